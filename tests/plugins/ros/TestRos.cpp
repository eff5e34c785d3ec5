// The ros plug-in against ROS's own command-line tools: what `rostopic pub` publishes arrives
// in Ros/Subscribe converted exactly (types, encodings, stamps, frames); what Ros/Publish sends
// is what `rostopic echo` prints; images, clouds and compressed images cross to another node
// (inet-run, another process) exactly; a message of a wrong encoding, size or type fails its
// pass naming the topic and the next pass goes on; a master restarted under a running node gets
// its topics registered again; tf2 transforms are looked up at a value's stamp. Every test runs
// in the network namespace of its process (RosTestMain.cpp) with a master of its own.

#include <gtest/gtest.h>


#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <pcl/io/pcd_io.h>

#include <chrono>
#include <atomic>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include "BlockHarness.h"
#include "ChildProcess.h"
#include "RosNamespace.h"
#include "TestUtil.h"
#include "logicnet/CameraModel.h"
#include "logicnet/Payloads.h"
#include "logicnet/PointCloud.h"
#include "logicnet/Pose.h"

using namespace inet;
using namespace inet::test;
using namespace std::chrono_literals;

namespace {

/// `rostopic pub -r RATE TOPIC TYPE YAML`, until it is destroyed.
std::unique_ptr<ChildProcess> rostopicPub(const std::string& topic, const std::string& type, const std::string& yaml,
                                          int rate = 5) {
  return std::make_unique<ChildProcess>("/usr/bin/rostopic",
                                        std::vector<std::string>{"pub", "-r", std::to_string(rate), topic, type, yaml},
                                        true);
}

/// What `rostopic echo -n 1 TOPIC` prints (bounded in time).
std::string rostopicEchoOnce(ChildProcess& echo) {
  std::string all, line;
  while (echo.readLine(line, 20s)) all += line + "\n";
  echo.wait(5s);
  return all;
}

std::unique_ptr<ChildProcess> rostopicEcho(const std::string& topic) {
  return std::make_unique<ChildProcess>("/usr/bin/rostopic", std::vector<std::string>{"echo", "-n", "1", topic}, true);
}

/// The number after "KEY: " in rostopic's YAML, from `from` on.
double yamlNumber(const std::string& yaml, const std::string& key, std::size_t from = 0) {
  const auto at = yaml.find(key + ": ", from);
  if (at == std::string::npos) return NAN;
  return std::atof(yaml.c_str() + at + key.size() + 2);
}

std::string yamlText(const std::string& yaml, const std::string& key) {
  const auto at = yaml.find(key + ": ");
  if (at == std::string::npos) return "?";
  std::string v = yaml.substr(at + key.size() + 2, yaml.find('\n', at) - at - key.size() - 2);
  if (v.size() >= 2 && (v.front() == '"' || v.front() == '\'')) v = v.substr(1, v.size() - 2);
  return v;
}

std::string listOf(const std::vector<int>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s + "]";
}

std::vector<int> bytesOf(const cv::Mat& m) {
  cv::Mat c = m.isContinuous() ? m : m.clone();
  return std::vector<int>(c.data, c.data + c.total() * c.elemSize());
}

// (Harnesses are held by pointer: a net's executor refers to it, so neither may move.)
std::unique_ptr<Harness> subscriber(const std::string& topic, const std::string& type, double timeout = 20) {
  auto h = std::make_unique<Harness>("Ros/Subscribe");
  h->set("topic", topic).set("type", type).set("timeout", timeout);
  return h;
}

}  // namespace

class Ros : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const char* why = std::getenv("INET_ROS_TEST_NO_NETNS")) GTEST_FAIL() << why;
    startMaster();
  }
  void startMaster() {
    master_ = startRosMaster();
    ASSERT_TRUE(master_) << "rosmaster (package ros-core) did not start and answer within 20 s";
  }
  void stopMaster() {
    master_->signal(SIGINT);
    if (master_->wait(10s) < 0) master_->signal(SIGKILL), master_->wait(5s);
    master_.reset();
  }
  std::unique_ptr<ChildProcess> master_;
};

