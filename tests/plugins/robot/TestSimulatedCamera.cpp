// Robot/SimulatedCamera against OpenCV's projection: a box's silhouette is the convex hull of
// its corners as cv::projectPoints puts them and every depth pixel lies on the box; the inner
// corners of a chessboard texture, found by cv::findChessboardCorners in the render, are where
// cv::projectPoints puts them; the head camera sees the arm; the shelf scene's book cover is at
// its depth; bad input names the thing.

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

#include "BlockHarness.h"
#include "RobotTestUtil.h"
#include "TestUtil.h"
#include "logicnet/CameraModel.h"
#include "logicnet/Payloads.h"
#include "logicnet/RobotDevice.h"
#include "logicnet/RobotModel.h"

using namespace inet;
using namespace inet::test;

namespace {

const std::string kArm = armUrdf();

std::string oneBox(const std::string& size, const std::string& xyz, const std::string& rpy, const std::string& material) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"scene\">\n" + material +
         "  <link name=\"world\"/>\n  <link name=\"thing\"><visual><geometry><box size=\"" + size +
         "\"/></geometry><material name=\"m\"/></visual></link>\n"
         "  <joint name=\"place\" type=\"fixed\"><parent link=\"world\"/><child link=\"thing\"/><origin xyz=\"" +
         xyz + "\" rpy=\"" + rpy + "\"/></joint>\n</robot>\n";
}

/// A camera at `at` looking along world +x, image x to world -y, image y to world -z.
Pose lookingAlongX(const Eigen::Vector3d& at) {
  Pose p = Pose::Identity();
  p.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  p.translation() = at;
  return p;
}

/// cv::projectPoints of world points seen by a camera with pose camera-to-world.
std::vector<cv::Point2f> project(const std::vector<Eigen::Vector3d>& world, const CameraModel& cam) {
  Pose w2c = cam.pose.inverse();
  cv::Matx33d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = w2c.linear()(r, c);
  cv::Vec3d rvec, tvec(w2c.translation().x(), w2c.translation().y(), w2c.translation().z());
  cv::Rodrigues(R, rvec);
  std::vector<cv::Point3d> pts;
  for (const auto& p : world) pts.emplace_back(p.x(), p.y(), p.z());
  std::vector<cv::Point2d> out;
  cv::projectPoints(pts, rvec, tvec, cv::Mat(cam.K), cv::noArray(), out);
  return {out.begin(), out.end()};
}

}  // namespace

TEST(SimulatedCamera, BoxSilhouetteIsTheHullOfProjectedCornersAndDepthLiesOnTheBox) {
  TempDir t;
  const Eigen::Vector3d half(0.15, 0.1, 0.05), centre(1.0, 0.05, -0.02);
  RobotModel scene = loadRobotFile(t.write("box.urdf", oneBox("0.3 0.2 0.1", "1.0 0.05 -0.02", "0.3 0.2 0.5",
                                                     "  <material name=\"m\"><color rgba=\"0.9 0.2 0.1 1\"/></material>\n")));
  Harness h("Robot/SimulatedCamera");
  h.input("scene", scene).input("pose", lookingAlongX(Eigen::Vector3d::Zero()));
  ASSERT_TRUE(h.run()) << h.error();
  const cv::Mat& depth = h.out<cv::Mat>("depth");
  const CameraModel& cam = h.out<CameraModel>("camera");
  ASSERT_EQ(depth.size(), cv::Size(640, 480));
  EXPECT_NEAR(cam.K(0, 0), 320 / std::tan(M_PI / 6), 1e-9);

  const Pose W = scene.linkPoses[static_cast<std::size_t>(scene.linkIndex("thing"))];
  std::vector<Eigen::Vector3d> corners;
  for (int k = 0; k < 8; ++k)
    corners.push_back(W * Eigen::Vector3d((k & 1 ? 1 : -1) * half.x(), (k & 2 ? 1 : -1) * half.y(), (k & 4 ? 1 : -1) * half.z()));
  EXPECT_TRUE((W.translation() - centre).norm() < 1e-12);
  std::vector<cv::Point2f> px = project(corners, cam), hull;
  cv::convexHull(px, hull);
  int wrong = 0, inside = 0;
  double worstOff = 0;
  const Pose c2b = W.inverse() * cam.pose;
  const cv::Matx33d Kinv = cam.K.inv();
  for (int y = 0; y < depth.rows; ++y)
    for (int x = 0; x < depth.cols; ++x) {
      double d = cv::pointPolygonTest(hull, cv::Point2f(static_cast<float>(x), static_cast<float>(y)), true);
      float z = depth.at<float>(y, x);
      bool hit = std::isfinite(z);
      if (d > 0.5 && !hit) ++wrong;   // well inside the hull: must see the box
      if (d < -0.5 && hit) ++wrong;   // well outside: must not
      if (!hit) continue;
      ++inside;
      // The pixel's ray at that depth, in the box frame: on its surface.
      cv::Vec3d r = Kinv * cv::Vec3d(x, y, 1);
      Eigen::Vector3d p = c2b * (Eigen::Vector3d(r[0], r[1], r[2]) * static_cast<double>(z));
      double onFace = ((p.cwiseAbs() - half).cwiseAbs()).minCoeff();
      bool within = (p.cwiseAbs().array() <= half.array() + 1e-5).all();
      worstOff = std::max(worstOff, within ? onFace : 1.0);
    }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(inside, 5000);
  EXPECT_LT(worstOff, 1e-5) << "depth is single precision";
  // Deterministic.
  cv::Mat first = h.out<cv::Mat>("image").clone();
  ASSERT_TRUE(h.run());
  EXPECT_EQ(cv::norm(first, h.out<cv::Mat>("image"), cv::NORM_INF), 0);
}

