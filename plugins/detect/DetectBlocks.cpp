#include "DetectBlocks.h"

#include <algorithm>
#include <filesystem>
#include <numeric>
#include <tuple>
#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

#include "logicnet/Payloads.h"

namespace inet::detect {

namespace {

constexpr const char* kHaarDir = "/usr/share/opencv4/haarcascades/";
constexpr const char* kLbpDir = "/usr/share/opencv4/lbpcascades/";

// The cascades installed with OpenCV: choice name, file.
struct Bundled {
  std::string name;
  std::string file;
};
const std::vector<Bundled>& bundledCascades() {
  static const std::vector<Bundled> list = [] {
    std::vector<Bundled> l;
    for (const char* f : {"frontalface_default", "frontalface_alt", "frontalface_alt2", "frontalface_alt_tree",
                          "profileface", "eye", "eye_tree_eyeglasses", "lefteye_2splits", "righteye_2splits", "smile",
                          "frontalcatface", "frontalcatface_extended", "fullbody", "upperbody", "lowerbody",
                          "russian_plate_number", "licence_plate_rus_16stages"})
      l.push_back({std::string("haar_") + f, std::string(kHaarDir) + "haarcascade_" + f + ".xml"});
    for (const char* f : {"frontalface", "frontalface_improved", "profileface", "frontalcatface", "silverware"})
      l.push_back({std::string("lbp_") + f, std::string(kLbpDir) + "lbpcascade_" + f + ".xml"});
    return l;
  }();
  return list;
}

struct Dictionary {
  const char* name;
  int id;
  const char* doc;
};
const Dictionary kDictionaries[] = {
    {"4x4_50", cv::aruco::DICT_4X4_50, "4x4 bits, 50 markers"},
    {"4x4_100", cv::aruco::DICT_4X4_100, "4x4 bits, 100 markers"},
    {"4x4_250", cv::aruco::DICT_4X4_250, "4x4 bits, 250 markers"},
    {"4x4_1000", cv::aruco::DICT_4X4_1000, "4x4 bits, 1000 markers"},
    {"5x5_50", cv::aruco::DICT_5X5_50, "5x5 bits, 50 markers"},
    {"5x5_100", cv::aruco::DICT_5X5_100, "5x5 bits, 100 markers"},
    {"5x5_250", cv::aruco::DICT_5X5_250, "5x5 bits, 250 markers"},
    {"5x5_1000", cv::aruco::DICT_5X5_1000, "5x5 bits, 1000 markers"},
    {"6x6_50", cv::aruco::DICT_6X6_50, "6x6 bits, 50 markers"},
    {"6x6_100", cv::aruco::DICT_6X6_100, "6x6 bits, 100 markers"},
    {"6x6_250", cv::aruco::DICT_6X6_250, "6x6 bits, 250 markers"},
    {"6x6_1000", cv::aruco::DICT_6X6_1000, "6x6 bits, 1000 markers"},
    {"7x7_50", cv::aruco::DICT_7X7_50, "7x7 bits, 50 markers"},
    {"7x7_100", cv::aruco::DICT_7X7_100, "7x7 bits, 100 markers"},
    {"7x7_250", cv::aruco::DICT_7X7_250, "7x7 bits, 250 markers"},
    {"7x7_1000", cv::aruco::DICT_7X7_1000, "7x7 bits, 1000 markers"},
    {"aruco_original", cv::aruco::DICT_ARUCO_ORIGINAL, "the original ArUco dictionary, 1024 markers"},
    {"apriltag_16h5", cv::aruco::DICT_APRILTAG_16h5, "AprilTag 16h5, 4x4 bits, 30 markers"},
    {"apriltag_25h9", cv::aruco::DICT_APRILTAG_25h9, "AprilTag 25h9, 5x5 bits, 35 markers"},
    {"apriltag_36h10", cv::aruco::DICT_APRILTAG_36h10, "AprilTag 36h10, 6x6 bits, 2320 markers"},
    {"apriltag_36h11", cv::aruco::DICT_APRILTAG_36h11, "AprilTag 36h11, 6x6 bits, 587 markers"},
};

ParamSpec dictionaryParam() {
  std::vector<std::string> names, docs;
  for (const auto& d : kDictionaries) {
    names.emplace_back(d.name);
    docs.emplace_back(d.doc);
  }
  return ParamSpec::choice("dictionary", names, "4x4_50")
      .withDoc("Marker dictionary (bits per side, number of markers)")
      .withChoiceDocs(docs);
}

const Dictionary& dictionaryOf(const Block& b) { return kDictionaries[b.param<int>("dictionary")]; }

// 8-bit gray or colour, as the detectors convert colour to gray themselves.
void requireGrayOrColour8(const ProcessContext& ctx, int i) {
  requireDepth(ctx, i, {CV_8U}, "8-bit with 1, 3 or 4 channels");
  requireChannels(ctx, i, {1, 3, 4}, "8-bit with 1, 3 or 4 channels");
}

// The detectors take gray or BGR; BGRA is converted (this is the only case that copies pixels).
cv::Mat withoutAlpha(const cv::Mat& m) {
  if (m.channels() != 4) return m;
  cv::Mat gray;
  cv::cvtColor(m, gray, cv::COLOR_BGRA2GRAY);
  return gray;
}

}  // namespace

BlockInfo CascadeDetect::describe() {
  std::vector<std::string> names{"file"}, docs{"the cascade XML given by 'file'"};
  for (const auto& b : bundledCascades()) {
    names.push_back(b.name);
    docs.push_back(b.file);
  }
  return BlockInfo("Detect/CascadeDetect",
                   "Detects objects (faces by default) with a trained Haar or LBP cascade "
                   "(cv::CascadeClassifier::detectMultiScale), at every scale between minSize and maxSize. Choose "
                   "one of the cascades installed with OpenCV, or 'file' for your own.")
      .in(kImage, type::Image, "Image, 8-bit gray or colour (colour is converted to gray)")
      .out(kRects, type::Rects, "Bounding boxes of the detections (pixels), largest first")
      .out(kCount, type::Int, "Number of detections")
      .param(ParamSpec::choice("cascade", names, "file").withDoc("Which cascade").withChoiceDocs(docs))
      .param(ParamSpec::path("file", std::string(kHaarDir) + "haarcascade_frontalface_default.xml", "Cascades (*.xml)")
                 .withDoc("Cascade XML file, used when cascade is 'file'; relative paths start at the net's folder"))
      .param(ParamSpec::real("scaleFactor", 1.1, 1.01, 3.0, 0.01)
                 .withDoc("Scale step between searched sizes (> 1); smaller finds more, slower"))
      .param(ParamSpec::integer("minNeighbors", 3, 0, 100)
                 .withDoc("Overlapping raw detections needed to keep one; higher gives fewer false positives"))
      .param(ParamSpec::integer("minSize", 30, 0, 10000)
                 .withDoc("Smallest object side (pixels); 0 = the cascade's own size"))
      .param(ParamSpec::integer("maxSize", 0, 0, 100000).withDoc("Largest object side (pixels); 0 = no limit"));
}

void CascadeDetect::process(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireGrayOrColour8(ctx, kImage);
  const int choice = param<int>("cascade");
  const std::string path = choice == 0 ? resolvePath(baseDir(), param<std::string>("file"))
                                       : bundledCascades()[static_cast<std::size_t>(choice - 1)].file;
  if (path != loadedPath_) {
    loadedPath_.clear();
    if (path.empty()) throw Error("parameter 'file' is empty: give a cascade XML file");
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw Error("cascade file '" + path + "' does not exist");
    bool ok = false;
    try {
      ok = classifier_.load(path);
    } catch (const cv::Exception&) {
      ok = false;
    }
    if (!ok || classifier_.empty())
      throw Error("cannot load cascade file '" + path + "': not a Haar or LBP cascade XML");
    loadedPath_ = path;
  }
  const int minSide = param<int>("minSize");
  const int maxSide = param<int>("maxSize");
  if (maxSide > 0 && maxSide < minSide)
    throw Error("maxSize " + std::to_string(maxSide) + " is smaller than minSize " + std::to_string(minSide));
  Rects rects;
  classifier_.detectMultiScale(withoutAlpha(in), rects, param<double>("scaleFactor"), param<int>("minNeighbors"), 0,
                               cv::Size(minSide, minSide), cv::Size(maxSide, maxSide));
  // The detector groups candidates found on several threads in no fixed order: largest first,
  // then top to bottom and left to right, so that every run lists the same boxes the same way.
  std::sort(rects.begin(), rects.end(), [](const cv::Rect& a, const cv::Rect& b) {
    return std::make_tuple(-a.area(), a.y, a.x, a.width) < std::make_tuple(-b.area(), b.y, b.x, b.width);
  });
  const auto count = static_cast<std::int64_t>(rects.size());
  ctx.out(kRects, std::move(rects));
  ctx.out(kCount, count);
}

HogPeople::HogPeople() { hog_.setSVMDetector(cv::HOGDescriptor::getDefaultPeopleDetector()); }

BlockInfo HogPeople::describe() {
  return BlockInfo(
             "Detect/HOGPeople",
             "Detects upright people with OpenCV's default pedestrian detector: histograms of oriented "
             "gradients in a 64x128 window scored by a linear SVM (cv::HOGDescriptor::detectMultiScale). "
             "People smaller than about 48x96 pixels are not found; an image smaller than the 64x128 window gives no "
             "detections.")
      .in(kImage, type::Image, "Image, 8-bit gray or BGR")
      .out(kRects, type::Rects, "Bounding boxes of the people found (pixels), highest score first")
      .out(kWeights, type::Numbers, "SVM score of each box, in the order of 'rects' (higher is surer)")
      .out(kCount, type::Int, "Number of people found")
      .param(ParamSpec::real("hitThreshold", 0, -2, 5, 0.1)
                 .withDoc("Minimum SVM score of a window; higher gives fewer false positives"))
      .param(ParamSpec::integer("winStride", 8, 8, 64, 8).withDoc("Window step (pixels, a multiple of 8)"))
      .param(ParamSpec::real("scale", 1.05, 1.01, 2.0, 0.01).withDoc("Scale step between searched sizes (> 1)"))
      .param(ParamSpec::integer("groupThreshold", 2, 0, 20)
                 .withDoc("Overlapping windows needed to keep a detection; 0 = no grouping"));
}

void HogPeople::process(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  if (in.type() != CV_8UC1 && in.type() != CV_8UC3)
    throw Error("input 'image' must be 8-bit gray or BGR, got " + cv::typeToString(in.type()));
  Rects rects;
  std::vector<double> weights;
  const int stride = param<int>("winStride");
  // Nobody fits in an image smaller than the detection window (and OpenCV must not be given one).
  if (in.cols < hog_.winSize.width || in.rows < hog_.winSize.height) {
    ctx.out(kRects, Rects{});
    ctx.out(kWeights, Numbers{});
    ctx.out(kCount, std::int64_t{0});
    return;
  }
  try {
    hog_.detectMultiScale(in, rects, weights, param<double>("hitThreshold"), cv::Size(stride, stride), cv::Size(),
                          param<double>("scale"), param<int>("groupThreshold"));
  } catch (const cv::Exception& e) {
    throw Error("people detection failed on " + describeMat(in) + ": " + e.err);
  }
  // One weight per box, whatever the grouping did, so that the two outputs stay aligned.
  weights.resize(rects.size(), 0.0);
  // Windows are collected on several threads in no fixed order: surest first, so that every
  // run lists the same boxes the same way.
  std::vector<std::size_t> order(rects.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::make_tuple(-weights[a], rects[a].y, rects[a].x) < std::make_tuple(-weights[b], rects[b].y, rects[b].x);
  });
  Rects sortedRects;
  std::vector<double> sortedWeights;
  for (std::size_t i : order) sortedRects.push_back(rects[i]), sortedWeights.push_back(weights[i]);
  rects = std::move(sortedRects);
  weights = std::move(sortedWeights);
  const auto count = static_cast<std::int64_t>(rects.size());
  ctx.out(kRects, std::move(rects));
  ctx.out(kWeights, Numbers(std::move(weights)));
  ctx.out(kCount, count);
}

