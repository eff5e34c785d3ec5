#include "RosBag.h"

#include <geometry_msgs/PoseStamped.h>
#include <pcl/conversions.h>
#include <rosbag/bag.h>
#include <rosbag/query.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Float64.h>
#include <std_msgs/Float64MultiArray.h>
#include <std_msgs/Int64.h>
#include <std_msgs/String.h>

#include <opencv2/imgproc.hpp>

#include <cstring>
#include <map>
#include <stdexcept>

namespace inet::bag::ros1 {

namespace {

// A header stamp of 0 is ROS's "no stamp"; a value stamped exactly 0 ns (the first frame of a
// video file) is written with this connection-header field, so that it comes back stamped.
const char* const kStampField = "inet_stamp";

ros::Time rosTime(std::int64_t ns) {
  if (ns <= 0) return ros::Time(0, 0);
  return ros::Time(static_cast<std::uint32_t>(ns / 1000000000), static_cast<std::uint32_t>(ns % 1000000000));
}
std::int64_t nanoseconds(const ros::Time& t) { return static_cast<std::int64_t>(t.sec) * 1000000000 + t.nsec; }

std_msgs::Header header(const StampInfo& s, const std::string& frame) {
  std_msgs::Header h;
  h.seq = static_cast<std::uint32_t>(s.seq);
  h.stamp = s.stamped ? rosTime(s.ns) : ros::Time(0, 0);
  h.frame_id = frame;
  return h;
}

std::string encodingOf(const cv::Mat& m) {
  switch (m.type()) {
    case CV_8UC1: return "mono8";
    case CV_8UC3: return "bgr8";
    case CV_8UC4: return "bgra8";
    case CV_16UC1: return "mono16";
    default: break;
  }
  static const char* depths[] = {"8U", "8S", "16U", "16S", "32S", "32F", "64F", "16F"};
  return std::string(depths[m.depth()]) + "C" + std::to_string(m.channels());
}

int typeOfEncoding(const std::string& e, bool& rgb) {
  rgb = false;
  if (e == "mono8" || e == "8UC1") return CV_8UC1;
  if (e == "bgr8" || e == "8UC3") return CV_8UC3;
  if (e == "bgra8" || e == "8UC4") return CV_8UC4;
  if (e == "rgb8") return rgb = true, CV_8UC3;
  if (e == "rgba8") return rgb = true, CV_8UC4;
  if (e == "mono16" || e == "16UC1") return CV_16UC1;
  static const std::map<std::string, int> depths{{"8U", CV_8U},   {"8S", CV_8S},   {"16U", CV_16U}, {"16S", CV_16S},
                                                 {"32S", CV_32S}, {"32F", CV_32F}, {"64F", CV_64F}};
  auto c = e.find('C');
  if (c != std::string::npos && depths.count(e.substr(0, c))) {
    int n = std::atoi(e.c_str() + c + 1);
    if (n >= 1 && n <= 4) return CV_MAKETYPE(depths.at(e.substr(0, c)), n);
  }
  return -1;
}

StampInfo stampOf(const std_msgs::Header& h, const rosbag::MessageInstance& m) {
  StampInfo s;
  s.seq = h.seq;
  if (h.stamp.sec != 0 || h.stamp.nsec != 0) {
    s.stamped = true;
    s.ns = nanoseconds(h.stamp);
  } else {
    auto ch = m.getConnectionHeader();
    if (ch && ch->count(kStampField)) s.stamped = true;
  }
  return s;
}

const std::map<std::string, Kind>& kinds() {
  static const std::map<std::string, Kind> k{
      {"sensor_msgs/Image", Kind::Image},           {"sensor_msgs/CameraInfo", Kind::Camera},
      {"geometry_msgs/PoseStamped", Kind::Pose},    {"sensor_msgs/PointCloud2", Kind::Cloud},
      {"sensor_msgs/JointState", Kind::Joints},     {"std_msgs/Float64MultiArray", Kind::Numbers},
      {"std_msgs/Float64", Kind::Float64},          {"std_msgs/Int64", Kind::Int64},
      {"std_msgs/Bool", Kind::Bool},                {"std_msgs/String", Kind::String}};
  return k;
}

}  // namespace

const char* datatypeOf(Kind kind) {
  for (const auto& [name, k] : kinds())
    if (k == kind) return name.c_str();
  return "";
}

bool kindOf(const std::string& datatype, Kind& kind) {
  auto it = kinds().find(datatype);
  if (it == kinds().end()) return false;
  kind = it->second;
  return true;
}

// ---- Writer ---------------------------------------------------------------------------------

struct Writer::Impl {
  rosbag::Bag bag;
  bool closeChunk = false;

