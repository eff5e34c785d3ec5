// Blocks for the engine's own tests. Not installed; the tests load them through INET_PLUGIN_PATH.

#include <algorithm>
#include <atomic>
#include <vector>
#include <cstdlib>
#include <memory>
#include <cstring>
#include <QObject>
#include <chrono>
#include <cmath>
#include <opencv2/core.hpp>
#include <thread>

#include "logicnet/PluginManager.h"

namespace inet::testblocks {

namespace {
// Sleeps `ms`, polling cancellation every millisecond.
void sleepFor(ProcessContext& ctx, std::int64_t ms) {
  auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  while (std::chrono::steady_clock::now() < end) {
    if (ctx.cancelled()) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}
}  // namespace

class Counter : public Block {
  static constexpr Out kCount{0, "count"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Counter", "Outputs 0, 1, 2, ... one number per pass; ends the stream at 'limit'.")
        .out(kCount, type::Int, "The pass count of this block")
        .param(ParamSpec::integer("limit", 0, 0, 1000000000).withDoc("Frames before the end of the stream; 0 = endless"))
        .flag(Source | Stream);
  }
  void process(ProcessContext& ctx) override {
    ctx.out<std::int64_t>(kCount, n_++);
    auto limit = param<std::int64_t>("limit");
    if (limit > 0 && n_ >= limit) ctx.endOfStream();
  }
  void reset() override { n_ = 0; }

 private:
  std::int64_t n_ = 0;
};

class Clock : public Block {
  static constexpr Out kCount{0, "count"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Clock",
                     "Outputs 0, 1, 2, ... stamped as frames: n at offset + n x period, plus a repeatable jitter.")
        .out(kCount, type::Int, "The frame number")
        .param(ParamSpec::real("period", 0.04, 1e-6, 100, 0.01).withDoc("Seconds between frames"))
        .param(ParamSpec::real("offset", 0, -100, 100, 0.01).withDoc("Stamp of frame 0 in seconds"))
        .param(ParamSpec::real("jitter", 0, 0, 1, 0.001).withDoc("Largest deviation from the period grid, seconds"))
        .param(ParamSpec::integer("limit", 0, 0, 1000000000).withDoc("Frames before the end of the stream; 0 = endless"))
        .flag(Source | Stream);
  }
  void process(ProcessContext& ctx) override {
    // A fixed pseudo-random sequence (a 64-bit LCG) keeps the test repeatable.
    state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL;
    const double u = static_cast<double>(state_ >> 11) / 9007199254740992.0 * 2 - 1;
    const double t = param<double>("offset") + static_cast<double>(n_) * param<double>("period") +
                     u * param<double>("jitter");
    ctx.setStamp(Stamp{static_cast<std::int64_t>(std::llround(t * 1e9)), static_cast<std::uint64_t>(n_)});
    ctx.out<std::int64_t>(kCount, n_++);
    auto limit = param<std::int64_t>("limit");
    if (limit > 0 && n_ >= limit) ctx.endOfStream();
  }
  void reset() override {
    n_ = 0;
    state_ = 1;
  }

