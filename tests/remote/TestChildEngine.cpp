// An engine in a process of its own: blocks that crash, abort, hang or exhaust the memory take
// that process down (or fail there), never this one; what ended it is told with the block's
// name, and a new engine runs at once.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>

#include "RemoteTestUtil.h"
#include "TestUtil.h"
#include "logicnet/ChildEngine.h"
#include "logicnet/IsolatedSession.h"
#include "logicnet/NetFile.h"
#include "logicnet/RemoteClient.h"

namespace inet::test {
namespace {

using namespace std::chrono_literals;
using remote::ChildEngine;
using remote::EngineExit;

/// A constant into Test/Crash "boom" (how none, 4096 MiB to allocate when asked), as .inet text.
std::string crashNet() {
  Net net;
  const int k = net.addBlock("Test/Constant", "source");
  const int boom = net.addBlock("Test/Crash", "boom");
  net.block(boom)->setParamText("megabytes", "4096");
  EXPECT_EQ(net.connect({k, "value", boom, "in"}), "");
  return saveNetToString(net);
}

/// A child engine that tells its exits to the test.
struct Engine {
  explicit Engine(remote::ChildEngineOptions o = {}) : engine([&] {
    o.program = INET_RUN;
    return o;
  }()) {
    engine.setExitHandler([this](const EngineExit& e) {
      std::lock_guard l(m);
      exits.push_back(e);
      cv.notify_all();
    });
  }
  std::optional<EngineExit> waitForExit(std::chrono::milliseconds limit = 20s) {
    std::unique_lock l(m);
    if (!cv.wait_for(l, limit, [&] { return !exits.empty(); })) return std::nullopt;
    return exits.back();
  }
  /// Starts it with the crash net, "boom.how" set to `how`; the client to it.
  std::unique_ptr<remote::Client> startWith(const std::string& how) {
    engine.start();
    auto c = std::make_unique<remote::Client>(engine.address());
    EXPECT_TRUE(c->replaceNet(crashNet(), "crash.inet").empty());
    c->set("boom.how", how);
    return c;
  }
  ChildEngine engine;
  std::mutex m;
  std::condition_variable cv;
  std::vector<EngineExit> exits;
};

/// Runs one pass and waits for its report.
std::optional<remote::RemotePass> runOnce(remote::Client& c, std::chrono::milliseconds limit = 20s) {
  Collector col;
  auto w = c.watch({.passes = true}, col.handler());
  c.run();
  if (!col.waitFor([&] { return !col.passes.empty() || col.ended; }, limit) || col.passes.empty()) return std::nullopt;
  return col.passes.back();
}

TEST(ChildEngine, RunsANetAndStopsWithoutTellingAnExit) {
  Engine e;
  auto c = e.startWith("none");
  EXPECT_GT(e.engine.pid(), 0);
  EXPECT_EQ(e.engine.address().rfind("unix:", 0), 0u) << e.engine.address();
  auto p = runOnce(*c);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->status, "done");
  const int pid = e.engine.pid();
  c.reset();  // (a client still connected holds the engine's service up to 2 s)
  e.engine.stop();
  EXPECT_FALSE(e.engine.isRunning());
  EXPECT_NE(::kill(pid, 0), 0) << "the engine process is gone";
  EXPECT_FALSE(e.waitForExit(300ms)) << "stop() is not an exit to report";
}

struct CrashCase {
  const char* how;
  int signal;
  const char* reason;
};

class ChildEngineCrash : public ::testing::TestWithParam<CrashCase> {};

TEST_P(ChildEngineCrash, NamesTheBlockAndStartsAgainAtOnce) {
  const CrashCase k = GetParam();
  Engine e;
  auto c = e.startWith(k.how);
  try {
    c->run();
  } catch (const remote::RemoteError&) {  // the engine may go before it answers
  }
  auto exit = e.waitForExit();
  ASSERT_TRUE(exit);
  EXPECT_EQ(exit->kind, EngineExit::Kind::Crashed);
  EXPECT_EQ(exit->signal, k.signal);
  EXPECT_EQ(exit->block, "boom");
  EXPECT_EQ(exit->blockType, "Test/Crash");
  EXPECT_TRUE(contains(exit->reason, k.reason)) << exit->reason;
  EXPECT_TRUE(contains(exit->text(), "block 'boom' (Test/Crash) crashed: ")) << exit->text();
  EXPECT_FALSE(e.engine.isRunning());

  // Ready again: a new engine, the net given again, a pass that works.
  const auto t0 = std::chrono::steady_clock::now();
  c = e.startWith("none");
  const auto ready = std::chrono::steady_clock::now() - t0;
  auto p = runOnce(*c);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->status, "done");
  ::testing::Test::RecordProperty("restart_ms", static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(ready).count()));
}

