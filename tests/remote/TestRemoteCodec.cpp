// Values to the service's messages and back, for every view kind: what a client decodes equals
// what the engine had, and RemoteValue::toValue() gives the value itself where its type shows it
// as it is, else a value that shows as what came. Malformed messages are refused, not trusted.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "Codec.h"
#include "SharedArena.h"
#include "logicnet/CameraModel.h"
#include "logicnet/Payloads.h"
#include "logicnet/PointCloud.h"
#include "logicnet/RobotModel.h"
#include "logicnet/Types.h"

namespace inet::test {
namespace {

using remote::EncodeOptions;

remote::RemoteValue roundTrip(const Value& v, EncodeOptions o = {}) {
  remote::pb::PortValue msg;
  msg.set_port("b.p");
  remote::encodeValue(v, o, msg);
  remote::pb::PortValue back;
  EXPECT_TRUE(back.ParseFromString(msg.SerializeAsString()));
  return remote::decodeValue(back);
}

TEST(RemoteCodec, ImagesOfEveryDepthAndEncoding) {
  cv::Mat bgr(37, 53, CV_8UC3), u16(20, 30, CV_16UC1), f32(10, 12, CV_32FC1), two(5, 6, CV_8UC2);
  cv::randu(bgr, 0, 256);
  cv::randu(u16, 0, 65536);
  cv::randu(f32, -1000.0, 1000.0);
  cv::randu(two, 0, 256);
  for (const cv::Mat& m : {bgr, u16, f32, two}) {
    for (auto enc : {remote::pb::PNG, remote::pb::RAW}) {
      remote::RemoteValue r = roundTrip(Value::make<cv::Mat>(type::Image, m), {.encoding = enc});
      ASSERT_FALSE(r.empty);
      const cv::Mat got = r.view(viewkind::Image).get<cv::Mat>();
      ASSERT_EQ(got.type(), m.type()) << enc;
      EXPECT_EQ(cv::norm(got, m, cv::NORM_INF), 0) << "lossless, encoding " << enc << ", type " << m.type();
      const Value itself = r.toValue();
      EXPECT_STREQ(itself.type(), type::Image);
      EXPECT_TRUE(itself.is<cv::Mat>());
    }
  }
  remote::RemoteValue j = roundTrip(Value::make<cv::Mat>(type::Image, bgr), {.encoding = remote::pb::JPEG, .jpegQuality = 100});
  EXPECT_EQ(j.view(viewkind::Image).get<cv::Mat>().size(), bgr.size());
  // A 16-bit image cannot be JPEG: it comes as PNG, lossless.
  remote::RemoteValue j16 = roundTrip(Value::make<cv::Mat>(type::Image, u16), {.encoding = remote::pb::JPEG});
  EXPECT_EQ(cv::norm(j16.view(viewkind::Image).get<cv::Mat>(), u16, cv::NORM_INF), 0);
}

TEST(RemoteCodec, NumbersTextCamerasPosesAndClouds) {
  remote::RemoteValue i = roundTrip(Value::make<std::int64_t>(type::Int, 42));
  EXPECT_EQ(i.toValue().get<std::int64_t>(), 42) << "an int comes back an int";
  EXPECT_EQ(roundTrip(Value::make<bool>(type::Bool, true)).toValue().get<bool>(), true);
  EXPECT_EQ(roundTrip(Value::make<std::string>(type::String, "héllo")).toValue().get<std::string>(), "héllo");

  CameraModel cam;
  cam.K = cv::Matx33d(500, 0, 320, 0, 510, 240, 0, 0, 1);
  cam.distortion = (cv::Mat_<double>(1, 5) << 0.1, -0.2, 0.001, 0.002, 0.03);
  cam.imageSize = {640, 480};
  cam.pose.translation() = Eigen::Vector3d(1, 2, 3);
  const Value c = roundTrip(Value::make<CameraModel>(type::Camera, cam)).toValue();
  ASSERT_TRUE(c.is<CameraModel>());
  EXPECT_EQ(cv::norm(cv::Mat(c.get<CameraModel>().K), cv::Mat(cam.K)), 0);
  EXPECT_EQ(cv::norm(c.get<CameraModel>().distortion, cam.distortion), 0);
  EXPECT_EQ(c.get<CameraModel>().imageSize, cam.imageSize);
  EXPECT_TRUE(c.get<CameraModel>().pose.isApprox(cam.pose));

  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Value pv = roundTrip(Value::make<Pose>(type::Pose, p)).toValue();
  ASSERT_TRUE(pv.is<Pose>());
  EXPECT_TRUE(pv.get<Pose>().isApprox(p));

  PointCloud cloud;
  for (int k = 0; k < 100; ++k) {
    pcl::PointXYZRGB q;
    q.x = static_cast<float>(k) * 0.1f;
    q.y = -q.x;
    q.z = 1.5f;
    q.r = static_cast<std::uint8_t>(k);
    q.g = 7;
    q.b = 200;
    cloud.push_back(q);
  }
  const Value cv2 = roundTrip(Value::make<PointCloud>(type::PointCloud, cloud)).toValue();
  ASSERT_TRUE(cv2.is<PointCloud>());
  ASSERT_EQ(cv2.get<PointCloud>().size(), 100u);
  EXPECT_EQ(cv2.get<PointCloud>().points[42].x, cloud.points[42].x);
  EXPECT_EQ(cv2.get<PointCloud>().points[42].r, 42);
  const Value many = roundTrip(Value::make<Clouds>(type::Clouds, Clouds{cloud, cloud})).toValue();
  ASSERT_FALSE(many.empty());
  EXPECT_EQ(viewAs(many, viewkind::Clouds).get<Clouds>().size(), 2u);

  Histogram h{{1, 5, 2}, 0, 256};
  const Value hv = roundTrip(Value::make<Histogram>(type::Histogram, h)).toValue();
  EXPECT_EQ(viewAs(hv, viewkind::Histogram).get<Histogram>().bins, h.bins);
}

TEST(RemoteCodec, LargeImagesAndCloudsTravelThroughSharedMemory) {
  std::string why;
  const int fd = remote::SharedArena::create(8u << 20, &why);
  ASSERT_GE(fd, 0) << why;
  remote::SharedArena writer(fd, true), reader(fd, false);
  ::close(fd);
  cv::Mat img(480, 640, CV_8UC3);
  cv::randu(img, 0, 256);
  PointCloud cloud;
  for (int k = 0; k < 20000; ++k) {
    pcl::PointXYZRGB q;
    q.x = static_cast<float>(k) * 0.01f;
    q.y = std::sin(q.x);
    q.z = 2.0f;
    q.r = static_cast<std::uint8_t>(k % 256);
    q.g = 3;
    q.b = static_cast<std::uint8_t>(255 - k % 256);
    cloud.push_back(q);
  }
  const EncodeOptions o{.encoding = remote::pb::RAW, .arena = &writer};
  auto through = [&](const Value& v, const char* kind, bool* shared) {
    remote::pb::PortValue msg;
    msg.set_port("b.p");
    remote::encodeValue(v, o, msg);
    const remote::pb::View& view = msg.views(0);
    *shared = view.kind() == kind && (view.has_image() ? view.image().has_shared() && view.image().data().empty()
                                                       : view.cloud().has_shared() && view.cloud().xyz().empty());
    remote::pb::PortValue back;
    EXPECT_TRUE(back.ParseFromString(msg.SerializeAsString()));
    EXPECT_LT(back.ByteSizeLong(), 1024u) << "only the place travels";
    return remote::decodeValue(back, &reader).toValue();
  };
  bool shared = false;
  const Value gotImage = through(Value::make<cv::Mat>(type::Image, img), viewkind::Image, &shared);
  EXPECT_TRUE(shared);
  ASSERT_TRUE(gotImage.is<cv::Mat>());
  EXPECT_EQ(cv::norm(gotImage.get<cv::Mat>(), img, cv::NORM_INF), 0);
  const Value gotCloud = through(Value::make<PointCloud>(type::PointCloud, cloud), viewkind::Cloud, &shared);
  EXPECT_TRUE(shared);
  ASSERT_TRUE(gotCloud.is<PointCloud>());
  const PointCloud& c = gotCloud.get<PointCloud>();
  ASSERT_EQ(c.size(), cloud.size());
  for (std::size_t i = 0; i < c.size(); i += 997) {
    EXPECT_EQ(c.points[i].x, cloud.points[i].x);
    EXPECT_EQ(c.points[i].y, cloud.points[i].y);
    EXPECT_EQ(c.points[i].r, cloud.points[i].r);
    EXPECT_EQ(c.points[i].b, cloud.points[i].b);
  }

  // A record the writer has overwritten since (the ring came round) is refused, never half-read;
  // a client without the memory mapped says so.
  remote::pb::PortValue old;
  remote::encodeValue(Value::make<PointCloud>(type::PointCloud, cloud), o, old);
  for (int k = 0; k < 40; ++k) {
    remote::pb::PortValue later;
    remote::encodeValue(Value::make<cv::Mat>(type::Image, img), o, later);
  }
  EXPECT_TRUE(remote::decodeValue(old, &reader).views.empty());
  remote::pb::PortValue fresh;
  remote::encodeValue(Value::make<PointCloud>(type::PointCloud, cloud), o, fresh);
  EXPECT_TRUE(remote::decodeValue(fresh, nullptr).views.empty());
  EXPECT_FALSE(remote::decodeValue(fresh, &reader).views.empty());
}

TEST(RemoteCodec, ATypeShownThroughAConversionComesAsItsViews) {
  const Contours contours{{{0, 0}, {10, 0}, {10, 10}}, {{20, 20}, {30, 25}, {25, 30}}};
  const remote::RemoteValue r = roundTrip(Value::make<Contours>(type::Contours, contours));
  EXPECT_EQ(r.type, type::Contours);
  EXPECT_EQ(r.description, Value::make<Contours>(type::Contours, contours).describe());
  const Value shown = r.toValue();
  ASSERT_FALSE(shown.empty());
  EXPECT_TRUE(std::string(shown.type()).starts_with("remote:contours:")) << shown.type();
  EXPECT_EQ(shown.describe(), r.description) << "it describes itself as the engine did";
  const std::vector<std::string> kinds = viewKinds(shown);
  ASSERT_FALSE(kinds.empty());
  EXPECT_EQ(kinds.front(), viewkind::Shapes);
  const Overlay& o = viewAs(shown, viewkind::Shapes).get<Overlay>();
  ASSERT_EQ(o.polygons.size(), 2u);
  EXPECT_EQ(o.polygons[1][1], cv::Point(30, 25));
  // A matrix of 3-D points: shown as points (its 3-D view) with its depth kept.
  cv::Mat pts = (cv::Mat_<float>(2, 3) << 0, 0, 1, 1, 2, 3);
  const remote::RemoteValue m = roundTrip(Value::make<cv::Mat>(type::Matrix, pts), {.allViews = true});
  const Value p3 = m.view(viewkind::Points3D);
  ASSERT_FALSE(p3.empty());
  EXPECT_EQ(p3.get<cv::Mat>().type(), CV_32FC1);
  EXPECT_EQ(cv::norm(p3.get<cv::Mat>(), pts, cv::NORM_INF), 0);
}

TEST(RemoteCodec, RobotsWithTheirLinksJointsAndPose) {
  RobotModel m;
  m.name = "two-link";
  m.file = "/robots/two.urdf";
  m.links.resize(2);
  m.links[0].name = "base";
  m.links[1].name = "arm";
  m.links[1].parentJoint = 0;
  RobotVisual box;
  box.size = {0.1, 0.2, 0.3};
  box.color = {1, 0, 0, 1};
  m.links[0].visuals.push_back(box);
  RobotVisual mesh;
  mesh.shape = RobotVisual::Shape::Mesh;
  auto tri = std::make_shared<RobotMesh>();
  tri->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  tri->triangles = {{0, 1, 2}};
  mesh.mesh = tri;
  mesh.origin.translation() = Eigen::Vector3d(0, 0, 0.5);
  m.links[1].visuals.push_back(mesh);
  RobotJoint j;
  j.name = "shoulder";
  j.type = RobotJoint::Type::Revolute;
  j.parent = 0;
  j.child = 1;
  j.axis = Eigen::Vector3d::UnitZ();
  j.lower = -1;
  j.upper = 1;
  j.origin.translation() = Eigen::Vector3d(0, 0, 0.1);
  m.joints.push_back(j);
  m.movable = {0};
  m.pose({0.5});
  const Value got = roundTrip(Value::make<RobotModel>(type::Robot, m)).toValue();
  ASSERT_TRUE(got.is<RobotModel>()) << got.type();
  const RobotModel& r = got.get<RobotModel>();
  EXPECT_EQ(r.name, m.name);
  ASSERT_EQ(r.links.size(), 2u);
  ASSERT_EQ(r.joints.size(), 1u);
  EXPECT_EQ(r.joints[0].name, "shoulder");
  EXPECT_EQ(r.values, m.values);
  ASSERT_EQ(r.linkPoses.size(), 2u);
  EXPECT_TRUE(r.linkPoses[1].isApprox(m.linkPoses[1]));
  ASSERT_TRUE(r.links[1].visuals[0].mesh);
  EXPECT_EQ(r.links[1].visuals[0].mesh->triangles.size(), 1u);
  EXPECT_EQ(r.links[0].visuals[0].size, box.size);
  // Posed again on the client, it moves as it would on the engine.
  RobotModel again = r;
  again.pose({-0.25});
  m.pose({-0.25});
  EXPECT_TRUE(again.linkPoses[1].isApprox(m.linkPoses[1]));

  // Indices that point nowhere are refused.
  remote::pb::View v;
  ASSERT_TRUE(remote::encodeView(viewkind::Robot, Value::make<RobotModel>(type::Robot, m), {}, v));
  v.mutable_robot()->mutable_joints(0)->set_child(7);
  std::string error;
  EXPECT_TRUE(remote::decodeView(v, error).empty());
  EXPECT_NE(error.find("links it does not have"), std::string::npos) << error;
  ASSERT_TRUE(remote::encodeView(viewkind::Robot, Value::make<RobotModel>(type::Robot, m), {}, v));
  v.mutable_robot()->mutable_links(1)->mutable_visuals(0)->mutable_mesh()->set_triangles(2, 9);
  error.clear();
  EXPECT_TRUE(remote::decodeView(v, error).empty());
  EXPECT_NE(error.find("vertex"), std::string::npos) << error;
}

TEST(RemoteCodec, RefusesMalformedViews) {
  auto bad = [](remote::pb::View v) {
    std::string error;
    const Value got = remote::decodeView(v, error);
    EXPECT_TRUE(got.empty());
    return error;
  };
  remote::pb::View v;
  v.set_kind("image");
  auto* img = v.mutable_image();
  img->set_width(640);
  img->set_height(480);
  img->set_channels(3);
  img->set_encoding(remote::pb::RAW);
  img->set_data(std::string(100, 'x'));
  EXPECT_NE(bad(v).find("100 bytes"), std::string::npos);
  img->set_width(1 << 20);
  EXPECT_FALSE(bad(v).empty()) << "an image wider than any";
  img->set_width(4);
  img->set_height(4);
  img->set_channels(1);
  img->set_encoding(remote::pb::PNG);
  img->set_data("not a png");
  EXPECT_FALSE(bad(v).empty());
  remote::pb::View m;
  m.set_kind("points3d");
  m.mutable_numbers()->set_rows(1000);
  m.mutable_numbers()->set_cols(1000);
  EXPECT_FALSE(bad(m).empty()) << "a million numbers announced, none given";
  remote::pb::View c;
  c.set_kind("cloud");
  c.mutable_cloud()->set_points(10);
  c.mutable_cloud()->set_xyz("short");
  EXPECT_FALSE(bad(c).empty());
  remote::pb::View f;
  f.set_kind("frame");
  f.mutable_frame()->add_matrix(1);
  EXPECT_FALSE(bad(f).empty());
  remote::pb::View none;
  none.set_kind("image");
  EXPECT_FALSE(bad(none).empty());
}

}  // namespace
}  // namespace inet::test