 private:
  std::int64_t n_ = 0;
  std::uint64_t state_ = 1;
};

class SkipOdd : public Block {
  static constexpr In kIn{0, "in"};
  static constexpr Out kOut{0, "out"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Test/SkipOdd", "Passes its input on when it is an even number, and skips the pass when odd.")
        .in(kIn, type::Int, "A number")
        .out(kOut, type::Int, "The number, when even");
  }
  void process(ProcessContext& ctx) override {
    const auto n = static_cast<std::int64_t>(ctx.number(kIn));
    if (n % 2 != 0) {
      ctx.skipPass();
      return;
    }
    ctx.setOutput(kOut, ctx.value(kIn));
  }
};

class Constant : public Block {
  static constexpr Out kValue{0, "value"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Constant", "Outputs its parameter.")
        .out(kValue, type::Double, "The value")
        .param(ParamSpec::real("value", 0, -1e9, 1e9).withDoc("The value"))
        .flag(Source);
  }
  void process(ProcessContext& ctx) override { ctx.out(kValue, param<double>("value")); }
};

class Sequence : public Block {
  static constexpr Out kValues{0, "values"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Sequence", "Outputs the numbers start, start + step, ... ('count' of them).")
        .out(kValues, type::Numbers, "The numbers")
        .param(ParamSpec::integer("count", 10, 0, 100000).withDoc("How many"))
        .param(ParamSpec::real("start", 0, -1e9, 1e9).withDoc("The first"))
        .param(ParamSpec::real("step", 1, -1e9, 1e9).withDoc("The difference between two"))
        .flag(Source);
  }
  void process(ProcessContext& ctx) override {
    std::vector<double> v;
    for (std::int64_t i = 0; i < param<std::int64_t>("count"); ++i)
      v.push_back(param<double>("start") + static_cast<double>(i) * param<double>("step"));
    ctx.out(kValues, std::move(v));
  }
};

// How many Test/Overlap blocks run at this moment, in any net of the process.
std::atomic<int> g_overlapping{0};

class Overlap : public Block {
  static constexpr In kIn{0, "in"};
  static constexpr Out kPeak{0, "peak"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Overlap",
                     "Waits 'ms', then outputs the most Test/Overlap blocks seen running at once meanwhile.")
        .in(kIn, type::Any, "Anything", true)
        .out(kPeak, type::Int, "The most that ran at once, this one included")
        .param(ParamSpec::integer("ms", 20, 0, 600000).withDoc("Milliseconds to wait"));
  }
  void process(ProcessContext& ctx) override {
    int peak = ++g_overlapping;
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(param<std::int64_t>("ms"));
    while (std::chrono::steady_clock::now() < end && !ctx.cancelled()) {
      peak = std::max(peak, g_overlapping.load());
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    --g_overlapping;
    ctx.out<std::int64_t>(kPeak, peak);
  }
};

class Delay : public Block {
  static constexpr In kA{0, "a"}, kB{1, "b"};
  static constexpr Out kOut{0, "out"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Delay", "Waits, then passes its inputs' count on.")
        .in(kA, type::Any, "Anything", true)
        .in(kB, type::Any, "Anything", true)
        .out(kOut, type::Int, "How many inputs had a value")
        .param(ParamSpec::integer("ms", 10, 0, 600000).withDoc("Milliseconds to wait"));
  }
  void process(ProcessContext& ctx) override {
    sleepFor(ctx, param<std::int64_t>("ms"));
    ctx.out<std::int64_t>(kOut, std::int64_t{ctx.has(kA)} + std::int64_t{ctx.has(kB)});
  }
};

class Throw : public Block {
  static constexpr In kIn{0, "in"};
  static constexpr Out kOut{0, "out"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Throw", "Fails with its message (always, or when its number exceeds 'above').")
        .in(kIn, type::Any, "Anything", true)
        .out(kOut, type::Any, "The input, when it did not fail")
        .param(ParamSpec::text("message", "deliberate failure").withDoc("The exception's message"))
        .param(ParamSpec::real("above", -1e9, -1e9, 1e9)
                   .withDoc("Fails only when the input is a number above this; passes it on otherwise"));
  }
  void process(ProcessContext& ctx) override {
    double x = 0;
    if (ctx.has(kIn) && ctx.value(kIn).toDouble(x) && x <= param<double>("above")) {
      ctx.setOutput(kOut, ctx.value(kIn));
      return;
    }
    throw Error(param<std::string>("message"));
  }
};

class Nop : public Block {
  static constexpr In kIn{0, "in"};
  static constexpr Out kOut{0, "out"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Nop", "Does nothing: the empty block of the scheduler benchmarks.")
        .in(kIn, type::Any, "Ignored", true)
        .out(kOut, type::Any, "Never set");
  }
  void process(ProcessContext&) override {}
};

class Pass : public Block {
  static constexpr In kIn{0, "in"};
  static constexpr Out kOut{0, "out"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Pass", "Passes its input on unchanged (the same payload, no copy).")
        .in(kIn, type::Any, "Anything")
        .out(kOut, type::Any, "The same value");
  }
  void process(ProcessContext& ctx) override { ctx.setOutput(kOut, ctx.value(kIn)); }
};

class Function : public Block {
  static constexpr In kOffset{0, "offset"};
  static constexpr Out kY{0, "y"}, kX{1, "x"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Function", "y = (x - a)^2 + b + offset, with x a parameter; a test criterion for feedback.")
        .in(kOffset, type::Double, "Added to y", true)
        .out(kY, type::Double, "The function value")
        .out(kX, type::Double, "The x used")
        .param(ParamSpec::real("x", 0, -1000, 1000, 0.5).withDoc("The variable"))
        .param(ParamSpec::integer("k", 0, -1000000, 1000000).withDoc("An integer variable; y adds (k - ka)^2"))
        .param(ParamSpec::real("a", 0, -1000, 1000).withDoc("Where the minimum is"))
        .param(ParamSpec::real("ka", 0, -1000, 1000).withDoc("Where the minimum over k is"))
        .param(ParamSpec::real("b", 0, -1000, 1000).withDoc("The minimum value"))
        .param(ParamSpec::boolean("linear", false).withDoc("y = x - a + b instead (monotonic)"))
        .param(ParamSpec::real("ripple", 0, -1000, 1000).withDoc("y adds ripple * cos(x): many local minima"));
  }
  void process(ProcessContext& ctx) override {
    double x = param<double>("x"), a = param<double>("a"), b = param<double>("b");
    double k = param<double>("k"), ka = param<double>("ka");
    double y = param<bool>("linear") ? x - a + b : (x - a) * (x - a) + (k - ka) * (k - ka) + b;
    y += param<double>("ripple") * std::cos(x);
    if (ctx.has(kOffset)) y += ctx.number(kOffset);
    ctx.out(kY, y);
    ctx.out(kX, x);
  }
};

class Add : public Block {
  static constexpr In kA{0, "a"}, kB{1, "b"};
  static constexpr Out kSum{0, "sum"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Add", "a + b.")
        .in(kA, type::Double, "First term")
        .in(kB, type::Double, "Second term", true)
        .out(kSum, type::Double, "a + b")
        .param(ParamSpec::real("bias", 0, -1e9, 1e9).withDoc("Added too"));
  }
  void process(ProcessContext& ctx) override {
    ctx.out(kSum, ctx.number(kA) + (ctx.has(kB) ? ctx.number(kB) : 0.0) + param<double>("bias"));
  }
};

class Sleep : public Block {
  static constexpr In kIn{0, "in"};
  static constexpr Out kOut{0, "out"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Sleep", "Sleeps a long time, returning early when the run is cancelled.")
        .in(kIn, type::Any, "Anything", true)
        .out(kOut, type::Int, "1")
        .param(ParamSpec::integer("ms", 60000, 0, 3600000).withDoc("Milliseconds"));
  }
  void process(ProcessContext& ctx) override {
    sleepFor(ctx, param<std::int64_t>("ms"));
    ctx.out<std::int64_t>(kOut, 1);
  }
};

// The ways a block can take its process down, for the crash report and the isolated runs.
// (Not instrumented: a sanitizer build would report the store or the division itself, and end
// the process with its own exit code instead of the signal.)
__attribute__((no_sanitize("address", "undefined"))) void writeThroughNull() {
  volatile int* nowhere = nullptr;
  *nowhere = 1;
}

__attribute__((no_sanitize("address", "undefined"))) void divideByZero() {
  volatile int seven = 7, zero = 0;  // both read at run time: a real division (1 / x is folded)
  volatile int x = seven / zero;
  (void)x;
}

class Crash : public Block {
  static constexpr In kIn{0, "in"};
  static constexpr Out kOut{0, "out"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Crash", "Takes the process down as 'how' says (segfault, abort, divide by zero, hang, "
                                   "allocate); with 'how' none it passes a 1 on.")
        .in(kIn, type::Any, "Anything", true)
        .out(kOut, type::Int, "1, when it did not crash")
        .param(ParamSpec::choice("how", {"none", "segfault", "abort", "divide", "hang", "allocate"})
                   .withChoiceDocs({"pass 1 on", "write through a null pointer (SIGSEGV)", "std::abort() (SIGABRT)",
                                    "an integer division by zero (SIGFPE)", "sleep forever, deaf to cancel",
                                    "allocate and touch memory until 'megabytes' or an allocation fails"}))
        .param(ParamSpec::integer("megabytes", 64, 1, 1 << 20).withDoc("allocate: how much at most"))
        .param(ParamSpec::integer("every", 0, 0, 1000000)
                   .withDoc("0: at every run; N: only at every N-th run of the block in its process (the others pass 1 on)"));
  }
  void process(ProcessContext& ctx) override {
    const std::int64_t every = param<std::int64_t>("every");
    const std::string how = every > 0 && ++runs_ % every != 0 ? std::string("none") : param<std::string>("how");
    if (how == "segfault") {
      writeThroughNull();
    } else if (how == "abort") {
      std::abort();
    } else if (how == "divide") {
      divideByZero();
    } else if (how == "hang") {
      for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
    } else if (how == "allocate") {
      std::vector<std::unique_ptr<char[]>> chunks;
      for (std::int64_t mb = 0; mb < param<std::int64_t>("megabytes"); ++mb) {
        chunks.emplace_back(new char[1 << 20]);
        std::memset(chunks.back().get(), 1, 1 << 20);  // touched: really in memory
      }
    }
    ctx.out<std::int64_t>(kOut, 1);
  }

