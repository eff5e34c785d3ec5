// Record and replay in the ROS 1 bag format: every supported type through IO/Record and back
// through IO/Replay (payloads and stamps); rosbag's own tool reads the file; inet-run --record
// then --replay gives byte-equal outputs with the same stamps; a recording killed with SIGKILL
// keeps all but its last second after 'rosbag reindex'; real-time pace, start and loop; and the
// bad bags: truncated, not a bag, missing, without the topic asked for.

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <cstring>
#include <fstream>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>

#include "BlockHarness.h"
#include "TestUtil.h"
#include "logicnet/CameraModel.h"
#include "logicnet/Payloads.h"
#include "logicnet/PointCloud.h"
#include "logicnet/Pose.h"
#include "logicnet/RobotModel.h"

extern char** environ;

using namespace inet;
using namespace inet::test;

namespace {

std::string run(const std::string& cmd, int* status = nullptr) {
  FILE* f = popen((cmd + " 2>&1").c_str(), "r");
  std::string out;
  char buf[1024];
  while (f && fgets(buf, sizeof buf, f)) out += buf;
  int s = f ? pclose(f) : -1;
  if (status) *status = s;
  return out;
}

Value stamped(Value v, std::int64_t ns, std::uint64_t seq) {
  v.setStamp(Stamp{ns, seq});
  return v;
}

/// `rosbag info --yaml` of a bag, or "" when the tool is not there.
std::string rosbagInfo(const std::string& bag) { return run("rosbag info --yaml " + bag); }

double yamlNumber(const std::string& yaml, const std::string& key) {
  auto at = yaml.find("\n" + key + ":");
  if (at == std::string::npos) at = yaml.find(key + ":");
  if (at == std::string::npos) return NAN;
  return std::atof(yaml.c_str() + yaml.find(':', at) + 1);
}

}  // namespace

