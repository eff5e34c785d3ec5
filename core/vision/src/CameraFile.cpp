#include "logicnet/CameraFile.h"

#include <tinyxml2.h>

#include <algorithm>
#include <chrono>
#include <future>
#include <memory>
#include <thread>
#include <cstring>
#include <filesystem>

#include "logicnet/Error.h"
#include "logicnet/ReadFile.h"

namespace inet {

namespace {
constexpr std::uint64_t kMaxCameraFileBytes = 16ull << 20;
std::string sizeText(const cv::Size& s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

/// Reads matrix `key` of at most `maxValues` values. OpenCV allocates what a matrix node's
/// rows and cols say before it reads the data (a 1 KB file asked it for 16 GiB, found by
/// fuzzing): they are checked against the limit and against the data first.
cv::Mat smallMatrix(const cv::FileStorage& fs, const char* key, int maxValues, const std::string& file) {
  const cv::FileNode n = fs[key];
  cv::Mat m;
  if (n.empty()) return m;
  if (n.isMap()) {
    const cv::FileNode rows = n["rows"], cols = n["cols"], data = n["data"];
    if (!rows.isInt() || !cols.isInt())
      throw Error("camera file '" + file + "': '" + key + "' has no integer rows and cols");
    const long long r = static_cast<int>(rows), c = static_cast<int>(cols);
    if (r < 0 || c < 0 || r * c > maxValues)
      throw Error("camera file '" + file + "': '" + key + "' is " + std::to_string(r) + "x" + std::to_string(c) +
                  "; at most " + std::to_string(maxValues) + " values are expected");
    if (!data.isSeq() || static_cast<long long>(data.size()) < r * c)
      throw Error("camera file '" + file + "': '" + key + "' has fewer data values than rows x cols");
  } else if (n.isSeq() && static_cast<int>(n.size()) > maxValues) {
    throw Error("camera file '" + file + "': '" + key + "' has " + std::to_string(n.size()) + " values; at most " +
                std::to_string(maxValues) + " are expected");
  }
  n >> m;
  return m;
}
}  // namespace

/// The parsing by OpenCV, on the text read and checked by readCameraModel().
CameraModel parseCameraText(const std::string& text, const std::string& file) {
  cv::FileStorage fs;
  try {
    fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  } catch (const cv::Exception& e) {
    throw Error("camera file '" + file + "' is malformed: " + e.err);
  } catch (const std::exception& e) {  // OpenCV's parsers let std::length_error and others through
    throw Error("camera file '" + file + "' is malformed: " + e.what());
  }
  if (!fs.isOpened()) throw Error("camera file '" + file + "' is malformed or unreadable");
  CameraModel cam;
  try {
    cv::Mat K = smallMatrix(fs, "camera_matrix", 9, file), D, pose;
    if (K.rows != 3 || K.cols != 3) throw Error("camera file '" + file + "': 'camera_matrix' is missing or not 3x3");
    K.convertTo(K, CV_64F);
    cam.K = cv::Matx33d(K);
    if (fs["distortion_coefficients"].empty())
      throw Error("camera file '" + file + "': 'distortion_coefficients' is missing");
    D = smallMatrix(fs, "distortion_coefficients", 14, file);
    const auto nd = D.total();
    if (nd != 4 && nd != 5 && nd != 8 && nd != 12 && nd != 14)
      throw Error("camera file '" + file + "': 'distortion_coefficients' has " + std::to_string(nd) +
                  " values; OpenCV uses 4, 5, 8, 12 or 14");
    D.reshape(1, 1).convertTo(cam.distortion, CV_64F);
    if (!fs["image_width"].isInt() || !fs["image_height"].isInt())
      throw Error("camera file '" + file + "': 'image_width' and 'image_height' must be integers");
    cam.imageSize = cv::Size(static_cast<int>(fs["image_width"]), static_cast<int>(fs["image_height"]));
    if (cam.imageSize.width <= 0 || cam.imageSize.height <= 0)
      throw Error("camera file '" + file + "': the image size " + sizeText(cam.imageSize) + " is not positive");
    if (!fs["camera_pose"].empty()) {
      pose = smallMatrix(fs, "camera_pose", 16, file);
      if (pose.rows != 4 || pose.cols != 4) throw Error("camera file '" + file + "': 'camera_pose' is not 4x4");
      pose.convertTo(pose, CV_64F);
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) cam.pose.matrix()(r, c) = pose.at<double>(r, c);
    }
  } catch (const cv::Exception& e) {
    throw Error("camera file '" + file + "' is malformed: " + e.err);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error("camera file '" + file + "' is malformed: " + e.what());
  }
  if (cam.K(0, 0) <= 0 || cam.K(1, 1) <= 0)
    throw Error("camera file '" + file + "': camera_matrix is not a calibrated camera: its focal lengths must be positive");
  return cam;
}

CameraModel readCameraModel(const std::string& file) {
  // At most 16 MiB, whatever the path is (a camera model is a few hundred bytes).
  const std::string text = readFileLimited(file, kMaxCameraFileBytes, "camera file");
  // OpenCV's parsers are not safe on every malformed input (its XML parser dereferences a null
  // pointer on some, found by fuzzing): what no text format holds, and XML that is not well
  // formed, are refused before it sees them.
  if (std::memchr(text.data(), '\0', text.size()))
    throw Error("camera file '" + file + "' is malformed: it holds a NUL byte, so it is not YAML, XML or JSON text");
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '<') {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
      throw Error("camera file '" + file + "' is malformed XML: " + std::string(doc.ErrorStr() ? doc.ErrorStr() : "") +
                  " (line " + std::to_string(doc.ErrorLineNum()) + ")");
  }
  // OpenCV's YAML parser loops for ever on some files with '---' lines other than the one
  // document marker a camera file has (found by fuzzing, several variants). A camera file holds
  // one document: a second marker, or one that runs on into text, is refused with its line.
  {
    int markers = 0;
    std::size_t line = 1;
    for (std::size_t pos = 0; pos < text.size(); ++line) {
      std::size_t end = text.find('\n', pos);
      if (end == std::string::npos) end = text.size();
      std::size_t b = text.find_first_not_of(" \t", pos);
      if (b < end && text.compare(b, 3, "---") == 0) {
        std::size_t e = b;
        while (e < end && text[e] == '-') ++e;
        const bool alone = text.find_first_not_of(" \t\r", e) >= end && e - b == 3 && b == pos;
        if (!alone || ++markers > 1)
          throw Error("camera file '" + file + "' is malformed: line " + std::to_string(line) +
                      (alone ? ": a second YAML document ('---'); a camera file holds one"
                             : ": '---' that is not a document marker standing alone on its line"));
      }
      pos = end + 1;
    }
  }
  // OpenCV's parsers still loop for ever on some malformed files beyond those refused above
  // (fuzzing finds new ones): they run on a thread of their own, and a file they have not
  // parsed within two seconds is refused. That thread cannot be stopped; it is left to finish,
  // or to spin until the process ends (isolated runs end such a process).
  auto job = std::make_shared<std::packaged_task<CameraModel()>>([text, file] { return parseCameraText(text, file); });
  std::future<CameraModel> result = job->get_future();
  std::thread([job] { (*job)(); }).detach();
  if (result.wait_for(std::chrono::seconds(2)) != std::future_status::ready)
    throw Error("camera file '" + file + "' is malformed: OpenCV's parser did not finish within 2 s");
  return result.get();  // the parser's own Error, if it threw
}

}  // namespace inet
