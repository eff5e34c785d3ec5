// inet-run: runs an ImageNets net with no GUI.

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <dlfcn.h>
#include <unistd.h>
#include <thread>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>

#include "logicnet/Types.h"
#include "logicnet/VisionTypes.h"  // --print and --save know images, matrices, points, cameras and poses
#include "logicnet/CrashReport.h"
#include "logicnet/Executor.h"
#include "logicnet/OpenCvThreads.h"
#include "logicnet/Memory.h"
#include "logicnet/NetFile.h"
#include "logicnet/PluginManager.h"
#include "logicnet/ChildEngine.h"   // IsolatedRunOptions only: the library is loaded for --isolate
#include "logicnet/RemoteServer.h"  // ServerOptions only: the library is loaded when --serve asks for it
#include "logicnet/Session.h"

namespace {

std::atomic<bool> g_cancel{false};
extern "C" void onSigint(int) { g_cancel.store(true); }

const char* kUsage =
    "Usage: inet-run NET [options]\n"
    "       inet-run --serve ADDRESS [options]   (an empty net that clients replace)\n"
    "Runs an ImageNets net (.inet) with no GUI and prints what it computed.\n"
    "\n"
    "Options:\n"
    "  --set NAME.PARAM=VALUE   set a parameter of the block named NAME (repeatable)\n"
    "  --save NAME.PORT=FILE    write an output after the run (repeatable); the format follows\n"
    "                           the extension: images losslessly (.png .tiff .bmp .pgm .exr),\n"
    "                           numbers and text as text, matrices and camera models as OpenCV\n"
    "                           YAML (.yml .xml .json) or .csv, point clouds as .pcd or .ply.\n"
    "                           With --frames, a '%d' (or %05d ...) in FILE takes the frame number.\n"
    "                           NAME.history is the history of the feedback loop on NAME (a\n"
    "                           matrix: the parameters, then the criterion, a row per try);\n"
    "                           NAME.loop its outcome, chosen values, criterion and history\n"
    "                           (.json as JSON, any other extension as OpenCV YAML).\n"
    "  --print NAME.PORT        print an output after the run (repeatable)\n"
    "  --record FILE            record the outputs of every stream source (cameras, videos,\n"
    "                           devices) into a ROS 1 bag, topic /BLOCK/PORT (IO/Record)\n"
    "  --replay FILE            replace the stream sources recorded in FILE by its recording\n"
    "                           (IO/Replay): the run sees what the recorded run saw\n"
    "  --serve ADDRESS          serve the net (docs/remote.md): run it as the other options say,\n"
    "                           then go on serving until SIGINT; clients (the Designer's File >\n"
    "                           Attach to engine) watch it, set parameters, replace, run, stop.\n"
    "                           ADDRESS: 127.0.0.1:PORT (port 0: any free one, printed),\n"
    "                           unix:/path/engine.sock, or another address with a token\n"
    "  --token-file FILE        the token every client must give (its first line); also read\n"
    "                           from the environment variable INET_ENGINE_TOKEN\n"
    "  --tls-cert FILE --tls-key FILE   serve TLS with this PEM certificate and key\n"
    "  --idle                   with --serve: run nothing until a client asks\n"
    "  --isolate                run the net in an engine process of its own: a pass in which a\n"
    "                           block crashes it (or hangs past --block-time-limit) is reported,\n"
    "                           the engine started again and the next pass runs there; three\n"
    "                           crashes in a row end the run (exit code 5)\n"
    "  --memory-limit MIB       limit the process's memory (address space) to MIB MiB: a block\n"
    "                           that exhausts it ends the process, named on stderr; exit code 6\n"
    "  --block-time-limit S     end the process when a block runs longer than S seconds (a\n"
    "                           block that hangs cannot be stopped otherwise); exit code 4\n"
    "  --shared-memory-fd N     with --serve: raw images to the clients that ask go through the\n"
    "                           shared memory file N (inherited from the program that started\n"
    "                           this one, which maps it too)\n"
    "  --end-with-stdin         stop as SIGINT does when standard input closes (a program that\n"
    "                           runs this one as its engine holds it open while it lives)\n"
    "  --threads N              worker threads (default: one per core)\n"
    "  --frames N               run N passes (default: until a stream source ends, else 1)\n"
    "  --profile                print per-block execution times\n"
    "  --quiet                  print only errors\n"
    "  --help                   this text\n"
    "\n"
    "Plug-ins are loaded from lib/imagenets/plugins beside the program and from the folders\n"
    "listed in INET_PLUGIN_PATH.\n"
    "\n"
    "Exit codes:\n"
    "  0  the net ran and every block succeeded\n"
    "  1  a block failed (its message is printed; independent branches still ran)\n"
    "  2  usage error, or the net could not be loaded or is not valid\n"
    "  3  cancelled (SIGINT)\n"
    "  4  a block ran past --block-time-limit (named on stderr)\n"
    "  5  --isolate: the engine crashed in three passes in a row\n"
    "  6  a block exhausted --memory-limit (named on stderr)\n"
    "  128+N  a block crashed with signal N (named on stderr: \"crashed in block ...\")\n";

struct Args {
  std::string net;
  std::vector<std::pair<std::string, std::string>> sets, saves;
  std::vector<std::string> prints;
  std::string record, replay;
  std::string serve, tokenFile, tlsCert, tlsKey;
  bool idle = false, endWithStdin = false, isolate = false;
  int threads = 0;
  long frames = -1;
  long memoryLimitMiB = 0;
  int sharedMemoryFd = -1;
  double blockTimeLimit = 0;
  bool profile = false, quiet = false;
};

int usage(const std::string& msg) {
  std::cerr << "inet-run: " << msg << "\n(inet-run --help for usage)\n";
  return 2;
}

bool splitEq(const std::string& s, std::pair<std::string, std::string>& out) {
  auto eq = s.find('=');
  if (eq == std::string::npos || eq == 0) return false;
  out = {s.substr(0, eq), s.substr(eq + 1)};
  return true;
}

std::string frameName(const std::string& pattern, std::uint64_t frame) {
  auto pc = pattern.find('%');
  if (pc == std::string::npos) return pattern;
  auto d = pattern.find('d', pc);
  if (d == std::string::npos) return pattern;
  std::string spec = pattern.substr(pc, d - pc + 1);
  for (char c : spec.substr(1, spec.size() - 2))
    if (!std::isdigit(static_cast<unsigned char>(c))) return pattern;
  char buf[64];
  std::snprintf(buf, sizeof buf, spec.c_str(), static_cast<int>(frame));
  return pattern.substr(0, pc) + buf + pattern.substr(d + 1);
}

std::string ms(std::chrono::nanoseconds ns) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << static_cast<double>(ns.count()) / 1e6 << " ms";
  return s.str();
}



