// Replay throughput of a VGA bag (300 frames, 640x480 BGR): a net whose IO/Replay plays the
// bag as fast as possible, pass by pass to its end, against the same images read by hand with
// rosbag's View into cv::Mat (BenchBagByHand.cpp), interleaved in the same run.

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <opencv2/core.hpp>
#include <unistd.h>

#include "Compare.h"
#include "logicnet/Executor.h"
#include "logicnet/Memory.h"
#include "logicnet/Net.h"
#include "logicnet/PluginManager.h"

namespace inet::bench {
double readImagesByHand(const std::string& path, const std::string& topic, int& frames);
void writeVgaBag(const std::string& path, const std::string& topic, int frames);
}  // namespace inet::bench

using namespace inet;

namespace {

void BM_ReplayVga(benchmark::State& state) {
  const int frames = 300;
  const std::string path = (std::filesystem::temp_directory_path() / ("inet-bench-" + std::to_string(getpid()) + ".bag")).string();
  bench::writeVgaBag(path, "/camera/image", frames);
  Net net;
  int replay = net.addBlock("IO/Replay", "replay");
  net.block(replay)->setParam("topics", std::string("image=/camera/image"));
  net.block(replay)->setParam("file", path);
  Executor ex(net, RunOptions{.threads = 1});
  double sink = 0;
  bench::compare(
      state,
      [&] {
        net.block(replay)->reset();
        RunResult r = ex.run(Passes::untilEndOfStream());
        if (r.status != RunStatus::Done || r.passes != static_cast<std::uint64_t>(frames))
          throw Error("the replay net did not play the whole bag");
        sink += net.block(replay)->output("image").get<cv::Mat>().at<cv::Vec3b>(0, 0)[0];
      },
      [&] {
        int n = 0;
        sink += bench::readImagesByHand(path, "/camera/image", n);
        if (n != frames) throw Error("the bag has the wrong number of images");
      },
      frames);
  benchmark::DoNotOptimize(sink);
  if (state.counters.count("framework_median_us")) {
    state.counters["framework_frames_per_s"] = frames / (state.counters["framework_median_us"] * 1e-6);
    state.counters["baseline_frames_per_s"] = frames / (state.counters["baseline_median_us"] * 1e-6);
  }
  std::filesystem::remove(path);
}
BENCHMARK(BM_ReplayVga)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  if (!std::getenv("INET_PLUGIN_PATH")) setenv("INET_PLUGIN_PATH", INET_TEST_PLUGIN_DIR, 1);
  inet::keepFreedMemory();  // as inet-run and the Designer do: freed frames are reused, not returned
  PluginManager& pm = PluginManager::loadGlobalOnce();
  for (const auto& f : pm.failures()) std::cerr << "plug-in not loaded: " << f.path << ": " << f.error << "\n";
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