TEST_F(Ros, SubscribeTakesWhatRostopicPublishesExactly) {
  // Every publisher first (each is a Python program that takes a moment to start).
  cv::Mat png(3, 4, CV_8UC3);
  cv::randu(png, 0, 256);
  std::vector<std::uint8_t> pngBytes;
  ASSERT_TRUE(cv::imencode(".png", png, pngBytes));
  std::vector<int> pngList(pngBytes.begin(), pngBytes.end());
  cv::Mat bayer(4, 6, CV_8UC1);
  cv::randu(bayer, 0, 256);
  const std::string header = "header: {seq: 0, stamp: {secs: 7, nsecs: 250}, frame_id: 'cam'}";
  std::vector<std::unique_ptr<ChildProcess>> pubs;
  pubs.push_back(rostopicPub("/s", "std_msgs/String", "data: 'hello ros'"));
  pubs.push_back(rostopicPub("/f", "std_msgs/Float64", "data: 2.5"));
  pubs.push_back(rostopicPub("/i", "std_msgs/Int64", "data: -42"));
  pubs.push_back(rostopicPub("/b", "std_msgs/Bool", "data: true"));
  pubs.push_back(rostopicPub("/n", "std_msgs/Float64MultiArray", "{layout: {dim: [], data_offset: 0}, data: [1.5, -2.0, 3.0]}"));
  pubs.push_back(rostopicPub("/pose", "geometry_msgs/PoseStamped",
                             "{" + header + ", pose: {position: {x: 1.0, y: 2.0, z: 3.0}, orientation: {x: 0.0, y: 0.0, "
                             "z: 0.24740395925452294, w: 0.9689124217106447}}}"));
  pubs.push_back(rostopicPub("/joints", "sensor_msgs/JointState",
                             "{" + header + ", name: ['pan', 'tilt'], position: [0.1, -0.2], velocity: [], effort: []}"));
  pubs.push_back(rostopicPub("/info", "sensor_msgs/CameraInfo",
                             "{" + header + ", height: 480, width: 640, distortion_model: 'plumb_bob', "
                             "D: [-0.2, 0.05, 0.001, -0.002, 0.01], K: [500.0, 0.0, 320.0, 0.0, 505.0, 240.0, 0.0, 0.0, 1.0], "
                             "R: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0], "
                             "P: [500.0, 0.0, 320.0, 0.0, 0.0, 505.0, 240.0, 0.0, 0.0, 0.0, 1.0, 0.0]}"));
  pubs.push_back(rostopicPub("/rgb", "sensor_msgs/Image",
                             "{" + header + ", height: 2, width: 2, encoding: 'rgb8', is_bigendian: 0, step: 6, "
                             "data: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}"));
  pubs.push_back(rostopicPub("/mono16", "sensor_msgs/Image",
                             "{" + header + ", height: 1, width: 2, encoding: 'mono16', is_bigendian: 0, step: 4, "
                             "data: [1, 2, 3, 4]}"));
  pubs.push_back(rostopicPub("/bayer", "sensor_msgs/Image",
                             "{" + header + ", height: 4, width: 6, encoding: 'bayer_rggb8', is_bigendian: 0, step: 6, "
                             "data: " + listOf(bytesOf(bayer)) + "}"));
  pubs.push_back(rostopicPub("/png", "sensor_msgs/CompressedImage",
                             "{" + header + ", format: 'bgr8; png compressed bgr8', data: " + listOf(pngList) + "}"));
  for (auto& p : pubs) ASSERT_TRUE(p->started());

  {
    auto h = subscriber("/s", "std_msgs/String");
    ASSERT_TRUE(h->run()) << h->error();
    EXPECT_EQ(h->out<std::string>("value"), "hello ros");
    EXPECT_TRUE(h->output("value").stamp().valid()) << "a headerless message is stamped when it arrives";
  }
  {
    auto h = subscriber("/f", "std_msgs/Float64");
    ASSERT_TRUE(h->run()) << h->error();
    EXPECT_EQ(h->out<double>("value"), 2.5);
  }
  {
    auto h = subscriber("/i", "std_msgs/Int64");
    ASSERT_TRUE(h->run()) << h->error();
    EXPECT_EQ(h->out<std::int64_t>("value"), -42);
  }
  {
    auto h = subscriber("/b", "std_msgs/Bool");
    ASSERT_TRUE(h->run()) << h->error();
    EXPECT_TRUE(h->out<bool>("value"));
  }
  {
    auto h = subscriber("/n", "std_msgs/Float64MultiArray");
    ASSERT_TRUE(h->run()) << h->error();
    EXPECT_EQ(h->out<Numbers>("value"), (Numbers{1.5, -2.0, 3.0}));
  }
  {
    auto h = subscriber("/pose", "geometry_msgs/PoseStamped");
    ASSERT_TRUE(h->run()) << h->error();
    const Pose& p = h->out<Pose>("value");
    Pose truth = Pose::Identity();
    truth.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    truth.translation() = Eigen::Vector3d(1, 2, 3);
    EXPECT_TRUE(p.isApprox(truth, 1e-12)) << p.matrix();
    EXPECT_EQ(h->output("value").stamp().ns, 7'000'000'250);
    EXPECT_EQ(h->out<std::string>("frame"), "cam");
  }
  {
    auto h = subscriber("/joints", "sensor_msgs/JointState");
    ASSERT_TRUE(h->run()) << h->error();
    EXPECT_EQ(h->out<Numbers>("value"), (Numbers{0.1, -0.2}));
  }
  {
    auto h = subscriber("/info", "sensor_msgs/CameraInfo");
    ASSERT_TRUE(h->run()) << h->error();
    const CameraModel& c = h->out<CameraModel>("value");
    EXPECT_EQ(c.imageSize, cv::Size(640, 480));
    EXPECT_EQ(c.K, cv::Matx33d(500, 0, 320, 0, 505, 240, 0, 0, 1));
    ASSERT_EQ(c.distortion.total(), 5u);
    EXPECT_EQ(c.distortion.at<double>(0), -0.2);
    EXPECT_EQ(c.distortion.at<double>(4), 0.01);
  }
  {
    auto h = subscriber("/rgb", "sensor_msgs/Image");
    ASSERT_TRUE(h->run()) << h->error();
    const cv::Mat& m = h->out<cv::Mat>("value");
    ASSERT_EQ(m.type(), CV_8UC3);
    ASSERT_EQ(m.size(), cv::Size(2, 2));
    EXPECT_EQ(m.at<cv::Vec3b>(0, 0), cv::Vec3b(3, 2, 1)) << "rgb8 arrives as BGR";
    EXPECT_EQ(m.at<cv::Vec3b>(1, 1), cv::Vec3b(12, 11, 10));
    EXPECT_EQ(h->output("value").stamp().ns, 7'000'000'250);
  }
  {
    auto h = subscriber("/mono16", "sensor_msgs/Image");
    ASSERT_TRUE(h->run()) << h->error();
    const cv::Mat& m = h->out<cv::Mat>("value");
    ASSERT_EQ(m.type(), CV_16UC1);
    EXPECT_EQ(m.at<std::uint16_t>(0, 0), 0x0201);
    EXPECT_EQ(m.at<std::uint16_t>(0, 1), 0x0403);
  }
  {
    auto h = subscriber("/bayer", "sensor_msgs/Image");
    ASSERT_TRUE(h->run()) << h->error();
    cv::Mat truth;
    cv::cvtColor(bayer, truth, cv::COLOR_BayerBG2BGR);  // OpenCV's name of the RGGB pattern
    const cv::Mat& m = h->out<cv::Mat>("value");
    ASSERT_EQ(m.type(), CV_8UC3);
    EXPECT_EQ(cv::norm(m, truth, cv::NORM_INF), 0.0);
  }
  {
    auto h = subscriber("/png", "sensor_msgs/CompressedImage");
    ASSERT_TRUE(h->run()) << h->error();
    const cv::Mat& m = h->out<cv::Mat>("value");
    ASSERT_EQ(m.type(), CV_8UC3);
    EXPECT_EQ(cv::norm(m, png, cv::NORM_INF), 0.0);
  }
}

TEST_F(Ros, PublishSendsWhatRostopicEchoPrints) {
  auto publish = [](const std::string& topic, Value v, const std::string& images = "raw") {
    auto h = std::make_unique<Harness>("Ros/Publish");
    h->set("topic", topic).set("latch", true).set("frame", std::string("cam")).set("images", images);
    h->inputValue("value", std::move(v));
    EXPECT_TRUE(h->run()) << h->error();
    return h;
  };
  cv::Mat bgr(2, 2, CV_8UC3);
  for (int i = 0; i < 12; ++i) bgr.data[i] = static_cast<std::uint8_t>(10 + i);
  Value image = Value::make<cv::Mat>(type::Image, bgr);
  image.setStamp(Stamp{42'000'000'007, 3});
  Pose pose = Pose::Identity();
  pose.translation() = Eigen::Vector3d(0.5, -1.5, 2.25);
  CameraModel cam;
  cam.K = cv::Matx33d(600, 0, 319.5, 0, 610, 239.5, 0, 0, 1);
  cam.imageSize = cv::Size(640, 480);
  // Latched: each echo gets the message when it connects. The harnesses stay alive (their
  // publishers with them) until every echo has printed.
  std::vector<std::unique_ptr<Harness>> hs;
  hs.push_back(publish("/text", Value::make<std::string>(type::String, "hello")));
  hs.push_back(publish("/real", Value::make<double>(type::Double, -0.125)));
  hs.push_back(publish("/image", image));
  hs.push_back(publish("/pose", Value::make<Pose>(type::Pose, pose)));
  hs.push_back(publish("/camera", Value::make<CameraModel>(type::Camera, cam)));
  hs.push_back(publish("/numbers", Value::make<Numbers>(type::Numbers, Numbers{1, 2.5})));
  auto text = rostopicEcho("/text"), real = rostopicEcho("/real"), img = rostopicEcho("/image"),
       ps = rostopicEcho("/pose"), camera = rostopicEcho("/camera"), numbers = rostopicEcho("/numbers");

  EXPECT_EQ(yamlText(rostopicEchoOnce(*text), "data"), "hello");
  EXPECT_EQ(yamlNumber(rostopicEchoOnce(*real), "data"), -0.125);
  const std::string i = rostopicEchoOnce(*img);
  EXPECT_EQ(yamlText(i, "encoding"), "bgr8") << i;
  EXPECT_EQ(yamlNumber(i, "width"), 2);
  EXPECT_EQ(yamlNumber(i, "height"), 2);
  EXPECT_EQ(yamlNumber(i, "step"), 6);
  EXPECT_EQ(yamlNumber(i, "secs"), 42);
  EXPECT_EQ(yamlNumber(i, "nsecs"), 7);
  EXPECT_EQ(yamlText(i, "frame_id"), "cam");
  EXPECT_EQ(yamlText(i, "data"), listOf(bytesOf(bgr)));
  const std::string p = rostopicEchoOnce(*ps);
  EXPECT_EQ(yamlNumber(p, "x"), 0.5) << p;
  EXPECT_EQ(yamlNumber(p, "y"), -1.5);
  EXPECT_EQ(yamlNumber(p, "z"), 2.25);
  EXPECT_EQ(yamlNumber(p, "w"), 1.0);
  const std::string c = rostopicEchoOnce(*camera);
  EXPECT_EQ(yamlNumber(c, "width"), 640) << c;
  EXPECT_EQ(yamlText(c, "K"), "[600.0, 0.0, 319.5, 0.0, 610.0, 239.5, 0.0, 0.0, 1.0]");
  EXPECT_EQ(yamlText(rostopicEchoOnce(*numbers), "data"), "[1.0, 2.5]");
}

TEST_F(Ros, ImagesAndCloudsCrossToAnotherNodeExactly) {
  TempDir t;
  cv::Mat photo = cv::imread("/usr/share/doc/opencv-doc/examples/data/fruits.jpg", cv::IMREAD_COLOR);
  ASSERT_FALSE(photo.empty()) << "the OpenCV sample data (package opencv-doc) is missing";
  PointCloud cloud;
  cv::RNG rng(7);
  for (int k = 0; k < 5000; ++k) {
    pcl::PointXYZRGB q;
    q.x = static_cast<float>(rng.uniform(-2.0, 2.0));
    q.y = static_cast<float>(rng.uniform(-2.0, 2.0));
    q.z = static_cast<float>(rng.uniform(0.5, 4.0));
    q.r = static_cast<std::uint8_t>(k % 256);
    q.g = static_cast<std::uint8_t>(k * 7 % 256);
    q.b = static_cast<std::uint8_t>(k * 13 % 256);
    cloud.push_back(q);
  }
  // This process publishes (latched); inet-run, another node in another process, subscribes
  // and saves what it got.
  std::vector<std::unique_ptr<Harness>> hs;
  auto publish = [&](const std::string& topic, Value v, const std::string& images) {
    auto h = std::make_unique<Harness>("Ros/Publish");
    h->set("topic", topic).set("latch", true).set("images", images);
    h->inputValue("value", std::move(v));
    ASSERT_TRUE(h->run()) << h->error();
    hs.push_back(std::move(h));
  };
  publish("/raw", Value::make<cv::Mat>(type::Image, photo), "raw");
  publish("/png", Value::make<cv::Mat>(type::Image, photo), "png");
  publish("/jpeg", Value::make<cv::Mat>(type::Image, photo), "jpeg");
  publish("/cloud", Value::make<PointCloud>(type::PointCloud, cloud), "raw");
  const std::string net = t.file("consumer.inet");
  {
    std::ofstream f(net);
    f << "<?xml version=\"1.0\"?>\n<inet version=\"1\">\n";
    const char* subs[][3] = {{"raw", "/raw", "sensor_msgs/Image"},
                             {"png", "/png", "sensor_msgs/CompressedImage"},
                             {"jpeg", "/jpeg", "sensor_msgs/CompressedImage"},
                             {"cloud", "/cloud", "sensor_msgs/PointCloud2"}};
    int id = 1;
    for (auto& s : subs)
      f << "  <block id=\"" << id++ << "\" type=\"Ros/Subscribe\" name=\"" << s[0] << "\">\n"
        << "    <param name=\"topic\">" << s[1] << "</param>\n    <param name=\"type\">" << s[2]
        << "</param>\n    <param name=\"timeout\">20</param>\n  </block>\n";
    f << "</inet>\n";
  }
  ChildProcess run(INET_RUN, {net, "--frames", "1", "--save", "raw.value=" + t.file("raw.png"), "--save",
                              "png.value=" + t.file("png.png"), "--save", "jpeg.value=" + t.file("jpeg.png"), "--save",
                              "cloud.value=" + t.file("cloud.pcd")},
                   true);
  std::string out, line;
  while (run.readLine(line, 60s)) out += line + "\n";
  ASSERT_EQ(run.wait(10s), 0) << out;
  EXPECT_EQ(cv::norm(cv::imread(t.file("raw.png"), cv::IMREAD_UNCHANGED), photo, cv::NORM_INF), 0.0) << "raw: exact";
  EXPECT_EQ(cv::norm(cv::imread(t.file("png.png"), cv::IMREAD_UNCHANGED), photo, cv::NORM_INF), 0.0) << "PNG: lossless";
  // JPEG: what OpenCV's own encoder and decoder make of the photo (cv_bridge uses them).
  std::vector<std::uint8_t> jpeg;
  cv::imencode(".jpg", photo, jpeg);
  const cv::Mat viaJpeg = cv::imdecode(jpeg, cv::IMREAD_UNCHANGED);
  const cv::Mat got = cv::imread(t.file("jpeg.png"), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(cv::norm(got, viaJpeg, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::PSNR(got, photo), 30.0);
  pcl::PointCloud<pcl::PointXYZRGB> back;
  ASSERT_EQ(pcl::io::loadPCDFile(t.file("cloud.pcd"), back), 0);
  ASSERT_EQ(back.size(), cloud.size());
  for (std::size_t k = 0; k < cloud.size(); k += 97) {
    EXPECT_EQ(back[k].x, cloud[k].x);
    EXPECT_EQ(back[k].z, cloud[k].z);
    EXPECT_EQ(back[k].getRGBVector3i(), cloud[k].getRGBVector3i());
  }
}

TEST_F(Ros, AWrongEncodingSizeOrTypeFailsThePassNamingTheTopicAndTheNextGoesOn) {
  auto h = subscriber("/camera/image", "sensor_msgs/Image", 20);
  const std::string header = "header: {stamp: {secs: 1, nsecs: 0}}";
  {
    auto bad = rostopicPub("/camera/image", "sensor_msgs/Image",
                           "{" + header + ", height: 1, width: 2, encoding: 'weird8', step: 2, data: [1, 2]}");
    EXPECT_FALSE(h->run());
    EXPECT_NE(h->error().find("/camera/image"), std::string::npos) << h->error();
    EXPECT_NE(h->error().find("weird8"), std::string::npos) << h->error();
  }
  {
    auto shortData = rostopicPub("/camera/image", "sensor_msgs/Image",
                                 "{" + header + ", height: 2, width: 2, encoding: 'rgb8', step: 6, data: [1, 2, 3]}");
    // (A message of the first publisher may still be waiting: the pass after it sees this one.)
    bool said = false;
    for (int k = 0; k < 3 && !said; ++k) {
      EXPECT_FALSE(h->run());
      said = h->error().find("shorter than its size") != std::string::npos;
    }
    EXPECT_TRUE(said) << h->error();
    EXPECT_NE(h->error().find("/camera/image"), std::string::npos) << h->error();
  }
  {
    auto good = rostopicPub("/camera/image", "sensor_msgs/Image",
                            "{" + header + ", height: 1, width: 1, encoding: 'mono8', step: 1, data: [77]}");
    bool ok = false;
    for (int k = 0; k < 3 && !ok; ++k) ok = h->run();
    ASSERT_TRUE(ok) << h->error();
    EXPECT_EQ(h->out<cv::Mat>("value").at<std::uint8_t>(0, 0), 77);
  }
  // A topic of another type: said when no message comes.
  auto text = rostopicPub("/chatter", "std_msgs/String", "data: 'hi'");
  std::this_thread::sleep_for(1500ms);
  auto typed = subscriber("/chatter", "sensor_msgs/Image", 2);
  EXPECT_FALSE(typed->run());
  EXPECT_NE(typed->error().find("published as std_msgs/String, not sensor_msgs/Image"), std::string::npos) << typed->error();
}

TEST_F(Ros, ANodeRegistersItsTopicsAgainWhenTheMasterRestarts) {
  Harness pub("Ros/Publish");
  pub.set("topic", std::string("/chat"));
  pub.inputValue("value", Value::make<std::string>(type::String, "still here"));
  ASSERT_TRUE(pub.run()) << pub.error();
  auto sub = subscriber("/cmd", "std_msgs/String", 20);

  stopMaster();
  startMaster();
  // The node sees the new master within a second and registers /chat and /cmd with it.
  auto cmd = rostopicPub("/cmd", "std_msgs/String", "data: 'after the restart'");
  ASSERT_TRUE(sub->run()) << sub->error();
  EXPECT_EQ(sub->out<std::string>("value"), "after the restart");
  auto echo = rostopicEcho("/chat");
  std::string got;
  std::thread echoer([&] { got = rostopicEchoOnce(*echo); });
  for (int k = 0; k < 200 && got.empty(); ++k) {
    EXPECT_TRUE(pub.run()) << pub.error();
    std::this_thread::sleep_for(100ms);
  }
  echoer.join();
  EXPECT_EQ(yamlText(got, "data"), "still here") << got;
}

TEST_F(Ros, LookupTransformGivesThePoseAtTheStampOfItsInput) {
  auto broadcast = [](double x, std::int64_t ns) {
    Harness h("Ros/PublishTransform");
    h.set("parent", std::string("world")).set("child", std::string("camera"));
    Pose p = Pose::Identity();
    p.translation() = Eigen::Vector3d(x, 1, 0);
    Value v = Value::make<Pose>(type::Pose, p);
    v.setStamp(Stamp{ns, 0});
    h.inputValue("pose", v);
    EXPECT_TRUE(h.run()) << h.error();
  };
  Harness look("Ros/LookupTransform");
  look.set("target", std::string("world")).set("source", std::string("camera")).set("timeout", 0.5);
  Value at = Value::make<double>(type::Double, 0.0);
  at.setStamp(Stamp{101'000'000'000, 0});
  look.inputValue("at", at);
  bool ok = false;
  for (int k = 0; k < 20 && !ok; ++k) {  // until the listener has both transforms
    broadcast(0.0, 100'000'000'000);
    broadcast(2.0, 102'000'000'000);
    ok = look.run();
  }
  ASSERT_TRUE(ok) << look.error();
  // tf2 interpolates linearly between the stamps around the one asked for.
  EXPECT_NEAR(look.out<Pose>("pose").translation().x(), 1.0, 1e-9);
  EXPECT_NEAR(look.out<Pose>("pose").translation().y(), 1.0, 1e-9);

  at.setStamp(Stamp{300'000'000'000, 0});
  look.inputValue("at", at);
  EXPECT_FALSE(look.run());
  EXPECT_NE(look.error().find("into the future"), std::string::npos) << look.error();
  look.set("source", std::string("nowhere"));
  EXPECT_FALSE(look.run());
  EXPECT_NE(look.error().find("nowhere"), std::string::npos) << look.error();
}

TEST_F(Ros, WithoutAMasterABlockSaysWhichMasterItAskedFor) {
  TempDir t;
  const std::string net = t.file("lonely.inet");
  std::ofstream(net) << "<?xml version=\"1.0\"?>\n<inet version=\"1\">\n"
                        "  <block id=\"1\" type=\"Ros/Subscribe\" name=\"camera\"/>\n</inet>\n";
  setenv("ROS_MASTER_URI", "http://127.0.0.1:11399", 1);  // (for the child only: this node is not started)
  ChildProcess run(INET_RUN, {net}, true);
  setenv("ROS_MASTER_URI", "http://127.0.0.1:11311", 1);
  std::string out, line;
  while (run.readLine(line, 30s)) out += line + "\n";
  EXPECT_NE(run.wait(10s), 0);
  EXPECT_NE(out.find("camera"), std::string::npos) << out;
  EXPECT_NE(out.find("no ROS master answers at http://127.0.0.1:11399"), std::string::npos) << out;
}

// ---- inet-ros ---------------------------------------------------------------------------------

namespace {

std::string netPath(const std::string& name) { return std::string(INET_SOURCE_DIR) + "/nets/ros/" + name; }

/// Runs `program args`, returning what it printed (bounded in time).
std::string runTool(const std::string& program, const std::vector<std::string>& args, int* code = nullptr) {
  ChildProcess p(program, args, true);
  std::string out, line;
  while (p.readLine(line, 20s)) out += line + "\n";
  const int c = p.wait(10s);
  if (code) *code = c;
  return out;
}

cv::Mat thresholded(const cv::Mat& bgr, double level) {
  cv::Mat gray, mask;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  cv::threshold(gray, mask, level, 255, cv::THRESH_BINARY);
  return mask;
}

}  // namespace

/// Frames sent to the Table 4 node on /camera/image, masks taken from /camera/mask.
struct Table4Loop {
  cv::Mat photo = cv::imread("/usr/share/doc/opencv-doc/examples/data/fruits.jpg", cv::IMREAD_COLOR);
  std::unique_ptr<Harness> masks = subscriber("/camera/mask", "sensor_msgs/Image", 20);
  Harness camera{"Ros/Publish"};
  Table4Loop() {
    masks->set("messages", std::string("every"));
    camera.set("topic", std::string("/camera/image")).set("subscribers", 1).set("wait", 20.0);
  }
  /// One frame in, its mask out (empty when none came): the subscriber waits in a thread
  /// while the frame goes out.
  cv::Mat through(int k) {
    Value frame = Value::make<cv::Mat>(type::Image, photo);
    frame.setStamp(Stamp{1'000'000'000LL * (k + 1), static_cast<std::uint64_t>(k)});
    camera.inputValue("value", frame);
    bool got = false;
    std::thread taker([&] { got = masks->run(); });
    std::this_thread::sleep_for(50ms);
    EXPECT_TRUE(camera.run()) << camera.error();
    taker.join();
    if (!got) return {};
    EXPECT_EQ(masks->output("value").stamp().ns, 1'000'000'000LL * (k + 1)) << "the mask keeps the frame's stamp";
    return masks->out<cv::Mat>("value");
  }
  /// Frames through until the mask is the threshold at `level` (true), at most `n` of them.
  bool until(double level, int& k, int n) {
    for (int end = k + n; k < end; ++k) {
      cv::Mat m = through(k);
      if (!m.empty() && cv::norm(m, thresholded(photo, level), cv::NORM_INF) == 0) return true;
    }
    return false;
  }
};

TEST_F(Ros, InetRosRunsANetAsANodeAndTakesParametersWhileItRuns) {
  ChildProcess node(INET_ROS, {netPath("threshold-node.inet"), "image:=/camera/image", "mask:=/camera/mask",
                               "__name:=thresholder", "--wait-subscribers", "1"},
                    true);
  ASSERT_TRUE(node.started());
  Table4Loop loop;
  ASSERT_FALSE(loop.photo.empty());
  const cv::Mat& photo = loop.photo;
  auto& masks = loop.masks;
  auto frameThrough = [&](int k) { return loop.through(k); };
  cv::Mat first = frameThrough(0);
  ASSERT_FALSE(first.empty()) << masks->error();
  EXPECT_EQ(cv::norm(first, thresholded(photo, 128), cv::NORM_INF), 0.0);

  // The block parameters are on the parameter server; a change reaches the next passes.
  EXPECT_NE(runTool("/usr/bin/rosparam", {"get", "/thresholder/threshold/value"}).find("128"), std::string::npos);
  runTool("/usr/bin/rosparam", {"set", "/thresholder/threshold/value", "50"});
  bool changed = false;
  for (int k = 1; k < 40 && !changed; ++k) {
    cv::Mat m = frameThrough(k);
    ASSERT_FALSE(m.empty()) << masks->error();
    changed = cv::norm(m, thresholded(photo, 50), cv::NORM_INF) == 0;
    if (!changed) {
      EXPECT_EQ(cv::norm(m, thresholded(photo, 128), cv::NORM_INF), 0.0) << "a mask of neither level";
    }
  }
  EXPECT_TRUE(changed) << "the new level never reached the net";
  // A value the block refuses is said and set back.
  runTool("/usr/bin/rosparam", {"set", "/thresholder/threshold/value", "300"});
  std::string back;
  for (int k = 40; k < 80 && back.find("50") == std::string::npos; ++k) {
    frameThrough(k);
    back = runTool("/usr/bin/rosparam", {"get", "/thresholder/threshold/value"});
  }
  EXPECT_NE(back.find("50"), std::string::npos) << back;
  // dynamic_reconfigure's own client (what rqt_reconfigure uses) sees every block parameter,
  // with the choices of a list, and tunes the net; a refused value keeps the last one.
  const std::string script = std::string(INET_SOURCE_DIR) + "/tests/plugins/ros/reconfigure.py";
  std::string dr = runTool("/usr/bin/python3", {script, "/thresholder", "threshold/value", "80"});
  EXPECT_NE(dr.find("described threshold/value double"), std::string::npos) << dr;
  EXPECT_NE(dr.find("described threshold/type str choices"), std::string::npos) << dr;
  EXPECT_NE(dr.find("now threshold/value 80.0"), std::string::npos) << dr;
  int k80 = 100;
  EXPECT_TRUE(loop.until(80, k80, 40)) << "the level set by dynamic_reconfigure never reached the net";
  dr = runTool("/usr/bin/python3", {script, "/thresholder", "threshold/value", "999"});
  EXPECT_NE(dr.find("now threshold/value 80.0"), std::string::npos) << dr;
  // Per-block diagnostics, once a second.
  std::atomic<bool> echoed{false};
  std::thread feeder([&] {
    for (int k = 200; k < 500 && !echoed; ++k) frameThrough(k);
  });
  const std::string diag = runTool("/usr/bin/rostopic", {"echo", "-n", "1", "/diagnostics"});
  echoed = true;
  feeder.join();
  EXPECT_NE(diag.find("thresholder: threshold"), std::string::npos) << diag;
  EXPECT_NE(diag.find("time (ms)"), std::string::npos) << diag;

  EXPECT_NE(runTool("/usr/bin/rosnode", {"list"}).find("/thresholder"), std::string::npos);
  runTool("/usr/bin/rosnode", {"kill", "/thresholder"});
  EXPECT_EQ(node.wait(15s), 0) << "rosnode kill ends the node cleanly";
}

TEST_F(Ros, TwoChainedNodesGiveWhatTheNetGivesInOneProcessFrameForFrame) {
  constexpr int kFrames = 30;
  const std::string video = "/usr/share/doc/opencv-doc/examples/data/vtest.avi";
  // What the Table 4 net gives for the video's frames, computed here with OpenCV.
  std::vector<cv::Mat> truth;
  {
    cv::VideoCapture cap(video);
    ASSERT_TRUE(cap.isOpened()) << video;
    cv::Mat f;
    while (static_cast<int>(truth.size()) < kFrames && cap.read(f)) truth.push_back(thresholded(f, 128));
  }
  ASSERT_EQ(static_cast<int>(truth.size()), kFrames);
  auto masks = subscriber("/camera/mask", "sensor_msgs/Image", 30);
  masks->set("messages", std::string("every")).set("queue", 1000);
  std::vector<cv::Mat> got;
  std::vector<Stamp> stamps;
  std::string failure;
  std::thread taker([&] {
    while (static_cast<int>(got.size()) < kFrames) {
      if (!masks->run()) {
        failure = masks->error();
        return;
      }
      got.push_back(masks->out<cv::Mat>("value").clone());
      stamps.push_back(masks->output("value").stamp());
    }
  });
  std::this_thread::sleep_for(500ms);  // (the test's subscriber is registered before the nodes start)
  // The consumer's first mask waits for this test's subscriber, the camera's first frame for
  // the consumer: no frame is lost at the start.
  ChildProcess consumer(INET_ROS, {netPath("threshold-node.inet"), "image:=/camera/image_raw", "mask:=/camera/mask",
                                   "--wait-subscribers", "1"},
                        true);
  ChildProcess camera(INET_ROS, {netPath("camera-node.inet"), "image:=/camera/image_raw", "--frames",
                                 std::to_string(kFrames), "--wait-subscribers", "1"},
                      true);
  taker.join();
  ASSERT_TRUE(failure.empty()) << failure;
  ASSERT_EQ(static_cast<int>(got.size()), kFrames);
  for (int k = 0; k < kFrames; ++k) {
    EXPECT_EQ(cv::norm(got[static_cast<std::size_t>(k)], truth[static_cast<std::size_t>(k)], cv::NORM_INF), 0.0)
        << "frame " << k;
    if (k > 0) {
      EXPECT_GT(stamps[static_cast<std::size_t>(k)].ns, stamps[static_cast<std::size_t>(k - 1)].ns) << "frame " << k;
    }
  }
  EXPECT_EQ(camera.wait(20s), 0) << "the camera node ends with its video's frames";
  consumer.signal(SIGINT);
  EXPECT_EQ(consumer.wait(15s), 0) << "SIGINT ends the node cleanly";
}

namespace {

// Runs a launch file of nets/ros with level:=60 and checks that the masks on /camera/mask are the
// threshold at 60 of the frames their stamps name (the camera stamps frames with their time in
// the video); SIGINT ends the launch.
void checkTable4Launch(const std::string& file) {
  // ROS finds the package "imagenets" (inet-ros, the nodelet) in the build tree's share folder.
  setenv("ROS_PACKAGE_PATH", (std::string(INET_BINARY_DIR) + "/share").c_str(), 1);
  ChildProcess launch("/usr/bin/roslaunch", {std::string(INET_SOURCE_DIR) + "/nets/ros/" + file, "level:=60"}, true);
  ASSERT_TRUE(launch.started());
  auto masks = subscriber("/camera/mask", "sensor_msgs/Image", 30);
  masks->set("messages", std::string("every"));
  std::vector<std::pair<cv::Mat, std::int64_t>> got;
  for (int k = 0; k < 5; ++k) {
    ASSERT_TRUE(masks->run()) << masks->error();
    got.emplace_back(masks->out<cv::Mat>("value").clone(), masks->output("value").stamp().ns);
  }
  cv::VideoCapture cap("/usr/share/doc/opencv-doc/examples/data/vtest.avi");
  ASSERT_TRUE(cap.isOpened());
  const double fps = cap.get(cv::CAP_PROP_FPS);
  std::vector<cv::Mat> frames;
  cv::Mat f;
  for (const auto& [mask, ns] : got) {
    const auto index = static_cast<std::size_t>(std::llround(static_cast<double>(ns) * 1e-9 * fps));
    while (frames.size() <= index && cap.read(f)) frames.push_back(thresholded(f, 60));
    ASSERT_LT(index, frames.size()) << "a stamp past the video's end: " << ns;
    EXPECT_EQ(cv::norm(mask, frames[index], cv::NORM_INF), 0.0) << "frame " << index;
  }
  launch.signal(SIGINT);
  EXPECT_EQ(launch.wait(30s), 0);
}

}  // namespace

TEST_F(Ros, TheLaunchFileRunsTheCameraAndTheTable4NodeTunedByItsArgument) { checkTable4Launch("two-nodes.launch"); }

TEST_F(Ros, TheNetsRunAsNodeletsOfOneManager) {
  checkTable4Launch("nodelets.launch");
}

TEST_F(Ros, InetRosGoesOnAcrossAMasterRestart) {
  ChildProcess node(INET_ROS, {netPath("threshold-node.inet"), "image:=/camera/image", "mask:=/camera/mask",
                               "__name:=thresholder", "--wait-subscribers", "1"},
                    true);
  Table4Loop loop;
  int k = 0;
  ASSERT_TRUE(loop.until(128, k, 5)) << loop.masks->error();
  stopMaster();
  startMaster();
  // The node writes its parameters to the new master, and its topics work again.
  std::string level;
  for (int i = 0; i < 100 && level.find("128") == std::string::npos; ++i) {
    std::this_thread::sleep_for(100ms);
    level = runTool("/usr/bin/rosparam", {"get", "/thresholder/threshold/value"});
  }
  EXPECT_NE(level.find("128"), std::string::npos) << level;
  runTool("/usr/bin/rosparam", {"set", "/thresholder/threshold/value", "50"});
  EXPECT_TRUE(loop.until(50, k, 60)) << "the new level never reached the net after the restart";
  node.signal(SIGTERM);
  EXPECT_EQ(node.wait(15s), 0) << "SIGTERM ends the node cleanly";
}

TEST_F(Ros, SubscribeSyncPairsTopicsByTheirStampsExactlyOrWithinTheSlop) {
  auto run = [&](const std::string& mode, const std::vector<double>& left, const std::vector<double>& right,
                 const std::string& prefix) {
    auto sync = std::make_unique<Harness>("Ros/SubscribeSync");
    sync->set("topics", "left=" + prefix + "/left, right=" + prefix + "/right")
        .set("types", std::string("sensor_msgs/Image"))
        .set("sync", mode)
        .set("slop", 0.01)
        .set("timeout", 10.0);
    Harness l("Ros/Publish"), r("Ros/Publish");
    l.set("topic", prefix + "/left").set("subscribers", 1).set("wait", 20.0);
    r.set("topic", prefix + "/right").set("subscribers", 1).set("wait", 20.0);
    auto send = [](Harness& h, double t, int marker) {
      Value v = Value::make<cv::Mat>(type::Image, cv::Mat(2, 2, CV_8UC1, cv::Scalar(marker)));
      v.setStamp(Stamp{std::llround(t * 1e9), 0});
      h.inputValue("value", v);
      EXPECT_TRUE(h.run()) << h.error();
    };
    std::vector<std::pair<double, double>> sets;
    auto take = [&] {
      if (!sync->run()) return false;
      sets.emplace_back(sync->output("left").stamp().seconds(), sync->output("right").stamp().seconds());
      EXPECT_EQ(sync->output("dropped").stamp().ns,
                std::max(sync->output("left").stamp().ns, sync->output("right").stamp().ns))
          << "the pass is stamped with the set's latest stamp";
      return true;
    };
    bool first = false;
    std::thread taker([&] { first = take(); });  // (subscribes, then waits for the first set)
    for (double t : left) send(l, t, 1);
    for (double t : right) send(r, t, 2);
    taker.join();
    EXPECT_TRUE(first) << sync->error();
    while (sets.size() < 3 && take()) {
    }
    EXPECT_EQ(sets.size(), 3u) << sync->error();
    return std::make_pair(sets, sync->number("dropped"));
  };
  {
    auto [sets, dropped] = run("exact", {1, 2, 3, 4}, {1, 3, 4}, "/exact");
    ASSERT_EQ(sets.size(), 3u);
    EXPECT_EQ(sets[0], std::make_pair(1.0, 1.0));
    EXPECT_EQ(sets[1], std::make_pair(3.0, 3.0));
    EXPECT_EQ(sets[2], std::make_pair(4.0, 4.0));
    EXPECT_EQ(dropped, 1) << "left's 2 s has no partner";
  }
  {
    auto [sets, dropped] = run("approximate", {1, 2, 3, 4}, {1.004, 2.03, 3.002, 4.009}, "/approx");
    ASSERT_EQ(sets.size(), 3u);
    EXPECT_NEAR(sets[0].second, 1.004, 1e-9);
    EXPECT_NEAR(sets[1].first, 3.0, 1e-9);
    EXPECT_NEAR(sets[1].second, 3.002, 1e-9);
    EXPECT_NEAR(sets[2].second, 4.009, 1e-9);
    EXPECT_EQ(dropped, 2) << "2 s and 2.03 s are more than the slop apart";
  }
  Harness text("Ros/SubscribeSync");
  text.set("topics", std::string("/a, /b")).set("types", std::string("std_msgs/String"));
  EXPECT_FALSE(text.run());
  EXPECT_NE(text.error().find("cannot be synchronised: std_msgs/String messages have no header stamp"), std::string::npos)
      << text.error();
}

TEST_F(Ros, AnImageBetweenNetsOfOneProcessIsNotCopied) {
  // Two nets in one process (two nodelets in a manager, say): the subscriber gets the
  // publisher's pixels themselves; another process gets them through the wire (the other tests).
  cv::Mat frame(480, 640, CV_8UC3);
  cv::randu(frame, 0, 256);
  auto sub = subscriber("/local/image", "sensor_msgs/Image", 20);
  Harness pub("Ros/Publish");
  pub.set("topic", std::string("/local/image")).set("subscribers", 1).set("wait", 20.0);
  pub.inputValue("value", Value::make<cv::Mat>(type::Image, frame));
  bool got = false;
  std::thread taker([&] { got = sub->run(); });
  std::this_thread::sleep_for(100ms);
  EXPECT_TRUE(pub.run()) << pub.error();
  taker.join();
  ASSERT_TRUE(got) << sub->error();
  EXPECT_EQ(sub->out<cv::Mat>("value").data, frame.data) << "the pixels were copied";
  EXPECT_EQ(cv::norm(sub->out<cv::Mat>("value"), frame, cv::NORM_INF), 0.0);
}
