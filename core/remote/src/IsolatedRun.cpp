// A net in an engine process, pass by pass, that survives the engine: IsolatedSession, and
// inet-run --isolate's whole run on top of it.

#include <algorithm>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <thread>

#include "logicnet/Error.h"
#include "logicnet/IsolatedSession.h"
#include "logicnet/ReadFile.h"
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

constexpr std::uint64_t kMaxNetBytes = 64u << 20;

}  // namespace

struct IsolatedSession::Impl {
  IsolatedSessionOptions options;
  std::string text, file;
  News news;
  ChildEngine engine;
  std::unique_ptr<Client> client;
  std::unique_ptr<Watch> watch;
  std::vector<std::string> problems;
  // What this object did to the net, for the engines started after a crash: the parameters (in
  // the order first set, the latest value) and the inputs fed.
  std::vector<std::pair<std::string, std::string>> assignments;
  std::map<std::string, Value> inputs;
  std::uint64_t passes = 0, crashes = 0;
  bool engineGone = false;
  std::atomic<bool> cancelled{false};  // until the pass going on (or the next) has ended

  explicit Impl(IsolatedSessionOptions o) : options(std::move(o)), engine(options.engine) {
    engine.setExitHandler([this](const EngineExit& x) {
      std::lock_guard l(news.m);
      news.exit = x;
      news.cv.notify_all();
    });
  }

  /// A new engine process with the net and everything this object did to it.
  void start() {
    watch.reset();
    client.reset();
    {
      std::lock_guard l(news.m);
      news.exit.reset();
    }
    engine.start();
    ClientOptions co;
    co.timeout = std::chrono::seconds(10);
    co.sharedMemoryFd = engine.sharedMemoryFd();
    co.quiet = true;
    auto c = std::make_unique<Client>(engine.address(), co);
    try {
      problems = c->replaceNet(text, file.empty() ? "isolated.inet" : file, file, true);
    } catch (const RemoteError& e) {
      if (e.kind() == RemoteError::Kind::Refused) throw LoadError(e.what());
      throw;
    }
    if (!assignments.empty()) c->set(assignments);
    for (const auto& [name, value] : inputs) c->setInput(name, value);
    WatchOptions w;
    w.passes = true;
    w.ports = options.ports;
    w.encoding = ImageEncoding::Raw;
    WatchHandler h;
    h.value = [this](const RemoteValue& v) {
      Value value = v.toValue();
      std::lock_guard l(news.m);
      news.values.emplace_back(v.port, std::move(value));
    };
    h.pass = [this](const RemotePass& p) {
      if (p.running) return;  // the report that ends the pass's run says the same
      std::lock_guard l(news.m);
      news.pass = p;
      news.cv.notify_all();
    };
    watch = c->watch(w, h);
    client = std::move(c);
    engineGone = false;
  }

  Client& current() {
    if (engineGone) start();
    return *client;
  }

  IsolatedPass run() {
    IsolatedPass out;
    out.pass = passes++;
    Client& c = current();
    news.reset();
    struct Reset {
      std::atomic<bool>& flag;
      ~Reset() { flag = false; }
    } reset{cancelled};
    try {
      c.run(Client::RunMode::Once);
    } catch (const RemoteError& e) {
      if (e.kind() != RemoteError::Kind::Unavailable) throw;  // (gone: the exit tells why)
    }
    std::unique_lock l(news.m);
    // A block past the time limit ends the engine; a cancel is passed on to it.
    bool stopSent = false;
    while (!news.pass && !news.exit) {
      news.cv.wait_for(l, std::chrono::milliseconds(100));
      if (cancelled && !stopSent) {
        stopSent = true;
        l.unlock();
        try {
          c.stop();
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
      return out;
    }
    out.status = "crashed";
    out.crash = news.exit;
    out.crashText = news.exit->text();
    ++crashes;
    engineGone = true;  // the next call starts another
    return out;
  }
};

IsolatedSession::IsolatedSession(const std::string& netFile, IsolatedSessionOptions options)
    : IsolatedSession(readFileLimited(netFile, kMaxNetBytes, "net file"), std::filesystem::absolute(netFile).string(),
                      std::move(options)) {}

IsolatedSession::IsolatedSession(const std::string& netText, const std::string& netFile, IsolatedSessionOptions options)
    : impl_(std::make_unique<Impl>(std::move(options))) {
  impl_->text = netText;
  impl_->file = netFile;
  impl_->start();
}

IsolatedSession::~IsolatedSession() {
  impl_->watch.reset();
  impl_->client.reset();
  impl_->engine.stop();
}

void IsolatedSession::set(std::string_view blockDotParam, std::string_view value) {
  const std::string name(blockDotParam), text(value);
  impl_->current().set(name, text);  // (refused: not kept)
  auto same = std::find_if(impl_->assignments.begin(), impl_->assignments.end(), [&](const auto& a) { return a.first == name; });
  if (same != impl_->assignments.end()) same->second = text;
  else impl_->assignments.emplace_back(name, text);
}

void IsolatedSession::setInput(std::string_view input, const Value& value) {
  const std::string name(input);
  impl_->current().setInput(name, value);
  impl_->inputs[name] = value;
}

IsolatedPass IsolatedSession::run() { return impl_->run(); }

void IsolatedSession::cancel() { impl_->cancelled = true; }

Value IsolatedSession::output(std::string_view blockDotPort) {
  if (impl_->engineGone) return {};
  const std::vector<RemoteValue> v = impl_->client->values({std::string(blockDotPort)});
  return v.empty() ? Value() : v.front().toValue();
}

const std::vector<std::string>& IsolatedSession::problems() const { return impl_->problems; }
std::uint64_t IsolatedSession::passes() const { return impl_->passes; }
std::uint64_t IsolatedSession::crashes() const { return impl_->crashes; }
int IsolatedSession::enginePid() const { return impl_->engineGone ? 0 : impl_->engine.pid(); }

IsolatedRunSummary runIsolated(const IsolatedRunOptions& o) {
  IsolatedRunSummary sum;
  IsolatedSession s(o.netText, o.netFile, {.engine = o.engine, .ports = o.ports});
  for (const std::string& p : s.problems()) sum.invalid += (sum.invalid.empty() ? "" : "\n") + p;
  if (!sum.invalid.empty()) return sum;

  // Cancels reach the pass going on.
  std::atomic<bool> done{false};
  std::thread watcher;
  if (o.cancel)
    watcher = std::thread([&] {
      for (; !done.load(); std::this_thread::sleep_for(std::chrono::milliseconds(50)))
        if (o.cancel->load()) s.cancel();
    });
  struct Join {
    std::atomic<bool>& done;
    std::thread& t;
    ~Join() {
      done = true;
      if (t.joinable()) t.join();
    }
  } join{done, watcher};

  const long passes = o.frames > 0 ? o.frames : (o.stream ? -1 : 1);
  int crashesInARow = 0;
  for (std::uint64_t pass = 0; passes < 0 || pass < static_cast<std::uint64_t>(passes); ++pass) {
    if (o.cancel && o.cancel->load()) {
      sum.cancelled = true;
      break;
    }
    IsolatedPass out = s.run();
    ++sum.passes;
    if (o.cancel && o.cancel->load()) sum.cancelled = true;
    if (out.crash) {
      ++sum.crashes;
      ++crashesInARow;
      const bool more = !o.afterPass || o.afterPass(out);
      if (crashesInARow >= o.maxCrashesInARow) {
        sum.gaveUp = true;
        break;
      }
      if (!more || sum.cancelled) break;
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
