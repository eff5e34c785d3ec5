#include "logicnet/RemoteServer.h"

#include <grpcpp/grpcpp.h>
#include <grpcpp/resource_quota.h>
#include <unistd.h>

#include <algorithm>
#include <condition_variable>
#include <cstring>
#include <filesystem>
#include <deque>
#include <fstream>
#include <map>
#include <unordered_map>
#include <functional>
#include <optional>
#include <sstream>

#include "Codec.h"
#include "SharedArena.h"
#include "engine.grpc.pb.h"
#include "logicnet/NetFile.h"
#include "logicnet/Param.h"
#include "logicnet/Session.h"

namespace inet::remote {

namespace {

using grpc::ServerContext;
using grpc::Status;
using grpc::StatusCode;

constexpr std::size_t kMaxPorts = 64;          // ports one watch may ask for
constexpr std::size_t kMaxName = 512;          // characters of a port or parameter name
constexpr std::size_t kMaxPath = 4096;         // characters of a file name
constexpr std::size_t kMaxAssignments = 1024;  // parameters one call may set
constexpr std::size_t kEventQueue = 10000;     // events kept for a slow watcher
constexpr std::size_t kChangeQueue = 8;        // net changes kept for a slow watcher
constexpr std::size_t kMaxValues = 4096;  // values of one GetValues call
constexpr std::size_t kBatchBytes = 4u << 20;  // updates sent as one message, up to this size
constexpr auto kPoll = std::chrono::milliseconds(100);  // how often a stream checks for its end
// A pass's progress is sent once it has run this long: a shorter pass says it all in its report.
constexpr auto kProgressAfter = std::chrono::milliseconds(40);

std::string readFile(const std::string& path, const char* what) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error(std::string("cannot read the ") + what + " file '" + path + "'");
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// Takes a time that depends only on the length of `expected`, so that timing tells nothing.
bool sameToken(std::string_view given, std::string_view expected) {
  std::size_t diff = given.size() ^ expected.size();
  for (std::size_t i = 0; i < expected.size(); ++i)
    diff |= static_cast<unsigned char>(i < given.size() ? given[i] : 0) ^ static_cast<unsigned char>(expected[i]);
  return diff == 0;
}

std::string hostAndPid() {
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0) std::strcpy(host, "localhost");
  return std::string(host) + " (pid " + std::to_string(getpid()) + ")";
}

std::string problemText(const Net& net, const Problem& p) {
  if (p.blockId < 0) return p.text;
  const Block* b = net.block(p.blockId);
  return (b ? b->name() : "block " + std::to_string(p.blockId)) + ": " + p.text;
}

/// A port a watcher asked for: "block.port", or "block.history" of a feedback loop.
Value portValue(const Net& net, const Executor& ex, const std::string& name) {
  const auto dot = name.find('.');
  const Block* b = net.blockByName(std::string_view(name).substr(0, dot));
  if (!b) return {};
  const std::string port = name.substr(dot + 1);
  if (b->outputIndex(port) >= 0) return b->output(port);
  if (port == HistoryOutput && net.feedback(b->id()))
    if (const Value* h = ex.history(b->id())) return *h;
  return {};
}

/// Why `name` is no port of the net, or "".
std::string checkPort(const Net& net, const std::string& name) {
  if (name.size() > kMaxName) return "a port name of " + std::to_string(name.size()) + " characters";
  const auto dot = name.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == name.size())
    return "'" + name + "' must be BLOCK.PORT (a block's name, a dot, an output)";
  const std::string block = name.substr(0, dot), port = name.substr(dot + 1);
  const Block* b = net.blockByName(block);
  if (!b) return "no block named '" + block + "' in the net";
  if (b->outputIndex(port) >= 0 || (port == HistoryOutput && net.feedback(b->id()))) return {};
  std::string outs;
  for (const PortSpec& o : b->outputs()) outs += (outs.empty() ? "" : ", ") + o.name;
  return "block '" + block + "' has no output '" + port + "'" + (outs.empty() ? std::string() : " (its outputs: " + outs + ")");
}

void fillBlocks(const Net& net, const Executor& ex, const std::map<int, std::string>& failures,
                google::protobuf::RepeatedPtrField<pb::BlockState>& out) {
  for (int id : net.blockIds()) {
    const Block* b = net.block(id);
    pb::BlockState* s = out.Add();
    s->set_id(id);
    s->set_name(b->name());
    s->set_type(b->type());
    s->set_status(toProto(ex.status(id)));
    s->set_duration_ns(ex.duration(id).count());
    s->set_total_duration_ns(ex.totalDuration(id).count());
    s->set_runs(ex.runCount(id));
    if (auto it = failures.find(id); it != failures.end()) s->set_message(it->second);
  }
}

/// One Watch stream: what is waiting to be sent to it. The session's threads fill it, the
/// stream's thread empties it; values and pass reports keep only the latest.
struct Watcher {
  bool events = false, passes = false, changes = false, mirror = false, batched = false, progress = false;
  std::vector<std::string> ports;
  std::unordered_map<std::string, std::size_t> portIndex;  // mirror: the slot of each port
  EncodeOptions encode;
  std::chrono::nanoseconds period{0};