  template <class M>
  void put(const Message& src, const M& msg) {
    auto h = boost::make_shared<ros::M_string>();
    (*h)["type"] = ros::message_traits::datatype<M>();
    (*h)["md5sum"] = ros::message_traits::md5sum<M>();
    (*h)["message_definition"] = ros::message_traits::definition<M>();
    (*h)["callerid"] = "/imagenets";
    (*h)["latching"] = "0";
    if (src.stamp.stamped && src.stamp.ns == 0) (*h)[kStampField] = "zero";
    if (closeChunk) bag.setChunkThreshold(0);  // this message closes the chunk
    bag.write(src.topic, rosTime(std::max<std::int64_t>(src.timeNs, 1)), msg, h);
    if (closeChunk) {
      bag.setChunkThreshold(768 * 1024);
      closeChunk = false;
    }
  }
};

Writer::Writer(const std::string& path, Compression c) : d_(std::make_unique<Impl>()) {
  d_->bag.open(path, rosbag::bagmode::Write);
  d_->bag.setCompression(c == Compression::LZ4   ? rosbag::compression::LZ4
                         : c == Compression::BZ2 ? rosbag::compression::BZ2
                                                 : rosbag::compression::Uncompressed);
}

Writer::~Writer() {
  try {
    close();
  } catch (const std::exception&) {  // a full or vanished disk: nothing more can be done here
  }
}

void Writer::close() {
  if (d_->bag.isOpen()) d_->bag.close();
}

void Writer::closeChunkAfterNext() { d_->closeChunk = true; }

void Writer::write(const Message& m, const std::string& frame) {
  switch (m.kind) {
    case Kind::Image: {
      const cv::Mat& img = m.image;
      sensor_msgs::Image msg;
      msg.header = header(m.stamp, frame);
      msg.height = static_cast<std::uint32_t>(img.rows);
      msg.width = static_cast<std::uint32_t>(img.cols);
      msg.encoding = encodingOf(img);
      msg.is_bigendian = 0;
      const std::size_t row = static_cast<std::size_t>(img.cols) * img.elemSize();
      msg.step = static_cast<std::uint32_t>(row);
      msg.data.resize(row * static_cast<std::size_t>(img.rows));
      for (int r = 0; r < img.rows; ++r) std::memcpy(msg.data.data() + row * static_cast<std::size_t>(r), img.ptr(r), row);
      d_->put(m, msg);
      return;
    }
    case Kind::Camera: {
      sensor_msgs::CameraInfo msg;
      msg.header = header(m.stamp, frame);
      msg.width = static_cast<std::uint32_t>(m.size.width);
      msg.height = static_cast<std::uint32_t>(m.size.height);
      cv::Mat d;
      if (!m.distortion.empty()) m.distortion.reshape(1, 1).convertTo(d, CV_64F);
      if (!d.empty()) msg.D.assign(d.begin<double>(), d.end<double>());
      msg.distortion_model = msg.D.size() <= 5 ? "plumb_bob" : msg.D.size() == 8 ? "rational_polynomial" : "opencv";
      for (int i = 0; i < 9; ++i) msg.K[static_cast<std::size_t>(i)] = m.K.val[i];
      msg.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) msg.P[static_cast<std::size_t>(r * 4 + k)] = m.K(r, k);
      d_->put(m, msg);
      return;
    }
    case Kind::Pose: {
      geometry_msgs::PoseStamped msg;
      msg.header = header(m.stamp, frame);
      msg.pose.position.x = m.pose.translation().x();
      msg.pose.position.y = m.pose.translation().y();
      msg.pose.position.z = m.pose.translation().z();
      Eigen::Quaterniond q(m.pose.linear());
      msg.pose.orientation.x = q.x();
      msg.pose.orientation.y = q.y();
      msg.pose.orientation.z = q.z();
      msg.pose.orientation.w = q.w();
      d_->put(m, msg);
      return;
    }
    case Kind::Cloud: {
      pcl::PCLPointCloud2 pc;
      pcl::toPCLPointCloud2(m.cloud, pc);
      sensor_msgs::PointCloud2 msg;
      msg.header = header(m.stamp, frame);
      msg.height = pc.height;
      msg.width = pc.width;
      for (const auto& f : pc.fields) {
        sensor_msgs::PointField pf;
        pf.name = f.name;
        pf.offset = f.offset;
        pf.datatype = f.datatype;
        pf.count = f.count;
        msg.fields.push_back(pf);
      }
      msg.is_bigendian = pc.is_bigendian;
      msg.point_step = pc.point_step;
      msg.row_step = pc.row_step;
      msg.data = std::move(pc.data);
      msg.is_dense = pc.is_dense;
      d_->put(m, msg);
      return;
    }
    case Kind::Joints: {
      sensor_msgs::JointState msg;
      msg.header = header(m.stamp, frame);
      msg.name = m.names;
      msg.position = m.numbers;
      d_->put(m, msg);
      return;
    }
    case Kind::Numbers: {
      std_msgs::Float64MultiArray msg;
      msg.data = m.numbers;
      d_->put(m, msg);
      return;
    }
    case Kind::Float64: {
      std_msgs::Float64 msg;
      msg.data = m.real;
      d_->put(m, msg);
      return;
    }
    case Kind::Int64: {
      std_msgs::Int64 msg;
      msg.data = m.integer;
      d_->put(m, msg);
      return;
    }
    case Kind::Bool: {
      std_msgs::Bool msg;
      msg.data = m.boolean;
      d_->put(m, msg);
      return;
    }
    case Kind::String: {
      std_msgs::String msg;
      msg.data = m.text;
      d_->put(m, msg);
      return;
    }
  }
}