/// A block name not yet used in `net`, from `base`.
std::string freeName(const inet::Net& net, const std::string& base) {
  std::string n = base;
  for (int i = 2; net.blockByName(n); ++i) n = base + std::to_string(i);
  return n;
}

/// The stream sources whose outputs --record and --replay cover (not the Designer's own blocks).
std::vector<int> recordable(const inet::Net& net) {
  std::vector<int> out;
  for (int id : net.blockIds()) {
    const inet::BlockInfo& info = net.block(id)->info();
    if (info.has(inet::Stream) && !info.has(inet::DesignerOnly) && !net.block(id)->outputs().empty()) out.push_back(id);
  }
  return out;
}

/// --record FILE: an IO/Record block fed by every output of every stream source.
std::string recordStreamSources(inet::Net& net, const std::string& file) {
  if (!net.registry().find("IO/Record")) return "recording needs the bag plug-in (IO/Record), which is not installed";
  std::vector<std::pair<int, std::string>> outs;
  for (int id : recordable(net))
    for (const auto& o : net.block(id)->outputs()) outs.emplace_back(id, o.name);
  if (outs.empty()) return "the net has no stream source (camera, video, device) to record";
  const int rec = net.addBlock("IO/Record", freeName(net, "recording"));
  std::string inputs, topics;
  for (std::size_t k = 0; k < outs.size(); ++k) {
    inputs += (k ? ", in" : "in") + std::to_string(k);
    topics += (k ? ", /" : "/") + net.block(outs[k].first)->name() + "/" + outs[k].second;
  }
  try {
    inet::Block* r = net.block(rec);
    r->setParam("file", std::filesystem::absolute(file).string());
    r->setParam("existing", std::string("replace"));
    r->setParam("inputs", inputs);
    r->setParam("topics", topics);
  } catch (const std::exception& e) {
    return e.what();
  }
  for (std::size_t k = 0; k < outs.size(); ++k)
    if (auto why = net.connect({outs[k].first, outs[k].second, rec, "in" + std::to_string(k)}); !why.empty()) return why;
  return {};
}

