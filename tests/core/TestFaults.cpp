// Faults while saving: a full disk (a file-size limit, as setrlimit gives it) while a net or an
// image is written says so and leaves the file as it was, with nothing half-written beside it.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <random>
#include <thread>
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


// SIGKILL at 200 random moments while a program saves over an older file (a net of 3,000 blocks
// rewritten by inet-inspect --format, an image written by inet-run --save, in turn): the file is
// always the old one or the new one, byte for byte, never part of either.
TEST(Faults, AKillAtAnyMomentOfASaveLeavesTheOldFileOrTheNew) {
  TempDir dir;
  const std::string net = dir.file("net.inet"), image = dir.file("out.png");
  Net large;
  for (int i = 0; i < 3000; ++i) large.addBlock("Test/Constant", "k" + std::to_string(i));
  const std::string canonical = saveNetToString(large);
  // The old net: the same blocks, written another way (what --format rewrites).
  std::string old = canonical;
  for (std::size_t at = old.find("\n  <block"); at != std::string::npos; at = old.find("\n  <block", at + 4)) old.insert(at + 1, "  ");
  ASSERT_NE(old, canonical);
  const std::string inspect = std::string(INET_BINARY_DIR) + "/bin/inet-inspect";
  const std::string table4 = std::string(INET_SOURCE_DIR) + "/nets/gray-threshold.inet";
  auto saveImage = [&](const char* level) {
    return std::vector<std::string>{table4, "--quiet", "--set", std::string("threshold.value=") + level, "--save",
                                    "threshold.image=" + image};
  };
  auto runToEnd = [](const std::string& program, const std::vector<std::string>& args) {
    ChildProcess p(program, args, true);
    std::string line;
    while (p.readLine(line)) {
    }
    return p.wait(std::chrono::seconds(60));
  };
  auto put = [](const std::string& file, const std::string& bytes) { std::ofstream(file, std::ios::binary) << bytes; };

  // Each program once to its end: its new file, and how long it takes.
  put(net, old);
  auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(runToEnd(inspect, {"--format", net}), 0);
  const auto netTime = std::chrono::steady_clock::now() - t0;
  ASSERT_EQ(bytesOf(net), canonical);
  ASSERT_EQ(runToEnd(INET_RUN, saveImage("60")), 0);
  const std::string oldImage = bytesOf(image);
  t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(runToEnd(INET_RUN, saveImage("200")), 0);
  const auto imageTime = std::chrono::steady_clock::now() - t0;
  const std::string newImage = bytesOf(image);
  ASSERT_NE(oldImage, newImage);

  std::mt19937 random(20261225);
  int sawOld = 0, sawNew = 0, leftBehind = 0;
  for (int i = 0; i < 200; ++i) {
    const bool isNet = i % 2 == 0;
    const std::string& file = isNet ? net : image;
    const std::string& before = isNet ? old : oldImage;
    const std::string& after = isNet ? canonical : newImage;
    put(file, before);
    // Anywhere from the start of the process to a little past its usual end, every other time in
    // its last third, where the file is written.
    const auto whole = std::chrono::duration_cast<std::chrono::microseconds>(isNet ? netTime : imageTime).count();
    const long long from = i % 4 < 2 ? 0 : whole * 2 / 3;
    const auto wait = std::chrono::microseconds(std::uniform_int_distribution<long long>(from, whole * 6 / 5)(random));
    {
      ChildProcess p(isNet ? inspect : std::string(INET_RUN), isNet ? std::vector<std::string>{"--format", net} : saveImage("200"), true);
      ASSERT_TRUE(p.started());
      std::this_thread::sleep_for(wait);
      p.signal(SIGKILL);
      p.wait(std::chrono::seconds(30));
    }
    const std::string now = bytesOf(file);
    ASSERT_TRUE(now == before || now == after) << "kill " << i << " after " << wait.count() << " us left " << now.size()
                                               << " bytes, neither file";
    (now == before ? sawOld : sawNew)++;
    // A kill while the new file was being written leaves its temporary beside it (the next save
    // writes over it); counted, then removed, so that each round starts alike.
    for (const auto& e : fs::directory_iterator(dir.path))
      if (e.path() != net && e.path() != image) {
        ++leftBehind;
        fs::remove(e.path());
      }
  }
  EXPECT_GT(sawOld, 0) << "no kill came before the file was replaced";
  EXPECT_GT(sawNew, 0) << "no kill came after it";
  std::printf("200 kills: %d left the old file, %d the new one; %d left a partial file beside it\n", sawOld, sawNew,
              leftBehind);
}

}  // namespace
}  // namespace inet::test