BlockInfo QRDetect::describe() {
  return BlockInfo("Detect/QRDetect",
                   "Finds a QR code (cv::QRCodeDetector::detect) and decodes it with the ZXing decoder of "
                   "cv::wechat_qrcode::WeChatQRCode, applied to the located code and its surroundings.")
      .in(kImage, type::Image, "Image, 8-bit gray or colour")
      .out(kText, type::String, "Decoded text; empty when no code was found or it could not be read")
      .out(kCorners, type::Points2D,
           "The code's four corners (pixels: top-left, top-right, bottom-right, bottom-left) when it was located, "
           "else none")
      .out(kFound, type::Bool, "True when a code was located and decoded");
}

void QRDetect::process(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireGrayOrColour8(ctx, kImage);
  const cv::Mat image = withoutAlpha(in);
  Points2D corners;
  std::string text;
  try {
    if (!locator_.detect(image, corners)) corners.clear();
    if (corners.size() == 4) {
      // Decode only around the located code, with a quarter of its size as quiet zone, so that text and
      // corners belong to the same code.
      cv::Rect box = cv::boundingRect(corners);
      box -= cv::Point(box.width / 4, box.height / 4);
      box += cv::Size(box.width / 2, box.height / 2);
      box &= cv::Rect(0, 0, image.cols, image.rows);
      std::vector<std::string> texts = decoder_.detectAndDecode(image(box));
      if (!texts.empty()) text = texts.front();
    }
  } catch (const cv::Exception& e) {
    throw Error(std::string("QR code detection failed: ") + e.err);
  }
  const bool found = !text.empty();
  ctx.out(kText, std::move(text));
  ctx.out(kCorners, std::move(corners));
  ctx.out(kFound, found);
}

