// A block that takes the process down is named before the process goes: inet-run on a net whose
// Test/Crash block segfaults, aborts or divides by zero dies of that signal, with a line on
// stderr that names the block, its type and the signal.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "ChildProcess.h"
#include "TestUtil.h"
#include "logicnet/CrashReport.h"
#include "logicnet/NetFile.h"

namespace inet::test {
namespace {

struct Case {
  const char* how;
  int signal;
  const char* says;
};

class CrashReportTest : public ::testing::TestWithParam<Case> {};

TEST_P(CrashReportTest, NamesTheBlockAndTheSignal) {
  const Case c = GetParam();
  TempDir dir;
  Net net;
  const int k = net.addBlock("Test/Constant", "source");
  const int boom = net.addBlock("Test/Crash", "boom");
  net.block(boom)->setParamText("how", c.how);
  ASSERT_EQ(net.connect({k, "value", boom, "in"}), "");
  const std::string file = dir.file("crash.inet");
  saveNet(net, file);
  ChildProcess run(INET_RUN, {file}, true);
  std::string line, all;
  while (run.readLine(line)) all += line + "\n";
  EXPECT_EQ(run.wait(), 128 + c.signal) << all;
  EXPECT_TRUE(contains(all, std::string("inet-run: crashed in block 'boom' (Test/Crash): ") + c.says)) << all;
}

INSTANTIATE_TEST_SUITE_P(Signals, CrashReportTest,
                         ::testing::Values(Case{"segfault", SIGSEGV, "SIGSEGV (invalid memory access)"},
                                           Case{"abort", SIGABRT, "SIGABRT (aborted)"},
                                           Case{"divide", SIGFPE, "SIGFPE"}),
                         [](const auto& p) { return std::string(p.param.how); });

/// A net of a constant into Test/Crash "boom" with `how`, saved in `dir`.
std::string crashNet(TempDir& dir, const std::string& how, int megabytes = 64) {
  Net net;
  const int k = net.addBlock("Test/Constant", "source");
  const int boom = net.addBlock("Test/Crash", "boom");
  net.block(boom)->setParamText("how", how);
  net.block(boom)->setParamText("megabytes", std::to_string(megabytes));
  EXPECT_EQ(net.connect({k, "value", boom, "in"}), "");
  const std::string file = dir.file(how + ".inet");
  saveNet(net, file);
  return file;
}

TEST(CrashReportLimits, ABlockThatHangsIsEndedAtTheTimeLimit) {
  TempDir dir;
  const auto t0 = std::chrono::steady_clock::now();
  ChildProcess run(INET_RUN, {crashNet(dir, "hang"), "--block-time-limit", "0.5"}, true);
  std::string line, all;
  while (run.readLine(line)) all += line + "\n";
  EXPECT_EQ(run.wait(), CrashReport::kTimeLimitExit) << all;
  EXPECT_TRUE(contains(all, "inet-run: hung in block 'boom' (Test/Crash): ran past the time limit of 500 ms")) << all;
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(15));  // bounded, not a wall-time figure
}

TEST(CrashReportLimits, BlocksWithinTheTimeLimitRunAsBefore) {
  TempDir dir;
  ChildProcess run(INET_RUN, {crashNet(dir, "none"), "--block-time-limit", "5", "--print", "boom.out"}, true);
  std::string line, all;
  while (run.readLine(line)) all += line + "\n";
  EXPECT_EQ(run.wait(), 0) << all;
  EXPECT_TRUE(contains(all, "boom.out")) << all;
}

TEST(CrashReportLimits, ABlockThatExhaustsTheMemoryLimitEndsTheProcessNamingIt) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space: an address-space limit stops it";
#endif
  TempDir dir;
  // 8 GiB asked for, 2 GiB allowed: the process names the block and ends.
  ChildProcess run(INET_RUN, {crashNet(dir, "allocate", 8192), "--memory-limit", "2048"}, true);
  std::string line, all;
  while (run.readLine(line)) all += line + "\n";
  EXPECT_EQ(run.wait(), CrashReport::kMemoryLimitExit) << all;
  EXPECT_TRUE(contains(all, "inet-run: out of memory in block 'boom' (Test/Crash): exhausted the memory limit of 2048 MiB")) << all;
}

TEST(CrashReportLimits, WrongLimitsAreRefused) {
  TempDir dir;
  const std::string file = crashNet(dir, "none");
  for (const auto& args : std::vector<std::vector<std::string>>{{"--memory-limit", "0"},
                                                                 {"--memory-limit", "lots"},
                                                                 {"--block-time-limit", "-1"},
                                                                 {"--block-time-limit"}}) {
    std::vector<std::string> all{file};
    all.insert(all.end(), args.begin(), args.end());
    ChildProcess run(INET_RUN, all, true);
    std::string line, out;
    while (run.readLine(line)) out += line + "\n";
    EXPECT_EQ(run.wait(), 2) << out;
    EXPECT_TRUE(contains(out, args.front())) << out;
  }
}

