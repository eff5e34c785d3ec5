#include "Codec.h"

#include "SharedArena.h"

#include <cstring>
#include <opencv2/imgcodecs.hpp>

#include "logicnet/CameraModel.h"
#include "logicnet/Payloads.h"
#include "logicnet/Types.h"

namespace inet::remote {

std::optional<pb::SharedRef> writeShared(const EncodeOptions& o, std::size_t bytes,
                                         const std::function<void(unsigned char*)>& fill) {
  SharedArena::Ref ref;
  if (!o.arena || bytes < o.sharedMinBytes || !o.arena->write(bytes, fill, ref)) return std::nullopt;
  pb::SharedRef s;
  s.set_offset(ref.offset);
  s.set_size(ref.size);
  s.set_seq(ref.seq);
  return s;
}

namespace {

constexpr int kMaxSide = 1 << 16;       // the widest and tallest image a message may describe
constexpr std::size_t kMaxCells = 1u << 26;  // the most numbers a matrix may hold

bool is2D(std::string_view kind) {
  return kind == viewkind::Text || kind == viewkind::Scalar || kind == viewkind::Table || kind == viewkind::Plot ||
         kind == viewkind::Histogram || kind == viewkind::Image || kind == viewkind::Shapes;
}


void putMatrix(const cv::Mat& m, pb::Matrix& out) {
  cv::Mat d;
  m.reshape(1, m.rows).convertTo(d, CV_64F);
  out.set_rows(d.rows);
  out.set_cols(d.cols);
  out.set_depth(m.depth());
  auto* data = out.mutable_data();
  data->Reserve(static_cast<int>(d.total()));
  for (int r = 0; r < d.rows; ++r) data->Add(d.ptr<double>(r), d.ptr<double>(r) + d.cols);
}

cv::Mat getMatrix(const pb::Matrix& in, std::string& error) {
  const auto rows = static_cast<std::size_t>(in.rows()), cols = static_cast<std::size_t>(in.cols());
  if (in.rows() < 0 || in.cols() < 0 || rows * cols != static_cast<std::size_t>(in.data_size()) ||
      rows * cols > kMaxCells) {
    error = "a matrix of " + std::to_string(in.rows()) + " x " + std::to_string(in.cols()) + " with " +
            std::to_string(in.data_size()) + " numbers";
    return {};
  }
  cv::Mat d(in.rows(), in.cols(), CV_64F);
  if (!in.data().empty()) std::memcpy(d.data, in.data().data(), rows * cols * sizeof(double));
  const int depth = in.depth();
  if (depth == CV_32F || depth == CV_8U || depth == CV_16U || depth == CV_16S || depth == CV_32S || depth == CV_8S) {
    cv::Mat m;
    d.convertTo(m, depth);
    return m;
  }
  return d;
}

void putImage(const cv::Mat& img, const EncodeOptions& o, pb::Image& out) {
  out.set_width(img.cols);
  out.set_height(img.rows);
  out.set_channels(img.channels());
  out.set_depth(img.depth());
  const int ch = img.channels(), depth = img.depth();
  const bool pngable = (depth == CV_8U || depth == CV_16U) && (ch == 1 || ch == 3 || ch == 4);
  const bool jpegable = depth == CV_8U && (ch == 1 || ch == 3);
  pb::ImageEncoding enc = o.encoding;
  if (enc == pb::JPEG && !jpegable) enc = pb::PNG;
  if (enc == pb::PNG && !pngable) enc = pb::RAW;
  std::vector<uchar> buf;
  if (enc == pb::PNG) {
    // Speed over size: a stream is looked at, not archived (level 1 is 3-4x faster than 3).
    if (!cv::imencode(".png", img, buf, {cv::IMWRITE_PNG_COMPRESSION, 1})) enc = pb::RAW;
  } else if (enc == pb::JPEG) {
    const int q = o.jpegQuality >= 1 && o.jpegQuality <= 100 ? o.jpegQuality : 90;
    if (!cv::imencode(".jpg", img, buf, {cv::IMWRITE_JPEG_QUALITY, q})) enc = pb::RAW;
  }
  out.set_encoding(enc);
  if (enc != pb::RAW) {
    out.set_data(buf.data(), buf.size());
    return;
  }
  const std::size_t row = img.cols * img.elemSize();
  if (auto shared = writeShared(o, row * img.rows, [&](unsigned char* to) {
        for (int r = 0; r < img.rows; ++r) std::memcpy(to + r * row, img.ptr(r), row);
      })) {
    *out.mutable_shared() = *shared;
    return;
  }
  std::string* data = out.mutable_data();
  data->resize(row * img.rows);
  for (int r = 0; r < img.rows; ++r) std::memcpy(data->data() + r * row, img.ptr(r), row);
}

cv::Mat getImage(const pb::Image& in, std::string& error, const SharedArena* arena) {
  const int w = in.width(), h = in.height(), ch = in.channels(), depth = in.depth();
  if (w <= 0 || h <= 0 || w > kMaxSide || h > kMaxSide || ch < 1 || ch > 4 || depth < CV_8U || depth > CV_16F) {
    error = "an image of " + std::to_string(w) + " x " + std::to_string(h) + ", " + std::to_string(ch) +
            " channels, depth " + std::to_string(depth);
    return {};
  }
  const int type = CV_MAKETYPE(depth, ch);
  if (in.has_shared()) {
    cv::Mat m(h, w, type);
    const SharedArena::Ref ref{in.shared().offset(), in.shared().size(), in.shared().seq()};
    if (ref.size != m.total() * m.elemSize()) {
      error = "a shared image of " + std::to_string(w) + " x " + std::to_string(h) + " with " + std::to_string(ref.size) + " bytes";
      return {};
    }
    if (!arena) {
      error = "an image in shared memory that this client has not mapped";
      return {};
    }
    if (!arena->read(ref, m.data)) {
      error = "an image overwritten in shared memory before it was read";
      return {};
    }
    return m;
  }
  if (in.encoding() == pb::RAW) {
    cv::Mat m(h, w, type);
    if (in.data().size() != m.total() * m.elemSize()) {
      error = "a raw image of " + std::to_string(w) + " x " + std::to_string(h) + " with " +
              std::to_string(in.data().size()) + " bytes";
      return {};
    }
    std::memcpy(m.data, in.data().data(), in.data().size());
    return m;
  }
  const cv::Mat bytes(1, static_cast<int>(in.data().size()), CV_8U, const_cast<char*>(in.data().data()));
  cv::Mat m;
  try {
    m = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
  }
  if (m.empty() || m.cols != w || m.rows != h || m.type() != type) {
    error = "an encoded image that does not decode to " + std::to_string(w) + " x " + std::to_string(h);
    return {};
  }
  return m;
}

template <class Field, class T>
void putAll(Field* field, std::initializer_list<T> xs) {
  for (T x : xs) field->Add(x);
}

template <class T, class Field>
std::vector<T> evenGroups(const Field& f, int group, std::string& error, const char* what) {
  if (f.size() % group != 0) {
    error = std::string("a list of ") + what + " with " + std::to_string(f.size()) + " numbers";
    return {};
  }
  std::vector<T> out(f.size() / group);
  for (std::size_t i = 0; i < out.size(); ++i)
    for (int k = 0; k < group; ++k) out[i][k] = f[static_cast<int>(i) * group + k];
  return out;
}

}  // namespace

void putPose(const Pose& p, pb::Pose& out) {
  const Eigen::Matrix4d m = p.matrix();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out.add_matrix(m(r, c));
}

bool getPose(const pb::Pose& in, Pose& out, std::string& error) {
  if (in.matrix_size() != 16) {
    error = "a pose of " + std::to_string(in.matrix_size()) + " numbers (16 expected)";
    return false;
  }
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = in.matrix(r * 4 + c);
  out.matrix() = m;
  return true;
}

bool encodeView(const std::string& kind, const Value& payload, const EncodeOptions& o, pb::View& out) {
  out.set_kind(kind);
  if (kind == viewkind::Text && payload.is<std::string>()) {
    out.set_text(payload.get<std::string>());
  } else if (kind == viewkind::Scalar) {
    double d = 0;
    if (!payload.toDouble(d)) return false;
    out.set_scalar(d);
  } else if (kind == viewkind::Table && payload.is<Table>()) {
    const Table& t = payload.get<Table>();
    pb::Table* pt = out.mutable_table();
    for (const auto& c : t.columns) pt->add_columns(c);
    for (const auto& r : t.rowNames) pt->add_row_names(r);
    for (const auto& row : t.rows) {
      pb::Matrix* m = pt->add_rows();
      m->set_rows(1);
      m->set_cols(static_cast<int>(row.size()));
      m->mutable_data()->Add(row.begin(), row.end());
    }
    pt->set_first_row(t.firstRow);
    pt->set_total_rows(t.totalRows);
    pt->set_total_columns(t.totalColumns);
    pt->set_plot_column(t.plotColumn);
    pt->set_note(t.note);
  } else if ((kind == viewkind::Plot || kind == viewkind::Plane) && payload.is<Numbers>()) {
    const Numbers& n = payload.get<Numbers>();
    pb::Matrix* m = out.mutable_numbers();
    m->set_rows(1);
    m->set_cols(static_cast<int>(n.size()));
    m->mutable_data()->Add(n.begin(), n.end());
  } else if ((kind == viewkind::Points3D || kind == viewkind::Boxes) && payload.is<cv::Mat>()) {
    putMatrix(payload.get<cv::Mat>(), *out.mutable_numbers());
  } else if (kind == viewkind::Histogram && payload.is<Histogram>()) {
    const Histogram& h = payload.get<Histogram>();
    pb::Histogram* ph = out.mutable_histogram();
    ph->mutable_bins()->Add(h.bins.begin(), h.bins.end());
    ph->set_low(h.low);
    ph->set_high(h.high);
  } else if (kind == viewkind::Image && payload.is<cv::Mat>()) {
    putImage(payload.get<cv::Mat>(), o, *out.mutable_image());
  } else if (kind == viewkind::Shapes && payload.is<Overlay>()) {
    const Overlay& s = payload.get<Overlay>();
    pb::Overlay* po = out.mutable_shapes();
    for (const auto& p : s.markers) putAll(po->mutable_markers(), {p.x, p.y});
    for (const auto& c : s.circles) putAll(po->mutable_circles(), {c[0], c[1], c[2]});
    for (const auto& l : s.lines) putAll(po->mutable_lines(), {l[0], l[1], l[2], l[3]});
    for (const auto& r : s.rects) putAll(po->mutable_rects(), {r.x, r.y, r.width, r.height});
    for (const auto& poly : s.polygons) {
      auto* pp = po->add_polygons();
      for (const auto& p : poly) putAll(pp->mutable_points(), {p.x, p.y});
    }
    po->set_count(s.count);
  } else if (kind == viewkind::Frame && payload.is<Pose>()) {
    putPose(payload.get<Pose>(), *out.mutable_frame());
  } else if (kind == viewkind::Camera && payload.is<CameraModel>()) {
    const CameraModel& c = payload.get<CameraModel>();
    pb::Camera* pc = out.mutable_camera();
    putMatrix(cv::Mat(c.K), *pc->mutable_intrinsics());
    cv::Mat d;
    if (!c.distortion.empty()) c.distortion.reshape(1, 1).convertTo(d, CV_64F);
    for (int i = 0; i < d.cols; ++i) pc->add_distortion(d.at<double>(0, i));
    pc->set_width(c.imageSize.width);
    pc->set_height(c.imageSize.height);
    putPose(c.pose, *pc->mutable_pose());
  } else if (kind == viewkind::Cloud || kind == viewkind::Clouds) {
    return encodeCloudView(kind, payload, o, out);
  } else if (kind == viewkind::Robot) {
    return encodeRobotView(payload, out);
  } else {
    return false;  // a kind without a message (robot), or a payload that is not the kind's
  }
  return true;
}

void encodeValue(const Value& v, const EncodeOptions& o, pb::PortValue& out) {
  out.set_empty(v.empty());
  if (v.empty()) return;
  out.set_type(v.type());
  out.set_description(v.describe());
  pb::Stamp* st = out.mutable_stamp();
  st->set_valid(v.stamp().valid());
  if (v.stamp().valid()) st->set_ns(v.stamp().ns);
  st->set_seq(v.stamp().seq);
  bool have2D = false, have3D = false;
  for (const std::string& kind : viewKinds(v)) {
    const bool twoD = is2D(kind);
    if (!o.allViews && (twoD ? have2D : have3D)) continue;
    const Value payload = viewAs(v, kind);
    if (payload.empty()) continue;
    pb::View view;
    if (!encodeView(kind, payload, o, view)) continue;
    *out.add_views() = std::move(view);
    (twoD ? have2D : have3D) = true;
  }
}

Value decodeView(const pb::View& view, std::string& error, const SharedArena* arena) {
  const std::string& kind = view.kind();
  switch (view.payload_case()) {
    case pb::View::kText:
      return Value::make<std::string>(type::String, view.text());
    case pb::View::kScalar:
      return Value::make<double>(type::Double, view.scalar());
    case pb::View::kTable: {
      const pb::Table& pt = view.table();
      Table t;
      t.columns.assign(pt.columns().begin(), pt.columns().end());
      t.rowNames.assign(pt.row_names().begin(), pt.row_names().end());
      for (const pb::Matrix& r : pt.rows()) t.rows.emplace_back(r.data().begin(), r.data().end());
      t.firstRow = pt.first_row();
      t.totalRows = pt.total_rows();
      t.totalColumns = pt.total_columns();
      t.plotColumn = pt.plot_column();
      t.note = pt.note();
      return Value::make<Table>(type::Table, std::move(t));
    }
    case pb::View::kNumbers: {
      if (kind == viewkind::Plot || kind == viewkind::Plane) {
        const auto& d = view.numbers().data();
        return Value::make<Numbers>(type::Numbers, Numbers(d.begin(), d.end()));
      }
      cv::Mat m = getMatrix(view.numbers(), error);
      return m.empty() && !error.empty() ? Value() : Value::make<cv::Mat>(type::Matrix, std::move(m));
    }
    case pb::View::kHistogram: {
      const pb::Histogram& ph = view.histogram();
      Histogram h{{ph.bins().begin(), ph.bins().end()}, ph.low(), ph.high()};
      return Value::make<Histogram>(type::Histogram, std::move(h));
    }
    case pb::View::kImage: {
      cv::Mat m = getImage(view.image(), error, arena);
      return m.empty() ? Value() : Value::make<cv::Mat>(type::Image, std::move(m));
    }
    case pb::View::kShapes: {
      const pb::Overlay& po = view.shapes();
      Overlay s;
      for (const auto& p : evenGroups<cv::Vec2f>(po.markers(), 2, error, "markers")) s.markers.emplace_back(p[0], p[1]);
      s.circles = evenGroups<cv::Vec3f>(po.circles(), 3, error, "circles");
      s.lines = evenGroups<cv::Vec4f>(po.lines(), 4, error, "lines");
      for (const auto& r : evenGroups<cv::Vec4i>(po.rects(), 4, error, "rectangles")) s.rects.emplace_back(r[0], r[1], r[2], r[3]);
      for (const auto& poly : po.polygons()) {
        std::vector<cv::Point> pts;
        for (const auto& p : evenGroups<cv::Vec2i>(poly.points(), 2, error, "polygon points")) pts.emplace_back(p[0], p[1]);
        s.polygons.push_back(std::move(pts));
      }
      s.count = po.count();
      return error.empty() ? Value::make<Overlay>(type::Any, std::move(s)) : Value();
    }
    case pb::View::kCloud:
    case pb::View::kClouds:
      return decodeCloudView(view, error, arena);
    case pb::View::kRobot:
      return decodeRobotView(view, error);
    case pb::View::kFrame: {
      Pose p;
      return getPose(view.frame(), p, error) ? Value::make<Pose>(type::Pose, p) : Value();
    }
    case pb::View::kCamera: {
      const pb::Camera& pc = view.camera();
      CameraModel c;
      cv::Mat K = getMatrix(pc.intrinsics(), error);
      if (K.rows != 3 || K.cols != 3) {
        if (error.empty()) error = "camera intrinsics that are not 3 x 3";
        return {};
      }
      K.convertTo(K, CV_64F);
      c.K = cv::Matx33d(K);
      if (pc.distortion_size() > 0) c.distortion = cv::Mat(1, pc.distortion_size(), CV_64F, const_cast<double*>(pc.distortion().data())).clone();
      c.imageSize = {pc.width(), pc.height()};
      return getPose(pc.pose(), c.pose, error) ? Value::make<CameraModel>(type::Camera, std::move(c)) : Value();
    }
    case pb::View::PAYLOAD_NOT_SET:
      break;
  }
  error = "a view of kind '" + kind + "' without a payload";
  return {};
}

RemoteValue decodeValue(const pb::PortValue& in, const SharedArena* arena) {
  RemoteValue v;
  v.port = in.port();
  v.pass = in.pass_number();
  v.empty = in.empty();
  v.type = in.type();
  v.description = in.description();
  if (in.stamp().valid()) v.stamp.ns = in.stamp().ns();
  v.stamp.seq = in.stamp().seq();
  v.skipped = in.skipped();
  v.current = in.current();
  for (const pb::View& view : in.views()) {
    std::string error;
    Value payload = decodeView(view, error, arena);
    if (!payload.empty()) v.views.emplace_back(view.kind(), std::move(payload));
  }
  return v;
}

Value RemoteValue::view(std::string_view kind) const {
  for (const auto& [k, payload] : views)
    if (k == kind) return payload;
  return {};
}

pb::BlockStatus toProto(BlockStatus s) { return static_cast<pb::BlockStatus>(static_cast<int>(s)); }

BlockStatus fromProto(pb::BlockStatus s) {
  const int i = static_cast<int>(s);
  return i >= 0 && i <= static_cast<int>(BlockStatus::Off) ? static_cast<BlockStatus>(i) : BlockStatus::Idle;
}

void toProto(const Event& e, pb::Event& out) {
  out.set_time_ns(std::chrono::duration_cast<std::chrono::nanoseconds>(e.time.time_since_epoch()).count());
  out.set_level(static_cast<pb::Event::Level>(static_cast<int>(e.level)));
  out.set_block(e.blockId);
  out.set_block_name(e.blockName);
  out.set_text(e.text);
}

Event fromProto(const pb::Event& e) {
  Event out;
  out.time = std::chrono::system_clock::time_point(
      std::chrono::duration_cast<std::chrono::system_clock::duration>(std::chrono::nanoseconds(e.time_ns())));
  const int level = static_cast<int>(e.level());
  out.level = level >= 0 && level <= 3 ? static_cast<LogLevel>(level) : LogLevel::Info;
  out.blockId = e.block();
  out.blockName = e.block_name();
  out.text = e.text();
  return out;
}

RemoteBlock fromProto(const pb::BlockState& b) {
  return {b.id(), b.name(), b.type(), fromProto(b.status()), std::chrono::nanoseconds(b.duration_ns()),
          std::chrono::nanoseconds(b.total_duration_ns()), b.runs(), b.message()};
}

RemotePass fromProto(const pb::PassReport& p) {
  RemotePass out;
  out.pass = p.pass_number();
  out.status = p.status();
  out.endOfStream = p.end_of_stream();
  out.running = p.running();
  out.duration = std::chrono::nanoseconds(p.duration_ns());
  out.blocksRun = p.blocks_run();
  for (const auto& b : p.blocks()) out.blocks.push_back(fromProto(b));
  out.problems.assign(p.problems().begin(), p.problems().end());
  out.failures.assign(p.failures().begin(), p.failures().end());
  for (const auto& f : p.feedback()) {
    RemoteFeedback rf{f.block(), {f.params().begin(), f.params().end()}, f.outcome(), f.message(),
                      {f.chosen().begin(), f.chosen().end()}, std::nullopt, f.iterations()};
    if (f.has_criterion()) rf.criterion = f.criterion();
    out.feedback.push_back(std::move(rf));
  }
  out.skipped = p.skipped();
  for (const auto& c : p.params_changed()) out.paramsChanged.push_back({c.block(), c.param(), c.value()});
  return out;
}

}  // namespace inet::remote