BlockInfo ArucoDetect::describe() {
  return BlockInfo("Detect/ArucoDetect",
                   "Finds the ArUco (or AprilTag) markers of one dictionary (cv::aruco::detectMarkers). Each marker "
                   "needs a white quiet zone around its black border.")
      .in(kImage, type::Image, "Image, 8-bit gray or colour")
      .out(kIds, type::Numbers, "Marker ids, one per marker")
      .out(kCorners, type::Points2D,
           "Four corners per marker, in the order of 'ids' (pixels; clockwise from the marker's top-left)")
      .out(kCount, type::Int, "Number of markers")
      .param(dictionaryParam())
      .param(ParamSpec::choice("refinement", {"none", "subpix", "contour", "apriltag"}, "none")
                 .withDoc("Corner refinement")
                 .withChoiceDocs({"corners of the fitted quadrilateral", "sub-pixel corner search",
                                  "line fits to the contour points", "the AprilTag 2 method"}));
}

void ArucoDetect::process(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImage);
  requireGrayOrColour8(ctx, kImage);
  auto dictionary = cv::aruco::getPredefinedDictionary(dictionaryOf(*this).id);
  auto parameters = cv::aruco::DetectorParameters::create();
  parameters->cornerRefinementMethod = param<int>("refinement");  // choices in the order of CornerRefineMethod
  std::vector<std::vector<cv::Point2f>> markers;
  std::vector<int> ids;
  try {
    cv::aruco::detectMarkers(withoutAlpha(in), dictionary, markers, ids, parameters);
  } catch (const cv::Exception& e) {
    throw Error(std::string("marker detection failed: ") + e.err);
  }
  Numbers idNumbers(ids.begin(), ids.end());
  Points2D corners;
  corners.reserve(markers.size() * 4);
  for (const auto& m : markers) corners.insert(corners.end(), m.begin(), m.end());
  ctx.out(kIds, std::move(idNumbers));
  ctx.out(kCorners, std::move(corners));
  ctx.out(kCount, static_cast<std::int64_t>(ids.size()));
}

