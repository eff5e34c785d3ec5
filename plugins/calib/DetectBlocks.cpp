// Calibration-pattern detectors: chessboard corners, circle-grid centres, ChArUco corners.

#include <opencv2/aruco.hpp>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "CalibCommon.h"
#include "CalibPlugin.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/Checks.h"
#include "logicnet/Payloads.h"

namespace inet::calib {
namespace {

/// The 8-bit image at input `i` as a gray image (no copy when it is gray already).
cv::Mat grayInput(ProcessContext& ctx, int i) {
  const cv::Mat& img = requireImage(ctx, i);
  requireDepth(ctx, i, {CV_8U}, "8-bit with 1, 3 or 4 channels");
  requireChannels(ctx, i, {1, 3, 4}, "8-bit with 1, 3 or 4 channels");
  if (img.channels() == 1) return img;
  cv::Mat g;
  cv::cvtColor(img, g, img.channels() == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
  return g;
}

std::string boardText(int columns, int rows) { return std::to_string(columns) + "x" + std::to_string(rows); }

class FindChessboard : public Block {
  static constexpr In kImage{0, "image"};
  static constexpr Out kCorners{0, "corners"}, kFound{1, "found"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Calibration/FindChessboard",
                     "Finds the inner corners of a chessboard in a view (cv::findChessboardCorners) and refines "
                     "them to sub-pixel accuracy (cv::cornerSubPix). The corners come row by row, in the order "
                     "the calibration blocks expect. A view without the whole board is not an error: 'found' is "
                     "false, the corners are empty and a warning names the block, so a calibration over many "
                     "views simply skips it.")
        .in(kImage, type::Image, "The view: an 8-bit gray, BGR or BGRA image")
        .out(kCorners, type::Points2D, "The columns x rows inner corners in pixels, row by row; empty when not found")
        .out(kFound, type::Bool, "True when the whole board was found")
        .param(columnsParam())
        .param(rowsParam())
        .param(ParamSpec::boolean("adaptive-threshold", true)
                   .withDoc("Binarise with an adaptive threshold (CALIB_CB_ADAPTIVE_THRESH); copes with uneven light"))
        .param(ParamSpec::boolean("normalize", true)
                   .withDoc("Equalise the histogram before thresholding (CALIB_CB_NORMALIZE_IMAGE)"))
        .param(ParamSpec::boolean("filter-quads", false)
                   .withDoc("Reject false quadrangles by extra criteria (CALIB_CB_FILTER_QUADS)"))
        .param(ParamSpec::boolean("fast-check", false)
                   .withDoc("Look quickly for any board first and give up early on views without one (CALIB_CB_FAST_CHECK)"))
        .param(ParamSpec::boolean("refine", true).withDoc("Refine the corners with cv::cornerSubPix"))
        .param(ParamSpec::integer("window", 11, 1, 100)
                   .withDoc("Half the side of cornerSubPix's search window in pixels (11 gives a 23x23 window), 1 to 100"))
        .param(ParamSpec::integer("iterations", 30, 1, 10000)
                   .withDoc("Most refinement iterations per corner, 1 to 10000"))
        .param(ParamSpec::real("epsilon", 0.0001, 0.0, 10.0, 0.0001)
                   .withDoc("Refinement stops when a corner moves by less than this, in pixels, 0 to 10"));
  }
  void process(ProcessContext& ctx) override {
    cv::Mat gray = grayInput(ctx, kImage);
    const int cols = param<int>("columns"), rows = param<int>("rows");
    int flags = 0;
    if (param<bool>("adaptive-threshold")) flags |= cv::CALIB_CB_ADAPTIVE_THRESH;
    if (param<bool>("normalize")) flags |= cv::CALIB_CB_NORMALIZE_IMAGE;
    if (param<bool>("filter-quads")) flags |= cv::CALIB_CB_FILTER_QUADS;
    if (param<bool>("fast-check")) flags |= cv::CALIB_CB_FAST_CHECK;
    Points2D corners;
    bool found = cv::findChessboardCorners(gray, cv::Size(cols, rows), corners, flags);
    if (found && param<bool>("refine")) {
      const int w = param<int>("window");
      cv::cornerSubPix(gray, corners, cv::Size(w, w), cv::Size(-1, -1),
                       cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, param<int>("iterations"),
                                        param<double>("epsilon")));
    }
    if (!found) {
      corners.clear();
      ctx.log(LogLevel::Warning, "view '" + name() + "': no " + boardText(cols, rows) + " chessboard found in " +
                                     describeMat(ctx.in<cv::Mat>(kImage)) + "; corners are empty, 'found' is false");
    }
    ctx.out(kCorners, std::move(corners));
    ctx.out(kFound, found);
  }
};

class FindCircleGrid : public Block {
  static constexpr In kImage{0, "image"};
  static constexpr Out kCenters{0, "centers"}, kFound{1, "found"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Calibration/FindCircleGrid",
                     "Finds the centres of a grid of circles in a view (cv::findCirclesGrid): dark circles on a "
                     "light board, in a symmetric grid or in the asymmetric grid of OpenCV's acircles pattern. "
                     "A view without the whole grid is not an error: 'found' is false, the centres are empty "
                     "and a warning names the block.")
        .in(kImage, type::Image, "The view: an 8-bit gray, BGR or BGRA image")
        .out(kCenters, type::Points2D, "The columns x rows circle centres in pixels, row by row; empty when not found")
        .out(kFound, type::Bool, "True when the whole grid was found")
        .param(ParamSpec::choice("grid", {"symmetric", "asymmetric"}, "symmetric")
                   .withDoc("The arrangement of the circles")
                   .withChoiceDocs({"Rows and columns aligned (CALIB_CB_SYMMETRIC_GRID)",
                                    "Every other row shifted by half a step (CALIB_CB_ASYMMETRIC_GRID)"}))
        .param(columnsParam(4))
        .param(rowsParam(11))
        .param(ParamSpec::boolean("clustering", false)
                   .withDoc("Group the blobs by clustering (CALIB_CB_CLUSTERING): more robust to perspective and clutter"));
  }
  void process(ProcessContext& ctx) override {
    cv::Mat gray = grayInput(ctx, kImage);
    const int cols = param<int>("columns"), rows = param<int>("rows");
    int flags = param<int>("grid") == 0 ? cv::CALIB_CB_SYMMETRIC_GRID : cv::CALIB_CB_ASYMMETRIC_GRID;
    if (param<bool>("clustering")) flags |= cv::CALIB_CB_CLUSTERING;
    Points2D centers;
    bool found = cv::findCirclesGrid(gray, cv::Size(cols, rows), centers, flags);
    if (!found) {
      centers.clear();
      ctx.log(LogLevel::Warning, "view '" + name() + "': no " + boardText(cols, rows) + " circle grid found in " +
                                     describeMat(ctx.in<cv::Mat>(kImage)) + "; centers are empty, 'found' is false");
    }
    ctx.out(kCenters, std::move(centers));
    ctx.out(kFound, found);
  }
};

