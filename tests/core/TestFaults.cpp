// Faults while saving: a full disk (a file-size limit, as setrlimit gives it) while a net or an
// image is written says so and leaves the file as it was, with nothing half-written beside it.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ChildProcess.h"
#include "TestUtil.h"
#include "logicnet/NetFile.h"

namespace inet::test {
namespace {

namespace fs = std::filesystem;

std::string bytesOf(const std::string& file) {
  std::ifstream f(file, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<std::string> filesIn(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(Faults, ADiskFullWhileAnImageIsSavedLeavesThePreviousFile) {
  TempDir dir;
  const std::string net = std::string(INET_SOURCE_DIR) + "/nets/gray-threshold.inet";
  const std::string out = dir.file("out.png");
  {
    ChildProcess first(INET_RUN, {net, "--set", "threshold.value=97", "--save", "threshold.image=" + out}, true);
    std::string line;
    while (first.readLine(line)) {
    }
    ASSERT_EQ(first.wait(), 0);
  }
  const std::string before = bytesOf(out);
  ASSERT_GT(before.size(), 1024u);
  // 1 KiB at most per file, the signal ignored: writes fail with EFBIG, as on a full disk.
  ChildProcess full("/bin/sh",
                    {"-c", "trap '' XFSZ; ulimit -f 1; exec \"$0\" \"$@\"", INET_RUN, net, "--set", "threshold.value=150",
                     "--save", "threshold.image=" + out},
                    true);
  std::string line, all;
  while (full.readLine(line)) all += line + "\n";
  EXPECT_EQ(full.wait(), 1) << all;
  EXPECT_TRUE(contains(all, "--save threshold.image=" + out + ": writing it failed (the disk is full, or a file-size limit was reached)")) << all;
  EXPECT_EQ(bytesOf(out), before) << "the previous image is intact";
  EXPECT_EQ(filesIn(dir.path.string()), std::vector<std::string>{"out.png"}) << "nothing half-written is left";
}

TEST(Faults, ADiskFullWhileANetIsSavedLeavesThePreviousFile) {
  TempDir dir;
  const std::string file = dir.file("net.inet");
  Net small;
  small.addBlock("Test/Constant", "k");
  saveNet(small, file);
  const std::string before = bytesOf(file);
  Net large;
  for (int i = 0; i < 200; ++i) large.addBlock("Test/Constant", "k" + std::to_string(i));
  ASSERT_GT(saveNetToString(large).size(), 8192u);

  struct sigaction ignore {}, old {};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGXFSZ, &ignore, &old);
  rlimit was{};
  getrlimit(RLIMIT_FSIZE, &was);
  rlimit limit = was;
  limit.rlim_cur = 4096;
  setrlimit(RLIMIT_FSIZE, &limit);
  std::string message;
  try {
    saveNet(large, file);
  } catch (const Error& e) {
    message = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &was);
  sigaction(SIGXFSZ, &old, nullptr);

  EXPECT_TRUE(contains(message, file + ": writing failed")) << message;
  EXPECT_TRUE(contains(message, "the file is as it was")) << message;
  EXPECT_EQ(bytesOf(file), before);
  EXPECT_EQ(filesIn(dir.path.string()), std::vector<std::string>{"net.inet"});
}

}  // namespace
}  // namespace inet::test
