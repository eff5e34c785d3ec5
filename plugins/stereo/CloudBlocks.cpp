// Stereo/ReprojectTo3D: the only stereo source that includes PCL (through logicnet/PointCloud.h).

#include <cmath>
#include <limits>
#include <string>

#include "StereoBlocks.h"
#include "StereoCommon.h"
#include "logicnet/PointCloud.h"

namespace inet::stereo {

BlockInfo ReprojectTo3D::describe() {
  return withQParams(
      BlockInfo("Stereo/ReprojectTo3D",
                "Turns a disparity map into a coloured 3-D point cloud (cv::reprojectImageTo3D): each pixel "
                "(x, y) with disparity d becomes the point Q (x, y, d, 1) in the left camera's frame (x right, "
                "y down, z forward), coloured with the left image's pixel, as the paper's 6-D vectors. Pixels "
                "with an invalid disparity (NaN), at or behind the camera (Z <= 0), or farther than "
                "'maxDepth' are left out. Q comes from the 'Q' input or from the camera parameters.")
          .in(kDisparity, type::Image, "Disparity in pixels, CV_32FC1 (a matcher's 'disparity' output; NaN = invalid)")
          .in(kColor, type::Image,
              "Optional left image giving the points' colours, 8-bit BGR or gray, the size of the disparity; "
              "unlinked: white points",
              true)
          .in(kQ, type::Matrix,
              "Optional 4x4 reprojection matrix Q (cv::stereoRectify's, CV_64F or CV_32F); when linked it "
              "replaces the focalLength, baseline, doffs, cx and cy parameters",
              true)
          .out(kCloud, type::PointCloud,
               "The valid points with their colours, unorganised (height 1), in the unit of 'baseline' (or of Q)")
          .out(kPoints, type::Image,
               "The 3-D point of every pixel, CV_32FC3 (X, Y, Z), as cv::reprojectImageTo3D gives it; NaN where "
               "the pixel is not in the cloud")
          .param(ParamSpec::real("maxDepth", 0, 0, 1e9, 1)
                     .withDoc("Points with Z above this are left out, in the unit of 'baseline', 0 to 1e9; 0 = no "
                              "limit")),
      true);
}

void ReprojectTo3D::process(ProcessContext& ctx) {
  const cv::Mat& disp = requireDisparity(ctx, kDisparity);
  cv::Mat color;
  if (ctx.has(kColor)) {
    color = requireImage(ctx, kColor);
    requireDepth(ctx, kColor, {CV_8U}, "8-bit BGR or gray");
    requireChannels(ctx, kColor, {1, 3}, "8-bit BGR or gray");
    requireSameSize(ctx, kDisparity, kColor);
  }
  const cv::Matx44d q = chooseQ(ctx, *this, kQ, disp.size());
  const double maxDepth = param<double>("maxDepth");
  cv::Mat points;
  cv::reprojectImageTo3D(disp, points, q, false, CV_32F);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const double a = q(3, 2), b = q(3, 3);
  // First pass: mark what is left out (NaN in 'points') and count the rest, so that the cloud is
  // allocated once at its size (a reserve for every pixel would touch fresh pages on each run).
  std::size_t n = 0;
  for (int y = 0; y < disp.rows; ++y) {
    const float* d = disp.ptr<float>(y);
    cv::Vec3f* p = points.ptr<cv::Vec3f>(y);
    for (int x = 0; x < disp.cols; ++x) {
      cv::Vec3f& v = p[x];
      const bool ok = std::isfinite(d[x]) && a * d[x] + b != 0 && std::isfinite(v[0]) && std::isfinite(v[1]) &&
                      std::isfinite(v[2]) && v[2] > 0 && (maxDepth <= 0 || v[2] <= maxDepth);
      if (ok)
        ++n;
      else if (!std::isnan(v[2]))  // a NaN disparity already gave NaN
        v = cv::Vec3f(nan, nan, nan);
    }
  }
  PointCloud cloud;
  cloud.resize(n);
  std::size_t i = 0;
  for (int y = 0; y < disp.rows; ++y) {
    const cv::Vec3f* p = points.ptr<cv::Vec3f>(y);
    const uchar* c = color.empty() ? nullptr : color.ptr<uchar>(y);
    const int cn = color.empty() ? 0 : color.channels();
    for (int x = 0; x < disp.cols; ++x) {
      const cv::Vec3f& v = p[x];
      if (std::isnan(v[2])) continue;
      pcl::PointXYZRGB& pt = cloud[i++];
      pt.x = v[0];
      pt.y = v[1];
      pt.z = v[2];
      if (!c) {
        pt.r = pt.g = pt.b = 255;
      } else if (cn == 3) {
        pt.b = c[3 * x];
        pt.g = c[3 * x + 1];
        pt.r = c[3 * x + 2];
      } else {
        pt.r = pt.g = pt.b = c[x];
      }
    }
  }
  if (cloud.empty())
    ctx.log(LogLevel::Warning, "the cloud is empty: no pixel has a valid disparity in front of the camera" +
                                   std::string(maxDepth > 0 ? " within 'maxDepth'" : ""));
  cloud.width = static_cast<std::uint32_t>(cloud.size());
  cloud.height = 1;
  cloud.is_dense = true;
  ctx.out(kCloud, std::move(cloud));
  ctx.out(kPoints, std::move(points));
}

}  // namespace inet::stereo
