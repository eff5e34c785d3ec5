// Every reader of outside bytes stops at its limit whatever the path is: /dev/zero, a FIFO that
// never ends, a file that grows while it is read. Each message names the file and the limit.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <csignal>
#include <chrono>
#include <fstream>
#include <thread>

#include "TestUtil.h"
#include "logicnet/CameraFile.h"
#include "logicnet/NetFile.h"
#include "logicnet/ReadFile.h"

using namespace inet;
using namespace inet::test;
using Clock = std::chrono::steady_clock;

namespace {

// A FIFO fed by a thread: `text`, then (when `endless`) zeros until the reader is gone.
class Fifo {
 public:
  Fifo(const TempDir& t, std::string text, bool endless) : path_(t.file("pipe")) {
    std::signal(SIGPIPE, SIG_IGN);  // the reader leaves first: the writer gets EPIPE, not a signal
    ::mkfifo(path_.c_str(), 0600);
    writer_ = std::thread([this, text = std::move(text), endless] {
      const int fd = ::open(path_.c_str(), O_WRONLY);
      if (fd < 0) return void(done_ = true);
      bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
      static const char zeros[65536] = {};
      while (ok && endless && !stop_) ok = ::write(fd, zeros, sizeof zeros) > 0;  // EPIPE when the reader left
      ::close(fd);
      done_ = true;
    });
  }
  ~Fifo() {
    stop_ = true;
    // A writer still waiting for a reader is released by opening the other end; one that was
    // between two writes when the reader left now writes to this end, which is drained until
    // the writer has seen stop_ (else it would wait for room in a full pipe for ever).
    const int fd = ::open(path_.c_str(), O_RDONLY | O_NONBLOCK);
    static char sink[65536];
    while (!done_) {
      if (fd >= 0) (void)!::read(fd, sink, sizeof sink);
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    writer_.join();
    if (fd >= 0) ::close(fd);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::atomic<bool> stop_{false}, done_{false};
  std::thread writer_;
};

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

TEST(Unbounded, ReadFileLimitedStopsAtTheLimitWhateverThePathIs) {
  const auto t0 = Clock::now();
  try {
    readFileLimited("/dev/zero", 1 << 20, "net");
    FAIL() << "/dev/zero was read to its end";
  } catch (const Error& e) {
    EXPECT_TRUE(contains(e.what(), "net '/dev/zero' is larger than the limit of 1048576 bytes")) << e.what();
  }
  EXPECT_LT(secondsSince(t0), 5.0);
  TempDir t;
  {
    Fifo endless(t, "", true);
    EXPECT_THROW(readFileLimited(endless.path(), 1 << 20, "net"), Error);
  }
  std::filesystem::remove(t.file("pipe"));
  {
    Fifo finite(t, "<inet version=\"1\"/>", false);
    EXPECT_EQ(readFileLimited(finite.path(), 1 << 20, "net"), "<inet version=\"1\"/>");
  }
  // A file that grows while it is read: the reader stops at the limit, not at its end.
  const std::string growing = t.file("growing.log");
  std::atomic<bool> stop{false};
  std::thread grower([&] {
    std::ofstream out(growing, std::ios::binary);
    std::string block(65536, 'x');
    while (!stop) out.write(block.data(), static_cast<std::streamsize>(block.size())).flush();
  });
  while (!std::filesystem::exists(growing)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  bool threw = false;
  for (int i = 0; i < 50 && !threw; ++i) {  // until it has outgrown the limit, at the latest
    try {
      readFileLimited(growing, 4 << 20, "recording");
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    } catch (const Error& e) {
      threw = true;
      EXPECT_TRUE(contains(e.what(), "recording '" + growing + "' is larger than the limit of 4194304 bytes")) << e.what();
    }
  }
  stop = true;
  grower.join();
  EXPECT_TRUE(threw);
  // A folder and a missing file are named as such.
  EXPECT_THROW(readFileLimited(t.path.string(), 10, "net"), Error);
  try {
    readFileLimited(t.file("none.inet"), 10, "net");
  } catch (const Error& e) {
    EXPECT_TRUE(contains(e.what(), "none.inet' does not exist")) << e.what();
  }
}

TEST(Unbounded, NetsAndCameraFilesFromDevicesAndPipesStopAtTheirLimits) {
  try {
    loadNet("/dev/zero");
    FAIL() << "a net was loaded from /dev/zero";
  } catch (const LoadError& e) {
    EXPECT_TRUE(contains(e.what(), "'/dev/zero' is larger than the limit of 67108864 bytes")) << e.what();
  }
  try {
    readCameraModel("/dev/zero");
    FAIL() << "a camera model was read from /dev/zero";
  } catch (const Error& e) {
    EXPECT_TRUE(contains(e.what(), "camera file '/dev/zero' is larger than the limit of 16777216 bytes")) << e.what();
  }
  // A net that arrives through a pipe loads like a file.
  TempDir t;
  Fifo net(t, "<?xml version=\"1.0\"?>\n<inet version=\"1\">\n  <block id=\"1\" type=\"Test/Counter\" name=\"n\"/>\n</inet>\n",
           false);
  auto loaded = loadNet(net.path());
  ASSERT_TRUE(loaded);
  EXPECT_EQ(loaded->blockIds().size(), 1u);
}

TEST(Unbounded, RobotsCloudsAndTheRunnerRefuseDevicesWithAMessage) {
  TempDir t;
  auto run = [&](const std::string& type, const std::string& param, const std::string& value) {
    const std::string net = t.write(type.substr(type.find('/') + 1) + ".inet",
                                    "<inet version=\"1\">\n  <block id=\"1\" type=\"" + type + "\" name=\"b\">\n"
                                    "    <param name=\"" + param + "\">" + value + "</param>\n  </block>\n</inet>\n");
    const std::string out = t.file("out.txt");
    const int rc = std::system((std::string(INET_RUN) + " " + net + " > " + out + " 2>&1").c_str());
    std::ifstream in(out);
    return std::make_pair(rc, std::string(std::istreambuf_iterator<char>(in), {}));
  };
  const auto t0 = Clock::now();
  auto [rcRobot, robot] = run("Robot/LoadRobot", "path", "/dev/zero");
  EXPECT_NE(rcRobot, 0);
  EXPECT_TRUE(contains(robot, "URDF file '/dev/zero' is larger than the limit of 67108864 bytes")) << robot;
  auto [rcCloud, cloud] = run("PointCloud/LoadCloud", "path", "/dev/zero.pcd");
  EXPECT_NE(rcCloud, 0);
  EXPECT_TRUE(contains(cloud, "/dev/zero.pcd")) << cloud;
  const std::string link = t.file("zero.pcd");
  std::filesystem::create_symlink("/dev/zero", link);
  auto [rcLink, viaLink] = run("PointCloud/LoadCloud", "path", link);
  EXPECT_NE(rcLink, 0);
  EXPECT_TRUE(contains(viaLink, "is not a regular file")) << viaLink;
  // The runner itself, given /dev/zero as its net.
  const std::string out = t.file("run.txt");
  const int rc = std::system((std::string(INET_RUN) + " /dev/zero > " + out + " 2>&1").c_str());
  std::ifstream in(out);
  const std::string said(std::istreambuf_iterator<char>(in), {});
  EXPECT_EQ(WEXITSTATUS(rc), 2) << said;
  EXPECT_TRUE(contains(said, "'/dev/zero' is larger than the limit of 67108864 bytes")) << said;
  EXPECT_LT(secondsSince(t0), 30.0);
}
