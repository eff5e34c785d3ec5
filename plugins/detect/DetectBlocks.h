#pragma once
#include <opencv2/objdetect.hpp>
#include <opencv2/wechat_qrcode.hpp>

#include "DetectCommon.h"

namespace inet::detect {

/// Detect/CascadeDetect: Haar or LBP cascade object detection (cv::CascadeClassifier).
class CascadeDetect : public Block {
  static constexpr In kImage{0, "image"};
  static constexpr Out kRects{0, "rects"}, kCount{1, "count"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;

 private:
  // The loaded cascade, kept while the file stays the same (loading takes tens of milliseconds).
  cv::CascadeClassifier classifier_;
  std::string loadedPath_;
};

/// Detect/HOGPeople: pedestrian detection with the default HOG + linear SVM people detector.
class HogPeople : public Block {
  static constexpr In kImage{0, "image"};
  static constexpr Out kRects{0, "rects"}, kWeights{1, "weights"}, kCount{2, "count"};

 public:
  HogPeople();
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;

 private:
  cv::HOGDescriptor hog_;
};

/// Detect/QRDetect: finds a QR code (cv::QRCodeDetector) and decodes it (cv::wechat_qrcode).
class QRDetect : public Block {
  static constexpr In kImage{0, "image"};
  static constexpr Out kText{0, "text"}, kCorners{1, "corners"}, kFound{2, "found"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;

 private:
  cv::QRCodeDetector locator_;
  cv::wechat_qrcode::WeChatQRCode decoder_;  // without its CNN models: the ZXing detector and decoder only
};

/// Detect/ArucoDetect: finds ArUco markers of a dictionary (cv::aruco::detectMarkers).
class ArucoDetect : public Block {
  static constexpr In kImage{0, "image"};
  static constexpr Out kIds{0, "ids"}, kCorners{1, "corners"}, kCount{2, "count"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Detect/DrawMarkers: outlines detected ArUco markers with their ids (cv::aruco::drawDetectedMarkers).
class DrawMarkers : public Block {
  static constexpr In kImageIn{0, "image"}, kCorners{1, "corners"}, kIds{2, "ids"};
  static constexpr Out kImageOut{0, "image"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

/// Detect/ArucoMarker: draws one ArUco marker (cv::aruco::drawMarker).
class ArucoMarker : public Block {
  static constexpr Out kImage{0, "image"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::detect