// ---- Reader ---------------------------------------------------------------------------------

struct Reader::Impl {
  rosbag::Bag bag;
  std::unique_ptr<rosbag::View> view;
  rosbag::View::iterator it, end;
  std::int64_t first = 0;
};

Reader::Reader(const std::string& path) : d_(std::make_unique<Impl>()) { d_->bag.open(path, rosbag::bagmode::Read); }
Reader::~Reader() = default;

std::vector<std::pair<std::string, std::string>> Reader::topics() const {
  std::map<std::string, std::string> t;
  rosbag::View all(d_->bag);
  for (const rosbag::ConnectionInfo* c : all.getConnections()) t[c->topic] = c->datatype;
  return {t.begin(), t.end()};
}

bool Reader::start(const std::vector<std::string>& topics, std::int64_t startNs) {
  d_->view = std::make_unique<rosbag::View>(d_->bag, rosbag::TopicQuery(topics));
  if (d_->view->size() == 0) return false;
  d_->first = nanoseconds(d_->view->getBeginTime());
  if (startNs > 0)  // a second view, from the start time on
    d_->view = std::make_unique<rosbag::View>(d_->bag, rosbag::TopicQuery(topics), rosTime(d_->first + startNs));
  d_->it = d_->view->begin();
  d_->end = d_->view->end();
  return d_->it != d_->end;
}

std::int64_t Reader::firstNs() const { return d_->first; }
bool Reader::atEnd() const { return !d_->view || d_->it == d_->end; }
std::int64_t Reader::nextTimeNs() const { return nanoseconds(d_->it->getTime()); }
const std::string& Reader::nextTopic() const { return d_->it->getTopic(); }