TEST(SimulatedCamera, ChessboardTextureCornersAreWhereProjectPointsPutsThem) {
  TempDir t;
  // A 10 x 7 board of 50-pixel squares with a white margin of 40 pixels: 9 x 6 inner corners.
  const int sq = 50, margin = 40, cols = 10, rows = 7;
  cv::Mat board(rows * sq + 2 * margin, cols * sq + 2 * margin, CV_8UC3, cv::Scalar::all(255));
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      if ((r + c) % 2 == 0) cv::rectangle(board, cv::Rect(margin + c * sq, margin + r * sq, sq, sq), cv::Scalar::all(0), cv::FILLED);
  cv::imwrite(t.file("board.png"), board);
  // The plane: 0.58 x 0.43 m (the image's aspect), thinnest along z, facing the camera with +z.
  const double W = 0.58, H = W * board.rows / board.cols;
  std::string size = std::to_string(W) + " " + std::to_string(H) + " 0.002";
  RobotModel scene = loadRobotFile(t.write("board.urdf", oneBox(size, "0.9 0.05 0.1", "0.1 -1.35 0.25",
                                                       "  <material name=\"m\"><color rgba=\"1 1 1 1\"/><texture filename=\"board.png\"/></material>\n")));
  ASSERT_EQ(scene.links[1].visuals[0].texture, t.file("board.png"));
  Harness h("Robot/SimulatedCamera");
  h.input("scene", scene).input("pose", lookingAlongX(Eigen::Vector3d::Zero())).set("samples", 3).set("background", 128);
  ASSERT_TRUE(h.run()) << h.error();
  cv::Mat gray;
  cv::cvtColor(h.out<cv::Mat>("image"), gray, cv::COLOR_BGR2GRAY);
  cv::imwrite(t.file("render.png"), gray);
  std::vector<cv::Point2f> found;
  ASSERT_TRUE(cv::findChessboardCorners(gray, cv::Size(cols - 1, rows - 1), found));
  cv::cornerSubPix(gray, found, cv::Size(5, 5), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-4));
  // The same corners in 3D: the texture spans the +z face, u along +x, v down along -y.
  const Pose P = scene.linkPoses[1];
  std::vector<Eigen::Vector3d> world;
  for (int r = 1; r < rows; ++r)
    for (int c = 1; c < cols; ++c) {
      double u = static_cast<double>(margin + c * sq) / board.cols, v = static_cast<double>(margin + r * sq) / board.rows;
      world.push_back(P * Eigen::Vector3d(u * W - W / 2, H / 2 - v * H, 0.001));
    }
  std::vector<cv::Point2f> want = project(world, h.out<CameraModel>("camera"));
  // findChessboardCorners may start from either end: match each found corner to its nearest.
  double worst = 0, sum = 0;
  for (const auto& f : found) {
    double best = 1e9;
    for (const auto& w : want) best = std::min(best, static_cast<double>(cv::norm(f - w)));
    worst = std::max(worst, best);
    sum += best;
  }
  EXPECT_LT(sum / static_cast<double>(found.size()), 0.1);
  EXPECT_LT(worst, 0.25);
  std::cout << "chessboard corners: mean " << sum / static_cast<double>(found.size()) << " px, worst " << worst << " px\n";
}

TEST(SimulatedCamera, HeadCameraSeesTheArmAndNotWithoutIt) {
  RobotModel arm = loadRobotFile(kArm);  // posed at zero: the arm stands straight up at x = 0
  Harness h("Robot/SimulatedCamera");
  h.input("robot", arm).set("link", std::string("head_camera"));
  ASSERT_TRUE(h.run()) << h.error();
  const cv::Mat& depth = h.out<cv::Mat>("depth");
  // The head camera is 0.3 m behind the arm's axis and looks along +x at the forearm's height.
  float z = depth.at<float>(240, 320);
  const Pose& cam = h.out<Pose>("pose");
  EXPECT_NEAR(cam.translation().x(), -0.25, 1e-12);
  EXPECT_NEAR(z, 0.25 - 0.035, 1e-4) << "the front of the 0.07 m forearm box";
  h.set("showRobot", false);
  ASSERT_TRUE(h.run());
  EXPECT_TRUE(std::isnan(h.out<cv::Mat>("depth").at<float>(240, 320)));
}