INSTANTIATE_TEST_SUITE_P(Signals, ChildEngineCrash,
                         ::testing::Values(CrashCase{"segfault", SIGSEGV, "SIGSEGV"}, CrashCase{"abort", SIGABRT, "SIGABRT"},
                                           CrashCase{"divide", SIGFPE, "SIGFPE"}),
                         [](const auto& p) { return std::string(p.param.how); });

void PrintTo(const CrashCase& c, std::ostream* os) { *os << c.how; }

TEST(ChildEngine, ABlockThatHangsIsEndedAtTheTimeLimitAndNamed) {
  Engine e({.blockTimeLimit = 300ms});
  auto c = e.startWith("hang");
  c->run();
  auto exit = e.waitForExit();
  ASSERT_TRUE(exit);
  EXPECT_EQ(exit->kind, EngineExit::Kind::Hung);
  EXPECT_EQ(exit->block, "boom");
  EXPECT_EQ(exit->reason, "ran past the time limit of 300 ms");
  EXPECT_EQ(exit->text(), "block 'boom' (Test/Crash) ran past the time limit of 300 ms");
}

TEST(ChildEngine, ABlockThatExhaustsTheMemoryLimitIsNamedAndANewEngineRuns) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space: an address-space limit stops it";
#endif
  Engine e({.memoryLimitMiB = 2048});
  auto c = e.startWith("allocate");  // 4096 MiB asked for
  try {
    c->run();
  } catch (const remote::RemoteError&) {
  }
  auto exit = e.waitForExit();
  ASSERT_TRUE(exit);
  EXPECT_EQ(exit->kind, EngineExit::Kind::OutOfMemory);
  EXPECT_EQ(exit->block, "boom");
  EXPECT_EQ(exit->text(), "block 'boom' (Test/Crash) exhausted the memory limit of 2048 MiB");
  c = e.startWith("none");
  auto p = runOnce(*c);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->status, "done");
}

TEST(ChildEngine, AProgramThatIsNotThereIsNamed) {
  ChildEngine e({.program = "/nonexistent/inet-run"});
  try {
    e.start();
    FAIL() << "started";
  } catch (const Error& err) {
    EXPECT_TRUE(contains(err.what(), "/nonexistent/inet-run")) << err.what();
  }
  EXPECT_FALSE(e.isRunning());
}

TEST(ChildEngine, AnEngineThatCannotStartSaysWhy) {
  // A wrong option: inet-run refuses it and ends before it serves; its words come back.
  ChildEngine e({.program = INET_RUN, .memoryLimitMiB = 1});
  try {
    e.start();
    FAIL() << "started";
  } catch (const Error& err) {
    EXPECT_TRUE(contains(err.what(), "did not start")) << err.what();
    EXPECT_TRUE(contains(err.what(), "--memory-limit")) << err.what();
  }
}

TEST(ChildEngine, TheEngineEndsWithItsOwner) {
  int pid = 0;
  {
    Engine e;
    e.engine.start();
    pid = e.engine.pid();
    ASSERT_GT(pid, 0);
  }
  EXPECT_NE(::kill(pid, 0), 0);
}