BlockInfo DrawMarkers::describe() {
  return BlockInfo("Detect/DrawMarkers",
                   "Draws the outlines of detected markers on a copy of the image, with a small square on each "
                   "marker's first corner and its id (cv::aruco::drawDetectedMarkers).")
      .in(kImageIn, type::Image, "Image, 8-bit gray or BGR")
      .in(kCorners, type::Points2D, "Four corners per marker, as ArucoDetect outputs them (pixels)")
      .in(kIds, type::Numbers, "Optional marker ids, one per four corners, written next to each marker", true)
      .out(kImageOut, type::Image, "BGR copy of the image with the markers drawn")
      .param(ParamSpec::choice("colour", {"green", "red", "blue", "yellow"}, "green").withDoc("Outline colour"));
}

void DrawMarkers::process(ProcessContext& ctx) {
  const cv::Mat& in = requireImage(ctx, kImageIn);
  if (in.type() != CV_8UC1 && in.type() != CV_8UC3)
    throw Error("input 'image' must be 8-bit gray or BGR, got " + cv::typeToString(in.type()));
  const auto& corners = ctx.in<Points2D>(kCorners);
  if (corners.size() % 4 != 0)
    throw Error("input 'corners' must hold four points per marker, got " + std::to_string(corners.size()));
  std::vector<std::vector<cv::Point2f>> markers;
  for (std::size_t i = 0; i < corners.size(); i += 4)
    markers.emplace_back(corners.begin() + i, corners.begin() + i + 4);
  std::vector<int> ids;
  if (ctx.has(kIds)) {
    const auto& numbers = ctx.in<Numbers>(kIds);
    if (numbers.size() != markers.size())
      throw Error("input 'ids' must have one id per marker (" + std::to_string(markers.size()) + "), got " +
                  std::to_string(numbers.size()));
    for (double d : numbers) ids.push_back(static_cast<int>(d));
  }
  static const cv::Scalar colours[] = {{0, 255, 0}, {0, 0, 255}, {255, 0, 0}, {0, 255, 255}};
  cv::Mat out;
  // Drawing happens in place: on a BGR copy, never on the input.
  if (in.channels() == 1)
    cv::cvtColor(in, out, cv::COLOR_GRAY2BGR);
  else
    in.copyTo(out);
  if (!markers.empty()) cv::aruco::drawDetectedMarkers(out, markers, ids, colours[param<int>("colour")]);
  ctx.out(kImageOut, std::move(out));
}