  std::mutex m;
  std::condition_variable cv;
  std::deque<pb::Event> eventQueue;
  std::uint64_t eventsDropped = 0;
  std::shared_ptr<const pb::PassReport> pass;
  std::uint64_t passesSkipped = 0;
  // The parameter changes of the reports waiting, skipped ones included: they reach the client
  // with the next report sent (by block and name, the newest value).
  std::map<std::pair<std::string, std::string>, std::string> paramsChanged;

  /// Keeps `rep` as the report to send (the one waiting is skipped, not its parameters).
  void keep(std::shared_ptr<const pb::PassReport> rep) {
    if (pass) ++passesSkipped;
    for (const pb::ParamChange& c : rep->params_changed()) paramsChanged[{c.block(), c.param()}] = c.value();
    pass = std::move(rep);
  }
  struct Slot {
    Value value;
    bool fresh = false;
    bool current = false;  // the value when the stream started
    bool duringPass = false;  // mirror: taken as its block ended, in the pass going on
    std::uint64_t pass = 0, skipped = 0;
    /// Takes `v`, made by pass `p` (a value not sent yet is counted as skipped).
    void set(Value v, std::uint64_t p) {
      if (fresh) ++skipped;
      value = std::move(v);
      fresh = true;
      current = false;
      pass = p;
    }
  };
  // Progress: the pass going on, since when, and the blocks that began or ended in it since
  // the last Progress sent (the latest of each).
  bool inPass = false;
  std::uint64_t passNumber = 0;
  std::chrono::steady_clock::time_point passStart;
  std::map<int, std::pair<BlockStatus, std::chrono::nanoseconds>> progressBlocks;
  bool progressDue(std::chrono::steady_clock::time_point now) const {
    return inPass && now - passStart >= kProgressAfter;
  }
  std::vector<Slot> slots;
  std::deque<pb::NetChanged> changeQueue;

  /// Mirror: the slot of `port`, made when the port is new (a block added by a new net).
  Slot& slotOf(const std::string& port) {
    auto [it, added] = portIndex.try_emplace(port, ports.size());
    if (added) {
      ports.push_back(port);
      slots.emplace_back();
    }
    return slots[it->second];
  }
};

/// Every output of `b`, and its feedback history, as "block.port".
void forEachPort(const Net& net, const Block& b, const std::function<void(std::string)>& fn) {
  for (const PortSpec& o : b.outputs()) fn(b.name() + "." + o.name);
  if (net.feedback(b.id()) && b.outputIndex(HistoryOutput) < 0) fn(b.name() + "." + HistoryOutput);
}

}  // namespace

struct Server::Impl final : pb::Engine::Service, SessionListener {
  Session& session;
  ServerOptions options;
  std::string address;
  std::string host = hostAndPid();
  std::unique_ptr<grpc::Server> server;
  std::atomic<bool> stopping{false};
  std::atomic<std::uint64_t> refused{0};
  int logSubscription = 0;

  std::mutex watchersMutex;
  std::vector<std::shared_ptr<Watcher>> watchers;
  std::atomic<int> progressWatchers{0};  // of `watchers`, those that asked for progress
  std::unique_ptr<SharedArena> arena;  // options.sharedMemoryFd, mapped
  // Under the session's lock (the listener calls come with it):
  std::map<int, std::string> failures;  // the last pass's failed blocks
  bool endReported = false;             // the last pass's report said that the run ends
  // The parameters as the clients last heard of them (by block id, in the block's order): a pass
  // report carries those the run changed since. Compared as values; only a change is formatted.
  std::map<int, std::vector<ParamValue>> knownParams;

  /// Adds the parameters that differ from knownParams to `out` (null: none, only remember).
  void diffParams(const Net& net, google::protobuf::RepeatedPtrField<pb::ParamChange>* out) {
    for (int id : net.blockIds()) {
      const Block* b = net.block(id);
      const std::vector<ParamSpec>& specs = b->params();
      std::vector<ParamValue>& known = knownParams[id];
      if (known.size() != specs.size()) {  // a block new to the clients, or of another shape
        known.clear();
        for (const ParamSpec& p : specs) known.push_back(b->paramValue(p.name));
        continue;
      }
      for (std::size_t i = 0; i < specs.size(); ++i) {
        const ParamValue& now = b->paramValue(specs[i].name);
        if (now == known[i]) continue;
        known[i] = now;
        if (!out) continue;
        pb::ParamChange* c = out->Add();
        c->set_block(b->name());
        c->set_param(specs[i].name);
        c->set_value(formatParam(now));
      }
    }
  }

  Impl(Session& s, ServerOptions o) : session(s), options(std::move(o)) {}

  Status authorize(ServerContext* ctx, const char* call) {
    if (options.token.empty()) return Status::OK;
    const auto& md = ctx->client_metadata();
    auto it = md.find("authorization");
    const std::string_view given = it == md.end() ? std::string_view() : std::string_view(it->second.data(), it->second.size());
    if (sameToken(given, "Bearer " + options.token)) return Status::OK;
    ++refused;
    session.log().add(LogLevel::Warning, -1, "",
                      std::string("refused a ") + call + " request from " + ctx->peer() +
                          (it == md.end() ? ": it carries no token" : ": wrong token"));
    return {StatusCode::UNAUTHENTICATED, "this engine needs its token (authorization: Bearer TOKEN)"};
  }