TEST(IsolatedSession, ACrashedPassIsReportedAndTheNextRunsWithTheNetAsTheApplicationLeftIt) {
  // An application's net: its camera frame in, gray out, and a block that crashes when told.
  Net net;
  const int in = net.addBlock("Net/Input", "frame");
  net.block(in)->setParamText("name", "frame");
  net.block(in)->setParamText("type", "image");
  const int gray = net.addBlock("Color/ConvertColor", "gray");
  EXPECT_EQ(net.connect({in, "out", gray, "image"}), "");
  const int k = net.addBlock("Test/Constant", "source");
  const int boom = net.addBlock("Test/Crash", "boom");
  EXPECT_EQ(net.connect({k, "value", boom, "in"}), "");
  remote::IsolatedSessionOptions o;
  o.engine.program = INET_RUN;
  remote::IsolatedSession s(saveNetToString(net), "", o);
  EXPECT_TRUE(s.problems().empty());
  const cv::Mat fruits = cv::imread(kFruits, cv::IMREAD_COLOR);
  cv::Mat want;
  cv::cvtColor(fruits, want, cv::COLOR_BGR2GRAY);
  s.setInput("frame", Value::make<cv::Mat>(type::Image, fruits));
  const int firstPid = s.enginePid();
  EXPECT_GT(firstPid, 0);
  remote::IsolatedPass p = s.run();
  EXPECT_EQ(p.status, "done");
  Value g = s.output("gray.image");
  ASSERT_TRUE(g.is<cv::Mat>());
  EXPECT_TRUE(sameImage(g.get<cv::Mat>(), want));

  s.set("boom.how", "segfault");
  p = s.run();
  EXPECT_EQ(p.status, "crashed");
  ASSERT_TRUE(p.crash);
  EXPECT_EQ(p.crash->kind, EngineExit::Kind::Crashed);
  EXPECT_EQ(p.crash->signal, SIGSEGV);
  EXPECT_EQ(p.crash->block, "boom");
  EXPECT_NE(p.crashText.find("block 'boom' (Test/Crash) crashed"), std::string::npos) << p.crashText;
  EXPECT_TRUE(s.output("gray.image").empty()) << "nothing is left of a crashed pass";
  EXPECT_EQ(s.enginePid(), 0);

  // The next engine has the net, the frame and the parameters as the application left them.
  s.set("boom.how", "none");
  EXPECT_NE(s.enginePid(), firstPid);
  p = s.run();
  EXPECT_EQ(p.status, "done");
  g = s.output("gray.image");
  ASSERT_TRUE(g.is<cv::Mat>());
  EXPECT_TRUE(sameImage(g.get<cv::Mat>(), want)) << "the frame fed before the crash is the input still";
  EXPECT_EQ(s.passes(), 3u);
  EXPECT_EQ(s.crashes(), 1u);

  // Refusals in the engine's words; the session goes on.
  std::string why;
  try {
    s.set("boom.how", "sideways");
  } catch (const remote::RemoteError& e) {
    why = e.what();
  }
  EXPECT_NE(why.find("sideways"), std::string::npos) << why;
  EXPECT_NE(why.find("segfault"), std::string::npos) << "the choices are named: " << why;
  EXPECT_THROW(s.output("nope.image"), remote::RemoteError);
  EXPECT_EQ(s.run().status, "done");
}

TEST(IsolatedSession, ANetThatCannotBeReadOrLoadedIsNamed) {
  remote::IsolatedSessionOptions o;
  o.engine.program = INET_RUN;
  std::string why;
  try {
    remote::IsolatedSession s("/nonexistent/net.inet", o);
  } catch (const Error& e) {
    why = e.what();
  }
  EXPECT_NE(why.find("'/nonexistent/net.inet' does not exist"), std::string::npos) << why;
  why.clear();
  try {
    remote::IsolatedSession s("<inet version=\"1\"><block id=", "/tmp/bad.inet", o);
  } catch (const LoadError& e) {
    why = e.what();
  }
  EXPECT_NE(why.find("/tmp/bad.inet:1:"), std::string::npos) << why;
  // A net that loads but cannot run: the session is made, and says why it cannot run.
  remote::IsolatedSession unknown("<inet version=\"1\"><block id=\"1\" type=\"No/Such\" name=\"odd\"/></inet>",
                                  "/tmp/odd.inet", o);
  ASSERT_FALSE(unknown.problems().empty());
  EXPECT_NE(unknown.problems().front().find("No/Such"), std::string::npos) << unknown.problems().front();
  EXPECT_EQ(unknown.run().status, "invalid");
}

TEST(ChildEngine, ReadsTheCrashReportsLines) {
  EngineExit x;
  ASSERT_TRUE(remote::parseCrashLine("inet-run: crashed in block 'a b' (IO/Camera): SIGBUS (bus error)", x));
  EXPECT_EQ(x.kind, EngineExit::Kind::Crashed);
  EXPECT_EQ(x.block, "a b");
  EXPECT_EQ(x.blockType, "IO/Camera");
  EXPECT_EQ(x.reason, "SIGBUS (bus error)");
  ASSERT_TRUE(remote::parseCrashLine("inet-run: hung in block 'spin' (Test/Crash): ran past the time limit of 5 s", x));
  EXPECT_EQ(x.kind, EngineExit::Kind::Hung);
  EXPECT_EQ(x.block, "spin");
  ASSERT_TRUE(remote::parseCrashLine("inet-run: crashed outside any block: SIGSEGV (invalid memory access)", x));
  EXPECT_TRUE(x.block.empty());
  EXPECT_EQ(x.text(), "the engine crashed outside any block: SIGSEGV (invalid memory access)");
  EXPECT_FALSE(remote::parseCrashLine("[info] boom: crashed in block, but not a report", x));
  EXPECT_FALSE(remote::parseCrashLine("inet-run: crashed in block 'unterminated", x));
}

}  // namespace
}  // namespace inet::test