 private:
  std::int64_t runs_ = 0;
};

class MakeImage : public Block {
  static constexpr Out kImage{0, "image"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Test/MakeImage", "A gray ramp image of the given size.")
        .out(kImage, type::Image, "8-bit gray image")
        .param(ParamSpec::integer("width", 1920, 1, 20000))
        .param(ParamSpec::integer("height", 1080, 1, 20000))
        .flag(Source);
  }
  void process(ProcessContext& ctx) override {
    cv::Mat m(param<int>("height"), param<int>("width"), CV_8UC1);
    for (int r = 0; r < m.rows; ++r)
      for (int c = 0; c < m.cols; ++c) m.at<uchar>(r, c) = static_cast<uchar>((r + c) & 255);
    ctx.out(kImage, std::move(m));
  }
};

class Frames : public Block {
  static constexpr Out kImage{0, "image"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Frames", "A stream of gray images, a new one each pass; ends after 'count' frames.")
        .out(kImage, type::Image, "8-bit gray frame")
        .param(ParamSpec::integer("width", 1920, 1, 20000))
        .param(ParamSpec::integer("height", 1080, 1, 20000))
        .param(ParamSpec::integer("count", 0, 0, 1000000000).withDoc("0 = endless"))
        .flag(Source | Stream);
  }
  void process(ProcessContext& ctx) override {
    cv::Mat m(param<int>("height"), param<int>("width"), CV_8UC1);
    cv::randu(m, cv::Scalar(0), cv::Scalar(256));
    ctx.out(kImage, std::move(m));
    if (param<std::int64_t>("count") > 0 && ++n_ >= param<std::int64_t>("count")) ctx.endOfStream();
  }
  void reset() override { n_ = 0; }