  // --- The session's news, with the session locked ----------------------------------

  std::shared_ptr<pb::PassReport> report(const Net& net, const Executor& ex, const RunResult& r, bool running) {
    auto rep = std::make_shared<pb::PassReport>();
    rep->set_pass_number(ex.passes() > 0 ? ex.passes() - 1 : 0);
    rep->set_status(toString(r.status));
    rep->set_end_of_stream(r.endOfStream);
    rep->set_duration_ns(r.duration.count());
    rep->set_blocks_run(r.blocksRun);
    rep->set_running(running);
    fillBlocks(net, ex, failures, *rep->mutable_blocks());
    diffParams(net, rep->mutable_params_changed());
    for (const Problem& p : r.problems) rep->add_problems(problemText(net, p));
    for (const Problem& p : r.failures) rep->add_failures(problemText(net, p));
    for (const FeedbackResult& f : r.feedback) {
      pb::FeedbackReport* fr = rep->add_feedback();
      fr->set_block(f.blockName);
      for (const auto& n : f.paramNames) fr->add_params(n);
      fr->set_outcome(toString(f.outcome));
      for (double c : f.chosen) fr->add_chosen(c);
      fr->set_has_criterion(f.criterion.has_value());
      if (f.criterion) fr->set_criterion(*f.criterion);
      fr->set_iterations(f.iterations);
      fr->set_message(f.message);
    }
    return rep;
  }

  void passFinished(const Net& net, const Executor& ex, const RunResult& r, bool last) override {
    endReported = last;  // the run's last report: runChanged() has nothing to add
    failures.clear();
    for (const Problem& p : r.failures)
      if (p.blockId >= 0) failures[p.blockId] = p.text;
    std::lock_guard lock(watchersMutex);
    std::shared_ptr<const pb::PassReport> rep;
    const std::uint64_t pass = ex.passes() > 0 ? ex.passes() - 1 : 0;
    for (const auto& w : watchers) {
      if (w->passes && !rep) rep = report(net, ex, r, !last);
      std::lock_guard wl(w->m);
      if (w->passes) w->keep(rep);
      auto take = [&](Watcher::Slot& s, const std::string& port) { s.set(portValue(net, ex, port), pass); };
      // The report says what the progress would have said.
      w->inPass = false;
      w->progressBlocks.clear();
      if (w->mirror) {
        // The blocks that ran (or failed, or were skipped: their outputs are empty now); those
        // done were taken as they ended.
        for (int id : net.blockIds()) {
          const BlockStatus st = ex.status(id);
          if (st == BlockStatus::Cached || st == BlockStatus::Idle || st == BlockStatus::Off) continue;
          forEachPort(net, *net.block(id), [&](std::string port) {
            Watcher::Slot& slot = w->slotOf(port);
            if (!(slot.duringPass && st == BlockStatus::Done)) take(slot, port);
          });
        }
        for (Watcher::Slot& slot : w->slots) slot.duringPass = false;
      } else {
        for (std::size_t i = 0; i < w->ports.size(); ++i) take(w->slots[i], w->ports[i]);
      }
      w->cv.notify_one();
    }
  }

  /// Calls `fn` with each watcher that asked for progress, locked.
  template <class Fn>
  void forEachProgressWatcher(Fn&& fn) {
    if (progressWatchers.load(std::memory_order_relaxed) == 0) return;
    std::lock_guard lock(watchersMutex);
    for (const auto& w : watchers) {
      if (!w->progress) continue;
      std::lock_guard wl(w->m);
      fn(*w);
    }
  }

  void passStarted(const Net&, std::uint64_t pass) override {
    const auto now = std::chrono::steady_clock::now();
    forEachProgressWatcher([&](Watcher& w) {
      w.inPass = true;
      w.passNumber = pass;
      w.passStart = now;
      w.progressBlocks.clear();
    });
  }

  void blockStarted(const Block& b) override { blockProgress(b, BlockStatus::Running, {}); }
  void blockFinished(const Block& b, BlockStatus st, std::chrono::nanoseconds d) override { blockProgress(b, st, d); }

  /// On the block's thread, while the pass goes on.
  void blockProgress(const Block& b, BlockStatus st, std::chrono::nanoseconds d) {
    const auto now = std::chrono::steady_clock::now();
    forEachProgressWatcher([&](Watcher& w) {
      if (!w.inPass) return;
      w.progressBlocks[b.id()] = {st, d};
      if (w.mirror && st == BlockStatus::Done)
        // Its outputs are final for this pass (a feedback re-run takes them again): nothing
        // writes them while its successors read them.
        for (const PortSpec& o : b.outputs()) {
          Watcher::Slot& slot = w.slotOf(b.name() + "." + o.name);
          slot.set(b.output(o.name), w.passNumber);
          slot.duringPass = true;
        }
      if (w.progressDue(now)) w.cv.notify_one();
    });
  }

  void runChanged(const Net& net, const Executor& ex, bool running, const RunResult* last) override {
    if (running) endReported = false;
    if (running || !last || std::exchange(endReported, false)) return;
    // The report that ends a run: the client learns that nothing runs any more.
    std::lock_guard lock(watchersMutex);
    std::shared_ptr<const pb::PassReport> rep;
    for (const auto& w : watchers) {
      if (!w->passes) continue;
      if (!rep) rep = report(net, ex, *last, false);
      std::lock_guard wl(w->m);
      w->keep(rep);
      w->cv.notify_one();
    }
  }

