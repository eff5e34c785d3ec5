// The engine service and its client in one process, over loopback: the net, its values, its
// parameters, replacing it, tokens, slow watchers, events, hostile requests.
#include <grpcpp/generic/generic_stub.h>
#include <grpcpp/grpcpp.h>

#include <future>
#include <optional>
#include <random>
#include <set>
#include <thread>

#include "ChildProcess.h"
#include "RemoteTestUtil.h"
#include "TestUtil.h"
#include "engine.pb.h"
#include "logicnet/Net.h"
#include "logicnet/NetFile.h"
#include "logicnet/RemoteServer.h"
#include "logicnet/Session.h"

namespace inet::test {
namespace {

using remote::Client;
using remote::RemoteError;
using remote::RemoteValue;
using remote::Server;
using namespace std::chrono_literals;

std::unique_ptr<Net> tableFour() { return loadNet(sourceDir() + "/nets/gray-threshold.inet"); }

std::string thrownBy(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

RemoteError::Kind kindThrownBy(const std::function<void()>& f) {
  try {
    f();
  } catch (const RemoteError& e) {
    return e.kind();
  }
  ADD_FAILURE() << "no RemoteError";
  return RemoteError::Kind::Other;
}

TEST(RemoteEngine, ServesTheNetItsStateAndItsValues) {
  Session s(tableFour());
  Server server(s, {.address = "127.0.0.1:0"});
  ASSERT_TRUE(server.address().starts_with("127.0.0.1:")) << server.address();
  EXPECT_NE(server.address(), "127.0.0.1:0");
  Client c(server.address());
  ASSERT_TRUE(c.waitForEngine(5s));

  remote::RemoteNet n = c.net();
  EXPECT_EQ(n.text, s.text());
  EXPECT_EQ(n.fileName, sourceDir() + "/nets/gray-threshold.inet");
  EXPECT_FALSE(n.running);
  EXPECT_FALSE(n.host.empty());
  ASSERT_EQ(n.blocks.size(), 3u);
  EXPECT_EQ(n.blocks[2].name, "threshold");
  EXPECT_EQ(n.blocks[2].type, "Segmentation/Threshold");
  EXPECT_EQ(n.blocks[2].status, BlockStatus::Idle);

  Collector got;
  auto w = c.watch({.passes = true, .ports = {"threshold.image", "gray.image"}, .encoding = remote::ImageEncoding::Raw},
                   got.handler());
  // The current values first: nothing ran yet.
  ASSERT_TRUE(got.waitForValue("threshold.image", [](const RemoteValue& v) { return v.empty && v.current; }));
  c.run();
  ASSERT_TRUE(got.waitFor([&] { return !got.passes.empty() && !got.passes.back().running; })) << "the run's end";
  RemoteValue v;
  ASSERT_TRUE(got.waitForValue("threshold.image", [](const RemoteValue& x) { return !x.empty; }, &v));
  EXPECT_EQ(v.type, "image");
  EXPECT_EQ(v.pass, 0u);
  EXPECT_FALSE(v.current);
  EXPECT_TRUE(contains(v.description, "512")) << v.description;
  EXPECT_TRUE(sameImage(imageOf(v), thresholdOfFruits(128))) << "the engine's result, sent raw, is OpenCV's";
  ASSERT_TRUE(got.waitForValue("gray.image", [](const RemoteValue& x) { return !x.empty; }, &v));
  EXPECT_TRUE(sameImage(imageOf(v), grayOfFruits()));

  const remote::RemotePass& p = got.passes.front();
  EXPECT_EQ(p.status, "done");
  ASSERT_EQ(p.blocks.size(), 3u);
  for (const auto& b : p.blocks) {
    EXPECT_EQ(b.status, BlockStatus::Done) << b.name;
    EXPECT_GT(b.duration.count(), 0) << b.name;
    EXPECT_EQ(b.runs, 1) << b.name;
  }
  n = c.net();
  EXPECT_EQ(n.passes, 1u);
  EXPECT_EQ(n.blocks[2].status, BlockStatus::Done);
}

TEST(RemoteEngine, ImagesComeAsPngJpegOrRawAtTheClientsChoice) {
  Session s(tableFour());
  Server server(s, {.address = "127.0.0.1:0"});
  Client c(server.address());
  Collector png, jpeg, raw;
  auto w1 = c.watch({.ports = {"gray.image"}, .encoding = remote::ImageEncoding::Png}, png.handler());
  auto w2 = c.watch({.ports = {"gray.image"}, .encoding = remote::ImageEncoding::Jpeg, .jpegQuality = 95}, jpeg.handler());
  auto w3 = c.watch({.ports = {"gray.image"}, .encoding = remote::ImageEncoding::Raw}, raw.handler());
  for (Collector* col : {&png, &jpeg, &raw}) ASSERT_TRUE(col->waitForValue("gray.image", [](auto&) { return true; }));
  c.run();
  const cv::Mat ref = grayOfFruits();
  RemoteValue v;
  auto ran = [](const RemoteValue& x) { return !x.empty; };
  ASSERT_TRUE(png.waitForValue("gray.image", ran, &v));
  EXPECT_TRUE(sameImage(imageOf(v), ref)) << "PNG is lossless";
  ASSERT_TRUE(raw.waitForValue("gray.image", ran, &v));
  EXPECT_TRUE(sameImage(imageOf(v), ref));
  ASSERT_TRUE(jpeg.waitForValue("gray.image", ran, &v));
  const cv::Mat j = imageOf(v);
  ASSERT_EQ(j.size(), ref.size());
  EXPECT_GT(cv::PSNR(j, ref), 35.0) << "JPEG at quality 95";
  EXPECT_FALSE(sameImage(j, ref)) << "it really is JPEG";
}

TEST(RemoteEngine, ParameterEditsApplyFromTheNextPassWithTheLocalMessages) {
  Session s(tableFour());
  Server server(s, {.address = "127.0.0.1:0"});
  Client c(server.address());
  Collector got;
  auto w = c.watch({.ports = {"threshold.image"}, .encoding = remote::ImageEncoding::Png}, got.handler());
  c.run(Client::RunMode::Continuously, 0, 10ms);
  const cv::Mat at128 = thresholdOfFruits(128), at200 = thresholdOfFruits(200);
  ASSERT_TRUE(got.waitForValue("threshold.image", [&](const RemoteValue& v) { return sameImage(imageOf(v), at128); }));
  c.set("threshold.value", "200");
  EXPECT_TRUE(got.waitForValue("threshold.image", [&](const RemoteValue& v) { return sameImage(imageOf(v), at200); }))
      << "the edit applies while the net runs";
  EXPECT_TRUE(c.net().running);

  // Refused exactly as locally.
  auto local = tableFour();
  const std::string outOfRange = thrownBy([&] { local->setParamText("threshold.value", "300"); });
  ASSERT_FALSE(outOfRange.empty());
  EXPECT_EQ(thrownBy([&] { c.set("threshold.value", "300"); }), outOfRange);
  EXPECT_EQ(kindThrownBy([&] { c.set("threshold.value", "300"); }), RemoteError::Kind::Refused);
  const std::string noBlock = thrownBy([&] { local->setParamText("nope.value", "1"); });
  EXPECT_EQ(thrownBy([&] { c.set("nope.value", "1"); }), noBlock);
  EXPECT_EQ(thrownBy([&] { c.set("threshold.type", "sideways"); }),
            thrownBy([&] { local->setParamText("threshold.type", "sideways"); }));
  // All or nothing.
  EXPECT_EQ(thrownBy([&] { c.set({{"threshold.value", "50"}, {"threshold.max", "-1"}}); }),
            thrownBy([&] { local->setParamText("threshold.max", "-1"); }));
  EXPECT_TRUE(contains(c.net().text, "<param name=\"value\">200</param>")) << "the first assignment was taken back";
  EXPECT_FALSE(contains(c.net().text, "<param name=\"max\">"));

  c.set({{"threshold.value", "50"}, {"threshold.type", "binary_inv"}});
  cv::Mat inv50;
  cv::threshold(grayOfFruits(), inv50, 50, 255, cv::THRESH_BINARY_INV);
  EXPECT_TRUE(got.waitForValue("threshold.image", [&](const RemoteValue& v) { return sameImage(imageOf(v), inv50); }));
  const std::uint64_t passes = c.stop();
  EXPECT_GT(passes, 2u);
  EXPECT_FALSE(c.net().running);
  // What the log says about it.
  bool logged = false;
  for (const Event& e : s.log().events()) logged = logged || contains(e.text, "set threshold.value = 50, threshold.type = binary_inv");
  EXPECT_TRUE(logged);
}

TEST(RemoteEngine, ARunTakesTheValuesSentWithItAndEndsWithOneReport) {
  Session s(tableFour());
  Server server(s, {.address = "127.0.0.1:0"});
  Client quiet(server.address(), {.quiet = true});
  Collector got;
  auto w = quiet.watch({.passes = true, .ports = {"threshold.image"}, .encoding = remote::ImageEncoding::Raw}, got.handler());
  auto ended = [&](std::size_t n) {
    return got.waitFor([&] {
      std::size_t e = 0;
      for (const auto& p : got.passes) e += !p.running;
      return e >= n;
    });
  };
  // Run after run, each started as soon as the last one said it ended, each with its own
  // threshold: never "already running", each image the one of its value.
  const cv::Mat gray = grayOfFruits();
  for (int i = 0; i < 20; ++i) {
    const int level = 60 + 7 * i;
    ASSERT_NO_THROW(quiet.run({.set = {{"threshold.value", std::to_string(level)}}})) << "run " << i;
    ASSERT_TRUE(ended(i + 1)) << "run " << i;
    cv::Mat want;
    cv::threshold(gray, want, level, 255, cv::THRESH_BINARY);
    std::lock_guard l(got.m);
    ASSERT_TRUE(sameImage(imageOf(got.values.back()), want)) << "run " << i << " at " << level;
  }
  {
    // A single pass ends with a single report: the end of the pass is the end of the run.
    std::lock_guard l(got.m);
    EXPECT_EQ(got.passes.size(), 20u);
  }
  // A value refused refuses the run, with the local message; the net is as it was.
  auto local = tableFour();
  const std::string outOfRange = thrownBy([&] { local->setParamText("threshold.value", "300"); });
  const std::string before = quiet.net().text;
  const std::uint64_t passes = quiet.net().passes;
  EXPECT_EQ(thrownBy([&] { quiet.run({.set = {{"threshold.type", "binary_inv"}, {"threshold.value", "300"}}}); }), outOfRange);
  EXPECT_EQ(kindThrownBy([&] { quiet.run({.set = {{"threshold.value", "300"}}}); }), RemoteError::Kind::Refused);
  EXPECT_EQ(quiet.net().text, before) << "all or nothing";
  EXPECT_EQ(quiet.net().passes, passes) << "no run";
  EXPECT_FALSE(quiet.net().running);
  // A quiet client leaves no word in the engine's log; another does.
  for (const Event& e : s.log().events()) EXPECT_FALSE(contains(e.text, "set threshold.value")) << e.text;
  Client loud(server.address());
  loud.run({.set = {{"threshold.value", "99"}}});
  ASSERT_TRUE(ended(21));
  bool logged = false;
  for (const Event& e : s.log().events()) logged = logged || contains(e.text, "set threshold.value = 99");
  EXPECT_TRUE(logged);
}

TEST(RemoteEngine, ReplacesTheNetAndRefusesTextThatDoesNotLoad) {
  Session s(tableFour());
  Server server(s, {.address = "127.0.0.1:0"});
  Client c(server.address());
  Collector got;
  auto w = c.watch({.ports = {"threshold.image"}, .encoding = remote::ImageEncoding::Raw, .netChanges = true}, got.handler());
  auto tuned = tableFour();
  tuned->setParamText("threshold.value", "10");
  EXPECT_TRUE(c.replaceNet(saveNetToString(*tuned), "tuned.inet").empty());
  EXPECT_TRUE(got.waitFor([&] { return !got.changes.empty(); }));
  EXPECT_EQ(got.changes.back().second, saveNetToString(*tuned));
  c.run();
  EXPECT_TRUE(got.waitForValue("threshold.image", [&](const RemoteValue& v) { return sameImage(imageOf(v), thresholdOfFruits(10)); }));
  EXPECT_EQ(c.net().fileName, sourceDir() + "/nets/gray-threshold.inet") << "the engine's file stays its own";

  const std::string bad = thrownBy([&] { c.replaceNet("<inet version=\"1\"><block id=\"1\" type=\"IO/LoadImage\"", "broken.inet"); });
  EXPECT_TRUE(contains(bad, "broken.inet")) << bad;
  EXPECT_EQ(c.net().text, saveNetToString(*tuned)) << "a net that does not load changes nothing";
  // A net that loads but cannot run is taken, with what keeps it from running.
  auto unlinked = tableFour();
  unlinked->disconnect(3, "image");
  const auto problems = c.replaceNet(saveNetToString(*unlinked));
  ASSERT_FALSE(problems.empty());
  EXPECT_TRUE(contains(problems.front(), "threshold")) << problems.front();
}

TEST(RemoteEngine, RefusesAndLogsRequestsWithoutTheToken) {
  Session s(tableFour());
  Server server(s, {.address = "127.0.0.1:0", .token = "s3cret-token"});
  EXPECT_EQ(kindThrownBy([&] { Client(server.address()).net(); }), RemoteError::Kind::Unauthenticated);
  EXPECT_EQ(kindThrownBy([&] { Client(server.address(), {.token = "s3cret-tokeN"}).set("threshold.value", "1"); }),
            RemoteError::Kind::Unauthenticated);
  Collector refused;
  {
    Client nobody(server.address());
    auto w = nobody.watch({.ports = {"threshold.image"}}, refused.handler());
    ASSERT_TRUE(refused.waitFor([&] { return refused.ended; }));
  }
  EXPECT_TRUE(contains(refused.endedWhy, "token")) << refused.endedWhy;
  EXPECT_EQ(server.refusedRequests(), 3u);
  int warnings = 0;
  for (const Event& e : s.log().events())
    if (e.level == LogLevel::Warning && contains(e.text, "refused a")) ++warnings;
  EXPECT_EQ(warnings, 3);
  EXPECT_FALSE(contains(s.text(), "value\">1<")) << "nothing of a refused request was applied";

  Client good(server.address(), {.token = "s3cret-token"});
  EXPECT_EQ(good.net().text, s.text());
  good.set("threshold.value", "1");

  // Only loopback and Unix sockets go without a token (the check comes before any listening).
  const std::string why = thrownBy([&] { Server open(s, {.address = "0.0.0.0:0"}); });
  EXPECT_TRUE(contains(why, "needs a token")) << why;
  EXPECT_TRUE(remote::isLocalAddress("127.0.0.1:5"));
  EXPECT_TRUE(remote::isLocalAddress("localhost:5"));
  EXPECT_TRUE(remote::isLocalAddress("[::1]:5"));
  EXPECT_TRUE(remote::isLocalAddress("unix:/tmp/x.sock"));
  EXPECT_FALSE(remote::isLocalAddress("0.0.0.0:5"));
  EXPECT_FALSE(remote::isLocalAddress("192.168.1.2:5"));
  EXPECT_FALSE(remote::isLocalAddress("127.0.0.1.example.com:5"));
  EXPECT_TRUE(contains(thrownBy([&] { Server taken(s, {.address = server.address()}); }), "cannot listen on"));
  EXPECT_TRUE(contains(thrownBy([&] { Server tls(s, {.address = "127.0.0.1:0", .tlsCertFile = "/nonexistent.pem", .tlsKeyFile = "/nonexistent.key"}); }),
                       "/nonexistent"));
}

TEST(RemoteEngine, ServesOnAUnixSocket) {
  TempDir dir;
  Session s(tableFour());
  Server server(s, {.address = "unix:" + dir.file("engine.sock")});
  EXPECT_EQ(server.address(), "unix:" + dir.file("engine.sock"));
  Client c(server.address());
  Collector got;
  auto w = c.watch({.ports = {"threshold.image"}, .encoding = remote::ImageEncoding::Raw}, got.handler());
  c.set("threshold.value", "97");
  c.run();
  EXPECT_TRUE(got.waitForValue("threshold.image", [](const RemoteValue& v) { return sameImage(imageOf(v), thresholdOfFruits(97)); }));
}

TEST(RemoteEngine, ServesTlsWithTheCertificateGiven) {
  TempDir dir;
  const std::string key = dir.file("engine.key"), cert = dir.file("engine.pem");
  ChildProcess openssl("/usr/bin/openssl",
                       {"req", "-x509", "-newkey", "rsa:2048", "-nodes", "-keyout", key, "-out", cert, "-days", "1",
                        "-subj", "/CN=localhost", "-addext", "subjectAltName=DNS:localhost,IP:127.0.0.1"});
  ASSERT_EQ(openssl.wait(), 0);
  Session s(tableFour());
  Server server(s, {.address = "127.0.0.1:0", .token = "t", .tlsCertFile = cert, .tlsKeyFile = key});
  Client secure(server.address(), {.token = "t", .tlsRootCertFile = cert, .timeout = 5s});
  EXPECT_EQ(secure.net().text, s.text());
  Collector got;
  auto w = secure.watch({.ports = {"threshold.image"}, .encoding = remote::ImageEncoding::Raw}, got.handler());
  secure.run();
  EXPECT_TRUE(got.waitForValue("threshold.image", [](const RemoteValue& v) { return sameImage(imageOf(v), thresholdOfFruits(128)); }));
  // A client without TLS does not get through.
  EXPECT_EQ(kindThrownBy([&] { Client(server.address(), {.token = "t", .timeout = 1s}).net(); }), RemoteError::Kind::Unavailable);
  EXPECT_TRUE(contains(thrownBy([&] { Server half(s, {.address = "127.0.0.1:0", .tlsCertFile = cert}); }), "both"));
}

std::unique_ptr<Net> counterNet() {
  auto net = std::make_unique<Net>();
  net->addBlock("Test/Counter", "counter");
  return net;
}

TEST(RemoteEngine, ASlowWatcherGetsTheLatestValuesNotAQueue) {
  Session s(counterNet());
  Server server(s, {.address = "127.0.0.1:0"});
  Client c(server.address());
  Collector slow, limited;
  slow.onValue = [](const RemoteValue&) { std::this_thread::sleep_for(50ms); };
  auto w1 = c.watch({.ports = {"counter.count"}}, slow.handler());
  auto w2 = c.watch({.ports = {"counter.count"}, .maxRate = 20}, limited.handler());
  c.run(Client::RunMode::Continuously);
  ASSERT_TRUE(slow.waitFor([&] { return slow.values.size() >= 12; }));
  const std::uint64_t passes = c.stop();
  std::lock_guard l1(slow.m);
  std::lock_guard l2(limited.m);
  // Values are numbers that rise, each telling how many the engine left out before it.
  std::int64_t last = -1;
  std::uint64_t covered = 0;
  for (const RemoteValue& v : slow.values) {
    if (v.empty) continue;
    const double x = v.view("scalar").get<double>();
    EXPECT_GT(x, static_cast<double>(last));
    last = static_cast<std::int64_t>(x);
    covered += 1 + v.skipped;
  }
  EXPECT_GT(passes, 100u) << "the engine did not wait for its slow watcher";
  EXPECT_LT(slow.values.size() * 5, passes) << "old values were dropped, not queued";
  EXPECT_LE(covered, passes + 1);
  EXPECT_LT(limited.values.size() * 5, passes) << "at most 20 values a second";
  EXPECT_GE(limited.values.size(), 2u);
}

TEST(RemoteEngine, APassComesAsFewMessagesEachBoundedAndInOrder) {
  // Six images of 11.8 MB (raw, no shared memory) and a small one: more than one message may
  // hold (64 MiB), so they come in several, every value before the report of its pass.
  auto net = tableFour();
  const int big = net->addBlock("Geometry/Resize", "big");
  net->block(big)->setParamText("mode", "scale");
  net->block(big)->setParamText("fx", "4");
  net->block(big)->setParamText("fy", "4");
  ASSERT_TRUE(net->connect({net->blockByName("load")->id(), "image", big, "image"}).empty());
  for (const char* name : {"big2", "big3", "big4", "big5", "big6"}) {
    const int b = net->addBlock("Geometry/Resize", name);
    net->block(b)->setParamText("mode", "scale");
    net->block(b)->setParamText("fx", "1");
    net->block(b)->setParamText("fy", "1");
    ASSERT_TRUE(net->connect({big, "image", b, "image"}).empty());
  }
  Session s(std::move(net));
  Server server(s, {.address = "127.0.0.1:0"});
  Client c(server.address());
  std::mutex m;
  std::vector<std::string> order;
  cv::Mat bigImage;
  remote::WatchHandler h;
  h.value = [&](const RemoteValue& v) {
    std::lock_guard l(m);
    order.push_back(v.port);
    if (v.port == "big6.image") bigImage = imageOf(v);
  };
  h.pass = [&](const remote::RemotePass& p) {
    std::lock_guard l(m);
    order.push_back(p.running ? "pass" : "end");
  };
  auto w = c.watch({.passes = true,
                    .ports = {"big.image", "big2.image", "big3.image", "big4.image", "big5.image", "big6.image", "threshold.image"},
                    .encoding = remote::ImageEncoding::Raw},
                   h);
  c.run();
  const auto until = std::chrono::steady_clock::now() + 30s;
  for (;;) {
    {
      std::lock_guard l(m);
      if (!order.empty() && order.back() == "end") break;
    }
    ASSERT_LT(std::chrono::steady_clock::now(), until) << "no end report";
    std::this_thread::sleep_for(10ms);
  }
  std::lock_guard l(m);
  // (The values the stream started with, then the pass's.)
  ASSERT_GE(order.size(), 8u);
  EXPECT_EQ(std::vector<std::string>(order.end() - 8, order.end()),
            (std::vector<std::string>{"big.image", "big2.image", "big3.image", "big4.image", "big5.image", "big6.image",
                                      "threshold.image", "end"}));
  cv::Mat want;
  cv::resize(cv::imread(kFruits, cv::IMREAD_COLOR), want, {}, 4, 4, cv::INTER_LINEAR);
  EXPECT_TRUE(sameImage(bigImage, want));
}

TEST(RemoteEngine, ALongPassTellsWhichBlocksRunAndMirrorsEachValueAsItsBlockEnds) {
  // k -> slow (800 ms) -> after: k's value and "slow runs" reach a mirroring client while slow
  // still runs, well before the pass's report; after's value comes with the report.
  auto owned = std::make_unique<Net>();
  Net& net = *owned;
  const int k = net.addBlock("Test/Constant", "k");
  net.block(k)->setParamText("value", "7");
  const int slow = net.addBlock("Test/Delay", "slow");
  net.block(slow)->setParamText("ms", "800");
  const int after = net.addBlock("Test/Delay", "after");
  net.block(after)->setParamText("ms", "0");
  ASSERT_TRUE(net.connect({k, "value", slow, "a"}).empty());
  ASSERT_TRUE(net.connect({k, "value", after, "a"}).empty());
  ASSERT_TRUE(net.connect({slow, "out", after, "b"}).empty());
  Session s(std::move(owned));
  Server server(s, {.address = "127.0.0.1:0"});
  Client c(server.address());
  using Clock = std::chrono::steady_clock;
  std::mutex m;
  std::condition_variable cv;
  std::optional<Clock::time_point> kValueAt, slowRunningAt, slowDoneAt, endAt, afterValueAt;
  double kValue = 0;
  remote::WatchHandler h;
  h.value = [&](const RemoteValue& v) {
    std::lock_guard l(m);
    if (v.port == "k.value" && !v.empty) {
      kValueAt = Clock::now();
      kValue = v.toValue().get<double>();
    }
    if (v.port == "after.out" && !v.empty) afterValueAt = Clock::now();
  };
  h.progress = [&](const remote::RemoteProgress& p) {
    std::lock_guard l(m);
    for (const auto& b : p.blocks) {
      if (b.id == slow && b.status == BlockStatus::Running && !slowRunningAt) slowRunningAt = Clock::now();
      if (b.id == slow && b.status == BlockStatus::Done) slowDoneAt = Clock::now();
    }
  };
  h.pass = [&](const remote::RemotePass& p) {
    std::lock_guard l(m);
    if (!p.running) endAt = Clock::now();
    cv.notify_all();
  };
  auto w = c.watch({.passes = true, .encoding = remote::ImageEncoding::Raw, .mirror = true, .progress = true}, h);
  c.run();
  std::unique_lock l(m);
  ASSERT_TRUE(cv.wait_for(l, 20s, [&] { return endAt.has_value(); })) << "no end report";
  ASSERT_TRUE(kValueAt) << "the mirror never sent k's value";
  ASSERT_TRUE(slowRunningAt) << "no progress said that 'slow' runs";
  EXPECT_EQ(kValue, 7);
  // Both came while 'slow' slept (they are sent within about 100 ms of the pass's start): at
  // least 300 ms before the report.
  EXPECT_GE(*endAt - *kValueAt, 300ms);
  EXPECT_GE(*endAt - *slowRunningAt, 300ms);
  // 'slow' ended in the pass: its end comes in the report (or a progress just before it).
  EXPECT_TRUE(!slowDoneAt || *slowDoneAt <= *endAt);
  ASSERT_TRUE(afterValueAt) << "after's value never came";
  EXPECT_LE(*afterValueAt, *endAt);
}

TEST(RemoteEngine, GivesTheValuesOfAnyPortInsideSubNetsOnRequest) {
  // fruits -> gray -> segment (nets/subnets/otsu-threshold.inet: smoothing, then a threshold
  // whose level an inner feedback loop sweeps for the largest between-class variance).
  auto owned = std::make_unique<Net>();
  Net& net = *owned;
  const int load = net.addBlock("IO/LoadImage", "load");
  net.block(load)->setParamText("path", kFruits);
  const int gray = net.addBlock("Color/ConvertColor", "gray");
  const int segment = net.addBlock("Net/SubNet", "segment");
  net.block(segment)->setParamText("net", sourceDir() + "/nets/subnets/otsu-threshold.inet");
  ASSERT_TRUE(net.connect({load, "image", gray, "image"}).empty());
  ASSERT_EQ(net.connect({gray, "image", segment, "image"}), "");
  Session s(std::move(owned));
  Server server(s, {.address = "127.0.0.1:0"});
  Client c(server.address());
  Collector got;
  auto w = c.watch({.passes = true}, got.handler());
  c.run();
  ASSERT_TRUE(got.waitFor([&] { return !got.passes.empty() && !got.passes.back().running; }));
  ASSERT_EQ(got.passes.back().status, "done") << (got.passes.back().failures.empty() ? "" : got.passes.back().failures[0]);

  const std::vector<RemoteValue> v = c.values({"segment.mask", "segment/threshold.image", "segment/threshold.threshold"});
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[1].port, "segment/threshold.image");
  // The inner threshold's image is what the sub-net gives out, at Otsu's level.
  const cv::Mat mask = imageOf(v[0]), inner = imageOf(v[1]);
  EXPECT_TRUE(sameImage(inner, mask));
  cv::Mat g = grayOfFruits(), otsu;
  const double level = cv::threshold(g, otsu, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
  EXPECT_NEAR(v[2].toValue().get<double>(), level, 1.0);
  EXPECT_GT(cv::countNonZero(inner), 0);

  // Wildcards: every output of every block inside.
  std::set<std::string> ports;
  for (const RemoteValue& one : c.values({"segment/*.*"})) ports.insert(one.port);
  for (const char* p : {"segment/smooth.image", "segment/threshold.image", "segment/threshold.threshold",
                        "segment/variance.variance", "segment/image.out"})
    EXPECT_TRUE(ports.count(p)) << p;
  std::set<std::string> all;
  for (const RemoteValue& one : c.values({"*.*"})) all.insert(one.port);
  EXPECT_TRUE(all.count("gray.image") && all.count("segment.mask") && !all.count("segment/smooth.image"));

  // Names that name nothing, in the engine's words.
  auto refusal = [&](const std::string& port) { return thrownBy([&] { c.values({port}); }); };
  EXPECT_NE(refusal("nope/x.image").find("no block named 'nope' in the net"), std::string::npos);
  EXPECT_NE(refusal("gray/x.image").find("block 'gray' runs no net"), std::string::npos);
  EXPECT_NE(refusal("segment/threshold.nope").find("block 'segment/threshold' has no output 'nope' (its outputs: image"),
            std::string::npos);
  EXPECT_NE(refusal("segment/nope.image").find("no block named 'nope' in the net of 'segment'"), std::string::npos);
  EXPECT_NE(refusal("gray").find("must be BLOCK.PORT"), std::string::npos);
}

TEST(RemoteEngine, AnApplicationFeedsTheNetsInputsFromAnotherProcess) {
  auto owned = std::make_unique<Net>();
  Net& net = *owned;
  const int in = net.addBlock("Net/Input", "frame");
  net.block(in)->setParamText("name", "frame");
  net.block(in)->setParamText("type", "image");
  const int gray = net.addBlock("Color/ConvertColor", "gray");
  ASSERT_TRUE(net.connect({in, "out", gray, "image"}).empty());
  Session s(std::move(owned));
  Server server(s, {.address = "127.0.0.1:0"});
  Client c(server.address());
  Collector got;
  auto w = c.watch({.passes = true}, got.handler());
  const cv::Mat fruits = cv::imread(kFruits, cv::IMREAD_COLOR);
  for (int k = 0; k < 2; ++k) {
    const cv::Mat frame = k == 0 ? fruits : cv::Mat(fruits, cv::Rect(10, 20, 200, 100)).clone();
    c.setInput("frame", Value::make<cv::Mat>(type::Image, frame));
    const std::size_t before = got.passes.size();
    c.run();
    ASSERT_TRUE(got.waitFor([&] { return got.passes.size() > before && !got.passes.back().running; }));
    ASSERT_EQ(got.passes.back().status, "done");
    cv::Mat want;
    cv::cvtColor(frame, want, cv::COLOR_BGR2GRAY);
    EXPECT_TRUE(sameImage(imageOf(c.values({"gray.image"}).at(0)), want)) << "frame " << k;
  }
  EXPECT_NE(thrownBy([&] { c.setInput("nope", Value::make<double>(type::Double, 1.0)); })
                .find("the net has no input named 'nope' (its inputs: frame)"),
            std::string::npos);
}

TEST(RemoteEngine, EventsAndFailuresReachTheWatcher) {
  auto net = std::make_unique<Net>();
  const int k = net->addBlock("Test/Constant", "k");
  const int t = net->addBlock("Test/Throw", "boom");
  net->block(t)->setParamText("message", "the part is missing");
  ASSERT_EQ(net->connect({k, "value", t, "in"}), "");
  Session s(std::move(net));
  Server server(s, {.address = "127.0.0.1:0"});
  Client c(server.address());
  Collector got;
  auto w = c.watch({.events = true, .passes = true, .ports = {"boom.out"}}, got.handler());
  c.run();
  ASSERT_TRUE(got.waitFor([&] { return !got.passes.empty() && !got.passes.back().running; }));
  ASSERT_TRUE(got.waitFor([&] {
    for (const Event& e : got.events)
      if (e.level == LogLevel::Error && e.blockName == "boom" && contains(e.text, "the part is missing")) return true;
    return false;
  }));
  const remote::RemotePass& p = got.passes.front();
  EXPECT_EQ(p.status, "failed");
  ASSERT_EQ(p.failures.size(), 1u);
  EXPECT_TRUE(contains(p.failures[0], "boom: ")) << p.failures[0];
  for (const auto& b : p.blocks)
    if (b.name == "boom") {
      EXPECT_EQ(b.status, BlockStatus::Failed);
      EXPECT_TRUE(contains(b.message, "the part is missing")) << b.message;
    }
  for (const auto& b : c.net().blocks)
    if (b.name == "boom") {
      EXPECT_TRUE(contains(b.message, "the part is missing"));
    }
  EXPECT_TRUE(got.waitForValue("boom.out", [](const RemoteValue& v) { return v.empty && v.pass == 0; }));
}

TEST(RemoteEngine, FeedbackLoopsReportTheirOutcomeAndHistory) {
  // The Fig. 6 net: a sweep of the threshold for the largest Kapur entropy.
  Session s(sourceDir() + "/nets/entropy-threshold.inet");
  Session local(sourceDir() + "/nets/entropy-threshold.inet");
  const RunResult here = local.run();
  ASSERT_EQ(here.feedback.size(), 1u);
  Server server(s, {.address = "127.0.0.1:0"});
  Client c(server.address());
  Collector got;
  auto w = c.watch({.passes = true, .ports = {"threshold.history"}}, got.handler());
  c.run();
  ASSERT_TRUE(got.waitFor([&] { return !got.passes.empty() && !got.passes.back().running; }));
  const remote::RemotePass& p = got.passes.back();
  ASSERT_EQ(p.feedback.size(), 1u);
  EXPECT_EQ(p.feedback[0].block, "threshold");
  EXPECT_EQ(p.feedback[0].params, here.feedback[0].paramNames);
  EXPECT_EQ(p.feedback[0].chosen, here.feedback[0].chosen) << "the engine chose what a local run chooses";
  EXPECT_EQ(p.feedback[0].iterations, here.feedback[0].iterations);
  ASSERT_TRUE(p.feedback[0].criterion.has_value());
  EXPECT_DOUBLE_EQ(*p.feedback[0].criterion, *here.feedback[0].criterion);
  RemoteValue h;
  ASSERT_TRUE(got.waitForValue("threshold.history", [](const RemoteValue& v) { return !v.empty; }, &h));
  const Value table = h.view("table");
  ASSERT_FALSE(table.empty()) << "the history comes as a table";
  EXPECT_EQ(table.get<Table>().rows.size(), here.feedback[0].history.size()) << "one row per evaluation";
}

TEST(RemoteEngine, TheApplicationRunsTheNetWhileAClientTunesIt) {
  Session s(tableFour());
  Server server(s, {.address = "127.0.0.1:0"});
  Client c(server.address());
  std::atomic<bool> seen200{false};
  std::thread app([&] {
    for (int i = 0; i < 2000 && !seen200; ++i) {
      ASSERT_EQ(s.run().status, RunStatus::Done);
      seen200 = sameImage(s.output("threshold.image").get<cv::Mat>(), thresholdOfFruits(200));
      std::this_thread::sleep_for(2ms);
    }
  });
  std::this_thread::sleep_for(20ms);
  c.set("threshold.value", "200");
  app.join();
  EXPECT_TRUE(seen200) << "the application's next passes used the client's value";
  EXPECT_EQ(s.output("threshold.image").get<cv::Mat>().cols, 512);
  // The application's run and a client's run exclude each other.
  c.run(Client::RunMode::Continuously, 0, 5ms);
  EXPECT_THROW(s.run(), Error);
  EXPECT_EQ(kindThrownBy([&] { c.run(); }), RemoteError::Kind::Refused);
  c.stop();
  EXPECT_EQ(s.run().status, RunStatus::Done);
}

// --- Hostile requests: random and mutated bytes into every method ------------------------

grpc::Status rawCall(grpc::GenericStub& stub, const std::string& method, const std::string& bytes) {
  grpc::ClientContext ctx;
  ctx.set_deadline(std::chrono::system_clock::now() + (method.ends_with("Watch") ? 50ms : 1000ms));
  grpc::Slice slice(bytes);
  grpc::ByteBuffer request(&slice, 1), reply;
  std::promise<grpc::Status> done;
  stub.UnaryCall(&ctx, method, grpc::StubOptions(), &request, &reply, [&](grpc::Status st) { done.set_value(st); });
  return done.get_future().get();
}

TEST(RemoteEngine, SurvivesAThousandHostileRequests) {
  Session s(tableFour());
  Server server(s, {.address = "127.0.0.1:0", .maxMessageBytes = 1 << 20});
  auto channel = grpc::CreateChannel(server.address(), grpc::InsecureChannelCredentials());
  grpc::GenericStub stub(channel);
  const std::vector<std::string> methods = {"GetNet", "SetParameters", "ReplaceNet", "Run",       "Stop",
                                            "Watch",  "GetValues",     "SetInput",   "NoSuchMethod"};
  // Well-formed requests to mutate.
  namespace pb = imagenets::remote::v1;
  std::vector<std::string> seeds;
  {
    pb::SetParametersRequest r;
    auto* a = r.add_assignments();
    a->set_name("threshold.value");
    a->set_value("97");
    seeds.push_back(r.SerializeAsString());
    pb::ReplaceNetRequest rn;
    rn.set_text(s.text());
    seeds.push_back(rn.SerializeAsString());
    pb::RunRequest run;
    run.set_mode(pb::RunRequest::COUNT);
    run.set_count(3);
    seeds.push_back(run.SerializeAsString());
    pb::WatchRequest wr;
    wr.add_ports("threshold.image");
    wr.set_max_rate(5);
    wr.set_progress(true);
    wr.set_mirror(true);
    seeds.push_back(wr.SerializeAsString());
    pb::GetValuesRequest gv;
    gv.add_ports("threshold.image");
    gv.add_ports("*.*");
    gv.set_encoding(pb::RAW);
    seeds.push_back(gv.SerializeAsString());
    pb::SetInputRequest si;
    si.set_input("image");
    pb::View* view = si.mutable_value()->add_views();
    view->set_kind("image");
    pb::Image* img = view->mutable_image();
    img->set_width(4);
    img->set_height(3);
    img->set_channels(1);
    img->set_encoding(pb::RAW);
    img->set_data(std::string(12, '\x7f'));
    si.mutable_value()->set_type("image");
    seeds.push_back(si.SerializeAsString());
  }
  std::mt19937 rng(1);
  int answered = 0;
  for (int i = 0; i < 1000; ++i) {
    std::string bytes;
    if (i % 2 == 0) {
      bytes.resize(rng() % 200);
      for (char& ch : bytes) ch = static_cast<char>(rng());
    } else {
      bytes = seeds[rng() % seeds.size()];
      for (int flips = 1 + rng() % 8; flips > 0 && !bytes.empty(); --flips) bytes[rng() % bytes.size()] = static_cast<char>(rng());
      if (rng() % 4 == 0) bytes.resize(rng() % (bytes.size() + 1));
    }
    const std::string method = "/imagenets.remote.v1.Engine/" + methods[rng() % methods.size()];
    const grpc::Status st = rawCall(stub, method, bytes);
    answered += st.error_code() != grpc::StatusCode::UNAVAILABLE;
  }
  EXPECT_EQ(answered, 1000) << "the engine answered every request";
  Client c(server.address());
  c.stop();
  c.replaceNet(saveNetToString(*tableFour()));  // what the mutated nets that loaded made of it
  c.set("threshold.value", "97");
  c.run();
  Collector got;
  auto w = c.watch({.ports = {"threshold.image"}, .encoding = remote::ImageEncoding::Raw}, got.handler());
  EXPECT_TRUE(got.waitForValue("threshold.image", [](const RemoteValue& v) { return sameImage(imageOf(v), thresholdOfFruits(97)); }));
  // An oversized request is refused by size, before it is read.
  EXPECT_EQ(kindThrownBy([&] { c.replaceNet(std::string(2 << 20, 'x')); }), RemoteError::Kind::Refused);
}

}  // namespace
}  // namespace inet::test
