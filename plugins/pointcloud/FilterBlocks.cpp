// Filters and geometry on one cloud: pass-through, crop box, voxel grid, outlier removal,
// rigid transform, merge, and a summary.

#include <pcl/common/common.h>
#include <pcl/common/transforms.h>
#include <pcl/filters/crop_box.h>
#include <pcl/filters/passthrough.h>
#include <pcl/filters/radius_outlier_removal.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>

#include <cmath>

#include "CloudCommon.h"
#include "PointCloudBlocks.h"
#include "logicnet/Checks.h"
#include "logicnet/Payloads.h"
#include "logicnet/Pose.h"
#include "logicnet/Types.h"

namespace inet::pointcloud {

namespace {

void unorganized(PointCloud& c) {
  c.width = static_cast<std::uint32_t>(c.size());
  c.height = 1;
}

const char* kCloudDoc = "The input cloud (points with NaN coordinates are ignored)";

}  // namespace

// ---- PassThrough ---------------------------------------------------------------------------

BlockInfo PassThrough::describe() {
  return BlockInfo("PointCloud/PassThrough",
                   "Keeps the points whose x, y or z coordinate lies within [min, max] (pcl::PassThrough), or, "
                   "with 'negative', those outside. Points with NaN coordinates are dropped. A typical use: "
                   "cut away everything farther than 2 m, or below a table.")
      .in(kCloudIn, inet::type::PointCloud, kCloudDoc)
      .out(kCloudOut, inet::type::PointCloud, "The points that pass (unorganized)")
      .out(kPoints, inet::type::Int, "Number of points that pass")
      .param(ParamSpec::choice("field", {"x", "y", "z"}, "z").withDoc("The coordinate that is tested"))
      .param(ParamSpec::real("min", 0.0, -1e6, 1e6, 0.01).withDoc("Lower limit in the cloud's unit (metres), inclusive"))
      .param(ParamSpec::real("max", 1.0, -1e6, 1e6, 0.01).withDoc("Upper limit in the cloud's unit (metres), inclusive"))
      .param(ParamSpec::boolean("negative", false).withDoc("true: keep the points outside [min, max] instead"));
}

void PassThrough::process(ProcessContext& ctx) {
  const PointCloud& in = requireCloud(ctx, kCloudIn);
  double lo = param<double>("min"), hi = param<double>("max");
  if (lo > hi) throw Error("parameter 'min' (" + std::to_string(lo) + ") is larger than 'max' (" + std::to_string(hi) + ")");
  pcl::PassThrough<pcl::PointXYZRGB> f;
  f.setInputCloud(borrow(in));
  f.setFilterFieldName(param<std::string>("field"));
  f.setFilterLimits(static_cast<float>(lo), static_cast<float>(hi));
  f.setNegative(param<bool>("negative"));
  PointCloud out;
  f.filter(out);
  auto n = static_cast<std::int64_t>(out.size());
  ctx.out(kCloudOut, std::move(out));
  ctx.out<std::int64_t>(kPoints, n);
}

// ---- CropBox -------------------------------------------------------------------------------

BlockInfo CropBox::describe() {
  return BlockInfo("PointCloud/CropBox",
                   "Keeps the points inside an axis-aligned box [minX, maxX] x [minY, maxY] x [minZ, maxZ] "
                   "(pcl::CropBox), or, with 'negative', those outside it. Useful to keep only the working "
                   "volume of a robot.")
      .in(kCloudIn, inet::type::PointCloud, kCloudDoc)
      .out(kCloudOut, inet::type::PointCloud, "The points that pass (unorganized)")
      .out(kPoints, inet::type::Int, "Number of points that pass")
      .param(ParamSpec::real("minX", -1.0, -1e6, 1e6, 0.01).withDoc("Box corner, x, in metres"))
      .param(ParamSpec::real("minY", -1.0, -1e6, 1e6, 0.01).withDoc("Box corner, y, in metres"))
      .param(ParamSpec::real("minZ", -1.0, -1e6, 1e6, 0.01).withDoc("Box corner, z, in metres"))
      .param(ParamSpec::real("maxX", 1.0, -1e6, 1e6, 0.01).withDoc("Opposite corner, x, in metres (>= minX)"))
      .param(ParamSpec::real("maxY", 1.0, -1e6, 1e6, 0.01).withDoc("Opposite corner, y, in metres (>= minY)"))
      .param(ParamSpec::real("maxZ", 1.0, -1e6, 1e6, 0.01).withDoc("Opposite corner, z, in metres (>= minZ)"))
      .param(ParamSpec::boolean("negative", false).withDoc("true: keep the points outside the box instead"));
}

void CropBox::process(ProcessContext& ctx) {
  PointCloud::ConstPtr in = finiteInput(ctx, kCloudIn);
  double mn[3], mx[3];
  const char* axes[3] = {"X", "Y", "Z"};
  for (int k = 0; k < 3; ++k) {
    mn[k] = param<double>(std::string("min") + axes[k]);
    mx[k] = param<double>(std::string("max") + axes[k]);
    if (mn[k] > mx[k]) throw Error(std::string("parameter 'min") + axes[k] + "' is larger than 'max" + axes[k] + "'");
  }
  pcl::CropBox<pcl::PointXYZRGB> f;
  f.setInputCloud(in);
  f.setMin(Eigen::Vector4f(static_cast<float>(mn[0]), static_cast<float>(mn[1]), static_cast<float>(mn[2]), 1.f));
  f.setMax(Eigen::Vector4f(static_cast<float>(mx[0]), static_cast<float>(mx[1]), static_cast<float>(mx[2]), 1.f));
  f.setNegative(param<bool>("negative"));
  PointCloud out;
  f.filter(out);
  unorganized(out);
  auto n = static_cast<std::int64_t>(out.size());
  ctx.out(kCloudOut, std::move(out));
  ctx.out<std::int64_t>(kPoints, n);
}

// ---- VoxelGrid -----------------------------------------------------------------------------

BlockInfo VoxelGrid::describe() {
  return BlockInfo("PointCloud/VoxelGrid",
                   "Downsamples a cloud on a regular 3-D grid (pcl::VoxelGrid): all points in one cubic voxel of "
                   "edge 'leaf' are replaced by their centroid (and mean colour). Evens out the density and makes "
                   "the following steps faster.")
      .in(kCloudIn, inet::type::PointCloud, kCloudDoc)
      .out(kCloudOut, inet::type::PointCloud, "One point per occupied voxel (unorganized)")
      .out(kPoints, inet::type::Int, "Number of points after downsampling")
      .param(ParamSpec::real("leaf", 0.01, 1e-5, 100.0, 0.001)
                 .withDoc("Edge of a voxel in the cloud's unit (metres), in [0.00001, 100]; the cloud's extent "
                          "divided by it must stay below 2^31 voxels"));
}

void VoxelGrid::process(ProcessContext& ctx) {
  PointCloud::ConstPtr in = finiteInput(ctx, kCloudIn);
  const double leaf = param<double>("leaf");
  pcl::VoxelGrid<pcl::PointXYZRGB> f;
  f.setInputCloud(in);
  auto l = static_cast<float>(leaf);
  f.setLeafSize(l, l, l);
  PointCloud out;
  f.filter(out);
  if (out.size() == in->size()) {
    // PCL returns the input unchanged (with a warning on the console) when the grid would
    // have more cells than a 32-bit index can number; tell that apart from a sparse cloud.
    pcl::PointXYZRGB lo, hi;
    pcl::getMinMax3D(*in, lo, hi);
    double cells = (std::floor((hi.x - lo.x) / leaf) + 1) * (std::floor((hi.y - lo.y) / leaf) + 1) *
                   (std::floor((hi.z - lo.z) / leaf) + 1);
    if (cells > static_cast<double>(std::numeric_limits<std::int32_t>::max()))
      throw Error("parameter 'leaf' = " + std::to_string(leaf) + " is too small for a cloud of extent " +
                  std::to_string(hi.x - lo.x) + " x " + std::to_string(hi.y - lo.y) + " x " +
                  std::to_string(hi.z - lo.z) + ": the grid would have more than 2^31 voxels");
  }
  auto n = static_cast<std::int64_t>(out.size());
  ctx.out(kCloudOut, std::move(out));
  ctx.out<std::int64_t>(kPoints, n);
}

// ---- Outlier removal -----------------------------------------------------------------------

BlockInfo StatisticalOutlierRemoval::describe() {
  return BlockInfo("PointCloud/StatisticalOutlierRemoval",
                   "Removes sparse outliers (pcl::StatisticalOutlierRemoval): for every point the mean distance "
                   "to its k nearest neighbours is computed; points whose mean distance is larger than the global "
                   "mean plus 'stddev' standard deviations are removed.")
      .in(kCloudIn, inet::type::PointCloud, kCloudDoc)
      .out(kCloudOut, inet::type::PointCloud, "The inliers (or, with 'negative', the outliers)")
      .out(kRemoved, inet::type::Int, "Number of points removed")
      .param(ParamSpec::integer("meanK", 20, 1, 1000).withDoc("Number of neighbours k, in [1, 1000]"))
      .param(ParamSpec::real("stddev", 1.0, 0.0, 100.0, 0.1)
                 .withDoc("Multiplier of the standard deviation of the mean distances, in [0, 100]"))
      .param(ParamSpec::boolean("negative", false).withDoc("true: output the outliers instead"));
}

namespace {
// Runs an outlier filter and outputs the points it keeps (at `kept`) and how many of `inputSize`
// it removed (at `removed`).
template <class Filter>
void outputKeptAndRemoved(ProcessContext& ctx, Filter& f, std::size_t inputSize, Out kept, Out removed) {
  PointCloud out;
  f.filter(out);
  auto n = static_cast<std::int64_t>(inputSize - out.size());
  ctx.out(kept, std::move(out));
  ctx.out<std::int64_t>(removed, n);
}
}  // namespace

void StatisticalOutlierRemoval::process(ProcessContext& ctx) {
  PointCloud::ConstPtr in = finiteInput(ctx, kCloudIn);
  pcl::StatisticalOutlierRemoval<pcl::PointXYZRGB> f;
  f.setInputCloud(in);
  f.setMeanK(param<int>("meanK"));
  f.setStddevMulThresh(param<double>("stddev"));
  f.setNegative(param<bool>("negative"));
  outputKeptAndRemoved(ctx, f, in->size(), kCloudOut, kRemoved);
}

BlockInfo RadiusOutlierRemoval::describe() {
  return BlockInfo("PointCloud/RadiusOutlierRemoval",
                   "Removes isolated points (pcl::RadiusOutlierRemoval): a point is kept when at least "
                   "'minNeighbors' other points lie within 'radius' of it.")
      .in(kCloudIn, inet::type::PointCloud, kCloudDoc)
      .out(kCloudOut, inet::type::PointCloud, "The points kept (or, with 'negative', those removed)")
      .out(kRemoved, inet::type::Int, "Number of points removed")
      .param(ParamSpec::real("radius", 0.02, 1e-6, 100.0, 0.005).withDoc("Search radius in the cloud's unit (metres)"))
      .param(ParamSpec::integer("minNeighbors", 5, 0, 100000).withDoc("Neighbours needed within the radius to keep a point"))
      .param(ParamSpec::boolean("negative", false).withDoc("true: output the removed points instead"));
}

void RadiusOutlierRemoval::process(ProcessContext& ctx) {
  PointCloud::ConstPtr in = finiteInput(ctx, kCloudIn);
  pcl::RadiusOutlierRemoval<pcl::PointXYZRGB> f;
  f.setInputCloud(in);
  f.setRadiusSearch(param<double>("radius"));
  f.setMinNeighborsInRadius(param<int>("minNeighbors"));
  f.setNegative(param<bool>("negative"));
  outputKeptAndRemoved(ctx, f, in->size(), kCloudOut, kRemoved);
}

// ---- TransformCloud ------------------------------------------------------------------------

BlockInfo TransformCloud::describe() {
  return BlockInfo("PointCloud/TransformCloud",
                   "Moves every point by a rigid transform (pcl::transformPointCloud): p' = pose * p, or "
                   "pose^-1 * p with 'invert'. With a camera's pose (camera-to-world) it takes a cloud from camera "
                   "to world coordinates.")
      .in(kCloudIn, inet::type::PointCloud, "The input cloud (NaN points stay NaN; organization is kept)")
      .in(kPose, inet::type::Pose, "The transform (Eigen::Isometry3d, translation in metres)")
      .out(kCloudOut, inet::type::PointCloud, "The transformed cloud, same size and order")
      .param(ParamSpec::boolean("invert", false).withDoc("true: apply the inverse of the pose"));
}

void TransformCloud::process(ProcessContext& ctx) {
  const PointCloud& in = requireCloud(ctx, kCloudIn);
  Pose pose = ctx.in<Pose>(kPose);
  if (!pose.matrix().allFinite()) throw Error("input 'pose' has non-finite entries");
  if (param<bool>("invert")) pose = pose.inverse();
  PointCloud out;
  pcl::transformPointCloud(in, out, Eigen::Affine3d(pose.matrix()));
  ctx.out(kCloudOut, std::move(out));
}

// ---- MergeClouds ---------------------------------------------------------------------------

BlockInfo MergeClouds::describe() {
  return BlockInfo("PointCloud/MergeClouds",
                   "Concatenates the points of several clouds (in0, in1, ...) into one unorganized cloud, in input "
                   "order. Unlinked inputs are skipped; at least one input needs a cloud.")
      .repeatedIn(kIn, inet::type::PointCloud, "A cloud to append", "count", true)
      .out(kCloud, inet::type::PointCloud, "All points of all inputs")
      .out(kPoints, inet::type::Int, "Number of points")
      .param(ParamSpec::integer("count", 2, 1, 64).withDoc("Number of inputs in0 .. in<count-1>, in [1, 64]"));
}

void MergeClouds::process(ProcessContext& ctx) {
  PointCloud out;
  int used = 0;
  for (int k = 0; k < ctx.count(kIn); ++k) {
    if (!ctx.has(kIn[k])) continue;
    out += ctx.in<PointCloud>(kIn[k]);
    ++used;
  }
  if (used == 0) throw Error("none of the inputs in0 .. in" + std::to_string(ctx.count(kIn) - 1) + " has a cloud");
  unorganized(out);
  out.is_dense = allFinite(out);
  auto n = static_cast<std::int64_t>(out.size());
  ctx.out(kCloud, std::move(out));
  ctx.out<std::int64_t>(kPoints, n);
}

// ---- CloudInfo -----------------------------------------------------------------------------

BlockInfo CloudInfo::describe() {
  return BlockInfo("PointCloud/CloudInfo",
                   "Summarises a cloud: the number of points, how many have finite coordinates, and the "
                   "axis-aligned bounds of the finite ones (pcl::getMinMax3D).")
      .in(kCloud, inet::type::PointCloud, "The cloud (may contain NaN points, not only NaN points)")
      .out(kPoints, inet::type::Int, "Number of points, NaN points included")
      .out(kFinite, inet::type::Int, "Number of points with finite coordinates")
      .out(kBounds, inet::type::Numbers, "minX minY minZ maxX maxY maxZ of the finite points, in metres");
}

void CloudInfo::process(ProcessContext& ctx) {
  const PointCloud& in = requireCloud(ctx, kCloud);
  PointCloud::ConstPtr f = finiteInput(ctx, kCloud);
  pcl::PointXYZRGB lo, hi;
  pcl::getMinMax3D(*f, lo, hi);
  ctx.out<std::int64_t>(kPoints, static_cast<std::int64_t>(in.size()));
  ctx.out<std::int64_t>(kFinite, static_cast<std::int64_t>(f->size()));
  ctx.out(kBounds, Numbers{lo.x, lo.y, lo.z, hi.x, hi.y, hi.z});
}

}  // namespace inet::pointcloud