  void netChanged(const Net& net, const std::string& what) override {
    diffParams(net, nullptr);  // a client's edit: the clients know it already
    std::lock_guard lock(watchersMutex);
    std::string text;
    for (const auto& w : watchers) {
      if (!w->changes) continue;
      if (text.empty()) text = saveNetToString(net);
      std::lock_guard wl(w->m);
      if (w->changeQueue.size() >= kChangeQueue) w->changeQueue.pop_front();  // the newest has the whole text
      pb::NetChanged& c = w->changeQueue.emplace_back();
      c.set_what(what);
      c.set_text(text);
      w->cv.notify_one();
    }
  }

  void eventAdded(const Event& e) {
    std::lock_guard lock(watchersMutex);
    for (const auto& w : watchers) {
      if (!w->events) continue;
      std::lock_guard wl(w->m);
      if (w->eventQueue.size() >= kEventQueue) {
        w->eventQueue.pop_front();
        ++w->eventsDropped;
      }
      toProto(e, w->eventQueue.emplace_back());
      w->cv.notify_one();
    }
  }

  // --- The calls ---------------------------------------------------------------------

  Status GetNet(ServerContext* ctx, const pb::GetNetRequest*, pb::NetState* reply) override {
    if (Status s = authorize(ctx, "GetNet"); !s.ok()) return s;
    reply->set_host(host);
    reply->set_version(INET_VERSION);
    reply->set_running(session.isRunning());
    session.withNet([&](const Net& net, const Executor& ex) {
      reply->set_text(saveNetToString(net));
      reply->set_file_name(net.fileName());
      reply->set_passes(ex.passes());
      fillBlocks(net, ex, failures, *reply->mutable_blocks());
    });
    return Status::OK;
  }

  using Assignments = google::protobuf::RepeatedPtrField<pb::SetParametersRequest::Assignment>;

  /// Sets every assignment, all or nothing; returns them in words ("a.b = 1, c.d = 2"). Throws
  /// ParamError with the local message (Net::setParamText()'s), the net as it was.
  static std::string assign(Net& net, const Assignments& assignments) {
    struct Before {
      Block* block;
      std::string param;
      ParamValue value;
      bool set;
    };
    std::vector<Before> undo;
    std::string said;
    for (const auto& a : assignments) {
      try {
        if (a.name().size() > kMaxName || a.value().size() > (1u << 20))
          throw ParamError("a parameter name of " + std::to_string(a.name().size()) + " characters or a value of " +
                           std::to_string(a.value().size()));
        const auto dot = a.name().find('.');
        Block* b = dot == std::string::npos ? nullptr : net.blockByName(std::string_view(a.name()).substr(0, dot));
        const std::string param = dot == std::string::npos ? std::string() : a.name().substr(dot + 1);
        if (b && b->findParam(param)) undo.push_back({b, param, b->paramValue(param), b->isParamSet(param)});
        net.setParamText(a.name(), a.value());
        said += (said.empty() ? "" : ", ") + a.name() + " = " + a.value();
      } catch (const std::exception& e) {
        for (auto it = undo.rbegin(); it != undo.rend(); ++it) {
          if (it->set) it->block->setParam(it->param, it->value);
          else it->block->resetParam(it->param);
        }
        throw ParamError(e.what());
      }
    }
    return said;
  }

  static Status checkCount(const Assignments& a) {
    if (static_cast<std::size_t>(a.size()) <= kMaxAssignments) return Status::OK;
    return {StatusCode::INVALID_ARGUMENT,
            std::to_string(a.size()) + " parameters in one call (at most " + std::to_string(kMaxAssignments) + ")"};
  }

  void saySet(ServerContext* ctx, const std::string& said) {
    if (!said.empty()) session.log().add(LogLevel::Info, -1, "", "set " + said + " (from " + ctx->peer() + ")");
  }

  Status SetParameters(ServerContext* ctx, const pb::SetParametersRequest* req, pb::SetParametersReply*) override {
    if (Status s = authorize(ctx, "SetParameters"); !s.ok()) return s;
    if (Status s = checkCount(req->assignments()); !s.ok()) return s;
    std::string error, said;
    session.edit([&](Net& net) -> std::string {
      try {
        said = assign(net, req->assignments());
      } catch (const std::exception& e) {
        error = e.what();
      }
      return said;
    });
    if (!error.empty()) return {StatusCode::INVALID_ARGUMENT, error};
    if (!req->quiet()) saySet(ctx, said);
    return Status::OK;
  }

