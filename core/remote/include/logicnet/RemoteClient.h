#pragma once
// A client of the engine service (logicnet/RemoteServer.h): reads a remote net, edits its
// parameters, replaces it, runs and stops it, and watches its events, passes and values.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "logicnet/Error.h"
#include "logicnet/Events.h"
#include "logicnet/Value.h"

namespace inet::remote {

/// A call that failed: the engine refused it (its message is the engine's, as a local run
/// gives it), the token was wrong, or the engine could not be reached.
class RemoteError : public Error {
 public:
  enum class Kind { Refused, Unauthenticated, Unavailable, Other };
  RemoteError(Kind kind, const std::string& what) : Error(what), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

struct ClientOptions {
  std::string token = {};      ///< the service's token, if it has one
  std::string tlsRootCertFile = {};  ///< PEM: connect with TLS, trusting this certificate
  std::chrono::milliseconds timeout{5000};  ///< per call (not for watch streams)
  std::size_t maxMessageBytes = 64u << 20;
  /// The shared memory the engine was started with (ChildEngine::sharedMemoryFd(), mapped here
  /// at once; the descriptor is not taken over): raw images come through it. -1: none.
  int sharedMemoryFd = -1;
  /// This client's set(), run() and replaceNet() leave no event in the engine's log: for the
  /// engine's owner, which says itself what it does.
  bool quiet = false;
};

struct RemoteBlock {
  int id = 0;
  std::string name, type;
  BlockStatus status = BlockStatus::Idle;
  std::chrono::nanoseconds duration{0}, totalDuration{0};
  int runs = 0;
  std::string message;  ///< why it failed
};

struct RemoteNet {
  std::string text;      ///< .inet text
  std::string fileName;  ///< on the engine's machine
  std::string host;      ///< "robot1 (pid 4242)"
  std::string version;
  bool running = false;
  std::uint64_t passes = 0;
  std::vector<RemoteBlock> blocks;
};

struct RemoteFeedback {
  std::string block;
  std::vector<std::string> params;
  std::string outcome, message;
  std::vector<double> chosen;
  std::optional<double> criterion;
  int iterations = 0;
};

struct RemotePass {
  std::uint64_t pass = 0;
  std::string status;  ///< "done", "failed", "cancelled", "invalid"
  bool endOfStream = false, running = true;
  std::chrono::nanoseconds duration{0};
  int blocksRun = 0;
  std::vector<RemoteBlock> blocks;
  std::vector<std::string> problems, failures;
  std::vector<RemoteFeedback> feedback;
  std::uint64_t skipped = 0;  ///< reports the engine left out since the last (a slow client)
  struct ParamChange {
    std::string block, param, value;
  };
  /// Parameters the run changed since the last report (feedback loops, rules), as text.
  std::vector<ParamChange> paramsChanged;
};

/// The blocks of the pass going on that began or ended (WatchOptions::progress).
struct RemoteProgress {
  std::uint64_t pass = 0;
  struct Block {
    int id = 0;
    BlockStatus status = BlockStatus::Idle;  ///< Running: it runs now
    std::chrono::nanoseconds duration{0};
  };
  std::vector<Block> blocks;
};

/// The payload of a value that came over as its views only: one of a type this program does
/// not know, or does not show as it is (contours come as shapes). Its data type
/// ("remote:TYPE:KIND,KIND") shows exactly those views and describes it as the engine did.
struct RemoteViews {
  std::string type, description;
  std::vector<std::pair<std::string, Value>> views;
};

/// The engine's own data type of `v`: TYPE for a RemoteViews value (of type "remote:TYPE:KINDS"),
/// else v's type ("keypoints" whether the keypoints were computed here or came as shapes).
std::string engineType(const Value& v);

/// A port's value as it came over: its identity and each view of it, decoded into the
/// payload of that view kind (logicnet/Types.h viewkind: "image" a cv::Mat, "scalar" a double,
/// "cloud" an inet::PointCloud ...).
struct RemoteValue {
  std::string port;  ///< "block.port"
  std::uint64_t pass = 0;
  bool empty = true;
  std::string type, description;
  Stamp stamp;
  std::vector<std::pair<std::string, Value>> views;
  std::uint64_t skipped = 0;  ///< values of the port the engine left out since the last
  bool current = false;       ///< sent as the stream started: the port's value then
  /// The payload of view `kind`, or an empty value.
  Value view(std::string_view kind) const;
  /// The value as this program can hold it, stamped as it was: the value itself when one of its
  /// views is the value as it is (an image, a camera model, a cloud, a number, a text of a type
  /// this program knows), else a RemoteViews value that shows as what came. Empty when empty.
  Value toValue() const;
};

enum class ImageEncoding { Png, Jpeg, Raw };

namespace detail {
struct ClientImpl;
}

struct WatchOptions {
  bool events = false;
  bool passes = false;
  std::vector<std::string> ports = {};  ///< "block.port"
  ImageEncoding encoding = ImageEncoding::Png;
  int jpegQuality = 90;
  double maxRate = 0;      ///< values at most this many times a second; 0: every pass
  bool allViews = false;   ///< every view, not only the first 2D and the first 3D one
  bool netChanges = false;
  /// Every output of every block that ran, and the feedback histories, after each pass: for a
  /// client that keeps a copy of the whole net (see engine.proto).
  bool mirror = false;
  /// While a pass runs: which blocks begin and end (WatchHandler::progress), and with `mirror`
  /// each block's outputs once it is done. Only once a pass has run about 40 ms: a short one
  /// says it all in its report.
  bool progress = false;
};

/// What a watch stream delivers, on the stream's own thread.
struct WatchHandler {
  std::function<void(const Event&)> event = {};
  std::function<void(std::uint64_t dropped)> eventsDropped = {};
  std::function<void(const RemotePass&)> pass = {};
  std::function<void(const RemoteProgress&)> progress = {};
  std::function<void(const RemoteValue&)> value = {};
  std::function<void(const std::string& what, const std::string& text)> netChanged = {};
  /// The stream ended: "" when the client ended it, else why (the engine went away).
  std::function<void(const std::string& why)> ended = {};
};

/// A watch stream; destroying it ends the stream and waits for its thread.
class Watch {
 public:
  virtual ~Watch() = default;
  virtual bool active() const = 0;
};

/// A connection to an engine. Calls are synchronous and thread-safe; they throw RemoteError.
///
///   inet::remote::Client c("127.0.0.1:50051");
///   c.set("threshold.value", "97");
///   auto w = c.watch({.ports = {"threshold.image"}}, {.value = [](const RemoteValue& v) {...}});
class Client {
 public:
  explicit Client(std::string address, ClientOptions options = {});
  ~Client();
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  const std::string& address() const;
  /// Waits until the engine answers (true) or `timeout` passes.
  bool waitForEngine(std::chrono::milliseconds timeout);

