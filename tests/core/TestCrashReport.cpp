// A block that takes the process down is named before the process goes: inet-run on a net whose
// Test/Crash block segfaults, aborts or divides by zero dies of that signal, with a line on
// stderr that names the block, its type and the signal.
#include <gtest/gtest.h>

#include <csignal>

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