BlockInfo ArucoMarker::describe() {
  return BlockInfo("Detect/ArucoMarker",
                   "Draws one ArUco (or AprilTag) marker of a dictionary (cv::aruco::drawMarker), optionally with a "
                   "white margin so that it can be detected as it is; for printing, tests and demos.")
      .out(kImage, type::Image, "The marker, 8-bit gray: black and white cells, size + 2 x margin pixels square")
      .param(dictionaryParam())
      .param(ParamSpec::integer("id", 0, 0, 2319).withDoc("Marker id, from 0 to the dictionary's size - 1"))
      .param(ParamSpec::integer("size", 200, 6, 10000)
                 .withDoc("Side of the marker (pixels), at least the cells plus the border"))
      .param(ParamSpec::integer("borderBits", 1, 1, 10).withDoc("Width of the black border (cells)"))
      .param(ParamSpec::integer("margin", 0, 0, 10000).withDoc("White margin around the marker (pixels)"))
      .flag(Source);
}

void ArucoMarker::process(ProcessContext& ctx) {
  const Dictionary& d = dictionaryOf(*this);
  auto dictionary = cv::aruco::getPredefinedDictionary(d.id);
  const int id = param<int>("id");
  if (id >= dictionary->bytesList.rows)
    throw Error("id " + std::to_string(id) + " is not in dictionary " + d.name + " (ids 0 to " +
                std::to_string(dictionary->bytesList.rows - 1) + ")");
  const int size = param<int>("size");
  const int border = param<int>("borderBits");
  const int cells = dictionary->markerSize + 2 * border;
  if (size < cells)
    throw Error("size " + std::to_string(size) + " is too small for dictionary " + d.name + " with borderBits " +
                std::to_string(border) + ": at least " + std::to_string(cells) + " pixels");
  cv::Mat marker;
  cv::aruco::drawMarker(dictionary, id, size, marker, border);
  const int margin = param<int>("margin");
  if (margin > 0) cv::copyMakeBorder(marker, marker, margin, margin, margin, margin, cv::BORDER_CONSTANT, 255);
  ctx.out(kImage, std::move(marker));
}

}  // namespace inet::detect