/// A stream of small frames into Test/Crash "boom" (`how` at every `every`-th run), saved in `dir`.
std::string streamCrashNet(TempDir& dir, const std::string& how, int every) {
  Net net;
  const int frames = net.addBlock("Test/Frames", "frames");
  net.block(frames)->setParamText("width", "16");
  net.block(frames)->setParamText("height", "16");
  const int boom = net.addBlock("Test/Crash", "boom");
  net.block(boom)->setParamText("how", how);
  net.block(boom)->setParamText("every", std::to_string(every));
  EXPECT_EQ(net.connect({frames, "image", boom, "in"}), "");
  const std::string file = dir.file(how + std::to_string(every) + ".inet");
  saveNet(net, file);
  return file;
}

std::string runAll(const std::vector<std::string>& args, int& code) {
  ChildProcess run(INET_RUN, args, true);
  std::string line, all;
  while (run.readLine(line, std::chrono::seconds(60))) all += line + "\n";
  code = run.wait(std::chrono::seconds(60));
  return all;
}

int countOf(const std::string& text, const std::string& part) {
  int n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(IsolatedRun, APassThatCrashesIsReportedAndTheNextOneRuns) {
  TempDir dir;
  int code = 0;
  const std::string out =
      runAll({streamCrashNet(dir, "segfault", 3), "--isolate", "--frames", "7", "--print", "boom.out"}, code);
  EXPECT_EQ(code, 1) << out;
  // Runs 3 and 6 of the block crash (the counter starts again with each engine process).
  EXPECT_TRUE(contains(out, "inet-run: pass 3: block 'boom' (Test/Crash) crashed: SIGSEGV (invalid memory access)")) << out;
  EXPECT_TRUE(contains(out, "inet-run: pass 6: block 'boom' (Test/Crash) crashed: SIGSEGV")) << out;
  EXPECT_EQ(countOf(out, "boom.out = "), 5) << out;
  EXPECT_TRUE(contains(out, "7 passes in an engine process, 2 crashes")) << out;
}

TEST(IsolatedRun, ThreeCrashesInARowEndTheRun) {
  TempDir dir;
  int code = 0;
  const std::string out = runAll({streamCrashNet(dir, "abort", 0), "--isolate", "--frames", "10"}, code);
  EXPECT_EQ(code, 5) << out;
  EXPECT_EQ(countOf(out, "crashed: SIGABRT"), 3) << out;
  EXPECT_TRUE(contains(out, "the engine crashed in 3 passes in a row: the run stops")) << out;
}

TEST(IsolatedRun, ABlockThatHangsEndsItsPassOnly) {
  TempDir dir;
  int code = 0;
  const std::string out = runAll(
      {streamCrashNet(dir, "hang", 2), "--isolate", "--frames", "3", "--block-time-limit", "0.3", "--print", "boom.out"}, code);
  EXPECT_EQ(code, 1) << out;
  EXPECT_TRUE(contains(out, "inet-run: pass 2: block 'boom' (Test/Crash) ran past the time limit of 300 ms")) << out;
  EXPECT_EQ(countOf(out, "boom.out = "), 2) << out;
}

TEST(IsolatedRun, GivesWhatARunInThisProcessGives) {
  TempDir dir;
  const std::string net = std::string(INET_SOURCE_DIR) + "/nets/gray-threshold.inet";
  int code = 0;
  const std::string here = dir.file("here.png"), there = dir.file("there.png");
  std::string out = runAll({net, "--set", "threshold.value=97", "--save", "threshold.image=" + here}, code);
  ASSERT_EQ(code, 0) << out;
  out = runAll({net, "--isolate", "--set", "threshold.value=97", "--save", "threshold.image=" + there, "--print",
                "threshold.threshold"},
               code);
  ASSERT_EQ(code, 0) << out;
  EXPECT_TRUE(contains(out, "threshold.threshold = 97")) << out;
  const cv::Mat a = cv::imread(here, cv::IMREAD_UNCHANGED), b = cv::imread(there, cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(a.empty());
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(cv::countNonZero(a != b), 0);
}

TEST(IsolatedRun, RefusesWhatTheEngineProcessCannotGive) {
  TempDir dir;
  int code = 0;
  std::string out = runAll({crashNet(dir, "none"), "--isolate", "--profile"}, code);
  EXPECT_EQ(code, 2) << out;
  EXPECT_TRUE(contains(out, "--isolate does not go with")) << out;
}

TEST(CrashReport, KeepsOnlyTheBlocksRunningNow) {
  Net net;
  const int k = net.addBlock("Test/Constant", "a");
  const int p = net.addBlock("Test/Crash", "b");
  ASSERT_EQ(net.connect({k, "value", p, "in"}), "");
  CrashReport& report = CrashReport::install(2, "test");
  RunOptions o;
  o.observer = &report;
  Executor ex(net, o);
  ASSERT_EQ(ex.run().status, RunStatus::Done);  // how = none: it passes a 1 on
  EXPECT_EQ(report.running(), 0);
  ASSERT_EQ(ex.run().status, RunStatus::Done);  // cached this time: nothing started, nothing left
  EXPECT_EQ(report.running(), 0);
}

}  // namespace
}  // namespace inet::test