  RemoteNet net();
  /// Sets "block.param" = text, all or nothing; applies from the next pass.
  void set(const std::vector<std::pair<std::string, std::string>>& assignments);
  void set(const std::string& blockDotParam, const std::string& value) { set({{blockDotParam, value}}); }
  /// Puts `text` in the place of the engine's net; returns what keeps it from running.
  /// `fileName`, when given, is where the net is from then on (its folder resolves relative
  /// paths), else it stays where the engine's net was. `quiet`: no event in the engine's log
  /// (for the engine's owner, which says itself what it does). `dirty`: blocks (by id) to
  /// compute again at the next run, even where the new net has them unchanged.
  std::vector<std::string> replaceNet(const std::string& text, const std::string& sourceName = "remote.inet",
                                      const std::string& fileName = {}, bool quiet = false,
                                      const std::vector<int>& dirty = {});
  enum class RunMode { Once, Count, UntilEndOfStream, Continuously };
  struct RunSpec {
    RunMode mode = RunMode::Once;
    std::uint64_t count = 0;  ///< RunMode::Count
    std::chrono::milliseconds minPeriod{0};  ///< the shortest time from one pass's start to the next's
    /// Set first, all or nothing, in the same call: the run takes exactly these values. A value
    /// the engine refuses refuses the run (RemoteError::Kind::Refused, the engine's message).
    std::vector<std::pair<std::string, std::string>> set = {};
  };
  void run(const RunSpec& spec);
  void run(RunMode mode = RunMode::Once, std::uint64_t count = 0, std::chrono::milliseconds minPeriod = std::chrono::milliseconds(0)) {
    run(RunSpec{.mode = mode, .count = count, .minPeriod = minPeriod});
  }
  /// The values of `ports` as the last pass left them: "block.port", "sub/inner.port" (inside
  /// Net/SubNet block "sub", any depth), "*" for every block or every output ("sub/*.*").
  /// Throws RemoteError (Refused, with the engine's words) for a name that names nothing.
  std::vector<RemoteValue> values(const std::vector<std::string>& ports, ImageEncoding encoding = ImageEncoding::Raw);
  /// Feeds `value` into the engine's Net/Input block named `input` (as Session::setInput()
  /// there): the net's input from the next pass. Images travel as they are.
  void setInput(const std::string& input, const Value& value);
  /// Ends the run going on; returns the engine's pass count.
  std::uint64_t stop();
  std::unique_ptr<Watch> watch(const WatchOptions& options, WatchHandler handler);

 private:
  std::shared_ptr<detail::ClientImpl> impl_;
};

}  // namespace inet::remote
