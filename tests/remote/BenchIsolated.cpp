// Benchmarks of runs in an engine process of their own (logicnet/ChildEngine.h), against the
// same net run in this process, in the same run:
//  - Table4Isolated: the paper's Table 4 net (nets/gray-threshold.inet: imread, gray, threshold)
//    computed whole each time (its file changes between two names of the same image) with its
//    image at hand, the way the Designer's engine process gives it: the path set and a pass run
//    in one call, until the thresholded image is here (through shared memory) and the pass has
//    ended; against a Session called on this thread doing the same (set, run, the output read).
//    (inet_bench_designer's IsolatedTable4ToViewer has the same with a Designer on both sides.)
//  - ThresholdEditIsolated: the same with only the threshold edited (the net's other blocks
//    reused): what the engine process adds to a small edit, in microseconds.
//  - CrashToReady: a block segfaults the engine process; the time from the run that crashes
//    until the exit is told, a new engine serves and has the net again (counter restart_ms).
#include <benchmark/benchmark.h>

#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <optional>
#include <opencv2/core.hpp>

#include "Compare.h"
#include "logicnet/ChildEngine.h"
#include "logicnet/DataPath.h"
#include "logicnet/NetFile.h"
#include "logicnet/RemoteClient.h"
#include "logicnet/Session.h"

using namespace inet;

namespace {

/// The end of each pass and the thresholded image, as the engine process sends them.
struct News {
  std::mutex m;
  std::condition_variable changed;
  std::uint64_t passes = 0;
  bool image = false;
  remote::WatchHandler handler() {
    return {.pass = [this](const remote::RemotePass& p) {
              if (p.running) return;
              std::lock_guard l(m);
              ++passes;
              changed.notify_all();
            },
            .value = [this](const remote::RemoteValue& v) {
              Value x = v.toValue();
              std::lock_guard l(m);
              image = !x.empty() && x.is<cv::Mat>();
            }};
  }
  void waitForPass(std::uint64_t n) {
    std::unique_lock l(m);
    changed.wait_for(l, std::chrono::seconds(30), [&] { return passes >= n; });
  }
};

std::string table4() { return std::string(INET_SOURCE_DIR) + "/nets/gray-threshold.inet"; }

/// A second name of the net's image, so that setting the path makes the whole net run again.
std::string secondName(const std::string& image) {
  const auto link = std::filesystem::temp_directory_path() / "imagenets-bench-fruits.jpg";
  std::error_code ec;
  std::filesystem::remove(link, ec);
  std::filesystem::create_symlink(image, link, ec);
  return link.string();
}

void Table4(benchmark::State& state, bool wholeNet) {
  Session local(table4());
  // The net names its image on the data search path; the edits give whole paths.
  const std::string image =
      findDataFile(std::string(INET_SOURCE_DIR) + "/nets", formatParam(local.net().blockByName("load")->paramValue("path")));
  const std::string other = secondName(image);
  remote::ChildEngine engine({.program = INET_RUN});
  engine.start();
  remote::Client client(engine.address(), {.sharedMemoryFd = engine.sharedMemoryFd(), .quiet = true});
  client.replaceNet(saveNetToString(local.net()), "gray-threshold.inet", table4());
  News news;
  auto watch = client.watch({.passes = true, .ports = {"threshold.image"}, .encoding = remote::ImageEncoding::Raw},
                            news.handler());
  long i = 0;
  auto edit = [&] {
    ++i;
    return wholeNet ? std::pair<std::string, std::string>{"load.path", i % 2 ? other : image}
                    : std::pair<std::string, std::string>{"threshold.value", i % 2 ? "97" : "98"};
  };
  std::pair<std::string, std::string> now = edit();
  bench::compare(
      state,
      [&] {
        const std::uint64_t before = news.passes;
        client.run({.set = {now}});
        news.waitForPass(before + 1);
      },
      [&] {
        local.set(now.first, now.second);
        local.run();
        benchmark::DoNotOptimize(local.output("threshold.image"));
        now = edit();  // (the next iteration's edit, for both)
      });
  std::lock_guard l(news.m);
  if (!news.image) state.SkipWithError("the engine process sent no image");
  watch.reset();
}

void BM_Table4Isolated(benchmark::State& s) { Table4(s, true); }
void BM_ThresholdEditIsolated(benchmark::State& s) { Table4(s, false); }
BENCHMARK(BM_Table4Isolated)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ThresholdEditIsolated)->UseManualTime()->Unit(benchmark::kMicrosecond);

void BM_CrashToReady(benchmark::State& state) {
  Net net;
  const int k = net.addBlock("Test/Constant", "source");
  const int boom = net.addBlock("Test/Crash", "boom");
  net.block(boom)->setParamText("how", "segfault");
  if (!net.connect({k, "value", boom, "in"}).empty()) throw Error("cannot link the benchmark's net");
  const std::string text = saveNetToString(net);
  remote::ChildEngine engine({.program = INET_RUN});
  std::mutex m;
  std::condition_variable cv;
  int exits = 0;
  engine.setExitHandler([&](const remote::EngineExit&) {
    std::lock_guard l(m);
    ++exits;
    cv.notify_all();
  });
  engine.start();
  std::vector<double> ms;
  for (auto _ : state) {
    auto client = std::make_unique<remote::Client>(engine.address());
    client->replaceNet(text, "crash.inet", {}, true);
    const int before = exits;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      client->run();
    } catch (const remote::RemoteError&) {
    }
    {
      std::unique_lock l(m);
      cv.wait_for(l, std::chrono::seconds(30), [&] { return exits > before; });
    }
    client.reset();
    engine.start();
    remote::Client again(engine.address());
    again.replaceNet(text, "crash.inet", {}, true);
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.SetIterationTime(t);
    ms.push_back(t * 1e3);
  }
  std::sort(ms.begin(), ms.end());
  state.counters["restart_ms"] = ms.empty() ? 0 : ms[ms.size() / 2];
}
BENCHMARK(BM_CrashToReady)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(10);

}  // namespace
