// Blocks for the engine's own tests. Not installed; the tests load them through INET_PLUGIN_PATH.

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
 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Counter", "Outputs 0, 1, 2, ... one number per pass; ends the stream at 'limit'.")
        .out("count", type::Int, "The pass count of this block")
        .param(ParamSpec::integer("limit", 0, 0, 1000000000).withDoc("Frames before the end of the stream; 0 = endless"))
        .flag(Source | Stream);
  }
  void process(ProcessContext& ctx) override {
    ctx.out<std::int64_t>(0, n_++);
    auto limit = param<std::int64_t>("limit");
    if (limit > 0 && n_ >= limit) ctx.endOfStream();
  }
  void reset() override { n_ = 0; }

 private:
  std::int64_t n_ = 0;
};

class Constant : public Block {
 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Constant", "Outputs its parameter.")
        .out("value", type::Double, "The value")
        .param(ParamSpec::real("value", 0, -1e9, 1e9).withDoc("The value"))
        .flag(Source);
  }
  void process(ProcessContext& ctx) override { ctx.out(0, param<double>("value")); }
};

class Delay : public Block {
 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Delay", "Waits, then passes its inputs' count on.")
        .in("a", type::Any, "Anything", true)
        .in("b", type::Any, "Anything", true)
        .out("out", type::Int, "How many inputs had a value")
        .param(ParamSpec::integer("ms", 10, 0, 600000).withDoc("Milliseconds to wait"));
  }
  void process(ProcessContext& ctx) override {
    sleepFor(ctx, param<std::int64_t>("ms"));
    ctx.out<std::int64_t>(0, std::int64_t{ctx.has(0)} + std::int64_t{ctx.has(1)});
  }
};

class Throw : public Block {
 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Throw", "Fails with its message (always, or when its number exceeds 'above').")
        .in("in", type::Any, "Anything", true)
        .out("out", type::Any, "The input, when it did not fail")
        .param(ParamSpec::text("message", "deliberate failure").withDoc("The exception's message"))
        .param(ParamSpec::real("above", -1e9, -1e9, 1e9)
                   .withDoc("Fails only when the input is a number above this; passes it on otherwise"));
  }
  void process(ProcessContext& ctx) override {
    double x = 0;
    if (ctx.has(0) && ctx.value(0).toDouble(x) && x <= param<double>("above")) {
      ctx.setOutput(0, ctx.value(0));
      return;
    }
    throw Error(param<std::string>("message"));
  }
};

class Nop : public Block {
 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Nop", "Does nothing: the empty block of the scheduler benchmarks.")
        .in("in", type::Any, "Ignored", true)
        .out("out", type::Any, "Never set");
  }
  void process(ProcessContext&) override {}
};

class Pass : public Block {
 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Pass", "Passes its input on unchanged (the same payload, no copy).")
        .in("in", type::Any, "Anything")
        .out("out", type::Any, "The same value");
  }
  void process(ProcessContext& ctx) override { ctx.setOutput(0, ctx.value(0)); }
};

class Function : public Block {
 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Function", "y = (x - a)^2 + b + offset, with x a parameter; a test criterion for feedback.")
        .in("offset", type::Double, "Added to y", true)
        .out("y", type::Double, "The function value")
        .out("x", type::Double, "The x used")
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
    if (ctx.has(0)) y += ctx.number(0);
    ctx.out(0, y);
    ctx.out(1, x);
  }
};

class Add : public Block {
 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Add", "a + b.")
        .in("a", type::Double, "First term")
        .in("b", type::Double, "Second term", true)
        .out("sum", type::Double, "a + b")
        .param(ParamSpec::real("bias", 0, -1e9, 1e9).withDoc("Added too"));
  }
  void process(ProcessContext& ctx) override {
    ctx.out(0, ctx.number(0) + (ctx.has(1) ? ctx.number(1) : 0.0) + param<double>("bias"));
  }
};

class Sleep : public Block {
 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Sleep", "Sleeps a long time, returning early when the run is cancelled.")
        .in("in", type::Any, "Anything", true)
        .out("out", type::Int, "1")
        .param(ParamSpec::integer("ms", 60000, 0, 3600000).withDoc("Milliseconds"));
  }
  void process(ProcessContext& ctx) override {
    sleepFor(ctx, param<std::int64_t>("ms"));
    ctx.out<std::int64_t>(0, 1);
  }
};

class MakeImage : public Block {
 public:
  static BlockInfo describe() {
    return BlockInfo("Test/MakeImage", "A gray ramp image of the given size.")
        .out("image", type::Image, "8-bit gray image")
        .param(ParamSpec::integer("width", 1920, 1, 20000))
        .param(ParamSpec::integer("height", 1080, 1, 20000))
        .flag(Source);
  }
  void process(ProcessContext& ctx) override {
    cv::Mat m(param<int>("height"), param<int>("width"), CV_8UC1);
    for (int r = 0; r < m.rows; ++r)
      for (int c = 0; c < m.cols; ++c) m.at<uchar>(r, c) = static_cast<uchar>((r + c) & 255);
    ctx.out(0, std::move(m));
  }
};

class Frames : public Block {
 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Frames", "A stream of gray images, a new one each pass; ends after 'count' frames.")
        .out("image", type::Image, "8-bit gray frame")
        .param(ParamSpec::integer("width", 1920, 1, 20000))
        .param(ParamSpec::integer("height", 1080, 1, 20000))
        .param(ParamSpec::integer("count", 0, 0, 1000000000).withDoc("0 = endless"))
        .flag(Source | Stream);
  }
  void process(ProcessContext& ctx) override {
    cv::Mat m(param<int>("height"), param<int>("width"), CV_8UC1);
    cv::randu(m, cv::Scalar(0), cv::Scalar(256));
    ctx.out(0, std::move(m));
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
 public:
  static BlockInfo describe() {
    return BlockInfo("Test/Show", "A designer-only sink.")
        .in("in", type::Any, "Anything")
        .out("seen", type::Int, "1 once it ran")
        .flag(DesignerOnly);
  }
  void process(ProcessContext& ctx) override { ctx.out<std::int64_t>(0, 1); }
};

class TestBlocksPlugin : public QObject, public Plugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID INET_PLUGIN_IID FILE "testblocks.json")
  Q_INTERFACES(inet::Plugin)
 public:
  void registerBlocks(BlockRegistry& r) override {
    r.add<Counter>();
    r.add<Constant>();
    r.add<Delay>();
    r.add<Throw>();
    r.add<Pass>();
    r.add<Nop>();
    r.add<Function>();
    r.add<Add>();
    r.add<Sleep>();
    r.add<MakeImage>();
    r.add<Show>();
    r.add<Frames>();
    r.add<Gather>();
  }
};

}  // namespace inet::testblocks

#include "TestBlocks.moc"
