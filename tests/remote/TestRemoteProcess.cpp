// The engine service across processes: inet-run --serve, killed engines, killed clients.
#include <thread>

#include "ChildProcess.h"
#include "ServedEngine.h"
#include "RemoteTestUtil.h"
#include "TestUtil.h"
#include "logicnet/NetFile.h"
#include "logicnet/RemoteServer.h"
#include "logicnet/Session.h"

namespace inet::test {
namespace {

using remote::Client;
using remote::RemoteError;
using remote::RemoteValue;
using namespace std::chrono_literals;

TEST(RemoteEngineProcess, InetRunServesANetUntilSigint) {
  ChildProcess engine(INET_RUN, {sourceDir() + "/nets/gray-threshold.inet", "--serve", "127.0.0.1:0", "--idle"});
  const std::string address = servedAddress(engine);
  ASSERT_FALSE(address.empty());
  Client c(address);
  EXPECT_TRUE(contains(c.net().host, "pid " + std::to_string(engine.pid())));
  EXPECT_FALSE(c.net().running) << "--idle: nothing runs until a client asks";
  Collector got;
  auto w = c.watch({.ports = {"threshold.image"}, .encoding = remote::ImageEncoding::Png}, got.handler());
  c.set("threshold.value", "97");
  c.run();
  EXPECT_TRUE(got.waitForValue("threshold.image", [](const RemoteValue& v) { return sameImage(imageOf(v), thresholdOfFruits(97)); }));
  engine.signal(SIGINT);
  EXPECT_EQ(engine.wait(), 0);
  ASSERT_TRUE(got.waitFor([&] { return got.ended; }));
  EXPECT_FALSE(got.endedWhy.empty()) << "the client learns that the engine went away";
  EXPECT_EQ(kindThrownByNet(c), RemoteError::Kind::Unavailable);
}

TEST(RemoteEngineProcess, AnEngineKilledMidStreamIsNoticedByItsClient) {
  TempDir dir;
  auto net = std::make_unique<Net>();
  net->addBlock("Test/Counter", "counter");
  const std::string file = dir.file("counter.inet");
  saveNet(*net, file);
  ChildProcess engine(INET_RUN, {file, "--serve", "127.0.0.1:0", "--quiet"});
  const std::string address = servedAddress(engine);
  ASSERT_FALSE(address.empty());
  Client c(address);
  Collector got;
  auto w = c.watch({.ports = {"counter.count"}}, got.handler());
  ASSERT_TRUE(got.waitFor([&] { return got.values.size() >= 5; })) << "the engine streams its passes";
  engine.signal(SIGKILL);
  EXPECT_EQ(engine.wait(), 128 + SIGKILL);
  ASSERT_TRUE(got.waitFor([&] { return got.ended; }, 10s));
  EXPECT_TRUE(contains(got.endedWhy, address)) << got.endedWhy;
  EXPECT_EQ(kindThrownByNet(c), RemoteError::Kind::Unavailable);
}

TEST(RemoteEngineProcess, AClientKilledMidStreamLeavesTheEngineRunning) {
  auto net = std::make_unique<Net>();
  net->addBlock("Test/Counter", "counter");
  Session s(std::move(net));
  remote::Server server(s, {.address = "127.0.0.1:0"});
  Client c(server.address());
  c.run(Client::RunMode::Continuously, 0, 1ms);
  ChildProcess client(INET_REMOTE_WATCH_CLIENT, {server.address(), "counter.count"});
  std::string line;
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(client.readUntil("value ", line)) << "the client watches";
  EXPECT_EQ(server.watchStreams(), 1u);
  client.signal(SIGKILL);
  EXPECT_EQ(client.wait(), 128 + SIGKILL);
  for (int i = 0; i < 200 && server.watchStreams() > 0; ++i) std::this_thread::sleep_for(50ms);
  EXPECT_EQ(server.watchStreams(), 0u) << "the engine closed the dead client's stream";
  const std::uint64_t before = c.net().passes;
  std::this_thread::sleep_for(100ms);
  EXPECT_GT(c.net().passes, before) << "and ran on";
  EXPECT_TRUE(c.net().running);
  Collector got;
  auto w = c.watch({.ports = {"counter.count"}}, got.handler());
  EXPECT_TRUE(got.waitFor([&] { return got.values.size() >= 3; })) << "a new client watches at once";
  c.stop();
}

#ifdef INET_REMOTE_PYTHON_DIR
TEST(RemoteEngineProcess, ThePythonExampleClientTunesAServedNet) {
  TempDir dir;
  ChildProcess engine(INET_RUN, {sourceDir() + "/nets/gray-threshold.inet", "--serve", "127.0.0.1:0", "--idle", "--quiet"});
  const std::string address = servedAddress(engine);
  ASSERT_FALSE(address.empty());
  setenv("PYTHONPATH", INET_REMOTE_PYTHON_DIR, 1);
  ChildProcess client("/usr/bin/python3", {sourceDir() + "/docs/examples/remote-client/tune.py", address, "--set",
                                           "threshold.value=97", "--port", "threshold.image", "--out", dir.file("result.pgm")});
  std::string line, all;
  while (client.readLine(line)) all += line + "\n";
  ASSERT_EQ(client.wait(), 0) << all;
  EXPECT_TRUE(contains(all, "threshold        Segmentation/Threshold")) << all;
  EXPECT_TRUE(contains(all, "threshold.image after pass 0: image 512x480 CV_8UC1")) << all;
  EXPECT_TRUE(sameImage(cv::imread(dir.file("result.pgm"), cv::IMREAD_UNCHANGED), thresholdOfFruits(97)));
  engine.signal(SIGINT);
  EXPECT_EQ(engine.wait(), 0);
}
#endif

}  // namespace
}  // namespace inet::test
