#pragma once
#include <opencv2/objdetect.hpp>
#include <opencv2/wechat_qrcode.hpp>

#include "DetectCommon.h"

namespace inet::detect {

/// Detect/CascadeDetect: Haar or LBP cascade object detection (cv::CascadeClassifier).
class CascadeDetect : public Block {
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
 public:
  HogPeople();
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;

 private:
  cv::HOGDescriptor hog_;
};

/// Detect/QRDetect: finds a QR code (cv::QRCodeDetector) and decodes it (cv::wechat_qrcode).
class QRDetect : public Block {
 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;

 private:
  cv::QRCodeDetector locator_;
  cv::wechat_qrcode::WeChatQRCode decoder_;  // without its CNN models: the ZXing detector and decoder only
};

/// Detect/ArucoDetect: finds ArUco markers of a dictionary (cv::aruco::detectMarkers).
INET_DETECT_BLOCK(ArucoDetect);

/// Detect/DrawMarkers: outlines detected ArUco markers with their ids (cv::aruco::drawDetectedMarkers).
INET_DETECT_BLOCK(DrawMarkers);

/// Detect/ArucoMarker: draws one ArUco marker (cv::aruco::drawMarker).
INET_DETECT_BLOCK(ArucoMarker);

}  // namespace inet::detect
