// The table-objects pipeline (depth image -> cloud -> voxel grid -> RANSAC plane removal ->
// Euclidean clusters -> centroids and upright boxes) through the engine against the same OpenCV
// and PCL calls written by hand, interleaved in one run; and one block (the voxel grid) alone
// against its PCL call. The ratio (framework / hand-written) is printed as a counter.

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>

#include "Compare.h"
#include "HandWrittenTablePipeline.h"
#include "logicnet/OpenCvThreads.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/PluginManager.h"
#include "logicnet/Session.h"

using namespace inet;

namespace {

struct Scene {
  cv::Mat depth, image;
  CameraModel camera;
};

// The scene of nets/table-objects.inet, rendered once by its own source block.
const Scene& scene() {
  static Scene s = [] {
    Session src(std::string(INET_SOURCE_DIR) + "/nets/table-objects.inet");
    if (src.run().status != RunStatus::Done) throw Error("nets/table-objects.inet did not run");
    return Scene{src.output("scene.depth").get<cv::Mat>(), src.output("scene.image").get<cv::Mat>(),
                 src.output("scene.camera").get<CameraModel>()};
  }();
  return s;
}

std::unique_ptr<Net> pipelineNet() {
  auto net = std::make_unique<Net>();
  auto input = [&](const char* name) {
    int id = net->addBlock("Net/Input", name);
    net->block(id)->setParam("name", std::string(name));
    return id;
  };
  int depth = input("depth"), image = input("image"), camera = input("camera");
  int cloud = net->addBlock("PointCloud/CloudFromDepth", "cloud");
  int voxels = net->addBlock("PointCloud/VoxelGrid", "downsample");
  net->block(voxels)->setParam("leaf", 0.005);
  int plane = net->addBlock("PointCloud/SegmentPlane", "table");
  net->block(plane)->setParam("distance", 0.006);
  net->block(plane)->setParam("maxIterations", std::int64_t{200});
  int objects = net->addBlock("PointCloud/EuclideanClusters", "objects");
  net->block(objects)->setParam("tolerance", 0.015);
  net->block(objects)->setParam("minSize", std::int64_t{30});
  int boxes = net->addBlock("PointCloud/ClusterBoxes", "boxes");
  net->block(boxes)->setParam("method", std::string("upright"));
  for (auto [from, out, to, in] : std::vector<std::tuple<int, const char*, int, const char*>>{
           {depth, "out", cloud, "depth"},
           {camera, "out", cloud, "camera"},
           {image, "out", cloud, "color"},
           {cloud, "cloud", voxels, "cloud"},
           {voxels, "cloud", plane, "cloud"},
           {plane, "remaining", objects, "cloud"},
           {objects, "clusters", boxes, "clusters"}}) {
    std::string why = net->connect({from, out, to, in});
    if (!why.empty()) throw Error("pipeline link: " + why);
  }
  return net;
}

void BM_TableObjects(benchmark::State& state) {
  if (!BlockRegistry::global().find("PointCloud/CloudFromDepth")) {
    state.SkipWithError("the pointcloud plug-in is not loaded");
    return;
  }
  const Scene& s = scene();
  RunOptions o;
  o.incremental = false;
  Session session(pipelineNet(), o);
  session.setInput("depth", Value::make<cv::Mat>(type::Image, s.depth));
  session.setInput("image", Value::make<cv::Mat>(type::Image, s.image));
  session.setInput("camera", Value::make<CameraModel>(type::Camera, s.camera));
  RunResult r = session.run();
  if (r.status != RunStatus::Done) {
    state.SkipWithError(("the pipeline failed: " + (r.failures.empty() ? std::string("invalid") : r.failures[0].text)).c_str());
    return;
  }
  // Both sides must find the same objects, or the timing means nothing.
  test::TableResult ref = test::handWrittenTablePipeline(s.depth, s.image, s.camera);
  const cv::Mat& c = session.output("boxes.centroids").get<cv::Mat>();
  bool same = static_cast<std::size_t>(c.rows) == ref.centroids.size();
  for (int k = 0; same && k < c.rows; ++k)
    for (int j = 0; j < 3; ++j) same = same && std::abs(c.at<double>(k, j) - ref.centroids[static_cast<std::size_t>(k)][j]) < 1e-9;
  if (!same) {
    state.SkipWithError("the net and the hand-written pipeline found different objects");
    return;
  }
  test::TableResult kept;
  bench::compare(
      state, [&] { session.run(); },
      [&] {
        // The same OpenCV and PCL calls, the upright box of each cluster included.
        kept = test::handWrittenTablePipeline(s.depth, s.image, s.camera);
        benchmark::DoNotOptimize(kept.centroids.data());
      });
  state.counters["objects"] = static_cast<double>(ref.centroids.size());
  state.counters["points_in"] = static_cast<double>(cv::countNonZero(s.depth));
}

// One block on the scene's data against its PCL call: the cost of the engine per block.
void BM_VoxelGrid(benchmark::State& state) {
  if (!BlockRegistry::global().find("PointCloud/VoxelGrid")) {
    state.SkipWithError("the pointcloud plug-in is not loaded");
    return;
  }
  Session src(std::string(INET_SOURCE_DIR) + "/nets/table-objects.inet");
  if (src.run().status != RunStatus::Done) {
    state.SkipWithError("nets/table-objects.inet did not run");
    return;
  }
  const Value cloudValue = src.output("cloud.cloud");
  auto cloud = cloudValue.shared<PointCloud>();
  auto net = std::make_unique<Net>();
  int in = net->addBlock("Net/Input", "cloud");
  net->block(in)->setParam("name", std::string("cloud"));
  int vg = net->addBlock("PointCloud/VoxelGrid", "voxels");
  net->block(vg)->setParam("leaf", 0.005);
  net->connect({in, "out", vg, "cloud"});
  RunOptions o;
  o.incremental = false;
  Session session(std::move(net), o);
  session.setInput("cloud", cloudValue);
  if (session.run().status != RunStatus::Done) {
    state.SkipWithError("PointCloud/VoxelGrid failed");
    return;
  }
  PointCloud kept;
  auto hand = [&] {
    pcl::VoxelGrid<pcl::PointXYZRGB> f;
    f.setInputCloud(cloud);
    f.setLeafSize(0.005f, 0.005f, 0.005f);
    kept = PointCloud();
    f.filter(kept);
  };
  hand();
  if (session.output("voxels.cloud").get<PointCloud>().size() != kept.size()) {
    state.SkipWithError("the block and pcl::VoxelGrid differ");
    return;
  }
  bench::compare(state, [&] { session.run(); }, hand, static_cast<double>(cloud->size()));
  state.counters["points_in"] = static_cast<double>(cloud->size());
}

}  // namespace

BENCHMARK(BM_TableObjects)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VoxelGrid)->UseManualTime()->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  if (!std::getenv("INET_PLUGIN_PATH")) setenv("INET_PLUGIN_PATH", INET_TEST_PLUGIN_DIR, 1);
  inet::shareOpenCvThreads();  // as inet-run and the Designer do
  inet::PluginManager::loadGlobalOnce();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