TEST(Bag, EveryTypeRoundTripsWithItsStamp) {
  TempDir t;
  const std::string file = t.file("all.bag");
  cv::Mat bgr(48, 64, CV_8UC3), gray(48, 64, CV_8UC1), depth(48, 64, CV_32FC1), u16(48, 64, CV_16UC1);
  cv::randu(bgr, 0, 256);
  cv::randu(gray, 0, 256);
  cv::randu(depth, 0.1, 5.0);
  cv::randu(u16, 0, 65535);
  CameraModel cam;
  cam.K = cv::Matx33d(500, 0, 319.5, 0, 505, 239.5, 0, 0, 1);
  cam.distortion = (cv::Mat_<double>(1, 5) << -0.2, 0.05, 0.001, -0.002, 0.01);
  cam.imageSize = cv::Size(640, 480);
  Pose pose = Pose::Identity();
  pose.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(0.1, -0.2, 0.3);
  PointCloud cloud;
  for (int i = 0; i < 100; ++i) {
    pcl::PointXYZRGB p;
    p.x = 0.01f * i, p.y = -0.02f * i, p.z = 1.0f + 0.001f * i;
    p.r = static_cast<std::uint8_t>(i), p.g = static_cast<std::uint8_t>(2 * i), p.b = 7;
    cloud.push_back(p);
  }
  Harness arm("Robot/LoadRobot");
  arm.set("path", sourceDir() + "/nets/robots/imagenets-arm.urdf");
  ASSERT_TRUE(arm.run()) << arm.error();
  RobotModel robot = arm.out<RobotModel>("robot");
  std::vector<double> q(robot.movable.size(), 0.0);
  q[2] = 0.4;
  robot.pose(q);

  const std::int64_t t0 = 1'797'000'000'123'456'789;
  {
    Harness rec("IO/Record");
    rec.set("file", file).set("inputs", std::string("bgr, gray, depth, u16, camera, pose, cloud, robot, numbers, real, "
                                                     "integer, flag, text, first"));
    rec.inputValue("bgr", stamped(Value::make<cv::Mat>(type::Image, bgr), t0, 7));
    rec.inputValue("gray", stamped(Value::make<cv::Mat>(type::Image, gray), t0 + 1, 8));
    rec.inputValue("depth", stamped(Value::make<cv::Mat>(type::Image, depth), t0 + 2, 9));
    rec.inputValue("u16", Value::make<cv::Mat>(type::Image, u16));  // unstamped
    rec.inputValue("camera", stamped(Value::make<CameraModel>(type::Camera, cam), t0, 7));
    rec.inputValue("pose", stamped(Value::make<Pose>(type::Pose, pose), t0, 7));
    rec.inputValue("cloud", stamped(Value::make<PointCloud>(type::PointCloud, cloud), t0, 7));
    rec.inputValue("robot", stamped(Value::make<RobotModel>(type::Robot, robot), t0, 7));
    rec.inputValue("numbers", Value::make<Numbers>(type::Numbers, Numbers{1.5, -2, 1e-300}));
    rec.inputValue("real", Value::make<double>(type::Double, 3.25));
    rec.inputValue("integer", Value::make<std::int64_t>(type::Int, -42));
    rec.inputValue("flag", Value::make<bool>(type::Bool, true));
    rec.inputValue("text", Value::make<std::string>(type::String, "a b\nc"));
    rec.inputValue("first", stamped(Value::make<cv::Mat>(type::Image, gray), 0, 0));  // stamped at exactly 0
    ASSERT_TRUE(rec.run()) << rec.error();
    EXPECT_EQ(rec.number("messages"), 14);
    EXPECT_EQ(rec.out<std::string>("file"), file);
    rec.block().reset();  // the bag is complete
  }
  Harness rep("IO/Replay");
  rep.set("file", file);
  ASSERT_EQ(rep.block().outputs().size(), 14u);
  ASSERT_TRUE(rep.run()) << rep.error();
  auto img = [&](const char* port) { return rep.out<cv::Mat>(port); };
  EXPECT_EQ(cv::norm(img("bgr"), bgr, cv::NORM_INF), 0);
  EXPECT_EQ(img("gray").type(), CV_8UC1);
  EXPECT_EQ(cv::norm(img("gray"), gray, cv::NORM_INF), 0);
  EXPECT_EQ(img("depth").type(), CV_32FC1);
  EXPECT_EQ(cv::norm(img("depth"), depth, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(img("u16"), u16, cv::NORM_INF), 0);
  EXPECT_EQ(rep.output("bgr").stamp(), (Stamp{t0, 7}));
  EXPECT_EQ(rep.output("depth").stamp(), (Stamp{t0 + 2, 9}));
  EXPECT_FALSE(rep.output("u16").stamp().valid());
  EXPECT_EQ(rep.output("first").stamp(), (Stamp{0, 0})) << "a stamp of 0 ns stays a stamp";
  const CameraModel& c = rep.out<CameraModel>("camera");
  EXPECT_EQ(cv::norm(cv::Mat(c.K), cv::Mat(cam.K), cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(c.distortion, cam.distortion, cv::NORM_INF), 0);
  EXPECT_EQ(c.imageSize, cam.imageSize);
  EXPECT_TRUE(rep.out<Pose>("pose").isApprox(pose, 1e-12));
  const PointCloud& back = rep.out<PointCloud>("cloud");
  ASSERT_EQ(back.size(), cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    EXPECT_EQ(back[i].x, cloud[i].x);
    EXPECT_EQ(back[i].z, cloud[i].z);
    EXPECT_EQ(back[i].rgba, cloud[i].rgba);
  }
  EXPECT_EQ(rep.out<Numbers>("robot"), Numbers(q.begin(), q.end())) << "a JointState comes back as its positions";
  EXPECT_EQ(rep.out<Numbers>("numbers"), (Numbers{1.5, -2, 1e-300}));
  EXPECT_EQ(rep.number("real"), 3.25);
  EXPECT_EQ(rep.number("integer"), -42);
  EXPECT_EQ(rep.out<bool>("flag"), true);
  EXPECT_EQ(rep.out<std::string>("text"), "a b\nc");
  // A headerless value takes the stamp of a stamped message of the same instant.
  EXPECT_TRUE(rep.output("real").stamp().valid());
  EXPECT_TRUE(rep.result().endOfStream);
}

TEST(Bag, RosbagsOwnToolReadsTheRecording) {
  TempDir t;
  const std::string file = t.file("tool.bag");
  {
    Harness rec("IO/Record");
    rec.set("file", file).set("inputs", std::string("image, value")).set("topics", std::string("/camera/image_raw, /value"));
    for (int i = 0; i < 3; ++i) {
      rec.inputValue("image", stamped(Value::make<cv::Mat>(type::Image, cv::Mat(30, 40, CV_8UC3, cv::Scalar(i, 2, 3))), 1000 + i, i));
      rec.inputValue("value", Value::make<double>(type::Double, i * 0.5));
      ASSERT_TRUE(rec.run()) << rec.error();
    }
    rec.block().reset();
  }
  std::string info = rosbagInfo(file);
  ASSERT_NE(info.find("messages: 6"), std::string::npos) << info;
  EXPECT_NE(info.find("topic: /camera/image_raw"), std::string::npos) << info;
  EXPECT_NE(info.find("type: sensor_msgs/Image"), std::string::npos) << info;
  EXPECT_NE(info.find("topic: /value"), std::string::npos) << info;
  EXPECT_NE(info.find("type: std_msgs/Float64"), std::string::npos) << info;
  EXPECT_NE(info.find("indexed: True"), std::string::npos) << info;
}

TEST(Bag, InetRunReplayOfItsRecordingGivesByteEqualOutputsAndStamps) {
  TempDir t;
  std::string net = t.write("thr.inet", R"(<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="IO/VideoFile" name="video">
    <param name="path">)" + kData + R"(/vtest.avi</param>
  </block>
  <block id="2" type="Color/ConvertColor" name="gray">
    <param name="conversion">bgr2gray</param>
  </block>
  <block id="3" type="Segmentation/Threshold" name="threshold">
    <param name="value">100</param>
  </block>
  <link from="1" out="image" to="2" in="image"/>
  <link from="2" out="image" to="3" in="image"/>
</inet>
)");
  const std::string bag = t.file("run.bag");
  int status = 0;
  std::string a = run(std::string(INET_RUN) + " " + net + " --frames 6 --record " + bag + " --save threshold.image=" +
                          t.file("a%d.png") + " --print threshold.image --print video.index --quiet",
                      &status);
  ASSERT_EQ(status, 0) << a;
  std::string b = run(std::string(INET_RUN) + " " + net + " --replay " + bag + " --save threshold.image=" +
                          t.file("b%d.png") + " --print threshold.image --print video.index --quiet",
                      &status);
  ASSERT_EQ(status, 0) << b;
  EXPECT_EQ(a, b) << "the same values with the same stamps, pass by pass";
  for (int i = 0; i < 6; ++i) {
    cv::Mat x = cv::imread(t.file("a" + std::to_string(i) + ".png"), cv::IMREAD_UNCHANGED);
    cv::Mat y = cv::imread(t.file("b" + std::to_string(i) + ".png"), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(x.empty());
    ASSERT_EQ(x.size(), y.size());
    EXPECT_EQ(cv::norm(x, y, cv::NORM_INF), 0) << "frame " << i;
  }
  EXPECT_NE(b.find("[t=0.500000000 s #5]"), std::string::npos) << b;
  // The replay ends with the recording: six passes, no more.
  EXPECT_EQ(std::count(b.begin(), b.end(), '\n'), 12) << b;
}

TEST(Bag, AKilledRecordingKeepsAllButItsLastSecond) {
  TempDir t;
  std::string net = t.write("live.inet", R"(<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="IO/GStreamerSource" name="camera">
    <param name="pipeline">videotestsrc is-live=true pattern=ball ! video/x-raw,width=160,height=120,framerate=30/1</param>
  </block>
</inet>
)");
  const std::string bag = t.file("killed.bag");
  std::vector<std::string> args{INET_RUN, net, "--record", bag, "--quiet"};
  std::vector<char*> argv;
  for (auto& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, INET_RUN, nullptr, nullptr, argv.data(), environ), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(3500));
  const double killedAt =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status));
  // Unindexed: refused with the advice to reindex.
  {
    Harness h("IO/Replay");
    h.set("file", bag);
    EXPECT_FALSE(h.run());
    EXPECT_TRUE(contains(h.error(), "rosbag reindex " + bag)) << h.error();
  }
  std::filesystem::create_directories(t.path / "fixed");
  std::string out = run("rosbag reindex --output-dir " + t.path.string() + "/fixed " + bag, &status);
  ASSERT_EQ(status, 0) << out;
  const std::string fixed = t.path.string() + "/fixed/killed.bag";
  std::string info = rosbagInfo(fixed);
  const double end = yamlNumber(info, "end"), start = yamlNumber(info, "start");
  const double messages = yamlNumber(info, "messages");
  EXPECT_GE(end, killedAt - 1.0) << info;
  EXPECT_GT(messages, 30) << info;
  // Every recovered frame plays back, in order.
  Harness h("IO/Replay");
  h.set("file", fixed);
  const auto topics = h.block().outputs().size();  // the image and the source's other outputs
  ASSERT_GE(topics, 1u);
  h.set("topics", std::string("image=/camera/image"));
  int frames = 0;
  std::uint64_t lastSeq = 0;
  for (; frames < 1000; ++frames) {
    ASSERT_TRUE(h.run()) << h.error();
    std::uint64_t seq = h.output("image").stamp().seq;
    if (frames) {
      EXPECT_EQ(seq, lastSeq + 1);
    }
    lastSeq = seq;
    if (h.result().endOfStream) break;
  }
  // Every output of every frame (the last frame may have lost its last outputs).
  EXPECT_NEAR(frames + 1, messages / static_cast<double>(topics), 1.0);
  std::cout << "killed at " << killedAt - start << " s of recording; recovered up to " << end - start << " s, "
            << frames + 1 << " frames\n";
}