  Status ReplaceNet(ServerContext* ctx, const pb::ReplaceNetRequest* req, pb::ReplaceNetReply* reply) override {
    if (Status s = authorize(ctx, "ReplaceNet"); !s.ok()) return s;
    std::string baseDir, fileName;
    session.withNet([&](const Net& net, const Executor&) {
      fileName = req->file_name().empty() ? net.fileName() : req->file_name().substr(0, kMaxPath);
      baseDir = fileName.empty() ? std::string(".") : std::filesystem::path(fileName).parent_path().string();
    });
    const std::string source = req->source_name().empty() ? "remote.inet" : req->source_name().substr(0, kMaxName);
    std::unique_ptr<Net> net;
    try {
      net = loadNetFromString(req->text(), source, baseDir.empty() ? "." : baseDir);
    } catch (const std::exception& e) {
      return {StatusCode::INVALID_ARGUMENT, e.what()};
    }
    for (const Problem& p : net->validate()) reply->add_problems(problemText(*net, p));
    net->setFileName(fileName);
    std::vector<int> dirty(req->dirty().begin(), req->dirty().end());
    if (dirty.size() > kMaxPorts * 64) dirty.resize(kMaxPorts * 64);
    session.replace(std::move(net));
    if (!dirty.empty())
      session.edit([&](Net& n) {
        for (int id : dirty)
          if (Block* b = n.block(id)) b->markDirty();
        return std::string();
      });
    if (!req->quiet()) session.log().add(LogLevel::Info, -1, "", "the net was replaced by " + source + " (from " + ctx->peer() + ")");
    return Status::OK;
  }

  Status Run(ServerContext* ctx, const pb::RunRequest* req, pb::RunReply*) override {
    if (Status s = authorize(ctx, "Run"); !s.ok()) return s;
    Passes passes;
    switch (req->mode()) {
      case pb::RunRequest::COUNT:
        if (req->count() == 0) return {StatusCode::INVALID_ARGUMENT, "a run of 0 passes"};
        passes = Passes::count(req->count());
        break;
      case pb::RunRequest::UNTIL_END_OF_STREAM: passes = Passes::untilEndOfStream(); break;
      case pb::RunRequest::CONTINUOUSLY: passes = Passes::untilCancelled(); break;
      default: passes = Passes::once(); break;
    }
    if (req->min_period_ms() > 3'600'000) return {StatusCode::INVALID_ARGUMENT, "a period over an hour between passes"};
    passes.minPeriod = std::chrono::milliseconds(req->min_period_ms());
    if (Status s = checkCount(req->assignments()); !s.ok()) return s;
    std::string said;
    bool refusedValue = false;
    std::function<std::string(Net&)> edit;
    if (req->assignments_size() > 0)
      edit = [&](Net& net) {
        try {
          return said = assign(net, req->assignments());
        } catch (const std::exception&) {
          refusedValue = true;
          throw;
        }
      };
    if (std::string why = session.start(passes, edit); !why.empty())
      return {refusedValue ? StatusCode::INVALID_ARGUMENT : StatusCode::FAILED_PRECONDITION, why};
    if (!req->quiet()) saySet(ctx, said);
    return Status::OK;
  }

  Status Stop(ServerContext* ctx, const pb::StopRequest*, pb::StopReply* reply) override {
    if (Status s = authorize(ctx, "Stop"); !s.ok()) return s;
    session.stop();
    session.withNet([&](const Net&, const Executor& ex) { reply->set_passes(ex.passes()); });
    return Status::OK;
  }