/// --replay FILE: every stream source with topics /BLOCK/PORT in FILE becomes an IO/Replay of
/// them, under its own name and with its links.
std::string replaceRecordedSources(inet::Net& net, const std::string& file) {
  if (!net.registry().find("IO/Replay")) return "replaying needs the bag plug-in (IO/Replay), which is not installed";
  const std::string path = std::filesystem::absolute(file).string();
  int replaced = 0;
  for (int id : recordable(net)) {
    inet::Block* src = net.block(id);
    const std::string name = src->name();
    std::string topics;
    for (const auto& o : src->outputs()) topics += (topics.empty() ? "" : ", ") + o.name + "=/" + name + "/" + o.name;
    const int rid = net.addBlock("IO/Replay", freeName(net, name + "-replay"));
    inet::Block* r = net.block(rid);
    try {
      r->setParam("missing", std::string("skip"));
      r->setParam("topics", topics);
      r->setParam("file", path);
    } catch (const std::exception& e) {
      return e.what();
    }
    std::vector<std::string> problems;
    r->validate(problems);
    if (!problems.empty()) return problems.front();
    if (r->outputs().empty()) {  // not recorded: it stays as it is
      net.removeBlock(rid);
      continue;
    }
    std::vector<inet::Link> links;
    for (const auto& l : net.links())
      if (l.fromBlock == id) {
        if (r->outputIndex(l.fromPort) < 0)
          return "output '" + name + "." + l.fromPort + "' is linked but was not recorded (no topic /" + name + "/" + l.fromPort + ")";
        links.push_back(l);
      }
    auto [x, y] = net.position(id);
    net.removeBlock(id);
    net.renameBlock(rid, name);
    net.setPosition(rid, x, y);
    for (inet::Link l : links) {
      l.fromBlock = rid;
      if (auto why = net.connect(l); !why.empty()) return why;
    }
    ++replaced;
  }
  if (replaced == 0) {
    const int probe = net.addBlock("IO/Replay", freeName(net, "replay-probe"));
    std::string topics;
    try {
      net.block(probe)->setParam("file", path);
      for (const auto& o : net.block(probe)->outputs()) topics += (topics.empty() ? "" : "; ") + o.doc;
    } catch (const std::exception&) {
    }
    net.removeBlock(probe);
    return "the bag holds no topic /BLOCK/PORT of this net's stream sources (it has: " +
           (topics.empty() ? std::string("none") : topics) + ")";
  }
  return {};
}

/// libLogicNetRemote, beside the engine library (or where the loader finds it).
void* openRemoteLibrary(std::string& error) {
  std::vector<std::string> tries;
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&inet::PluginManager::defaultDirectories), &info) && info.dli_fname)
    tries.push_back((std::filesystem::path(info.dli_fname).parent_path() / "libLogicNetRemote.so.0").string());
  tries.emplace_back("libLogicNetRemote.so.0");
  for (const std::string& t : tries)
    if (void* lib = dlopen(t.c_str(), RTLD_NOW | RTLD_LOCAL)) return lib;
  const char* why = dlerror();
  error = "cannot load the engine service library (" + tries.front() + "): " + (why ? why : "not found");
  return nullptr;
}

