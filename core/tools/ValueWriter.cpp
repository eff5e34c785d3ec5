#include "ValueWriter.h"

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "logicnet/CameraModel.h"
#include "logicnet/Payloads.h"
#include "logicnet/Types.h"
#ifdef INET_HAVE_PCL
#include "logicnet/CloudFiles.h"
#endif

namespace inet {

namespace {
std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool writeCsv(const cv::Mat& m, const std::string& path) {
  cv::Mat d;
  m.reshape(1, m.rows).convertTo(d, CV_64F);
  std::ofstream o(path);
  if (!o) return false;
  o.precision(17);
  for (int r = 0; r < d.rows; ++r) {
    for (int c = 0; c < d.cols; ++c) o << (c ? "," : "") << d.at<double>(r, c);
    o << '\n';
  }
  return static_cast<bool>(o);
}
#ifdef INET_HAVE_PCL
// PCD or PLY, binary, by the shared writer of LogicNetCloudFiles; its messages start with the path.
std::string writeCloud(const PointCloud& pc, const std::string& path) {
  if (pc.empty()) return "the point cloud is empty";
  try {
    writeCloudFile(pc, path, CloudData::Binary);
  } catch (const std::exception& e) {
    std::string m = e.what();
    return m.rfind(path + ": ", 0) == 0 ? m.substr(path.size() + 2) : m;
  }
  return {};
}
#endif

}  // namespace

std::string writeValue(const Value& v, const std::string& path, std::string& warning) {
  if (v.empty()) return "the port has no value (the block did not run or failed)";
  std::string ext = lower(std::filesystem::path(path).extension().string());
  bool yaml = ext == ".yml" || ext == ".yaml" || ext == ".xml" || ext == ".json";
  try {
    if (v.is<cv::Mat>()) {
      const cv::Mat& m = v.get<cv::Mat>();
      if (yaml) {
        cv::FileStorage fs(path, cv::FileStorage::WRITE);
        if (!fs.isOpened()) return "cannot open for writing";
        fs << (std::string(v.type()) == type::Image ? "image" : "matrix") << m;
        return {};
      }
      if (ext == ".csv") return writeCsv(m, path) ? "" : "cannot write";
      std::vector<int> opts;
      if (ext == ".jpg" || ext == ".jpeg") {
        warning = "JPEG is lossy; use .png or .tiff for exact pixels";
        opts = {cv::IMWRITE_JPEG_QUALITY, 100};
      } else if (ext == ".png") {
        opts = {cv::IMWRITE_PNG_COMPRESSION, 3};
      } else if (ext != ".tif" && ext != ".tiff" && ext != ".bmp" && ext != ".pgm" && ext != ".ppm" && ext != ".pnm" &&
                 ext != ".exr" && ext != ".hdr" && ext != ".webp") {
        return "cannot tell an image format from '" + ext + "': use .png, .tiff, .bmp, .pgm, .ppm, .exr or .yml";
      }
      if (ext == ".webp") opts = {cv::IMWRITE_WEBP_QUALITY, 101};  // > 100 is lossless
      if (!cv::imwrite(path, m, opts)) return "OpenCV could not write this image in this format";
      return {};
    }
    if (v.is<CameraModel>()) {
      if (!yaml) return "camera models are written as OpenCV YAML: use .yml, .yaml, .xml or .json";
      const CameraModel& c = v.get<CameraModel>();
      cv::FileStorage fs(path, cv::FileStorage::WRITE);
      if (!fs.isOpened()) return "cannot open for writing";
      fs << "image_width" << c.imageSize.width << "image_height" << c.imageSize.height;
      fs << "camera_matrix" << cv::Mat(c.K) << "distortion_coefficients" << c.distortion;
      cv::Mat pose(4, 4, CV_64F);
      for (int r = 0; r < 4; ++r)
        for (int k = 0; k < 4; ++k) pose.at<double>(r, k) = c.pose.matrix()(r, k);
      fs << "pose" << pose;
      return {};
    }
    if (v.is<Histogram>()) {
      const Histogram& h = v.get<Histogram>();
      std::ofstream o(path);
      if (!o) return "cannot open for writing";
      double w = h.bins.empty() ? 0 : (h.high - h.low) / static_cast<double>(h.bins.size());
      o << "bin_low,count\n";
      for (std::size_t i = 0; i < h.bins.size(); ++i) o << h.low + w * static_cast<double>(i) << ',' << h.bins[i] << '\n';
      return {};
    }
    if (v.is<std::vector<cv::Point2f>>()) {
      const auto& pts = v.get<std::vector<cv::Point2f>>();
      if (yaml) {
        cv::FileStorage fs(path, cv::FileStorage::WRITE);
        if (!fs.isOpened()) return "cannot open for writing";
        fs << "points" << pts;
        return {};
      }
      std::ofstream o(path);
      if (!o) return "cannot open for writing";
      o.precision(9);
      o << "x,y\n";
      for (const auto& p : pts) o << p.x << ',' << p.y << '\n';
      return {};
    }
#ifdef INET_HAVE_PCL
    if (v.is<PointCloud>()) return writeCloud(v.get<PointCloud>(), path);
#endif
    std::string text;
    double d = 0;
    if (v.is<std::string>())
      text = v.get<std::string>();
    else if (v.toDouble(d) || v.is<bool>())
      text = v.describe();
    else
      return std::string("values of type '") + v.type() + "' cannot be saved to a file";
    std::ofstream o(path);
    if (!o) return "cannot open for writing";
    o << text << '\n';
    return o ? "" : "cannot write";
  } catch (const std::exception& e) {
    return e.what();
  }
}

}  // namespace inet