  /// The values `name` stands for ("block.port", "sub/inner.port", "*" for blocks or ports),
  /// appended to `out`; "" or why it names none.
  static std::string resolve(const Net& net, const Executor& ex, const std::string& name,
                             std::vector<std::pair<std::string, Value>>& out) {
    if (name.size() > kMaxName) return "a port name of " + std::to_string(name.size()) + " characters";
    const auto dot = name.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == name.size())
      return "'" + name + "' must be BLOCK.PORT (a block's name, a dot, an output)";
    const std::string path = name.substr(0, dot), port = name.substr(dot + 1);
    const Net* at = &net;
    std::string prefix, where = "the net";
    std::size_t from = 0;
    for (auto slash = path.find('/'); slash != std::string::npos; slash = path.find('/', from)) {
      const std::string sub = path.substr(from, slash - from);
      const Block* b = at->blockByName(sub);
      if (!b) return "no block named '" + sub + "' in " + where;
      at = subNetInner(*b);
      if (!at) return "block '" + sub + "' runs no net (it is a " + b->type() + ", or its net did not load)";
      prefix += sub + "/";
      where = "the net of '" + prefix.substr(0, prefix.size() - 1) + "'";
      from = slash + 1;
    }
    const std::string blockName = path.substr(from);
    if (blockName != "*" && port != "*" && at == &net) {
      if (std::string why = checkPort(net, name); !why.empty()) return why;
      out.emplace_back(name, portValue(net, ex, name));
      return {};
    }
    std::vector<const Block*> blocks;
    if (blockName == "*") {
      for (int id : at->blockIds()) blocks.push_back(at->block(id));
    } else if (const Block* b = at->blockByName(blockName)) {
      blocks.push_back(b);
    } else {
      return "no block named '" + blockName + "' in " + where;
    }
    for (const Block* b : blocks) {
      if (port != "*" && b->outputIndex(port) < 0) {
        if (blockName == "*") continue;
        std::string outs;
        for (const PortSpec& o : b->outputs()) outs += (outs.empty() ? "" : ", ") + o.name;
        return "block '" + prefix + b->name() + "' has no output '" + port + "'" +
               (outs.empty() ? std::string() : " (its outputs: " + outs + ")");
      }
      for (const PortSpec& o : b->outputs())
        if (port == "*" || o.name == port) out.emplace_back(prefix + b->name() + "." + o.name, b->output(o.name));
      if (out.size() > kMaxValues) return "more than " + std::to_string(kMaxValues) + " values in one call";
    }
    return {};
  }

  Status GetValues(ServerContext* ctx, const pb::GetValuesRequest* req, pb::GetValuesReply* reply) override {
    if (Status s = authorize(ctx, "GetValues"); !s.ok()) return s;
    if (static_cast<std::size_t>(req->ports_size()) > kMaxPorts)
      return {StatusCode::INVALID_ARGUMENT, std::to_string(req->ports_size()) + " ports in one call (at most " +
                                                std::to_string(kMaxPorts) + ")"};
    EncodeOptions enc;
    enc.encoding = pb::ImageEncoding_IsValid(req->encoding()) ? req->encoding() : pb::PNG;
    enc.jpegQuality = req->jpeg_quality() == 0 ? 90 : std::clamp(req->jpeg_quality(), 1, 100);
    enc.allViews = req->all_views();
    if (req->shared_memory()) enc.arena = arena.get();
    std::vector<std::pair<std::string, Value>> values;
    std::string error;
    std::uint64_t pass = 0;
    session.withNet([&](const Net& net, const Executor& ex) {
      pass = ex.passes() > 0 ? ex.passes() - 1 : 0;
      for (const std::string& name : req->ports())
        if (error.empty()) error = resolve(net, ex, name, values);
    });
    if (!error.empty()) return {StatusCode::INVALID_ARGUMENT, error};
    for (auto& [port, value] : values) {  // (encoded outside the lock: the values share their payloads)
      pb::PortValue* v = reply->add_values();
      v->set_port(port);
      v->set_pass_number(pass);
      encodeValue(value, enc, *v);
    }
    return Status::OK;
  }

  Status SetInput(ServerContext* ctx, const pb::SetInputRequest* req, pb::SetInputReply*) override {
    if (Status s = authorize(ctx, "SetInput"); !s.ok()) return s;
    if (req->input().size() > kMaxName) return {StatusCode::INVALID_ARGUMENT, "an input name of " + std::to_string(req->input().size()) + " characters"};
    const RemoteValue got = decodeValue(req->value());
    if (!got.empty && got.views.empty())
      return {StatusCode::INVALID_ARGUMENT, "the value for input '" + req->input() + "' has no view this engine can read"};
    try {
      session.setInput(req->input(), got.toValue());
    } catch (const std::exception& e) {
      return {StatusCode::INVALID_ARGUMENT, e.what()};
    }
    return Status::OK;
  }

  Status Watch(ServerContext* ctx, const pb::WatchRequest* req, grpc::ServerWriter<pb::Update>* writer) override {
    if (Status s = authorize(ctx, "Watch"); !s.ok()) return s;
    if (static_cast<std::size_t>(req->ports_size()) > kMaxPorts)
      return {StatusCode::INVALID_ARGUMENT, std::to_string(req->ports_size()) + " ports in one watch (at most " +
                                                std::to_string(kMaxPorts) + ")"};
    if (!(req->max_rate() >= 0) || req->max_rate() > 1e6) return {StatusCode::INVALID_ARGUMENT, "a rate out of [0, 1e6]"};
    auto w = std::make_shared<Watcher>();
    w->events = req->events();
    w->passes = req->passes();
    w->changes = req->net_changes();
    w->mirror = req->mirror();
    w->batched = req->batched();
    w->progress = req->progress();
    w->ports.assign(req->ports().begin(), req->ports().end());
    w->encode.encoding = pb::ImageEncoding_IsValid(req->encoding()) ? req->encoding() : pb::PNG;
    w->encode.jpegQuality = req->jpeg_quality() == 0 ? 90 : req->jpeg_quality();
    w->encode.allViews = req->all_views();
    if (req->shared_memory()) w->encode.arena = arena.get();
    if (req->max_rate() > 0) w->period = std::chrono::nanoseconds(static_cast<std::int64_t>(1e9 / req->max_rate()));
    w->slots.resize(w->ports.size());
    std::string badPort;
    // Registered with the session locked, so that no pass falls between the current values
    // and the first news.
    bool full = false;
    std::uint64_t startPasses = 0;
    session.withNet([&](const Net& net, const Executor& ex) {
      startPasses = ex.passes();
      for (const std::string& p : w->ports)
        if (badPort.empty()) badPort = checkPort(net, p);
      if (!badPort.empty()) return;
      if (w->mirror) {
        for (std::size_t i = 0; i < w->ports.size(); ++i) w->portIndex.emplace(w->ports[i], i);
        for (int id : net.blockIds()) forEachPort(net, *net.block(id), [&](std::string port) { w->slotOf(port); });
        diffParams(net, nullptr);
      }
      // (A mirror's client has its own copy of the values: it hears of the passes from now on.)
      for (std::size_t i = 0; i < w->ports.size() && !w->mirror; ++i) {
        w->slots[i].value = portValue(net, ex, w->ports[i]);
        w->slots[i].fresh = true;
        w->slots[i].current = true;
        w->slots[i].pass = ex.passes() > 0 ? ex.passes() - 1 : 0;
      }
      std::lock_guard lock(watchersMutex);
      if (static_cast<int>(watchers.size()) >= options.maxWatchers) {
        full = true;
        return;
      }
      watchers.push_back(w);
      if (w->progress) ++progressWatchers;
    });
    if (!badPort.empty()) return {StatusCode::INVALID_ARGUMENT, badPort};
    if (full)
      return {StatusCode::RESOURCE_EXHAUSTED, "the engine serves " + std::to_string(options.maxWatchers) + " watch streams already"};
    pb::Update hello;
    hello.mutable_started()->set_passes(startPasses);
    hello.mutable_started()->set_running(session.isRunning());
    Status result = writer->Write(hello) ? stream(ctx, *w, *writer) : Status::OK;
    std::lock_guard lock(watchersMutex);
    std::erase(watchers, w);
    if (w->progress) --progressWatchers;
    return result;
  }

  Status stream(ServerContext* ctx, Watcher& w, grpc::ServerWriter<pb::Update>& writer) {
    auto lastValues = std::chrono::steady_clock::time_point{};
    for (;;) {
      std::vector<pb::Update> out;
      std::optional<pb::Update> passUpdate;  // after the values, so that a pass's report finds them there
      std::vector<std::pair<std::string, Watcher::Slot>> values;  // (a mirror's ports grow under w.m)
      {
        std::unique_lock lock(w.m);
        auto due = [&] {
          const auto now = std::chrono::steady_clock::now();
          return w.period.count() == 0 || now - lastValues >= w.period;
        };
        auto anyFresh = [&] {
          for (const auto& s : w.slots)
            if (s.fresh) return true;
          return false;
        };
        // Values and pass reports come at most `period` apart; events and net changes at once.
        auto news = [&] { return anyFresh() || w.pass != nullptr; };
        // A pass's progress once it has run a while; its values then as they come.
        auto progressReady = [&] {
          return w.progressDue(std::chrono::steady_clock::now()) && (!w.progressBlocks.empty() || anyFresh());
        };
        auto ready = [&] {
          return stopping.load() || !w.eventQueue.empty() || w.eventsDropped || !w.changeQueue.empty() ||
                 (news() && due() && (!w.inPass || w.pass)) || progressReady();
        };
        auto wait = kPoll;
        const auto now = std::chrono::steady_clock::now();
        auto until = [&](std::chrono::steady_clock::time_point t) {
          wait = std::min<std::chrono::milliseconds>(
              wait, std::chrono::duration_cast<std::chrono::milliseconds>(t - now) + std::chrono::milliseconds(1));
        };
        if (news() && !due()) until(lastValues + w.period);
        if (w.inPass && !w.progressDue(now)) until(w.passStart + kProgressAfter);
        w.cv.wait_for(lock, wait, ready);
        if (stopping.load() || ctx->IsCancelled()) return Status::OK;
        if (w.eventsDropped) {
          out.emplace_back().mutable_dropped()->set_events(w.eventsDropped);
          w.eventsDropped = 0;
        }
        while (!w.eventQueue.empty()) {
          *out.emplace_back().mutable_event() = std::move(w.eventQueue.front());
          w.eventQueue.pop_front();
        }
        while (!w.changeQueue.empty()) {
          *out.emplace_back().mutable_net_changed() = std::move(w.changeQueue.front());
          w.changeQueue.pop_front();
        }
        if (!w.progressBlocks.empty() && w.progressDue(std::chrono::steady_clock::now())) {
          pb::Progress* p = out.emplace_back().mutable_progress();
          p->set_pass_number(w.passNumber);
          for (const auto& [id, st] : w.progressBlocks) {
            pb::Progress::Block* b = p->add_blocks();
            b->set_id(id);
            b->set_status(toProto(st.first));
            b->set_duration_ns(st.second.count());
          }
          w.progressBlocks.clear();
        }
        const bool sendNews = news() && due();
        if (sendNews && w.pass) {
          pb::PassReport* p = passUpdate.emplace().mutable_pass_report();
          *p = *w.pass;
          p->set_skipped(w.passesSkipped);
          p->clear_params_changed();
          for (const auto& [key, value] : w.paramsChanged) {
            pb::ParamChange* c = p->add_params_changed();
            c->set_block(key.first);
            c->set_param(key.second);
            c->set_value(value);
          }
          w.paramsChanged.clear();
          w.pass.reset();
          w.passesSkipped = 0;
        }
        if (sendNews) {
          for (std::size_t i = 0; i < w.slots.size(); ++i)
            if (w.slots[i].fresh) {
              values.emplace_back(w.ports[i], w.slots[i]);
              w.slots[i].fresh = false;
              w.slots[i].skipped = 0;
              w.slots[i].value = {};
            }
          lastValues = std::chrono::steady_clock::now();
        }
      }
      for (auto& [port, slot] : values) {
        pb::PortValue* v = out.emplace_back().mutable_value();
        v->set_port(port);
        v->set_pass_number(slot.pass);
        v->set_skipped(slot.skipped);
        v->set_current(slot.current);
        encodeValue(slot.value, w.encode, *v);
      }
      if (passUpdate) out.push_back(std::move(*passUpdate));
      if (w.batched && out.size() > 1) {
        // As few messages as can be (each write costs a round through gRPC's threads), each
        // of at most kBatchBytes unless one update alone is larger.
        pb::Update batch;
        std::size_t bytes = 0;
        for (std::size_t i = 0; i < out.size(); ++i) {
          const std::size_t size = out[i].ByteSizeLong();
          if (bytes > 0 && bytes + size > kBatchBytes) {
            if (!writer.Write(batch)) return Status::OK;
            batch.Clear();
            bytes = 0;
          }
          *batch.mutable_batch()->add_updates() = std::move(out[i]);
          bytes += size;
        }
        if (!writer.Write(batch)) return Status::OK;
        continue;
      }
      // Sent together: every update but the last may wait in gRPC's buffer for the next one.
      for (std::size_t i = 0; i < out.size(); ++i) {
        grpc::WriteOptions o;
        if (i + 1 < out.size()) o.set_buffer_hint();
        if (!writer.Write(out[i], o)) return Status::OK;  // the client went away
      }
    }
  }
};