Message Reader::next(cv::Mat* reuse) {
  const rosbag::MessageInstance mi = *d_->it;  // a copy: the iterator moves on below
  Message m;
  m.topic = mi.getTopic();
  m.datatype = mi.getDataType();
  m.timeNs = nanoseconds(mi.getTime());
  ++d_->it;
  if (!kindOf(m.datatype, m.kind)) throw std::runtime_error("messages of type '" + m.datatype + "' are not supported");
  switch (m.kind) {
    case Kind::Image: {
      auto p = mi.instantiate<sensor_msgs::Image>();
      bool rgb = false;
      int type = typeOfEncoding(p->encoding, rgb);
      if (type < 0) throw std::runtime_error("image encoding '" + p->encoding + "' is not supported");
      cv::Mat img;
      if (reuse && reuse->rows == static_cast<int>(p->height) && reuse->cols == static_cast<int>(p->width) &&
          reuse->type() == type && !rgb && reuse->u && reuse->u->refcount == 1)
        img = *reuse;  // the buffer of an earlier frame that no one holds any more
      else
        img.create(static_cast<int>(p->height), static_cast<int>(p->width), type);
      const std::size_t row = static_cast<std::size_t>(img.cols) * img.elemSize();
      if (p->step < row || p->data.size() < static_cast<std::size_t>(p->step) * p->height)
        throw std::runtime_error("the image's data is shorter than its size says");
      if (p->is_bigendian && img.elemSize1() > 1) throw std::runtime_error("big-endian images are not supported");
      for (int r = 0; r < img.rows; ++r) std::memcpy(img.ptr(r), p->data.data() + static_cast<std::size_t>(p->step) * r, row);
      if (rgb) cv::cvtColor(img, img, img.channels() == 3 ? cv::COLOR_RGB2BGR : cv::COLOR_RGBA2BGRA);
      m.image = img;
      m.stamp = stampOf(p->header, mi);
      break;
    }
    case Kind::Camera: {
      auto p = mi.instantiate<sensor_msgs::CameraInfo>();
      for (int i = 0; i < 9; ++i) m.K.val[i] = p->K[static_cast<std::size_t>(i)];
      m.size = cv::Size(static_cast<int>(p->width), static_cast<int>(p->height));
      if (!p->D.empty()) m.distortion = cv::Mat(1, static_cast<int>(p->D.size()), CV_64F, p->D.data()).clone();
      m.stamp = stampOf(p->header, mi);
      break;
    }
    case Kind::Pose: {
      auto p = mi.instantiate<geometry_msgs::PoseStamped>();
      m.pose.translation() = Eigen::Vector3d(p->pose.position.x, p->pose.position.y, p->pose.position.z);
      m.pose.linear() = Eigen::Quaterniond(p->pose.orientation.w, p->pose.orientation.x, p->pose.orientation.y,
                                           p->pose.orientation.z)
                            .normalized()
                            .toRotationMatrix();
      m.stamp = stampOf(p->header, mi);
      break;
    }
    case Kind::Cloud: {
      auto p = mi.instantiate<sensor_msgs::PointCloud2>();
      pcl::PCLPointCloud2 pc;
      pc.height = p->height;
      pc.width = p->width;
      for (const auto& f : p->fields) {
        pcl::PCLPointField pf;
        pf.name = f.name;
        pf.offset = f.offset;
        pf.datatype = f.datatype;
        pf.count = f.count;
        pc.fields.push_back(pf);
      }
      pc.is_bigendian = p->is_bigendian;
      pc.point_step = p->point_step;
      pc.row_step = p->row_step;
      pc.data = p->data;
      pc.is_dense = p->is_dense;
      if (pc.data.size() < static_cast<std::size_t>(pc.row_step) * pc.height)
        throw std::runtime_error("the cloud's data is shorter than its size says");
      pcl::fromPCLPointCloud2(pc, m.cloud);
      m.stamp = stampOf(p->header, mi);
      break;
    }
    case Kind::Joints: {
      auto p = mi.instantiate<sensor_msgs::JointState>();
      m.names = p->name;
      m.numbers.assign(p->position.begin(), p->position.end());
      m.stamp = stampOf(p->header, mi);
      break;
    }
    case Kind::Numbers: m.numbers = mi.instantiate<std_msgs::Float64MultiArray>()->data; break;
    case Kind::Float64: m.real = mi.instantiate<std_msgs::Float64>()->data; break;
    case Kind::Int64: m.integer = mi.instantiate<std_msgs::Int64>()->data; break;
    case Kind::Bool: m.boolean = mi.instantiate<std_msgs::Bool>()->data != 0; break;
    case Kind::String: m.text = mi.instantiate<std_msgs::String>()->data; break;
  }
  return m;
}

}  // namespace inet::bag::ros1
