// A run of a net in an engine process, pass by pass, that survives the engine (inet-run --isolate).

#include <condition_variable>
#include <mutex>

#include "logicnet/ChildEngine.h"
#include "logicnet/Error.h"
#include "logicnet/RemoteClient.h"

namespace inet::remote {

using namespace std::chrono_literals;

namespace {

/// What the engine of one start told: its pass reports and values, and its end.
struct News {
  std::mutex m;
  std::condition_variable cv;
  std::vector<std::pair<std::string, Value>> values;
  std::optional<RemotePass> pass;  // the report that ends the run of one pass
  std::optional<EngineExit> exit;

  void reset() {
    std::lock_guard l(m);
    values.clear();
    pass.reset();
  }
};

}  // namespace

IsolatedRunSummary runIsolated(const IsolatedRunOptions& o) {
  IsolatedRunSummary sum;
  News news;
  ChildEngine engine(o.engine);
  engine.setExitHandler([&news](const EngineExit& x) {
    std::lock_guard l(news.m);
    news.exit = x;
    news.cv.notify_all();
  });
  std::unique_ptr<Client> client;
  std::unique_ptr<Watch> watch;
  auto start = [&] {
    watch.reset();
    client.reset();
    {
      std::lock_guard l(news.m);
      news.exit.reset();
    }
    engine.start();
    ClientOptions co;
    co.timeout = 10s;
    co.sharedMemoryFd = engine.sharedMemoryFd();
    client = std::make_unique<Client>(engine.address(), co);
    const std::vector<std::string> problems = client->replaceNet(o.netText, "isolated.inet", o.netFile, true);
    if (!problems.empty() && sum.invalid.empty())
      for (const std::string& p : problems) sum.invalid += (sum.invalid.empty() ? "" : "\n") + p;
    WatchOptions w;
    w.passes = true;
    w.ports = o.ports;
    w.encoding = ImageEncoding::Raw;
    WatchHandler h;
    h.value = [&news](const RemoteValue& v) {
      Value value = v.toValue();
      std::lock_guard l(news.m);
      news.values.emplace_back(v.port, std::move(value));
    };
    h.pass = [&news](const RemotePass& p) {
      if (p.running) return;  // the report that ends the pass's run says the same
      std::lock_guard l(news.m);
      news.pass = p;
      news.cv.notify_all();
    };
    watch = client->watch(w, h);
  };
  start();
  if (!sum.invalid.empty()) return sum;

  const long passes = o.frames > 0 ? o.frames : (o.stream ? -1 : 1);
  int crashesInARow = 0;
  bool engineGone = false;
  for (std::uint64_t pass = 0; passes < 0 || pass < static_cast<std::uint64_t>(passes); ++pass) {
    if (o.cancel && o.cancel->load()) {
      sum.cancelled = true;
      break;
    }
    if (engineGone) {
      start();  // a new engine with the net; this pass runs there
      engineGone = false;
    }
    news.reset();
    try {
      client->run(Client::RunMode::Once);
    } catch (const RemoteError& e) {
      if (e.kind() != RemoteError::Kind::Unavailable) throw;  // (gone: the exit tells why)
    }
    IsolatedPass out;
    out.pass = pass;
    {
      std::unique_lock l(news.m);
      // A block past the time limit ends the engine; a cancel is passed on to it.
      while (!news.pass && !news.exit) {
        news.cv.wait_for(l, 100ms);
        if (o.cancel && o.cancel->load() && !sum.cancelled) {
          sum.cancelled = true;
          l.unlock();
          try {
            client->stop();
          } catch (const RemoteError&) {
          }
          l.lock();
        }
      }
      if (news.pass) {
        out.status = news.pass->status;
        out.endOfStream = news.pass->endOfStream;
        out.failures = news.pass->failures;
        out.problems = news.pass->problems;
        out.values = std::move(news.values);
      } else {
        out.status = "crashed";
        out.crash = news.exit;
        out.crashText = news.exit->text();
      }
    }
    ++sum.passes;
    if (out.crash) {
      ++sum.crashes;
      ++crashesInARow;
      const bool more = !o.afterPass || o.afterPass(out);
      if (crashesInARow >= o.maxCrashesInARow) {
        sum.gaveUp = true;
        break;
      }
      if (!more || sum.cancelled) break;
      engineGone = true;
      continue;
    }
    crashesInARow = 0;
    if (out.status == "failed") ++sum.failed;
    if (out.status == "invalid") {
      for (const std::string& p : out.problems) sum.invalid += (sum.invalid.empty() ? "" : "\n") + p;
      break;
    }
    if (o.afterPass && !o.afterPass(out)) break;
    if (out.status == "cancelled") {
      sum.cancelled = true;
      break;
    }
    if (out.endOfStream && o.frames <= 0) break;
  }
  watch.reset();
  client.reset();
  engine.stop();
  return sum;
}

}  // namespace inet::remote

extern "C" bool inet_remote_run_isolated(const inet::remote::IsolatedRunOptions* options,
                                         inet::remote::IsolatedRunSummary* summary, std::string* error) {
  try {
    *summary = inet::remote::runIsolated(*options);
    return true;
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
}
