// Benchmarks of the engine service over loopback, each against the same net run locally in the
// same run (engine, server and client in this process, talking TCP on 127.0.0.1):
//  - VgaStreamRaw, VgaStreamJpeg: 30 passes of a VGA stream (Test/Frames 640x480 gray, then a
//    threshold), as fast as the engine goes, run by a client (Run COUNT 30) until the client has
//    the value of the last pass, against the same 30 passes run locally with the result read
//    after each (what a local viewer does). Counters: the frames the client got per pass made
//    (a client slower than the net gets the latest, not all), and the added latency of a frame:
//    from the end of its pass on the engine to its arrival, decoded, at the client (median).
//  - VgaStreamAt30Hz: the same at a camera's rate (a pass every 33 ms, 10 passes): every frame
//    should arrive, a few milliseconds after its pass.
//  - EditToValue: a parameter set by the client until the client has the value of a pass that
//    used it, the engine running continuously (Test/Constant, whose output is its parameter);
//    against the same edit made locally (Session::set, a pass, the output read).
#include <benchmark/benchmark.h>

#include <condition_variable>
#include <iostream>
#include <map>
#include <mutex>
#include <thread>
#include <unistd.h>

#include "Compare.h"
#include "logicnet/OpenCvThreads.h"
#include "logicnet/PluginManager.h"
#include "logicnet/RemoteClient.h"
#include "logicnet/RemoteServer.h"
#include "logicnet/Session.h"

using namespace inet;
using Clock = std::chrono::steady_clock;

namespace {

std::unique_ptr<Net> vgaNet() {
  auto net = std::make_unique<Net>();
  const int f = net->addBlock("Test/Frames", "camera");
  net->block(f)->setParamText("width", "640");
  net->block(f)->setParamText("height", "480");
  const int t = net->addBlock("Segmentation/Threshold", "threshold");
  if (!net->connect({f, "image", t, "image"}).empty()) throw Error("cannot link the benchmark's net");
  return net;
}

/// When each pass of a session ended, by pass number (the engine's side of the latency).
struct PassClock : SessionListener {
  std::mutex m;
  std::map<std::uint64_t, Clock::time_point> ended;
  void passFinished(const Net&, const Executor& ex, const RunResult&, bool) override {
    std::lock_guard l(m);
    ended[ex.passes() - 1] = Clock::now();
  }
};

/// What the client received: the latest pass number, and the latencies of the values.
struct Received {
  std::mutex m;
  std::condition_variable cv;
  std::uint64_t lastPass = 0;
  bool any = false;
  double lastScalar = -1;
  long values = 0;
  std::vector<double> latencyMs;
  PassClock* clock = nullptr;

  remote::WatchHandler handler() {
    return {.value = [this](const remote::RemoteValue& v) {
      const auto now = Clock::now();
      if (v.empty) return;
      std::lock_guard l(m);
      if (clock) {
        std::lock_guard lc(clock->m);
        if (auto it = clock->ended.find(v.pass); it != clock->ended.end())
          latencyMs.push_back(std::chrono::duration<double, std::milli>(now - it->second).count());
      }
      Value s = v.view("scalar");
      if (!s.empty()) lastScalar = s.get<double>();
      lastPass = v.pass;
      any = true;
      ++values;
      cv.notify_all();
    }};
  }
  template <class Pred>
  void waitFor(Pred pred) {
    std::unique_lock l(m);
    cv.wait_for(l, std::chrono::seconds(30), pred);
  }
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

void VgaStream(benchmark::State& state, remote::ImageEncoding encoding, int passes = 30,
               std::chrono::milliseconds period = std::chrono::milliseconds(0), std::string address = "127.0.0.1:0") {
  Session remoteSide(vgaNet()), local(vgaNet());
  PassClock clock;
  remoteSide.addListener(&clock);
  remote::Server server(remoteSide, {.address = address});
  remote::Client client(server.address());
  Received got;
  got.clock = &clock;
  auto watch = client.watch({.ports = {"threshold.image"}, .encoding = encoding}, got.handler());
  long runs = 0;
  bench::compare(
      state,
      [&] {
        const std::uint64_t first = remoteSide.executor().passes();
        client.run(remote::Client::RunMode::Count, static_cast<std::uint64_t>(passes), period);
        got.waitFor([&] { return got.any && got.lastPass >= first + passes - 1; });
        while (remoteSide.isRunning()) std::this_thread::yield();  // the run's end follows its last value
        ++runs;
      },
      [&] {
        Passes p = Passes::count(static_cast<std::uint64_t>(passes));
        p.minPeriod = period;
        local.run(p, nullptr);
        benchmark::DoNotOptimize(local.output("threshold.image"));
      },
      passes);
  std::lock_guard l(got.m);
  state.counters["delivered"] = runs ? static_cast<double>(got.values) / static_cast<double>(runs * passes) : 0;
  state.counters["latency_ms"] = median(got.latencyMs);
  remoteSide.removeListener(&clock);
}

void BM_VgaStreamRaw(benchmark::State& s) { VgaStream(s, remote::ImageEncoding::Raw); }
void BM_VgaStreamJpeg(benchmark::State& s) { VgaStream(s, remote::ImageEncoding::Jpeg); }
void BM_VgaStreamAt30Hz(benchmark::State& s) { VgaStream(s, remote::ImageEncoding::Raw, 10, std::chrono::milliseconds(33)); }
void BM_VgaStreamRawUnix(benchmark::State& s) {
  const std::string sock = "unix:/tmp/inet-bench-" + std::to_string(getpid()) + ".sock";
  VgaStream(s, remote::ImageEncoding::Raw, 30, std::chrono::milliseconds(0), sock);
}
BENCHMARK(BM_VgaStreamRawUnix)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VgaStreamRaw)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VgaStreamJpeg)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VgaStreamAt30Hz)->UseManualTime()->Unit(benchmark::kMillisecond);

void BM_EditToValue(benchmark::State& state) {
  auto constant = [] {
    auto net = std::make_unique<Net>();
    net->addBlock("Test/Constant", "k");
    return net;
  };
  Session remoteSide(constant()), local(constant());
  remote::Server server(remoteSide, {.address = "127.0.0.1:0"});
  remote::Client client(server.address());
  Received got;
  auto watch = client.watch({.ports = {"k.value"}}, got.handler());
  client.run(remote::Client::RunMode::Continuously);
  int i = 0;
  bench::compare(
      state,
      [&] {
        const double want = ++i;
        client.set("k.value", std::to_string(i));
        got.waitFor([&] { return got.lastScalar == want; });
      },
      [&] {
        local.set("k.value", std::to_string(i));
        local.run();
        benchmark::DoNotOptimize(local.output("k.value"));
      });
  client.stop();
}
BENCHMARK(BM_EditToValue)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  if (!std::getenv("INET_PLUGIN_PATH")) setenv("INET_PLUGIN_PATH", INET_TEST_PLUGIN_DIR, 1);
  inet::shareOpenCvThreads();  // as inet-run and the Designer do
  PluginManager& pm = PluginManager::loadGlobalOnce();
  for (const auto& f : pm.failures()) std::cerr << "plug-in not loaded: " << f.path << ": " << f.error << "\n";
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