const std::vector<std::string>& dictionaryNames() {
  static const std::vector<std::string> names{"4x4_50",  "4x4_100",  "4x4_250", "4x4_1000", "5x5_50",  "5x5_100",
                                              "5x5_250", "5x5_1000", "6x6_50",  "6x6_100",  "6x6_250", "6x6_1000",
                                              "7x7_50",  "7x7_100",  "7x7_250", "7x7_1000", "aruco_original"};
  return names;
}

class FindCharuco : public Block {
  static constexpr In kImage{0, "image"}, kCamera{1, "camera"};
  static constexpr Out kCorners{0, "corners"}, kIds{1, "ids"}, kMarkers{2, "markers"}, kFound{3, "found"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Calibration/FindCharuco",
                     "Finds the chessboard corners of a ChArUco board (a chessboard whose white squares hold "
                     "ArUco markers): detects the markers (cv::aruco::detectMarkers), then interpolates the "
                     "corners between them (cv::aruco::interpolateCornersCharuco). Unlike a plain chessboard, "
                     "a partly hidden board still gives the corners that are visible, each with its id. A view "
                     "with no corner is not an error: 'found' is false and a warning names the block.")
        .in(kImage, type::Image, "The view: an 8-bit gray, BGR or BGRA image")
        .in(kCamera, type::Camera, "Optional calibrated camera: corners are then interpolated from marker poses", true)
        .out(kCorners, type::Points2D, "The visible board corners in pixels")
        .out(kIds, type::Numbers, "The id of each corner (0 .. (squares-x - 1)(squares-y - 1) - 1, row by row)")
        .out(kMarkers, type::Int, "How many ArUco markers were detected")
        .out(kFound, type::Bool, "True when at least one corner was found")
        .param(ParamSpec::integer("squares-x", 5, 2, 100).withDoc("Squares along the board's width, 2 to 100"))
        .param(ParamSpec::integer("squares-y", 7, 2, 100).withDoc("Squares along the board's height, 2 to 100"))
        .param(ParamSpec::real("square-length", 40.0, 0.001, 10000.0, 1.0)
                   .withDoc("Side of one square in millimetres, 0.001 to 10000"))
        .param(ParamSpec::real("marker-length", 20.0, 0.001, 10000.0, 1.0)
                   .withDoc("Side of one marker in millimetres, 0.001 to 10000; smaller than 'square-length'"))
        .param(ParamSpec::choice("dictionary", dictionaryNames(), "6x6_250")
                   .withDoc("The ArUco dictionary the markers were drawn from: bits per side and number of codes"))
        .param(ParamSpec::integer("min-markers", 2, 0, 4)
                   .withDoc("A corner is interpolated only when at least this many of its neighbouring markers were seen, 0 to 4"));
  }
  void process(ProcessContext& ctx) override {
    cv::Mat gray = grayInput(ctx, kImage);
    const double sl = param<double>("square-length"), ml = param<double>("marker-length");
    if (ml >= sl)
      throw Error("parameter 'marker-length' (" + formatParam(ml) + " mm) must be smaller than 'square-length' (" +
                  formatParam(sl) + " mm)");
    auto dict = cv::aruco::getPredefinedDictionary(
        static_cast<cv::aruco::PREDEFINED_DICTIONARY_NAME>(param<int>("dictionary")));
    auto board = cv::aruco::CharucoBoard::create(param<int>("squares-x"), param<int>("squares-y"),
                                                 static_cast<float>(sl), static_cast<float>(ml), dict);
    std::vector<std::vector<cv::Point2f>> markerCorners;
    std::vector<int> markerIds;
    cv::aruco::detectMarkers(gray, dict, markerCorners, markerIds);
    Points2D corners;
    std::vector<int> ids;
    if (!markerIds.empty()) {
      if (ctx.has(kCamera)) {
        const auto& cam = ctx.in<CameraModel>(kCamera);
        requireCamera(cam, "camera");
        cv::aruco::interpolateCornersCharuco(markerCorners, markerIds, gray, board, corners, ids, cv::Mat(cam.K),
                                             distortionOf(cam), param<int>("min-markers"));
      } else {
        cv::aruco::interpolateCornersCharuco(markerCorners, markerIds, gray, board, corners, ids, cv::noArray(),
                                             cv::noArray(), param<int>("min-markers"));
      }
    }
    const bool found = !corners.empty();
    if (!found)
      ctx.log(LogLevel::Warning, "view '" + name() + "': no ChArUco corner found (" +
                                     std::to_string(markerIds.size()) + " markers) in " +
                                     describeMat(ctx.in<cv::Mat>(kImage)));
    ctx.out(kCorners, std::move(corners));
    ctx.out(kIds, Numbers(ids.begin(), ids.end()));
    ctx.out(kMarkers, static_cast<std::int64_t>(markerIds.size()));
    ctx.out(kFound, found);
  }
};

}  // namespace

void registerDetectBlocks(BlockRegistry& r) {
  r.add<FindChessboard>();
  r.add<FindCircleGrid>();
  r.add<FindCharuco>();
}

}  // namespace inet::calib
