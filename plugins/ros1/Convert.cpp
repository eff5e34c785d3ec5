#include "Convert.h"

#include <cv_bridge/cv_bridge.h>
#include <pcl/conversions.h>
#include <pcl_conversions/pcl_conversions.h>
#include <sensor_msgs/image_encodings.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstring>
#include <map>
#include <stdexcept>

namespace inet::ros1 {

ros::Time rosTime(std::int64_t ns) {
  if (ns <= 0) return ros::Time(0, 0);
  return ros::Time(static_cast<std::uint32_t>(ns / 1000000000), static_cast<std::uint32_t>(ns % 1000000000));
}
std::int64_t nanoseconds(const ros::Time& t) { return static_cast<std::int64_t>(t.sec) * 1000000000 + t.nsec; }

namespace {

const std::map<std::string, Kind>& kinds() {
  static const std::map<std::string, Kind> k{
      {"sensor_msgs/Image", Kind::Image},           {"sensor_msgs/CompressedImage", Kind::Compressed},
      {"sensor_msgs/CameraInfo", Kind::Camera},     {"geometry_msgs/PoseStamped", Kind::Pose},
      {"sensor_msgs/PointCloud2", Kind::Cloud},     {"sensor_msgs/JointState", Kind::Joints},
      {"std_msgs/Float64MultiArray", Kind::Numbers}, {"std_msgs/Float64", Kind::Float64},
      {"std_msgs/Int64", Kind::Int64},              {"std_msgs/Bool", Kind::Bool},
      {"std_msgs/String", Kind::String}};
  return k;
}

std_msgs::Header header(const Message& m) {
  std_msgs::Header h;
  h.seq = static_cast<std::uint32_t>(m.stamp.seq);
  h.stamp = m.stamp.stamped ? rosTime(m.stamp.ns) : ros::Time(0, 0);
  h.frame_id = m.frame;
  return h;
}

void readHeader(const std_msgs::Header& h, Message& m) {
  m.stamp = StampInfo{};
  m.stamp.seq = h.seq;
  if (h.stamp.sec != 0 || h.stamp.nsec != 0) {
    m.stamp.stamped = true;
    m.stamp.ns = nanoseconds(h.stamp);
  }
  m.frame = h.frame_id;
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

// Why an image message cannot be what it says, or "": its size checked against its data
// before anything of the size it claims is allocated (`pixel`: bytes a pixel).
std::string sizeProblem(std::uint32_t width, std::uint32_t height, std::uint32_t step, std::size_t bytes,
                        std::size_t pixel, const std::string& encoding) {
  const std::size_t row = static_cast<std::size_t>(width) * pixel;
  if (width <= (1u << 20) && height <= (1u << 20) && step >= row && bytes >= static_cast<std::size_t>(step) * height)
    return "";
  return "the " + std::to_string(width) + "x" + std::to_string(height) + " " + encoding + " image's data (" +
         std::to_string(bytes) + " bytes, step " + std::to_string(step) + ") is shorter than its size says";
}

// An encoding the direct path does not know (Bayer, YUV 4:2:2, 16-bit colour...): converted
// by cv_bridge to BGR (colour) or kept (gray), after the data's size is checked.
void decodeOther(const sensor_msgs::Image& p, Message& m) {
  namespace enc = sensor_msgs::image_encodings;
  int bits = 0, channels = 0;
  try {
    bits = enc::bitDepth(p.encoding);
    channels = enc::numChannels(p.encoding);
  } catch (const std::exception&) {
  }
  if (bits <= 0 || channels <= 0) throw std::runtime_error("image encoding '" + p.encoding + "' is not supported");
  const std::string size =
      sizeProblem(p.width, p.height, p.step, p.data.size(), static_cast<std::size_t>(bits / 8 * channels), p.encoding);
  if (!size.empty()) throw std::runtime_error(size);
  const bool colour = enc::isColor(p.encoding) || enc::isBayer(p.encoding) || p.encoding == enc::YUV422;
  const std::string target = !colour ? std::string() : bits == 16 && !enc::isBayer(p.encoding) ? "bgr16" : "bgr8";
  cv_bridge::CvImagePtr image;
  try {
    image = cv_bridge::toCvCopy(p, target);
  } catch (const std::exception& e) {
    throw std::runtime_error("image encoding '" + p.encoding + "': " + e.what());
  }
  m.image = image->image;
  readHeader(p.header, m);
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

std::vector<std::string> supportedDatatypes() {
  std::vector<std::pair<Kind, std::string>> all;
  for (const auto& [name, k] : kinds()) all.emplace_back(k, name);
  std::sort(all.begin(), all.end());
  std::vector<std::string> names;
  for (auto& [k, name] : all) names.push_back(name);
  return names;
}

// ---- encode ---------------------------------------------------------------------------------

// ---- ImageValue: sensor_msgs/Image's wire format from and into a cv::Mat -----------------

namespace {

std::string wireEncoding(const ImageValue& m) { return m.image.empty() ? m.encoding : encodingOf(m.image); }

thread_local cv::Mat* lentImage = nullptr;

}  // namespace

ImageLoan::ImageLoan(cv::Mat* image) { lentImage = image; }
ImageLoan::~ImageLoan() { lentImage = nullptr; }

std::uint32_t serializedLength(const ImageValue& m) {
  const std::uint32_t header = ros::serialization::serializationLength(m.header);
  const std::uint64_t data = m.image.empty() ? m.raw.size() : static_cast<std::uint64_t>(m.image.cols) * m.image.elemSize() * m.image.rows;
  return static_cast<std::uint32_t>(header + 4 + 4 + 4 + wireEncoding(m).size() + 1 + 4 + 4 + data);
}

void write(ros::serialization::OStream& s, const ImageValue& m) {
  s.next(m.header);
  if (m.image.empty()) {
    s.next(m.height);
    s.next(m.width);
    s.next(m.encoding);
    s.next(m.bigendian);
    s.next(m.step);
    s.next(static_cast<std::uint32_t>(m.raw.size()));
    if (!m.raw.empty()) std::memcpy(s.advance(static_cast<std::uint32_t>(m.raw.size())), m.raw.data(), m.raw.size());
    return;
  }
  const cv::Mat& img = m.image;
  const auto row = static_cast<std::uint32_t>(static_cast<std::size_t>(img.cols) * img.elemSize());
  s.next(static_cast<std::uint32_t>(img.rows));
  s.next(static_cast<std::uint32_t>(img.cols));
  s.next(encodingOf(img));
  s.next(static_cast<std::uint8_t>(0));
  s.next(row);
  s.next(row * static_cast<std::uint32_t>(img.rows));
  if (img.isContinuous()) {
    std::memcpy(s.advance(row * static_cast<std::uint32_t>(img.rows)), img.data, static_cast<std::size_t>(row) * img.rows);
  } else {
    for (int r = 0; r < img.rows; ++r) std::memcpy(s.advance(row), img.ptr(r), row);
  }
}

void read(ros::serialization::IStream& s, ImageValue& m) {
  s.next(m.header);
  s.next(m.height);
  s.next(m.width);
  s.next(m.encoding);
  s.next(m.bigendian);
  s.next(m.step);
  std::uint32_t length = 0;
  s.next(length);
  const std::uint8_t* data = s.advance(length);  // (throws when the message is shorter)
  m.image.release();
  m.raw.clear();
  bool rgb = false;
  const int type = typeOfEncoding(m.encoding, rgb);
  const std::size_t row = type < 0 ? 0 : static_cast<std::size_t>(m.width) * CV_ELEM_SIZE(type);
  const bool direct = type >= 0 && (!m.bigendian || CV_ELEM_SIZE1(type) == 1) &&
                      sizeProblem(m.width, m.height, m.step, length, CV_ELEM_SIZE(type), m.encoding).empty();
  if (!direct) {  // decode() converts it or says what is wrong
    m.raw.assign(data, data + length);
    return;
  }
  cv::Mat* lent = lentImage;
  lentImage = nullptr;
  if (lent && lent->rows == static_cast<int>(m.height) && lent->cols == static_cast<int>(m.width) &&
      lent->type() == type && lent->u && lent->u->refcount == 1)
    m.image = *lent;  // the buffer of an earlier frame that no one holds any more
  else
    m.image.create(static_cast<int>(m.height), static_cast<int>(m.width), type);
  if (m.step == row && m.image.isContinuous())
    std::memcpy(m.image.data, data, row * m.height);
  else
    for (int r = 0; r < m.image.rows; ++r) std::memcpy(m.image.ptr(r), data + static_cast<std::size_t>(m.step) * r, row);
}

void encode(const Message& m, ImageValue& msg) {
  if (m.image.dims > 2) throw std::runtime_error("an image of " + std::to_string(m.image.dims) + " dimensions has no message");
  msg.header = header(m);
  msg.image = m.image;  // shared, not copied: values are never changed once made
  msg.encoding = encodingOf(m.image);
}

void decode(const ImageValue& in, Message& m) {
  if (in.image.empty()) {  // read() kept it as received: an encoding for cv_bridge, or one to refuse
    bool rgb = false;
    const int type = typeOfEncoding(in.encoding, rgb);
    if (type >= 0 && in.bigendian && CV_ELEM_SIZE1(type) > 1) throw std::runtime_error("big-endian images are not supported");
    if (type >= 0)
      throw std::runtime_error(sizeProblem(in.width, in.height, in.step, in.raw.size(), CV_ELEM_SIZE(type), in.encoding));
    sensor_msgs::Image msg;
    msg.header = in.header;
    msg.height = in.height;
    msg.width = in.width;
    msg.encoding = in.encoding;
    msg.is_bigendian = in.bigendian;
    msg.step = in.step;
    msg.data = in.raw;
    decodeOther(msg, m);
    return;
  }
  if (in.encoding == "rgb8" || in.encoding == "rgba8")
    cv::cvtColor(in.image, m.image, in.image.channels() == 3 ? cv::COLOR_RGB2BGR : cv::COLOR_RGBA2BGRA);
  else
    m.image = in.image;  // the publisher's own pixels when it is in this process
  readHeader(in.header, m);
}

void encode(const Message& m, sensor_msgs::CompressedImage& msg) {
  const cv::Mat& img = m.image;
  const std::string format = m.text.empty() ? "jpeg" : m.text;
  if (format != "jpeg" && format != "png") throw std::runtime_error("'" + format + "' is not a compressed format (jpeg, png)");
  const bool jpeg = format == "jpeg";
  if (jpeg && !(img.depth() == CV_8U && (img.channels() == 1 || img.channels() == 3)))
    throw std::runtime_error("JPEG takes 8-bit gray or colour images, not " + encodingOf(img) + "; choose png");
  if (!jpeg && !((img.depth() == CV_8U || img.depth() == CV_16U) && img.channels() != 2))
    throw std::runtime_error("PNG takes 8- or 16-bit images of 1, 3 or 4 channels, not " + encodingOf(img));
  const std::string enc = encodingOf(img);
  cv_bridge::CvImage(header(m), enc, img).toCompressedImageMsg(msg, jpeg ? cv_bridge::JPG : cv_bridge::PNG);
  msg.format = enc + "; " + format + " compressed " + enc;  // as image_transport's compressed transport says it
}

void encode(const Message& m, sensor_msgs::CameraInfo& msg) {
  msg.header = header(m);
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
}

void encode(const Message& m, geometry_msgs::PoseStamped& msg) {
  msg.header = header(m);
  msg.pose.position.x = m.pose.translation().x();
  msg.pose.position.y = m.pose.translation().y();
  msg.pose.position.z = m.pose.translation().z();
  Eigen::Quaterniond q(m.pose.linear());
  msg.pose.orientation.x = q.x();
  msg.pose.orientation.y = q.y();
  msg.pose.orientation.z = q.z();
  msg.pose.orientation.w = q.w();
}

void encode(const Message& m, sensor_msgs::PointCloud2& msg) {
  pcl::PCLPointCloud2 pc;
  pcl::toPCLPointCloud2(m.cloud, pc);
  pcl_conversions::moveFromPCL(pc, msg);
  msg.header = header(m);
}

void encode(const Message& m, sensor_msgs::JointState& msg) {
  msg.header = header(m);
  msg.name = m.names;
  msg.position = m.numbers;
}

void encode(const Message& m, std_msgs::Float64MultiArray& msg) { msg.data = m.numbers; }
void encode(const Message& m, std_msgs::Float64& msg) { msg.data = m.real; }
void encode(const Message& m, std_msgs::Int64& msg) { msg.data = m.integer; }
void encode(const Message& m, std_msgs::Bool& msg) { msg.data = m.boolean; }
void encode(const Message& m, std_msgs::String& msg) { msg.data = m.text; }

// ---- decode ---------------------------------------------------------------------------------

void decode(const sensor_msgs::CompressedImage& p, Message& m) {
  if (p.data.empty()) throw std::runtime_error("the compressed image has no data");
  cv_bridge::CvImagePtr image;
  try {
    image = cv_bridge::toCvCopy(p);
  } catch (const std::exception&) {  // said below, with the message's format and size
    image.reset();
  }
  if (!image || image->image.empty())
    throw std::runtime_error("the compressed image (format '" + p.format + "', " + std::to_string(p.data.size()) +
                             " bytes) cannot be decoded");
  m.image = image->image;
  if (image->encoding == sensor_msgs::image_encodings::RGB8) cv::cvtColor(m.image, m.image, cv::COLOR_RGB2BGR);
  if (image->encoding == sensor_msgs::image_encodings::RGBA8) cv::cvtColor(m.image, m.image, cv::COLOR_RGBA2BGRA);
  m.text = p.format.find("png") != std::string::npos ? "png" : "jpeg";
  readHeader(p.header, m);
}

void decode(const sensor_msgs::CameraInfo& p, Message& m) {
  for (int i = 0; i < 9; ++i) m.K.val[i] = p.K[static_cast<std::size_t>(i)];
  m.size = cv::Size(static_cast<int>(p.width), static_cast<int>(p.height));
  if (!p.D.empty()) m.distortion = cv::Mat(1, static_cast<int>(p.D.size()), CV_64F, const_cast<double*>(p.D.data())).clone();
  readHeader(p.header, m);
}

void decode(const geometry_msgs::PoseStamped& p, Message& m) {
  m.pose.translation() = Eigen::Vector3d(p.pose.position.x, p.pose.position.y, p.pose.position.z);
  Eigen::Quaterniond q(p.pose.orientation.w, p.pose.orientation.x, p.pose.orientation.y, p.pose.orientation.z);
  if (!(q.norm() > 1e-9)) throw std::runtime_error("the pose's orientation is not a rotation (a quaternion of length 0)");
  m.pose.linear() = q.normalized().toRotationMatrix();
  readHeader(p.header, m);
}

void decode(const sensor_msgs::PointCloud2& p, Message& m) {
  pcl::PCLPointCloud2 pc;
  pcl_conversions::toPCL(p, pc);
  if (p.data.size() < static_cast<std::size_t>(p.row_step) * p.height)
    throw std::runtime_error("the cloud's data is shorter than its size says");
  // PCL reads each field at its offset in every point: they must lie inside the point, and the
  // points inside the rows (a hostile message says otherwise).
  if (static_cast<std::uint64_t>(pc.point_step) * pc.width > pc.row_step)
    throw std::runtime_error("the cloud's rows are shorter than its points say");
  for (const auto& f : pc.fields) {
    static const unsigned bytes[] = {0, 1, 1, 2, 2, 4, 4, 4, 8};  // sensor_msgs/PointField datatypes 1..8
    if (f.datatype < 1 || f.datatype > 8)
      throw std::runtime_error("the cloud's field '" + f.name + "' has the unknown datatype " + std::to_string(f.datatype));
    if (static_cast<std::uint64_t>(f.offset) + static_cast<std::uint64_t>(bytes[f.datatype]) * std::max<std::uint32_t>(f.count, 1) >
        pc.point_step)
      throw std::runtime_error("the cloud's field '" + f.name + "' lies outside its points");
  }
  pcl::fromPCLPointCloud2(pc, m.cloud);
  readHeader(p.header, m);
}

void decode(const sensor_msgs::JointState& p, Message& m) {
  if (!p.position.empty() && p.position.size() != p.name.size())
    throw std::runtime_error("the joint state names " + std::to_string(p.name.size()) + " joints and has " +
                             std::to_string(p.position.size()) + " positions");
  m.names = p.name;
  m.numbers.assign(p.position.begin(), p.position.end());
  readHeader(p.header, m);
}

void decode(const std_msgs::Float64MultiArray& p, Message& m) { m.numbers = p.data; }
void decode(const std_msgs::Float64& p, Message& m) { m.real = p.data; }
void decode(const std_msgs::Int64& p, Message& m) { m.integer = p.data; }
void decode(const std_msgs::Bool& p, Message& m) { m.boolean = p.data != 0; }
void decode(const std_msgs::String& p, Message& m) { m.text = p.data; }

}  // namespace inet::ros1