TEST(SimulatedCamera, ShelfSceneShowsTheBookCoverAtItsDepth) {
  RobotModel scene = loadRobotFile(sourceDir() + "/nets/scenes/shelf.urdf");
  Harness h("Robot/SimulatedCamera");
  Eigen::Vector3d at(0.3, 0.08, 0.72);  // level with the book's centre, 0.545 m from its cover
  h.input("scene", scene).input("pose", lookingAlongX(at));
  ASSERT_TRUE(h.run()) << h.error();
  const cv::Mat& depth = h.out<cv::Mat>("depth");
  EXPECT_NEAR(depth.at<float>(240, 320), 0.845 - 0.3, 1e-5);
  // The cover shows the graffiti: far from uniform.
  cv::Scalar mean, sd;
  cv::meanStdDev(h.out<cv::Mat>("image")(cv::Rect(300, 220, 40, 40)), mean, sd);
  EXPECT_GT(sd[0] + sd[1] + sd[2], 30);
}

TEST(SimulatedCamera, BadInputNamesTheThing) {
  TempDir t;
  {
    Harness h("Robot/LoadRobot");
    h.set("path", t.write("s.urdf", oneBox("1 1 1", "0 0 0", "0 0 0",
                                           "  <material name=\"m\"><texture filename=\"nowhere.png\"/></material>\n")));
    EXPECT_FALSE(h.run());
    EXPECT_TRUE(contains(h.error(), "texture file '" + t.file("nowhere.png") + "' does not exist")) << h.error();
  }
  {
    std::ofstream(t.file("broken.png")) << "not an image";
    RobotModel scene = loadRobotFile(t.write("b.urdf", oneBox("1 1 1", "2 0 0", "0 0 0",
                                                     "  <material name=\"m\"><texture filename=\"broken.png\"/></material>\n")));
    Harness h("Robot/SimulatedCamera");
    h.input("scene", scene).input("pose", lookingAlongX(Eigen::Vector3d::Zero()));
    EXPECT_FALSE(h.run());
    EXPECT_TRUE(contains(h.error(), "link 'thing' of 'scene': cannot read texture")) << h.error();
  }
  {
    Harness h("Robot/SimulatedCamera");
    h.input("robot", loadRobotFile(kArm)).set("link", std::string("eye"));
    EXPECT_FALSE(h.run());
    EXPECT_TRUE(contains(h.error(), "parameter 'link': robot 'imagenets_arm' has no link 'eye'")) << h.error();
  }
  {
    Harness h("Robot/SimulatedCamera");
    h.input("scene", loadRobotFile(kArm));
    EXPECT_FALSE(h.run());
    EXPECT_TRUE(contains(h.error(), "input 'robot'") && contains(h.error(), "input 'pose'")) << h.error();
  }
}

TEST(RobotLookNet, GripperCameraSeesTheBookAndTheHeadSeesTheGripperCamera) {
  auto net = loadNet(sourceDir() + "/nets/robot-look.inet");
  Executor ex(*net);
  for (int run = 0; run < 2; ++run) {
    RunResult r = ex.run();
    ASSERT_EQ(r.status, RunStatus::Done) << (r.failures.empty() ? "" : r.failures[0].text);
  }
  // The goal: the gripper camera at (0.35, 0.08, 0.72) looking along +x, image upright.
  const Pose& cam = net->blockByName("gripperView")->output("pose").get<Pose>();
  EXPECT_LT((cam.translation() - Eigen::Vector3d(0.35, 0.08, 0.72)).norm(), 1e-4);
  EXPECT_GT(cam.linear().col(2).dot(Eigen::Vector3d::UnitX()), 0.9999);
  EXPECT_GT(cam.linear().col(1).dot(-Eigen::Vector3d::UnitZ()), 0.9999) << "image rows go down";
  // It sees the book's cover, 0.845 - 0.35 m ahead, in the middle of the image.
  const cv::Mat& depth = net->blockByName("gripperView")->output("depth").get<cv::Mat>();
  EXPECT_NEAR(depth.at<float>(240, 320), 0.495, 2e-4);
  // The head camera looks at the gripper camera: what it sees in the middle is the camera's
  // housing, a few centimetres short of the camera's origin.
  const Pose& head = net->blockByName("headView")->output("pose").get<Pose>();
  Eigen::Vector3d to = cam.translation() - head.translation();
  EXPECT_GT(head.linear().col(2).dot(to.normalized()), std::cos(0.01 * M_PI / 180));
  float z = net->blockByName("headView")->output("depth").get<cv::Mat>().at<float>(240, 320);
  ASSERT_TRUE(std::isfinite(z));
  EXPECT_LT(z, to.norm() + 1e-3);
  EXPECT_GT(z, to.norm() - 0.05);
  // Two runs, one move each.
  EXPECT_EQ(net->blockByName("arm")->output("device").get<RobotDeviceHandle>()->moves(), 1u);
  EXPECT_EQ(net->blockByName("head")->output("device").get<RobotDeviceHandle>()->moves(), 1u);
}