/// --serve: the net runs in a shared session that the service offers to its clients.
int serveNet(const Args& a, std::unique_ptr<inet::Net> net, const inet::RunOptions& opt) {
  inet::remote::ServerOptions so;
  so.address = a.serve;
  so.tlsCertFile = a.tlsCert;
  so.tlsKeyFile = a.tlsKey;
  so.sharedMemoryFd = a.sharedMemoryFd;
  if (const char* env = std::getenv("INET_ENGINE_TOKEN")) so.token = env;
  if (!a.tokenFile.empty()) {
    std::ifstream f(a.tokenFile);
    if (!f || !std::getline(f, so.token) || so.token.empty()) {
      std::cerr << "inet-run: --token-file " << a.tokenFile << ": cannot read a token from its first line\n";
      return 2;
    }
  }
  std::string error;
  void* lib = openRemoteLibrary(error);
  auto create = lib ? reinterpret_cast<decltype(&inet_remote_server_create)>(dlsym(lib, "inet_remote_server_create")) : nullptr;
  auto destroy = lib ? reinterpret_cast<decltype(&inet_remote_server_destroy)>(dlsym(lib, "inet_remote_server_destroy")) : nullptr;
  if (!create || !destroy) {
    std::cerr << "inet-run: --serve: " << (error.empty() ? "the engine service library has no server" : error) << "\n";
    return 2;
  }
  const bool untilEnd = a.frames <= 0;
  inet::Session session(std::move(net), opt);
  std::string message;
  void* server = create(&session, &so, &message);
  if (!server) {
    std::cerr << "inet-run: --serve " << a.serve << ": " << message << "\n";
    return 2;
  }
  std::cout << "serving " << (a.net.empty() ? "an empty net" : a.net) << " at " << message << (so.token.empty() ? "" : " (token required)") << std::endl;
  if (!a.idle)
    session.start(untilEnd ? inet::Passes::untilEndOfStream() : inet::Passes::count(static_cast<std::uint64_t>(a.frames)));
  while (!g_cancel.load()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  destroy(server);  // the streams end first, then the run
  session.stop();
  if (!a.quiet) std::cout << "stopped serving " << (a.net.empty() ? "the net" : a.net) << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // First of all: a SIGINT while the plug-ins load must cancel the run too, not be lost.
  std::signal(SIGINT, onSigint);
  std::signal(SIGTERM, onSigint);
  inet::keepFreedMemory();  // passes reuse their buffers instead of faulting in fresh pages
  inet::shareOpenCvThreads();  // OpenCV's loops run on the threads of the block that calls them
  Args a;
  std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& s = args[i];
    auto value = [&](const char* opt) -> const std::string* {
      if (i + 1 >= args.size()) return nullptr;
      (void)opt;
      return &args[++i];
    };
    if (s == "--help" || s == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (s == "--set" || s == "--save") {
      const std::string* v = value(s.c_str());
      std::pair<std::string, std::string> kv;
      if (!v || !splitEq(*v, kv)) return usage(s + " needs NAME." + (s == "--set" ? "PARAM=VALUE" : "PORT=FILE"));
      (s == "--set" ? a.sets : a.saves).push_back(kv);
    } else if (s == "--print") {
      const std::string* v = value("--print");
      if (!v) return usage("--print needs NAME.PORT");
      a.prints.push_back(*v);
    } else if (s == "--record" || s == "--replay") {
      const std::string* v = value(s.c_str());
      if (!v || v->empty()) return usage(s + " needs a bag FILE");
      (s == "--record" ? a.record : a.replay) = *v;
    } else if (s == "--serve" || s == "--token-file" || s == "--tls-cert" || s == "--tls-key") {
      const std::string* v = value(s.c_str());
      if (!v || v->empty()) return usage(s + (s == "--serve" ? " needs an ADDRESS" : " needs a FILE"));
      (s == "--serve" ? a.serve : s == "--token-file" ? a.tokenFile : s == "--tls-cert" ? a.tlsCert : a.tlsKey) = *v;
    } else if (s == "--idle") {
      a.idle = true;
    } else if (s == "--end-with-stdin") {
      a.endWithStdin = true;
    } else if (s == "--isolate") {
      a.isolate = true;
    } else if (s == "--threads" || s == "--frames") {
      const std::string* v = value(s.c_str());
      char* end = nullptr;
      long n = v ? std::strtol(v->c_str(), &end, 10) : -1;
      if (!v || *end || n < (s == "--threads" ? 1 : 1) || n > 100000000) return usage(s + " needs a positive integer");
      if (s == "--threads") a.threads = static_cast<int>(std::min(n, 1024L));
      else a.frames = n;
    } else if (s == "--memory-limit") {
      const std::string* v = value(s.c_str());
      char* end = nullptr;
      const long n = v ? std::strtol(v->c_str(), &end, 10) : -1;
      if (!v || *end || n < 16 || n > (1L << 30)) return usage("--memory-limit needs a number of MiB, at least 16");
      a.memoryLimitMiB = n;
    } else if (s == "--shared-memory-fd") {
      const std::string* v = value(s.c_str());
      char* end = nullptr;
      const long n = v ? std::strtol(v->c_str(), &end, 10) : -1;
      if (!v || *end || n < 3 || n > 1 << 20) return usage("--shared-memory-fd needs a file descriptor, 3 or more");
      a.sharedMemoryFd = static_cast<int>(n);
    } else if (s == "--block-time-limit") {
      const std::string* v = value(s.c_str());
      char* end = nullptr;
      const double t = v ? std::strtod(v->c_str(), &end) : -1;
      if (!v || *end || !(t >= 0.01 && t <= 1e6)) return usage("--block-time-limit needs a number of seconds, at least 0.01");
      a.blockTimeLimit = t;
    } else if (s == "--profile") {
      a.profile = true;
    } else if (s == "--quiet" || s == "-q") {
      a.quiet = true;
    } else if (!s.empty() && s[0] == '-') {
      return usage("unknown option '" + s + "'");
    } else if (a.net.empty()) {
      a.net = s;
    } else {
      return usage("more than one net given ('" + a.net + "' and '" + s + "')");
    }
  }
  if (a.net.empty() && a.serve.empty()) return usage("no net given");
  if (a.serve.empty() && (a.idle || !a.tokenFile.empty() || !a.tlsCert.empty() || !a.tlsKey.empty()))
    return usage("--idle, --token-file, --tls-cert and --tls-key go with --serve");
  if (a.isolate && (!a.serve.empty() || a.profile))
    return usage("--isolate does not go with --serve or --profile (the engine process runs the blocks)");
  if (!a.serve.empty() && (!a.saves.empty() || !a.prints.empty() || a.profile))
    return usage("--save, --print and --profile do not go with --serve (clients watch the values)");

  // Plug-ins the description cache knows load when the net first needs one of their blocks.
  inet::PluginManager& pm = inet::PluginManager::loadGlobalOnce();
  std::size_t reported = 0;
  auto reportFailures = [&] {
    const auto failures = pm.failures();
    for (std::size_t i = reported; i < failures.size(); ++i)
      std::cerr << "inet-run: warning: plug-in " << failures[i].path << " not loaded: " << failures[i].error << "\n";
    reported = failures.size();
  };
  reportFailures();

  if (a.endWithStdin) {
    // The parent's end of the pipe closes when the parent goes, however it goes: stop as SIGINT
    // would, and if the run does not end within 3 s, end the process.
    std::thread([] {
      char buf[256];
      for (;;) {
        const ssize_t n = ::read(STDIN_FILENO, buf, sizeof buf);
        if (n == 0 || (n < 0 && errno != EINTR)) break;
      }
      g_cancel.store(true);
      std::this_thread::sleep_for(std::chrono::seconds(3));
      std::_Exit(3);
    }).detach();
  }
  if (a.memoryLimitMiB > 0 && !a.isolate) {  // (--isolate: the engine process's limit)
    std::string why;
    if (!inet::limitMemory(static_cast<std::size_t>(a.memoryLimitMiB) << 20, &why)) {
      std::cerr << "inet-run: --memory-limit " << a.memoryLimitMiB << ": " << why << "\n";
      return 2;
    }
  }
  std::unique_ptr<inet::Net> net;
  try {
    net = a.net.empty() ? std::make_unique<inet::Net>() : inet::loadNet(a.net);
  } catch (const std::exception& e) {
    std::cerr << "inet-run: " << e.what() << "\n";
    return 2;
  }
  for (const auto& [k, v] : a.sets) {
    try {
      net->setParamText(k, v);
    } catch (const std::exception& e) {
      std::cerr << "inet-run: --set " << k << "=" << v << ": " << e.what() << "\n";
      return 2;
    }
  }
  if (!a.replay.empty())
    if (auto why = replaceRecordedSources(*net, a.replay); !why.empty()) {
      std::cerr << "inet-run: --replay " << a.replay << ": " << why << "\n";
      return 2;
    }
  if (!a.record.empty())
    if (auto why = recordStreamSources(*net, a.record); !why.empty()) {
      std::cerr << "inet-run: --record " << a.record << ": " << why << "\n";
      return 2;
    }
  auto checkName = [&](const std::string& what) -> std::string {
    auto dot = what.find('.');
    if (dot == std::string::npos) return "'" + what + "' must be NAME.PORT";
    inet::Block* b = net->blockByName(what.substr(0, dot));
    if (!b) return "no block named '" + what.substr(0, dot) + "' in " + a.net;
    std::string port = what.substr(dot + 1);
    bool loopPort = (port == inet::HistoryOutput || port == "loop") && net->feedback(b->id());
    if (b->outputIndex(port) < 0 && !loopPort) {
      std::string outs;
      for (const auto& o : b->outputs()) outs += (outs.empty() ? "" : ", ") + o.name;
      return "block '" + b->name() + "' (" + b->type() + ") has no output '" + port + "' (outputs: " +
             (outs.empty() ? "none" : outs) + ")";
    }
    return {};
  };
  for (const auto& [k, f] : a.saves)
    if (auto why = checkName(k); !why.empty()) return usage("--save " + k + ": " + why);
  for (const auto& k : a.prints)
    if (auto why = checkName(k); !why.empty()) return usage("--print " + k + ": " + why);

  bool hasStream = false;
  std::vector<int> streamSources;  // when all of them fail in one pass, nothing more can come
  for (int id : net->blockIds()) {
    const inet::BlockInfo& info = net->block(id)->info();
    hasStream = hasStream || info.has(inet::Stream);
    if (info.has(inet::Stream) && info.has(inet::Source)) streamSources.push_back(id);
  }

  inet::EventLog log;
  log.subscribe([&](const inet::Event& e) {
    if (e.level == inet::LogLevel::Error && a.serve.empty()) return;  // failures are reported below, once
    if (a.quiet && e.level != inet::LogLevel::Warning) return;
    std::cerr << "[" << inet::toString(e.level) << "] " << (e.blockName.empty() ? "" : e.blockName + ": ") << e.text << "\n";
  });
  inet::RunOptions opt;
  opt.threads = a.threads;
  opt.log = &log;
  // A block that takes the process down is named on stderr before it goes (a parent that runs
  // this process as its isolated engine reads the line).
  inet::CrashReport& crashReport = inet::CrashReport::install(STDERR_FILENO, "inet-run");
  opt.observer = &crashReport;
  if (a.blockTimeLimit > 0 && !a.isolate)
    crashReport.setTimeLimit(std::chrono::milliseconds(std::max<long long>(10, std::llround(a.blockTimeLimit * 1000))));
  if (!a.serve.empty()) return serveNet(a, std::move(net), opt);
  inet::Executor ex(*net, opt);
  ex.setCancelFlag(&g_cancel);  // set by onSigint, installed at the start of main

  struct Totals {
    std::chrono::nanoseconds total{0};
    long runs = 0;
    inet::BlockStatus last = inet::BlockStatus::Idle;
  };
  std::map<int, Totals> prof;
  // The value at NAME.PORT (checked above): a block's output, or the history of its loop.
  auto valueAt = [&](const std::string& what) -> const inet::Value* {
    auto dot = what.find('.');
    inet::Block* b = net->blockByName(what.substr(0, dot));
    std::string port = what.substr(dot + 1);
    return b->outputIndex(port) >= 0 ? &b->output(port) : ex.history(b->id());
  };
  // NAME.loop: the last result of the feedback loop on NAME, as JSON or YAML.
  std::map<std::string, inet::FeedbackResult> loops;
  auto isLoop = [&](const std::string& what) {
    auto dot = what.find('.');
    return what.substr(dot + 1) == "loop" && net->blockByName(what.substr(0, dot))->outputIndex("loop") < 0;
  };
  auto writeLoop = [&](const std::string& what, const std::string& file) -> std::string {
    auto it = loops.find(what.substr(0, what.find('.')));
    if (it == loops.end()) return "the loop did not run";
    const inet::FeedbackResult& f = it->second;
    bool json = std::filesystem::path(file).extension() == ".json";
    std::ofstream o(file);
    if (!o) return "cannot write";
    auto q = [](const std::string& t) {
      std::string r = "\"";
      for (char c : t) r += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
      return r + "\"";
    };
    auto num = [](double v) { return std::isfinite(v) ? inet::formatParam(v) : std::string("null"); };
    auto list = [&](const std::vector<double>& v) {
      std::string r = "[";
      for (std::size_t i = 0; i < v.size(); ++i) r += (i ? ", " : "") + num(v[i]);
      return r + "]";
    };
    std::vector<std::string> names;
    for (const auto& n : f.paramNames) names.push_back(q(n));
    std::string nameList = "[";
    for (std::size_t i = 0; i < names.size(); ++i) nameList += (i ? ", " : "") + names[i];
    nameList += "]";
    const char* sep = json ? "," : "";
    o << (json ? "{\n" : "%YAML:1.0\n---\n");  // YAML as OpenCV writes and reads it
    auto key = [&](const char* k) { return json ? "  " + q(k) + ": " : std::string(k) + ": "; };
    o << key("block") << q(f.blockName) << sep << "\n";
    o << key("outcome") << q(inet::toString(f.outcome)) << sep << "\n";
    o << key("message") << q(f.message) << sep << "\n";
    o << key("iterations") << f.iterations << sep << "\n";
    o << key("parameters") << nameList << sep << "\n";
    o << key("chosen") << list(f.chosen) << sep << "\n";
    o << key("criterion") << (f.criterion ? num(*f.criterion) : std::string("null")) << sep << "\n";
    o << key("history") << "[";
    for (std::size_t i = 0; i < f.history.size(); ++i) {
      std::vector<double> row = f.history[i].params;
      row.push_back(f.history[i].valid ? f.history[i].criterion : std::nan(""));
      o << (i ? ", " : "") << list(row);
    }
    o << "]\n" << (json ? "}\n" : "");
    return o ? "" : "cannot write";
  };
  int exitCode = 0;
  // One file name per --save unless more than one pass can come.
  const bool single = a.frames == 1 || (a.frames <= 0 && !hasStream);
  // The values of a pass to save and print; `valueOf` finds NAME.PORT.
  auto emitOutputs = [&](std::uint64_t frame, const std::function<const inet::Value*(const std::string&)>& valueOf) {
    for (const auto& [k, pattern] : a.saves) {
      std::string file = single ? pattern : frameName(pattern, frame);
      if (isLoop(k)) {
        std::string err = writeLoop(k, file);
        if (!err.empty()) {
          std::cerr << "inet-run: --save " << k << "=" << file << ": " << err << "\n";
          exitCode = std::max(exitCode, 1);
        } else if (!a.quiet) {
          std::cout << "wrote " << k << " (the loop's result) to " << file << "\n";
        }
        continue;
      }
      const inet::Value* v = valueOf(k);
      std::string warning;
      std::string err = v ? inet::writeValue(*v, file, warning) : "no value";
      if (!err.empty()) {
        std::cerr << "inet-run: --save " << k << "=" << file << ": " << err << "\n";
        exitCode = std::max(exitCode, 1);
      } else {
        if (!warning.empty()) std::cerr << "inet-run: warning: " << file << ": " << warning << "\n";
        if (!a.quiet) std::cout << "wrote " << k << " (" << v->describe() << ") to " << file << "\n";
      }
    }
    for (const auto& k : a.prints) {
      if (isLoop(k)) {
        auto it = loops.find(k.substr(0, k.find('.')));
        std::cout << k << " = "
                  << (it == loops.end() ? std::string("(the loop did not run)")
                                        : std::string(inet::toString(it->second.outcome)) + " after " +
                                              std::to_string(it->second.iterations) + " iterations")
                  << "\n";
        continue;
      }
      const inet::Value* v = valueOf(k);
      std::cout << k << " = " << (v ? v->describe() : "(no value)");
      if (v && v->stamp().valid()) std::cout << " [" << v->stamp().text() << "]";
      std::cout << "\n";
    }
  };
  // After each pass: the profile, the loops, and the values to save and print.
  struct Reporter : inet::PassObserver {
    std::function<bool(std::uint64_t, const inet::RunResult&)> after;
    bool afterPass(std::uint64_t pass, const inet::RunResult& r) override { return after(pass, r); }
  } reporter;
  std::uint64_t cancelledIn = 0;  // the pass a SIGINT stopped, from 1
  reporter.after = [&](std::uint64_t frame, const inet::RunResult& r) -> bool {
    if (r.status == inet::RunStatus::Invalid) return false;
    for (int id : net->blockIds()) {
      auto& t = prof[id];
      t.total += ex.totalDuration(id);
      t.runs += ex.runCount(id);
      t.last = ex.status(id);
    }
    for (const auto& f : r.failures) std::cerr << "inet-run: " << f.text << "\n";
    // A stream with no source left (a camera that is not there, a pipeline that cannot play)
    // would fail pass after pass: the run stops with the failure instead.
    if (a.frames <= 0 && !streamSources.empty() &&
        std::all_of(streamSources.begin(), streamSources.end(), [&](int id) {
          return std::any_of(r.failures.begin(), r.failures.end(), [&](const auto& f) { return f.blockId == id; });
        })) {
      std::cerr << "inet-run: every stream source failed in pass " << frame + 1 << ": the run stops\n";
      exitCode = 1;
      return false;
    }
    for (const auto& fb : r.feedback) loops[fb.blockName] = fb;
    if (!a.quiet) {
      for (const auto& fb : r.feedback) {
        std::cout << "feedback " << fb.blockName << ": " << inet::toString(fb.outcome) << " after " << fb.iterations
                  << " iterations; ";
        for (std::size_t k = 0; k < fb.paramNames.size(); ++k)
          std::cout << (k ? ", " : "") << fb.paramNames[k] << "=" << inet::formatParam(fb.chosen[k]);
        if (fb.criterion) std::cout << ", criterion=" << inet::formatParam(*fb.criterion);
        std::cout << " (" << fb.message << ")\n";
      }
    }
    if (r.status == inet::RunStatus::Cancelled) {
      cancelledIn = frame + 1;
      return false;
    }
    if (r.status == inet::RunStatus::Failed) exitCode = 1;
    emitOutputs(frame, valueAt);
    return true;
  };
  if (a.isolate) {
    for (const auto& k : a.prints)
      if (k.substr(k.find('.') + 1) == inet::HistoryOutput || isLoop(k)) return usage("--isolate: --print " + k + ": only block outputs");
    for (const auto& [k, f] : a.saves)
      if (k.substr(k.find('.') + 1) == inet::HistoryOutput || isLoop(k)) return usage("--isolate: --save " + k + ": only block outputs");
    std::string error;
    void* lib = openRemoteLibrary(error);
    auto run = lib ? reinterpret_cast<decltype(&inet_remote_run_isolated)>(dlsym(lib, "inet_remote_run_isolated")) : nullptr;
    if (!run) {
      std::cerr << "inet-run: --isolate: " << (error.empty() ? "the engine service library has no isolated runs" : error) << "\n";
      return 2;
    }
    inet::remote::IsolatedRunOptions io;
    io.engine.memoryLimitMiB = static_cast<std::size_t>(std::max(0L, a.memoryLimitMiB));
    io.engine.blockTimeLimit = std::chrono::milliseconds(std::llround(a.blockTimeLimit * 1000));
    io.engine.threads = a.threads;
    io.netText = inet::saveNetToString(*net);
    io.netFile = std::filesystem::absolute(a.net).string();
    for (const auto& [k, f] : a.saves) io.ports.push_back(k);
    for (const auto& k : a.prints) io.ports.push_back(k);
    io.frames = a.frames;
    io.stream = hasStream;
    io.cancel = &g_cancel;
    io.afterPass = [&](const inet::remote::IsolatedPass& p) {
      if (p.crash) {
        std::cerr << "inet-run: pass " << p.pass + 1 << ": " << p.crashText << "\n";
        exitCode = 1;
        return true;
      }
      for (const auto& f : p.failures) std::cerr << "inet-run: " << f << "\n";
      if (p.status == "failed") exitCode = 1;
      if (p.status == "cancelled") return false;
      // The values into this process's copy of the net, where the saves and prints find them.
      for (const auto& [port, v] : p.values) {
        const auto dot = port.find('.');
        if (inet::Block* b = net->blockByName(port.substr(0, dot))) net->showResult(b->id(), port.substr(dot + 1), v);
      }
      emitOutputs(p.pass, [&](const std::string& k) -> const inet::Value* {
        const auto dot = k.find('.');
        const inet::Block* b = net->blockByName(k.substr(0, dot));
        const inet::Value* v = b ? &b->output(k.substr(dot + 1)) : nullptr;
        return v && !v->empty() ? v : nullptr;
      });
      return true;
    };
    inet::remote::IsolatedRunSummary sum;
    const auto t0 = std::chrono::steady_clock::now();
    if (!run(&io, &sum, &error)) {
      std::cerr << "inet-run: --isolate: " << error << "\n";
      return 2;
    }
    if (!sum.invalid.empty()) {
      std::cerr << "inet-run: " << a.net << " is not valid:\n  " << sum.invalid << "\n";
      return 2;
    }
    if (sum.cancelled) {
      std::cerr << "inet-run: cancelled after pass " << sum.passes << "\n";
      return 3;
    }
    if (!a.quiet)
      std::cout << a.net << ": " << sum.passes << (sum.passes == 1 ? " pass" : " passes") << " in an engine process, "
                << sum.crashes << (sum.crashes == 1 ? " crash" : " crashes") << ", in "
                << ms(std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0)) << "\n";
    if (sum.gaveUp) {
      std::cerr << "inet-run: the engine crashed in " << io.maxCrashesInARow << " passes in a row: the run stops\n";
      return 5;
    }
    return exitCode;
  }
  auto wall0 = std::chrono::steady_clock::now();
  const inet::RunResult last =
      ex.run(a.frames > 0 ? inet::Passes::count(static_cast<std::uint64_t>(a.frames)) : inet::Passes::untilEndOfStream(),
             &reporter);
  if (last.status == inet::RunStatus::Invalid) {
    std::cerr << "inet-run: " << a.net << " is not valid:\n";
    for (const auto& p : last.problems) std::cerr << "  " << p.text << "\n";
    return 2;
  }
  if (last.status == inet::RunStatus::Cancelled) {
    if (cancelledIn)
      std::cerr << "inet-run: cancelled during pass " << cancelledIn << "\n";
    else
      std::cerr << "inet-run: cancelled after pass " << last.passes << "\n";
    return 3;
  }
  const std::uint64_t frame = last.passes;
  auto wall = std::chrono::steady_clock::now() - wall0;
  if (!a.quiet)
    std::cout << a.net << ": " << frame << (frame == 1 ? " pass" : " passes") << " of " << net->blockCount()
              << " blocks in " << ms(std::chrono::duration_cast<std::chrono::nanoseconds>(wall))
              << (exitCode ? ", with failures" : "") << "\n";
  if (a.profile) {
    std::vector<std::pair<int, Totals>> rows(prof.begin(), prof.end());
    std::sort(rows.begin(), rows.end(), [](auto& x, auto& y) { return x.second.total > y.second.total; });
    std::cout << "profile (sum over all passes and feedback iterations):\n";
    std::cout << "  " << std::left << std::setw(20) << "block" << std::setw(28) << "type" << std::right << std::setw(8)
              << "runs" << std::setw(14) << "total" << std::setw(14) << "mean" << "  status\n";
    for (const auto& [id, t] : rows) {
      const inet::Block* b = net->block(id);
      std::cout << "  " << std::left << std::setw(20) << b->name() << std::setw(28) << b->type() << std::right
                << std::setw(8) << t.runs << std::setw(14) << ms(t.total) << std::setw(14)
                << ms(t.runs ? t.total / t.runs : std::chrono::nanoseconds{0}) << "  " << inet::toString(t.last) << "\n";
    }
    std::string names;
    std::size_t loaded = 0, found = 0;
    for (const auto& r : pm.records()) {
      if (!r.loaded && !r.deferred) continue;
      ++found;
      if (!r.loaded) continue;
      ++loaded;
      names += (names.empty() ? "" : ", ") + r.name;
    }
    std::cout << "plug-ins loaded: " << loaded << " of " << found << (names.empty() ? "" : " (" + names + ")") << "\n";
  }
  reportFailures();  // (of plug-ins the run loaded)
  return exitCode;
}