 private:
  std::int64_t n_ = 0;
};

// Repeated inputs: 'count' inputs named in0, in1, ... (a fan-in of any width).
class Gather : public Block {
  static constexpr InGroup kIn{0, "in"};
  static constexpr Out kCount{0, "count"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Gather", "Counts how many of its 'count' inputs carry a value.")
        .repeatedIn(kIn, type::Any, "A value", "count", true)
        .out(kCount, type::Int, "Inputs with a value")
        .param(ParamSpec::integer("count", 2, 1, 1000000).withDoc("Number of inputs in0 .. in<count-1>"));
  }
  void process(ProcessContext& ctx) override {
    std::int64_t n = 0;
    for (int k = 0; k < ctx.count(kIn); ++k) n += ctx.has(kIn[k]);
    ctx.out<std::int64_t>(kCount, n);
  }
};

class Show : public Block {
  static constexpr In kIn{0, "in"};
  static constexpr Out kSeen{0, "seen"};

 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Show", "A designer-only sink.")
        .in(kIn, type::Any, "Anything")
        .out(kSeen, type::Int, "1 once it ran")
        .flag(DesignerOnly);
  }
  void process(ProcessContext& ctx) override { ctx.out<std::int64_t>(kSeen, 1); }
};

class TestBlocksPlugin : public QObject, public Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "testblocks.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(BlockRegistry& r) override {
    r.add<Counter>();
    r.add<Clock>();
    r.add<SkipOdd>();
    r.add<Constant>();
    r.add<Delay>();
    r.add<Sequence>();
    r.add<Overlap>();
    r.add<Throw>();
    r.add<Pass>();
    r.add<Nop>();
    r.add<Function>();
    r.add<Add>();
    r.add<Sleep>();
    r.add<Crash>();
    r.add<MakeImage>();
    r.add<Show>();
    r.add<Frames>();
    r.add<Gather>();
  }
};

}  // namespace inet::testblocks

#include "TestBlocks.moc"