TEST(Bag, RealTimeStartAndLoop) {
  TempDir t;
  const std::string file = t.file("paced.bag");
  {
    Harness rec("IO/Record");
    rec.set("file", file).set("inputs", std::string("n"));
    for (int i = 0; i < 6; ++i) {
      rec.inputValue("n", stamped(Value::make<Numbers>(type::Numbers, Numbers{double(i)}), 0, i));
      ASSERT_TRUE(rec.run()) << rec.error();
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    rec.block().reset();
  }
  Harness rep("IO/Replay");
  rep.set("file", file).set("rate", std::string("realtime"));
  auto t0 = std::chrono::steady_clock::now();
  std::vector<double> seen;
  for (int i = 0; i < 6; ++i) {
    ASSERT_TRUE(rep.run()) << rep.error();
    seen.push_back(rep.out<Numbers>("n")[0]);
  }
  double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(seen, (std::vector<double>{0, 1, 2, 3, 4, 5}));
  EXPECT_GE(took, 0.45) << "five gaps of 0.1 s at the recorded pace";
  EXPECT_TRUE(rep.result().endOfStream);
  // From 0.25 s on: the fourth message first; looping starts over after the last.
  Harness from("IO/Replay");
  from.set("file", file).set("start", 0.25).set("loop", true);
  seen.clear();
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(from.run()) << from.error();
    seen.push_back(from.out<Numbers>("n")[0]);
  }
  EXPECT_EQ(seen, (std::vector<double>{3, 4, 5, 3, 4}));
}