bool isLocalAddress(std::string_view a) {
  if (a.starts_with("unix:") || a.starts_with("unix-abstract:")) return true;
  if (a.starts_with("ipv4:") || a.starts_with("ipv6:")) a.remove_prefix(5);
  if (a.starts_with("[::1]:") || a.starts_with("localhost:")) return true;
  if (!a.starts_with("127.")) return false;
  const auto colon = a.find(':');
  const std::string_view host = a.substr(0, colon);
  return host.find_first_not_of("0123456789.") == std::string_view::npos;
}

Server::Server(Session& session, ServerOptions options) : impl_(std::make_unique<Impl>(session, std::move(options))) {
  // A hostile request (text that is not UTF-8, say) makes protobuf log to stderr; the engine's
  // answer to the request says it instead.
  static std::once_flag quiet;
  std::call_once(quiet, [] { google::protobuf::SetLogHandler([](google::protobuf::LogLevel, const char*, int, const std::string&) {}); });
  Impl& m = *impl_;
  const std::string& addr = m.options.address;
  if (addr.empty()) throw Error("the engine service needs an address to listen on");
  if (m.options.sharedMemoryFd >= 0) m.arena = std::make_unique<SharedArena>(m.options.sharedMemoryFd, true);
  if (!isLocalAddress(addr) && m.options.token.empty())
    throw Error("listening on " + addr + ", which is not loopback or a Unix socket, needs a token");
  if (m.options.tlsCertFile.empty() != m.options.tlsKeyFile.empty())
    throw Error("TLS needs both a certificate and its key");
  std::shared_ptr<grpc::ServerCredentials> creds = grpc::InsecureServerCredentials();
  if (!m.options.tlsCertFile.empty()) {
    grpc::SslServerCredentialsOptions ssl;
    ssl.pem_key_cert_pairs.push_back({readFile(m.options.tlsKeyFile, "TLS key"), readFile(m.options.tlsCertFile, "TLS certificate")});
    creds = grpc::SslServerCredentials(ssl);
  }
  session.share();
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort(addr, creds, &port);
  builder.RegisterService(&m);
  const int limit = static_cast<int>(std::min<std::size_t>(m.options.maxMessageBytes, INT32_MAX));
  builder.SetMaxReceiveMessageSize(limit);
  builder.SetMaxSendMessageSize(limit);
  builder.AddChannelArgument(GRPC_ARG_MAX_METADATA_SIZE, 16 * 1024);
  builder.AddChannelArgument(GRPC_ARG_ALLOW_REUSEPORT, 0);  // a port in use is an error, not shared
  grpc::ResourceQuota quota("imagenets-engine");
  quota.SetMaxThreads(m.options.maxWatchers + 16);  // every stream holds a thread; calls get the rest
  builder.SetResourceQuota(quota);
  m.server = builder.BuildAndStart();
  if (!m.server || (port == 0 && !addr.starts_with("unix"))) {
    if (m.server) m.server->Shutdown();
    throw Error("cannot listen on " + addr + " (taken, or not an address of this machine)");
  }
  m.address = addr;
  if (!addr.starts_with("unix")) {
    const auto colon = addr.rfind(':');
    m.address = addr.substr(0, colon + 1) + std::to_string(port);
  }
  m.logSubscription = session.log().subscribe([&m](const Event& e) { m.eventAdded(e); });
  session.addListener(&m);
}

Server::~Server() { shutdown(); }

const std::string& Server::address() const { return impl_->address; }

std::uint64_t Server::refusedRequests() const { return impl_->refused.load(); }

std::size_t Server::watchStreams() const {
  std::lock_guard lock(impl_->watchersMutex);
  return impl_->watchers.size();
}

void Server::shutdown() {
  Impl& m = *impl_;
  if (!m.server) return;
  m.stopping = true;
  {
    std::lock_guard lock(m.watchersMutex);
    for (const auto& w : m.watchers) w->cv.notify_all();
  }
  m.server->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(2));
  m.server->Wait();
  m.server.reset();
  m.session.removeListener(&m);
  m.session.log().unsubscribe(m.logSubscription);
}

}  // namespace inet::remote

extern "C" void* inet_remote_server_create(inet::Session* session, const inet::remote::ServerOptions* options,
                                           std::string* message) {
  try {
    auto* s = new inet::remote::Server(*session, *options);
    *message = s->address();
    return s;
  } catch (const std::exception& e) {
    *message = e.what();
    return nullptr;
  }
}

extern "C" void inet_remote_server_destroy(void* server) { delete static_cast<inet::remote::Server*>(server); }
