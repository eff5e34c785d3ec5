// The image-processing vocabulary's types: what each value says of itself, the files it can be
// written to and how the Designer shows it. Registered when the library is loaded.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "logicnet/CameraModel.h"
#include "logicnet/Lists.h"
#include "logicnet/Payloads.h"
#include "logicnet/Pose.h"
#include "logicnet/Types.h"
#include "logicnet/VisionTypes.h"

#include <filesystem>

namespace inet {
namespace {

std::string count(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(8);
  s << v;
  return s.str();
}

// ---- writers ----

std::vector<std::string> storageExtensions() { return {".yml", ".yaml", ".xml", ".json"}; }

template <class T>
std::string writeStorage(const std::string& path, const char* key, const T& what) {
  cv::FileStorage fs(path, cv::FileStorage::WRITE);
  if (!fs.isOpened()) return "cannot open for writing";
  fs << key << what;
  return {};
}

std::string writeMatStorage(const Value& v, const std::string& path, std::string&) {
  return writeStorage(path, std::string(v.type()) == type::Image ? "image" : "matrix", v.get<cv::Mat>());
}

std::string writeMatCsv(const Value& v, const std::string& path, std::string&) {
  const cv::Mat& m = v.get<cv::Mat>();
  cv::Mat d;
  m.reshape(1, m.rows).convertTo(d, CV_64F);
  std::ofstream o(path);
  if (!o) return "cannot open for writing";
  o.precision(17);
  for (int r = 0; r < d.rows; ++r) {
    for (int c = 0; c < d.cols; ++c) o << (c ? "," : "") << d.at<double>(r, c);
    o << '\n';
  }
  return o ? "" : "cannot write";
}

ValueWriteFn imageWriter(std::vector<int> opts, const char* warning = nullptr) {
  return [opts, warning](const Value& v, const std::string& path, std::string& warn) -> std::string {
    if (warning) warn = warning;
    // Encoded first, then written: a format that cannot take the image and a disk that cannot
    // take the file are told apart. (Encoders that write only to files get the file itself.)
    std::vector<uchar> bytes;
    bool encoded = false;
    try {
      encoded = cv::imencode(std::filesystem::path(path).extension().string(), v.get<cv::Mat>(), bytes, opts);
    } catch (const cv::Exception&) {
    }
    if (!encoded) {
      if (cv::imwrite(path, v.get<cv::Mat>(), opts)) return {};
      return "OpenCV could not write this image in this format";
    }
    std::ofstream o(path, std::ios::binary | std::ios::trunc);
    if (!o) return "cannot open for writing";
    o.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    o.close();
    return o ? "" : "writing it failed (the disk is full, or a file-size limit was reached)";
  };
}

std::vector<FileFormat> matFormats() {
  return {
      {{".png"}, "PNG, lossless", imageWriter({cv::IMWRITE_PNG_COMPRESSION, 3})},
      {{".tif", ".tiff"}, "TIFF, lossless, any depth", imageWriter({})},
      {{".bmp"}, "BMP", imageWriter({})},
      {{".pgm", ".ppm", ".pnm"}, "Netpbm", imageWriter({})},
      {{".exr"}, "OpenEXR, floating point", imageWriter({})},
      {{".hdr"}, "Radiance HDR", imageWriter({})},
      {{".webp"}, "WebP, lossless", imageWriter({cv::IMWRITE_WEBP_QUALITY, 101})},  // > 100 is lossless
      {{".jpg", ".jpeg"}, "JPEG at quality 100, lossy",
       imageWriter({cv::IMWRITE_JPEG_QUALITY, 100}, "JPEG is lossy; use .png or .tiff for exact pixels")},
      {storageExtensions(), "OpenCV YAML, XML or JSON", writeMatStorage},
      {{".csv"}, "CSV, channels as columns", writeMatCsv},
  };
}

cv::Mat poseMatrix(const Pose& p) {
  cv::Mat m(4, 4, CV_64F);
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) m.at<double>(r, k) = p.matrix()(r, k);
  return m;
}

std::string writeCamera(const Value& v, const std::string& path, std::string&) {
  const CameraModel& c = v.get<CameraModel>();
  cv::FileStorage fs(path, cv::FileStorage::WRITE);
  if (!fs.isOpened()) return "cannot open for writing";
  fs << "image_width" << c.imageSize.width << "image_height" << c.imageSize.height;
  fs << "camera_matrix" << cv::Mat(c.K) << "distortion_coefficients" << c.distortion;
  fs << "pose" << poseMatrix(c.pose);
  return {};
}

std::string writeHistogram(const Value& v, const std::string& path, std::string&) {
  const Histogram& h = v.get<Histogram>();
  std::ofstream o(path);
  if (!o) return "cannot open for writing";
  double w = h.bins.empty() ? 0 : (h.high - h.low) / static_cast<double>(h.bins.size());
  o << "bin_low,count\n";
  for (std::size_t i = 0; i < h.bins.size(); ++i) o << h.low + w * static_cast<double>(i) << ',' << h.bins[i] << '\n';
  return o ? "" : "cannot write";
}

std::string writePoints(const Value& v, const std::string& path, std::string&) {
  const auto& pts = v.get<Points2D>();
  std::ofstream o(path);
  if (!o) return "cannot open for writing";
  o.precision(9);
  o << "x,y\n";
  for (const auto& p : pts) o << p.x << ',' << p.y << '\n';
  return o ? "" : "cannot write";
}

// ---- views ----

Value matAsTable(const Value& v) {
  constexpr int kRows = 100000, kCols = 10000;  // the viewer shows far fewer
  const cv::Mat& m = v.get<cv::Mat>();
  Table t;
  if (m.empty() || m.dims != 2) return Value::make<Table>(type::Table, std::move(t));
  cv::Mat one = m.reshape(1, m.rows);
  const int rows = std::min(one.rows, kRows), cols = std::min(one.cols, kCols);
  cv::Mat d;
  one(cv::Rect(0, 0, cols, rows)).convertTo(d, CV_64F);
  t.rows.resize(static_cast<std::size_t>(rows));
  for (int r = 0; r < rows; ++r) t.rows[static_cast<std::size_t>(r)].assign(d.ptr<double>(r), d.ptr<double>(r) + cols);
  t.totalRows = static_cast<std::size_t>(one.rows);
  t.totalColumns = static_cast<std::size_t>(one.cols);
  return Value::make<Table>(type::Table, std::move(t));
}

bool numericColumns(const cv::Mat& m, int cols) {
  return m.dims == 2 && m.channels() == 1 && (m.depth() == CV_64F || m.depth() == CV_32F) && m.cols == cols;
}

std::vector<double> row(const Eigen::Matrix4d& P, int r) { return {P(r, 0), P(r, 1), P(r, 2), P(r, 3)}; }

Value cameraAsTable(const Value& v) {
  const CameraModel& cam = v.get<CameraModel>();
  Table t;
  t.columns = {"", "", "", ""};
  t.rowNames = {"K", "", "", "distortion", "image size", "pose R|t", "", "", ""};
  for (int r = 0; r < 3; ++r) t.rows.push_back({cam.K(r, 0), cam.K(r, 1), cam.K(r, 2)});
  std::vector<double> dist;
  if (!cam.distortion.empty()) {
    cv::Mat d;
    cam.distortion.reshape(1, 1).convertTo(d, CV_64F);
    dist.assign(d.ptr<double>(0), d.ptr<double>(0) + d.cols);
  }
  t.rows.push_back(dist);
  t.rows.push_back({static_cast<double>(cam.imageSize.width), static_cast<double>(cam.imageSize.height)});
  const Eigen::Matrix4d P = cam.pose.matrix();
  for (int r = 0; r < 4; ++r) t.rows.push_back(row(P, r));
  t.note = "fx " + number(cam.K(0, 0)) + "  fy " + number(cam.K(1, 1)) + "  cx " + number(cam.K(0, 2)) + "  cy " +
           number(cam.K(1, 2)) + "  (pixels); pose camera-to-world, translation in the calibration's units";
  return Value::make<Table>(type::Table, std::move(t));
}

std::string poseWords(const Pose& pose) {
  Eigen::AngleAxisd aa(pose.rotation());
  return "rotation " + number(aa.angle() * 180.0 / CV_PI) + "\u00b0 about (" + number(aa.axis().x()) + ", " +
         number(aa.axis().y()) + ", " + number(aa.axis().z()) + "), translation (" + number(pose.translation().x()) + ", " +
         number(pose.translation().y()) + ", " + number(pose.translation().z()) + ")";
}

Value poseAsTable(const Value& v) {
  const Pose& pose = v.get<Pose>();
  Table t;
  t.columns = {"", "", "", "t"};
  t.rowNames = {"", "", "", ""};
  const Eigen::Matrix4d P = pose.matrix();
  for (int r = 0; r < 4; ++r) t.rows.push_back(row(P, r));
  t.note = poseWords(pose);
  return Value::make<Table>(type::Table, std::move(t));
}

template <class T, class Fill>
ValueView shapes(Fill fill) {
  return {viewkind::Shapes, [fill](const Value& v) {
            const T& items = v.get<T>();
            Overlay o;
            o.count = items.size();
            for (const auto& item : items) fill(item, o);
            return Value::make<Overlay>(type::Any, std::move(o));
          }};
}

template <class T>
std::function<std::string(const Value&)> counted(const char* one, const char* many) {
  return [one, many](const Value& v) { return count(v.get<T>().size(), one, many); };
}

std::string describeMat(const Value& v) {
  const cv::Mat& m = v.get<cv::Mat>();
  return std::string(v.type()) + ' ' + std::to_string(m.cols) + 'x' + std::to_string(m.rows) + ' ' + cv::typeToString(m.type());
}

void addVisionTypes() {
  auto& reg = TypeRegistry::instance();
  const std::vector<FileFormat> mats = matFormats();
  reg.add({type::Image, "Image", "#2e7dd7", "cv::Mat image, 1 to 4 channels, any depth", {type::Matrix}, describeMat, mats,
           {{viewkind::Image, {}}}});
  reg.add({type::Matrix, "Matrix", "#8e24aa", "numeric cv::Mat (a table flows in as the matrix of its cells)",
           {type::Image, type::Table}, describeMat, mats,
           {{viewkind::Table, matAsTable},
            {viewkind::Points3D, [](const Value& v) { return numericColumns(v.get<cv::Mat>(), 3) ? v : Value(); }},
            {viewkind::Boxes, [](const Value& v) { return numericColumns(v.get<cv::Mat>(), 15) ? v : Value(); }}}});
  reg.add({type::Points2D, "2D points", "#f4511e", "list of cv::Point2f", {}, counted<Points2D>("point", "points"),
           {{storageExtensions(), "OpenCV YAML, XML or JSON",
             [](const Value& v, const std::string& path, std::string&) {
               return writeStorage(path, "points", v.get<Points2D>());
             }},
            {{".csv", "*"}, "CSV x,y", writePoints}},
           {shapes<Points2D>([](const cv::Point2f& p, Overlay& o) { o.markers.push_back(p); })}});
  reg.add({type::Histogram, "Histogram", "#fb8c00", "1-D histogram with range", {},
           [](const Value& v) { return "histogram of " + std::to_string(v.get<Histogram>().bins.size()) + " bins"; },
           {{{".csv", "*"}, "CSV bin_low,count", writeHistogram}}, {{viewkind::Histogram, {}}}});
  reg.add({type::Camera, "Camera model", "#00897b", "intrinsics, distortion, image size and pose", {},
           [](const Value& v) {
             const CameraModel& c = v.get<CameraModel>();
             return "camera " + std::to_string(c.imageSize.width) + 'x' + std::to_string(c.imageSize.height) + ", fx " +
                    number(c.K(0, 0)) + " fy " + number(c.K(1, 1));
           },
           {{storageExtensions(), "OpenCV YAML, XML or JSON", writeCamera}},
           {{viewkind::Table, cameraAsTable}, {viewkind::Camera, {}}}});
  reg.add({type::Pose, "Pose", "#3949ab", "rigid 3-D transform (Eigen::Isometry3d)", {},
           [](const Value& v) { return "pose: " + poseWords(v.get<Pose>()); },
           {{storageExtensions(), "OpenCV YAML, XML or JSON: a 4x4 matrix", [](const Value& v, const std::string& path, std::string&) {
               return writeStorage(path, "pose", poseMatrix(v.get<Pose>()));
             }}},
           {{viewkind::Table, poseAsTable}, {viewkind::Frame, {}}}});
  reg.add({type::KeyPoints, "Keypoints", "#ff7043", "feature keypoints (position, size, angle, response)", {},
           counted<KeyPoints>("keypoint", "keypoints"), {},
           {shapes<KeyPoints>([](const cv::KeyPoint& k, Overlay& o) {
             const int r = std::max(1, cvRound(k.size / 2));
             o.circles.emplace_back(k.pt.x, k.pt.y, static_cast<float>(r));
             if (k.angle >= 0) {
               const double a = k.angle * CV_PI / 180.0;
               const cv::Point2f end = k.pt + cv::Point2f(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)));
               o.lines.emplace_back(k.pt.x, k.pt.y, end.x, end.y);
             }
           })}});
  reg.add({type::Matches, "Matches", "#ab47bc", "descriptor matches (query, train, distance)", {},
           counted<Matches>("match", "matches")});
  reg.add({type::Contours, "Contours", "#26a69a", "lists of integer points, one list per contour", {},
           counted<Contours>("contour", "contours"), {},
           {shapes<Contours>([](const std::vector<cv::Point>& c, Overlay& o) { o.polygons.push_back(c); })}});
  reg.add({type::Rects, "Rectangles", "#5c6bc0", "axis-aligned rectangles", {}, counted<Rects>("rectangle", "rectangles"), {},
           {shapes<Rects>([](const cv::Rect& r, Overlay& o) { o.rects.push_back(r); })}});
  // One rectangle: the element of a rects list (Net/ForEach maps over the rectangles found).
  reg.add({"rect", "Rectangle", "#7986cb", "one axis-aligned rectangle (cv::Rect)", {},
           [](const Value& v) {
             const cv::Rect& r = v.get<cv::Rect>();
             return "rectangle " + std::to_string(r.width) + 'x' + std::to_string(r.height) + " at " + std::to_string(r.x) +
                    ',' + std::to_string(r.y);
           },
           {},
           {{viewkind::Shapes, [](const Value& v) {
              Overlay o;
              o.count = 1;
              o.rects.push_back(v.get<cv::Rect>());
              return Value::make<Overlay>(type::Any, std::move(o));
            }}}});
  registerListType(type::Rects, "rect", [](const Value& v) {
    std::vector<Value> items;
    for (const cv::Rect& r : v.get<Rects>()) items.push_back(Value::make<cv::Rect>("rect", r));
    return items;
  });
  reg.add({type::RotatedRects, "Rotated rectangles", "#7e57c2", "rectangles with centre, size and angle", {},
           counted<RotatedRects>("rotated rectangle", "rotated rectangles"), {},
           {shapes<RotatedRects>([](const cv::RotatedRect& r, Overlay& o) {
             cv::Point2f c[4];
             r.points(c);
             for (int i = 0; i < 4; ++i) o.lines.emplace_back(c[i].x, c[i].y, c[(i + 1) % 4].x, c[(i + 1) % 4].y);
           })}});
  reg.add({type::Segments, "Line segments", "#ec407a", "segments x1 y1 x2 y2", {}, counted<Segments>("segment", "segments"), {},
           {shapes<Segments>([](const cv::Vec4f& g, Overlay& o) { o.lines.push_back(g); })}});
  reg.add({type::Circles, "Circles", "#29b6f6", "circles x y radius", {}, counted<Circles>("circle", "circles"), {},
           {shapes<Circles>([](const cv::Vec3f& c, Overlay& o) { o.circles.push_back(c); })}});
}

}  // namespace

bool registerVisionTypes() {
  static const bool done = (addVisionTypes(), true);
  return done;
}

}  // namespace inet