TEST(Bag, BadBagsAndTopicsAreNamed) {
  TempDir t;
  const std::string good = t.file("good.bag");
  {
    Harness rec("IO/Record");
    rec.set("file", good).set("inputs", std::string("image"));
    for (int i = 0; i < 20; ++i) {
      rec.inputValue("image", stamped(Value::make<cv::Mat>(type::Image, cv::Mat(200, 200, CV_8UC3, cv::Scalar::all(i))), i, i));
      ASSERT_TRUE(rec.run()) << rec.error();
    }
    rec.block().reset();
  }
  auto problem = [](const std::string& file, const std::string& topics = "") {
    Harness h("IO/Replay");
    h.set("topics", topics).set("file", file);
    std::vector<std::string> p;
    h.block().validate(p);
    EXPECT_FALSE(h.run());
    return p.empty() ? std::string() : p.front();
  };
  // Truncated: the first half of a good bag.
  {
    std::ifstream in(good, std::ios::binary);
    std::string data((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(t.file("half.bag"), std::ios::binary) << data.substr(0, data.size() / 2);
  }
  std::string p = problem(t.file("half.bag"));
  EXPECT_TRUE(contains(p, "cannot read bag '" + t.file("half.bag") + "'")) << p;
  EXPECT_TRUE(contains(p, "rosbag reindex")) << p;
  // A record that says it is larger than the file (rosbag would allocate what it says first).
  {
    std::ifstream in(good, std::ios::binary);
    std::string data((std::istreambuf_iterator<char>(in)), {});
    const std::uint32_t huge = 0x7fffffff;
    std::memcpy(data.data() + 13, &huge, 4);  // the header length of the first record, after "#ROSBAG V2.0\n"
    std::ofstream(t.file("lies.bag"), std::ios::binary) << data;
  }
  p = problem(t.file("lies.bag"));
  EXPECT_TRUE(contains(p, "cannot read bag '" + t.file("lies.bag") + "'")) << p;
  EXPECT_TRUE(contains(p, "the record at byte 13 has a header of 2147483647 bytes, more than the file holds")) << p;
  t.write("text.bag", "this is not a bag\n");
  p = problem(t.file("text.bag"));
  EXPECT_TRUE(contains(p, "cannot read bag '" + t.file("text.bag") + "': it is not a ROS 1 bag")) << p;
  p = problem(t.file("none.bag"));
  EXPECT_TRUE(contains(p, "cannot read bag '" + t.file("none.bag") + "': no such file")) << p;
  p = problem(good, "/camera/depth");
  EXPECT_TRUE(contains(p, "has no topic '/camera/depth'; its topics are /image (sensor_msgs/Image)")) << p;
  // The rest of a net runs: a replay that cannot read its bag fails alone.
  Net net;
  int r = net.addBlock("IO/Replay", "replay");
  net.block(r)->setParam("file", t.file("none.bag"));
  int c = net.addBlock("Test/Constant", "c");
  (void)c;
  Executor ex(net);
  RunResult res = ex.run();
  EXPECT_EQ(res.status, RunStatus::Invalid);
  EXPECT_TRUE(contains(allProblems(res.problems), "replay")) << allProblems(res.problems);
}

TEST(Bag, ARecordingNeverOverwritesAnEarlierOneUnlessTold) {
  TempDir t;
  const std::string file = t.file("take.bag");
  for (int take = 0; take < 2; ++take) {
    Harness rec("IO/Record");
    rec.set("file", file).set("inputs", std::string("value"));
    rec.inputValue("value", Value::make<double>(type::Double, take));
    ASSERT_TRUE(rec.run()) << rec.error();
    EXPECT_EQ(rec.out<std::string>("file"), take == 0 ? file : t.file("take-1.bag"));
  }
  EXPECT_TRUE(std::filesystem::exists(t.file("take-1.bag")));
  Harness over("IO/Record");
  over.set("file", file).set("inputs", std::string("value")).set("existing", std::string("replace"));
  over.inputValue("value", Value::make<double>(type::Double, 9));
  ASSERT_TRUE(over.run()) << over.error();
  EXPECT_EQ(over.out<std::string>("file"), file);
  // A type without a message is skipped with a warning, the others are recorded.
  EventLog log;
  Harness skip("IO/Record", RunOptions{.log = &log});
  skip.set("file", t.file("skip.bag")).set("inputs", std::string("value, table"));
  skip.inputValue("value", Value::make<double>(type::Double, 1));
  skip.inputValue("table", Value::make<Table>(type::Table, Table{}));
  ASSERT_TRUE(skip.run()) << skip.error();
  EXPECT_EQ(skip.number("messages"), 1);
  bool warned = false;
  for (const auto& e : log.events()) warned = warned || (e.level == LogLevel::Warning && contains(e.text, "input 'table'"));
  EXPECT_TRUE(warned);
}
