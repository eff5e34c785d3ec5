// The Designer's 3D viewer: the scene model's conversions (no OpenGL), and rendering under
// Xvfb (Mesa's llvmpipe): points, frusta and frames drawn from a known camera land where
// cv::projectPoints puts them; picking; the robot scene net shown whole; bad input.

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QListWidget>
#include <QMenu>
#include <QToolButton>
#include <QImage>
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <pcl/common/common.h>
#include <regex>
#include <set>
#include <sstream>

#include "GuiTestMain.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/CameraModel.h"
#include "logicnet/Executor.h"
#include "logicnet/Net.h"
#include "logicnet/NetFile.h"
#include "logicnet/Payloads.h"
#include "logicnet/PluginManager.h"
#include "logicnet/PointCloud.h"
#include "logicnet/RobotModel.h"
#include "logicnet/Types.h"
#include "view3d/Scene3D.h"
#include "view3d/View3DPanel.h"
#include "view3d/View3DWindow.h"

using namespace inet;
using namespace inet::designer;

namespace {
const std::string kSource = INET_SOURCE_DIR;
const std::string kUrdf = kSource + "/nets/robots/imagenets-arm.urdf";

/// A pose from a rotation vector (rad) and a translation (m).
Pose makePose(const cv::Vec3d& rvec, const cv::Vec3d& t) {
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  Pose p = Pose::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) p.linear()(i, j) = R(i, j);
    p.translation()(i) = t[i];
  }
  return p;
}

/// The test camera: fx != fy, the principal point off centre, rotated and translated.
CameraModel testCamera() {
  CameraModel c;
  c.K = cv::Matx33d(520.0, 0.0, 301.3, 0.0, 545.0, 227.6, 0.0, 0.0, 1.0);
  c.imageSize = cv::Size(640, 480);
  // Looks roughly along world +x from (-2, 0.5, 1), tilted and rolled a little.
  Pose look = Pose::Identity();
  look.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // camera z -> world x, camera x -> world -y, camera y -> world -z
  c.pose = makePose({0.0, 0.0, 0.12}, {-2.0, 0.5, 1.0}) * look * makePose({0.15, -0.1, 0.05}, {0, 0, 0});
  return c;
}

/// cv::projectPoints of world points through `cam` (no distortion).
std::vector<cv::Point2d> project(const CameraModel& cam, const std::vector<Eigen::Vector3f>& world) {
  Pose w2c = cam.pose.inverse();
  cv::Matx33d R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = w2c.linear()(i, j);
  cv::Vec3d rvec, tvec(w2c.translation().x(), w2c.translation().y(), w2c.translation().z());
  cv::Rodrigues(R, rvec);
  std::vector<cv::Point3d> obj;
  for (const auto& p : world) obj.emplace_back(p.x(), p.y(), p.z());
  std::vector<cv::Point2d> img;
  cv::projectPoints(obj, rvec, tvec, cv::Mat(cam.K), cv::Mat(), img);
  return img;
}

/// A world point at camera coordinates (x, y, z).
Eigen::Vector3f inCamera(const CameraModel& cam, double x, double y, double z) {
  return (cam.pose * Eigen::Vector3d(x, y, z)).cast<float>();
}

cv::Mat toMat(const QImage& img) {
  QImage rgb = img.convertToFormat(QImage::Format_RGB888);
  cv::Mat m(rgb.height(), rgb.width(), CV_8UC3, const_cast<uchar*>(rgb.constBits()), static_cast<size_t>(rgb.bytesPerLine()));
  cv::Mat out;
  cv::cvtColor(m, out, cv::COLOR_RGB2BGR);
  return out;
}

/// Pixels within `tol` of colour `rgb` (per channel).
cv::Mat colourMask(const cv::Mat& bgr, const cv::Vec3b& rgb, int tol = 8) {
  cv::Mat mask;
  cv::Scalar c(rgb[2], rgb[1], rgb[0]);
  cv::inRange(bgr, c - cv::Scalar::all(tol), c + cv::Scalar::all(tol), mask);
  return mask;
}

/// Distance from `p` (pixel coordinates, centres at integers) to the nearest set pixel of `mask`.
double nearestSet(const cv::Mat& mask, cv::Point2d p, int window = 6) {
  double best = 1e9;
  int cx = static_cast<int>(std::lround(p.x)), cy = static_cast<int>(std::lround(p.y));
  for (int y = cy - window; y <= cy + window; ++y)
    for (int x = cx - window; x <= cx + window; ++x)
      if (x >= 0 && y >= 0 && x < mask.cols && y < mask.rows && mask.at<uchar>(y, x))
        best = std::min(best, std::hypot(x - p.x, y - p.y));
  return best;
}

Value cloudValue(const std::vector<Eigen::Vector3f>& pts, const std::vector<cv::Vec3b>& rgb) {
  PointCloud pc;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    pcl::PointXYZRGB p;
    p.x = pts[i].x(), p.y = pts[i].y(), p.z = pts[i].z();
    p.r = rgb[i][0], p.g = rgb[i][1], p.b = rgb[i][2];
    pc.push_back(p);
  }
  return Value::make<PointCloud>(type::PointCloud, std::move(pc));
}

/// Runs Robot/LoadRobot on the arm's URDF and returns its robot output.
Value loadArm() {
  Net net;
  int id = net.addBlock("Robot/LoadRobot", "robot");
  net.block(id)->setParamText("path", kUrdf);
  Executor ex(net, {.threads = 1});
  RunResult r = ex.run();
  if (r.status != RunStatus::Done) return {};
  return net.block(id)->output("robot");
}

/// Where the tests leave their pictures for a person to look at (a folder of the build tree,
/// overwritten by each run).
QString tempPath(const QString& name) {
  QDir dir(INET_VIEW3D_OUT_DIR);
  dir.mkpath(".");
  return dir.filePath(name);
}
}  // namespace

class View3DGui : public QObject {
  Q_OBJECT

  /// A bare view of the camera's image size, black, without grid and axes.
  std::unique_ptr<View3DWindow> bareView(const CameraModel& cam) {
    auto w = std::make_unique<View3DWindow>();
    w->resize(cam.imageSize.width, cam.imageSize.height);
    w->setShowGrid(false);
    w->setShowAxes(false);
    w->setBackground(Qt::black);
    w->show();
    if (!QTest::qWaitForWindowExposed(w.get())) return nullptr;
    return w;
  }

  /// The test points as 9-pixel dots ("dots"), seen from the hidden camera layer "cam".
  bool showDotsFrom(View3DWindow& w, const CameraModel& cam, const std::vector<Eigen::Vector3f>& pts) {
    w.scene().setValue("dots", cloudValue(pts, kColours));
    Style s = w.scene().layer("dots")->style;
    s.pointSize = 9;
    w.scene().setStyle("dots", s);
    w.scene().setValue("cam", Value::make<CameraModel>(type::Camera, cam));
    w.scene().setVisible("cam", false);
    return w.viewFromCamera("cam");
  }

  const std::vector<cv::Vec3b> kColours{{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 0}, {255, 0, 255}, {0, 255, 255}};

  std::vector<Eigen::Vector3f> testPoints(const CameraModel& cam) {
    return {inCamera(cam, -0.6, -0.4, 2.5), inCamera(cam, 0.5, -0.3, 3.0), inCamera(cam, 0.0, 0.0, 2.0),
            inCamera(cam, -0.3, 0.45, 3.5), inCamera(cam, 0.9, 0.6, 4.0), inCamera(cam, 0.05, -0.2, 1.5)};
  }

 private slots:
  void initTestCase() {
    QSurfaceFormat::setDefaultFormat(View3DWindow::requestedFormat());
    PluginManager::loadGlobalOnce();
    QVERIFY2(BlockRegistry::global().find("Robot/LoadRobot"), "the robot plug-in is not loaded (INET_PLUGIN_PATH)");
  }

  // ---- Scene3D without OpenGL -------------------------------------------------------------

  void cloudSkipsNaNPoints() {
    PointCloud pc;
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    const float xyz[7][3] = {{0.1f, 0.2f, 0.3f}, {nan, 0, 0}, {-1.5f, 2.0f, 0.25f}, {0, nan, 1}, {3.0f, -0.5f, -2.0f},
                             {0, 0, inf}, {0.7f, 0.7f, 0.7f}};
    for (int i = 0; i < 7; ++i) {
      pcl::PointXYZRGB p;
      p.x = xyz[i][0], p.y = xyz[i][1], p.z = xyz[i][2];
      p.r = static_cast<uint8_t>(10 * i), p.g = static_cast<uint8_t>(20 * i), p.b = static_cast<uint8_t>(30 * i);
      pc.push_back(p);
    }
    pc.is_dense = false;
    Scene3D scene;
    QVERIFY(scene.setValue("c", Value::make<PointCloud>(type::PointCloud, pc)));
    const Layer& l = *scene.layer("c");
    QCOMPARE(l.kind, LayerKind::Cloud);
    std::vector<int> finite;
    for (int i = 0; i < 7; ++i)
      if (std::isfinite(xyz[i][0]) && std::isfinite(xyz[i][1]) && std::isfinite(xyz[i][2])) finite.push_back(i);
    QCOMPARE(l.geometry.points.size(), finite.size());
    for (std::size_t k = 0; k < finite.size(); ++k) {
      const auto& p = pc[static_cast<std::size_t>(finite[k])];
      const ColorVertex& v = l.geometry.points[k];
      QCOMPARE(v.x, p.x);
      QCOMPARE(v.y, p.y);
      QCOMPARE(v.z, p.z);
      QCOMPARE(int(v.r), int(p.r));
      QCOMPARE(int(v.g), int(p.g));
      QCOMPARE(int(v.b), int(p.b));
    }
    pcl::PointXYZRGB lo, hi;
    pcl::getMinMax3D(pc, lo, hi);
    QCOMPARE(l.geometry.bounds.min(), Eigen::Vector3f(lo.x, lo.y, lo.z));
    QCOMPARE(l.geometry.bounds.max(), Eigen::Vector3f(hi.x, hi.y, hi.z));
    QCOMPARE(scene.bounds().min(), l.geometry.bounds.min());

    // Height colouring: the lowest point takes the map's first colour, the highest its last.
    Style s = l.style;
    s.colorMode = ColorMode::Height;
    s.colorMap = ColorMap::Jet;
    scene.setStyle("c", s);
    cv::Mat ramp = (cv::Mat_<uchar>(1, 2) << 0, 255), jet;
    cv::applyColorMap(ramp, jet, cv::COLORMAP_JET);
    const auto& pts = scene.layer("c")->geometry.points;
    auto lowest = std::min_element(pts.begin(), pts.end(), [](auto& a, auto& b) { return a.z < b.z; });
    auto highest = std::max_element(pts.begin(), pts.end(), [](auto& a, auto& b) { return a.z < b.z; });
    QCOMPARE(int(lowest->r), int(jet.at<cv::Vec3b>(0, 0)[2]));
    QCOMPARE(int(lowest->b), int(jet.at<cv::Vec3b>(0, 0)[0]));
    QCOMPARE(int(highest->r), int(jet.at<cv::Vec3b>(0, 1)[2]));
    QCOMPARE(int(highest->b), int(jet.at<cv::Vec3b>(0, 1)[0]));

    // Clusters: one distinct colour each.
    std::vector<PointCloud> clusters(3);
    for (int c = 0; c < 3; ++c)
      for (int i = 0; i < 4; ++i) clusters[static_cast<std::size_t>(c)].push_back(pcl::PointXYZRGB(float(c), float(i), 0.0f));
    QVERIFY(scene.setValue("k", Value::make<std::vector<PointCloud>>("clouds", clusters)));
    const auto& kp = scene.layer("k")->geometry.points;
    QCOMPARE(kp.size(), std::size_t(12));
    std::set<std::tuple<int, int, int>> colours;
    for (int c = 0; c < 3; ++c) {
      const ColorVertex& first = kp[static_cast<std::size_t>(4 * c)];
      for (int i = 1; i < 4; ++i) QCOMPARE(int(kp[static_cast<std::size_t>(4 * c + i)].g), int(first.g));
      colours.insert({first.r, first.g, first.b});
    }
    QCOMPARE(colours.size(), std::size_t(3));
  }

  void boxesFromFifteenColumnMatrix() {
    // Two boxes: centre, extents, rotation row by row (columns = the box's axes).
    cv::Matx33d R1 = cv::Matx33d::eye(), R2;
    cv::Rodrigues(cv::Vec3d(0.2, -0.4, 0.9), R2);
    cv::Mat m(3, 15, CV_64F);
    auto fill = [&](int r, cv::Vec3d c, cv::Vec3d e, const cv::Matx33d& R) {
      for (int i = 0; i < 3; ++i) m.at<double>(r, i) = c[i], m.at<double>(r, 3 + i) = e[i];
      for (int i = 0; i < 9; ++i) m.at<double>(r, 6 + i) = R(i / 3, i % 3);
    };
    fill(0, {1, 2, 0.5}, {0.4, 0.2, 1.0}, R1);
    fill(1, {-0.5, 0.3, 1.2}, {0.3, 0.6, 0.9}, R2);
    fill(2, {0, 0, 0}, {1, 1, 1}, R1);
    m.at<double>(2, 4) = std::numeric_limits<double>::quiet_NaN();
    Scene3D scene;
    QVERIFY(scene.setValue("boxes", Value::make<cv::Mat>(type::Matrix, m)));
    const Layer& l = *scene.layer("boxes");
    QCOMPARE(l.kind, LayerKind::Boxes);
    QCOMPARE(l.geometry.lines.size(), std::size_t(2 * 12 * 2));  // 12 edges of 2 vertices per box
    QVERIFY2(!l.note.empty(), "the NaN row is reported");
    Eigen::AlignedBox3f want;
    for (int b = 0; b < 2; ++b) {
      cv::Vec3d c(m.at<double>(b, 0), m.at<double>(b, 1), m.at<double>(b, 2));
      cv::Vec3d e(m.at<double>(b, 3), m.at<double>(b, 4), m.at<double>(b, 5));
      cv::Matx33d R;
      for (int i = 0; i < 9; ++i) R(i / 3, i % 3) = m.at<double>(b, 6 + i);
      // Every corner centre + R * (+-e/2) is the end of exactly three edges.
      for (int k = 0; k < 8; ++k) {
        cv::Vec3d s((k & 1) ? 0.5 : -0.5, (k & 2) ? 0.5 : -0.5, (k & 4) ? 0.5 : -0.5);
        cv::Vec3d corner = c + R * cv::Vec3d(s[0] * e[0], s[1] * e[1], s[2] * e[2]);
        want.extend(Eigen::Vector3f(float(corner[0]), float(corner[1]), float(corner[2])));
        int ends = 0;
        for (std::size_t i = static_cast<std::size_t>(b) * 24; i < static_cast<std::size_t>(b + 1) * 24; ++i) {
          const ColorVertex& v = l.geometry.lines[i];
          if (std::abs(v.x - corner[0]) < 1e-5 && std::abs(v.y - corner[1]) < 1e-5 && std::abs(v.z - corner[2]) < 1e-5) ++ends;
        }
        QCOMPARE(ends, 3);
      }
    }
    QVERIFY(l.geometry.bounds.min().isApprox(want.min(), 1e-5f));
    QVERIFY(l.geometry.bounds.max().isApprox(want.max(), 1e-5f));

    // An N x 3 matrix is points; other shapes are refused.
    cv::Mat pts = (cv::Mat_<double>(2, 3) << 1, 2, 3, 4, 5, 6);
    QVERIFY(scene.setValue("pts", Value::make<cv::Mat>(type::Matrix, pts)));
    QCOMPARE(scene.layer("pts")->geometry.points.size(), std::size_t(2));
    QCOMPARE(scene.layer("pts")->geometry.points[1].y, 5.0f);
    QVERIFY(!Scene3D::canShow(Value::make<cv::Mat>(type::Matrix, cv::Mat::zeros(2, 4, CV_64F))));

    // A plane a x + b y + c z + d = 0: a patch around the point nearest the origin.
    Numbers plane{0.0, 0.0, 2.0, -3.0};  // z = 1.5
    QVERIFY(scene.setValue("plane", Value::make<Numbers>(type::Numbers, plane)));
    const Layer& pl = *scene.layer("plane");
    QCOMPARE(pl.geometry.transparent.size(), std::size_t(6));
    for (const MeshVertex& v : pl.geometry.transparent) QCOMPARE(v.z, 1.5f);
    QVERIFY(pl.geometry.bounds.center().isApprox(Eigen::Vector3f(0, 0, 1.5f), 1e-5f));
    QCOMPARE(pl.geometry.bounds.sizes().x(), pl.style.planeSize);
  }

  void robotGeometryOfTheArm() {
    Value v = loadArm();
    QVERIFY2(v.is<RobotModel>(), "Robot/LoadRobot gave no robot");
    const RobotModel& robot = v.get<RobotModel>();
    // The URDF's visuals, counted in the file itself.
    std::ifstream in(kUrdf);
    std::stringstream text;
    text << in.rdbuf();
    const std::string urdf = text.str();
    const std::regex visualTag("<visual[ >]");
    const std::ptrdiff_t visualsInFile =
        std::distance(std::sregex_iterator(urdf.begin(), urdf.end(), visualTag), std::sregex_iterator());
    std::size_t visuals = 0, boxes = 0, cylinders = 0, spheres = 0, meshTriangles = 0;
    for (const RobotLink& link : robot.links)
      for (const RobotVisual& vis : link.visuals) {
        ++visuals;
        boxes += vis.shape == RobotVisual::Shape::Box;
        cylinders += vis.shape == RobotVisual::Shape::Cylinder;
        spheres += vis.shape == RobotVisual::Shape::Sphere;
        if (vis.shape == RobotVisual::Shape::Mesh && vis.mesh) meshTriangles += vis.mesh->triangles.size();
      }
    QCOMPARE(static_cast<std::ptrdiff_t>(visuals), visualsInFile);
    QVERIFY(meshTriangles > 0);
    Scene3D scene;
    QVERIFY(scene.setValue("robot", v));
    const Layer& l = *scene.layer("robot");
    QCOMPARE(l.kind, LayerKind::Robot);
    // The tessellation: 12 triangles a box, 4 x 32 a cylinder (side and caps), 22 x 24 a sphere.
    const std::size_t triangles = 12 * boxes + 128 * cylinders + 528 * spheres + meshTriangles;
    QCOMPARE(l.geometry.triangles.size(), 3 * triangles);
    qInfo("arm: %zu visuals (%zu boxes, %zu cylinders, %zu spheres), %zu mesh triangles, %zu triangles drawn", visuals,
          boxes, cylinders, spheres, meshTriangles, triangles);
    // Every box corner and mesh vertex, placed by the link poses, lies inside the layer's bounds.
    Eigen::AlignedBox3f grown = l.geometry.bounds;
    grown.extend(grown.min() - Eigen::Vector3f::Constant(1e-4f));
    grown.extend(grown.max() + Eigen::Vector3f::Constant(1e-4f));
    int checked = 0;
    for (std::size_t i = 0; i < robot.links.size(); ++i)
      for (const RobotVisual& vis : robot.links[i].visuals) {
        Pose T = robot.linkPoses.at(i) * vis.origin;
        if (vis.shape == RobotVisual::Shape::Box)
          for (int k = 0; k < 8; ++k) {
            Eigen::Vector3d s((k & 1) ? 0.5 : -0.5, (k & 2) ? 0.5 : -0.5, (k & 4) ? 0.5 : -0.5);
            QVERIFY(grown.contains((T * s.cwiseProduct(vis.size)).cast<float>()));
            ++checked;
          }
        if (vis.shape == RobotVisual::Shape::Mesh && vis.mesh)
          for (const auto& p : vis.mesh->vertices) {
            QVERIFY(grown.contains((T * p.cast<double>()).cast<float>()));
            ++checked;
          }
      }
    QVERIFY(checked > 8);
  }

  // ---- Rendering ----------------------------------------------------------------------------

  void pointsLandWhereProjectPointsSays() {
    const CameraModel cam = testCamera();
    auto w = bareView(cam);
    QVERIFY(w);
    const auto pts = testPoints(cam);
    QVERIFY(showDotsFrom(*w, cam, pts));
    QImage shot = w->grabFramebuffer();
    QCOMPARE(shot.size(), QSize(cam.imageSize.width, cam.imageSize.height));
    shot.save(tempPath("points.png"));
    cv::Mat img = toMat(shot);
    const auto want = project(cam, pts);
    double worst = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      cv::Mat mask = colourMask(img, kColours[i], 2);
      cv::Moments mo = cv::moments(mask, true);
      QVERIFY2(mo.m00 > 20, qPrintable(QString("point %1 is not drawn").arg(i)));
      cv::Point2d centre(mo.m10 / mo.m00, mo.m01 / mo.m00);
      double err = cv::norm(centre - want[i]);
      worst = std::max(worst, err);
      QVERIFY2(err <= 1.0, qPrintable(QString("point %1 at (%2, %3), projectPoints (%4, %5)")
                                          .arg(i)
                                          .arg(centre.x)
                                          .arg(centre.y)
                                          .arg(want[i].x)
                                          .arg(want[i].y)));
      // The view's own projection agrees as well.
      QPointF at;
      QVERIFY(w->project(pts[i], at));
      QVERIFY(std::hypot(at.x() - want[i].x, at.y() - want[i].y) < 0.01);
    }
    qInfo("%zu points: largest distance of a blob centre from cv::projectPoints %.3f px (%s)", pts.size(), worst,
          qPrintable(w->glInfo()));
  }

  void frustumAndFrameLandWhereProjectPointsSays() {
    const CameraModel cam = testCamera();
    auto w = bareView(cam);
    QVERIFY(w);
    // A second camera, 2.5 m in front of the first, turned towards its left.
    CameraModel other;
    other.K = cv::Matx33d(300, 0, 170, 0, 280, 110, 0, 0, 1);
    other.imageSize = cv::Size(320, 240);
    other.pose = cam.pose * makePose({0.1, 0.6, -0.2}, {0.4, 0.1, 2.5});
    w->scene().setValue("cam", Value::make<CameraModel>(type::Camera, cam));
    w->scene().setVisible("cam", false);
    w->scene().setValue("other", Value::make<CameraModel>(type::Camera, other));
    Style fs = w->scene().layer("other")->style;
    fs.frustumDepth = 0.6f;
    fs.color = {1.0f, 1.0f, 1.0f};
    w->scene().setStyle("other", fs);
    // A pose frame at the lower left of the view.
    Pose frame = cam.pose * makePose({0.4, 0.3, 0.2}, {-0.8, 0.35, 3.0});
    w->scene().setValue("frame", Value::make<Pose>(type::Pose, frame));
    Style ps = w->scene().layer("frame")->style;
    ps.axisLength = 0.5f;
    w->scene().setStyle("frame", ps);
    QVERIFY(w->viewFromCamera("cam"));
    QImage shot = w->grabFramebuffer();
    shot.save(tempPath("frustum-frame.png"));
    cv::Mat img = toMat(shot);

    // The frustum: its centre, the far corners, and the midpoints of all its edges.
    Eigen::Vector3f c[4];
    QVERIFY(scene3d::frustumCorners(other.K, other.imageSize, 0.6f, c));
    std::vector<Eigen::Vector3f> onFrustum;
    Eigen::Vector3f centre = other.pose.translation().cast<float>();
    Eigen::Isometry3f T = other.pose.cast<float>();
    onFrustum.push_back(centre);
    for (int i = 0; i < 4; ++i) {
      Eigen::Vector3f corner = T * c[i], next = T * c[(i + 1) % 4];
      onFrustum.push_back(corner);
      onFrustum.push_back((centre + corner) / 2);
      onFrustum.push_back((corner + next) / 2);
    }
    // The far corners of the image: where OpenCV puts the pixel corners (-0.5, -0.5) ... at depth 0.6.
    {
      std::vector<cv::Point3d> farCam{{(-0.5 - 170) / 300 * 0.6, (-0.5 - 110) / 280 * 0.6, 0.6}};
      std::vector<cv::Point2d> back;
      cv::projectPoints(farCam, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Mat(other.K), cv::Mat(), back);
      QVERIFY(std::abs(back[0].x + 0.5) < 1e-9 && std::abs(back[0].y + 0.5) < 1e-9);
      QVERIFY((c[0] - Eigen::Vector3f(float(farCam[0].x), float(farCam[0].y), 0.6f)).norm() < 1e-6f);
    }
    cv::Mat white = colourMask(img, {255, 255, 255}, 8);
    const auto wantF = project(cam, onFrustum);
    double worstF = 0;
    for (std::size_t i = 0; i < wantF.size(); ++i) {
      double d = nearestSet(white, wantF[i]);
      worstF = std::max(worstF, d);
      QVERIFY2(d <= 1.0, qPrintable(QString("frustum point %1 (%2, %3): nearest line pixel %4 px away")
                                        .arg(i)
                                        .arg(wantF[i].x)
                                        .arg(wantF[i].y)
                                        .arg(d)));
    }
    // Away from the lines (the middle of the far plane) nothing is drawn.
    const auto mid = project(cam, {T * ((c[0] + c[2]) / 2)});
    QVERIFY(nearestSet(white, mid[0], 3) > 3);

    // The frame: each axis in its colour, from the origin to the tip.
    const cv::Vec3b axisColour[3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}};
    double worstA = 0, worstTip = 0;
    for (int a = 0; a < 3; ++a) {
      Eigen::Vector3d tip = frame * (Eigen::Vector3d::Unit(a) * 0.5), o = frame.translation();
      const auto want = project(cam, {((o + tip) / 2).cast<float>(), ((o + 3 * tip) / 4).cast<float>(), tip.cast<float>()});
      cv::Mat mask = colourMask(img, axisColour[a], 8);
      for (std::size_t k = 0; k < want.size(); ++k) {
        const cv::Point2d& p = want[k];
        double d = nearestSet(mask, p);
        // A line's last pixel may be left out (OpenGL's diamond-exit rule): at the free end of
        // an axis the nearest drawn pixel may be one pixel further, diagonally at most.
        const bool atTip = k == 2;
        (atTip ? worstTip : worstA) = std::max(atTip ? worstTip : worstA, d);
        QVERIFY2(d <= (atTip ? 1.5 : 1.0),
                 qPrintable(QString("axis %1 at (%2, %3): nearest pixel %4 px away").arg(a).arg(p.x).arg(p.y).arg(d)));
      }
    }
    qInfo("frustum: %zu points within %.3f px; frame: 6 points on the axes within %.3f px, the 3 tips within %.3f px "
          "of cv::projectPoints", wantF.size(), worstF, worstA, worstTip);
  }

  void imageOnTheFarPlaneFillsTheCamerasOwnView() {
    // Seen from its own camera, the far plane of a frustum is exactly the image: each window pixel
    // must show the image's pixel (the texture is sampled at the texel centres).
    const CameraModel cam = testCamera();
    auto w = bareView(cam);
    QVERIFY(w);
    cv::Mat aloe = cv::imread("/usr/share/doc/opencv-doc/examples/data/aloeL.jpg", cv::IMREAD_COLOR);
    QVERIFY(!aloe.empty());
    cv::Mat image = aloe(cv::Rect(0, 0, cam.imageSize.width, cam.imageSize.height)).clone();
    w->scene().setValue("cam", Value::make<CameraModel>(type::Camera, cam));
    Style s = w->scene().layer("cam")->style;
    s.opacity = 1.0f;
    w->scene().setStyle("cam", s);
    QVERIFY(w->scene().setImage("cam", Value::make<cv::Mat>(type::Image, image)));
    QVERIFY(w->scene().layer("cam")->geometry.hasQuad);
    QVERIFY(w->viewFromCamera("cam"));
    cv::Mat shot = toMat(w->grabFramebuffer());
    shot.convertTo(shot, CV_8UC3);
    cv::imwrite(tempPath("image-on-far-plane.png").toStdString(), shot);
    const cv::Rect inner(3, 3, image.cols - 6, image.rows - 6);  // the frustum's edges lie on the border
    cv::Mat diff;
    cv::absdiff(shot(inner), image(inner), diff);
    double maxDiff = 0;
    cv::minMaxLoc(diff.reshape(1), nullptr, &maxDiff);
    const double meanDiff = cv::mean(diff.reshape(1))[0];
    qInfo("image on the far plane against the image: mean difference %.3f, largest %.0f (of 255)", meanDiff, maxDiff);
    QVERIFY(meanDiff < 1.0);
    QVERIFY(maxDiff <= 8);
  }

  void clickPicksThePoint() {
    const CameraModel cam = testCamera();
    auto w = bareView(cam);
    QVERIFY(w);
    const auto pts = testPoints(cam);
    QVERIFY(showDotsFrom(*w, cam, pts));
    w->update();
    QTest::qWait(50);
    const auto want = project(cam, pts);
    QSignalSpy picked(w.get(), &View3DWindow::pointPicked);
    QSignalSpy missed(w.get(), &View3DWindow::pickMissed);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      // Click one pixel off the centre: still the point.
      QPoint at(static_cast<int>(std::lround(want[i].x)) + 1, static_cast<int>(std::lround(want[i].y)));
      QTest::mouseClick(w.get(), Qt::LeftButton, {}, at);
      QCOMPARE(picked.count(), static_cast<int>(i + 1));
      const QList<QVariant> args = picked.last();
      QCOMPARE(args.at(0).toString(), QString("dots"));
      QVector3D p = args.at(1).value<QVector3D>();
      QCOMPARE(p.x(), pts[i].x());
      QCOMPARE(p.y(), pts[i].y());
      QCOMPARE(p.z(), pts[i].z());
      QColor c = args.at(2).value<QColor>();
      QCOMPARE(c.red(), int(kColours[i][0]));
      QCOMPARE(c.green(), int(kColours[i][1]));
      QCOMPARE(c.blue(), int(kColours[i][2]));
    }
    // Far from every point: a miss.
    QTest::mouseClick(w.get(), Qt::LeftButton, {}, QPoint(5, 475));
    QCOMPARE(missed.count(), 1);
    QCOMPARE(picked.count(), static_cast<int>(pts.size()));
  }

  void mouseAndStandardViews() {
    auto w = std::make_unique<View3DWindow>();
    w->resize(800, 600);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w.get()));
    w->scene().setValue("p", Value::make<Pose>(type::Pose, Pose::Identity()));
    w->fitView();
    auto at = [&](float x, float y, float z) {
      QPointF p;
      w->project({x, y, z}, p);
      return p;
    };
    // Top: x to the right, y up the screen. Front: x to the right, z up. Side: y to the right, z up.
    w->viewTop();
    QVERIFY(at(1, 0, 0).x() > at(0, 0, 0).x() + 10 && std::abs(at(1, 0, 0).y() - at(0, 0, 0).y()) < 0.5);
    QVERIFY(at(0, 1, 0).y() < at(0, 0, 0).y() - 10 && std::abs(at(0, 1, 0).x() - at(0, 0, 0).x()) < 0.5);
    w->viewFront();
    QVERIFY(at(1, 0, 0).x() > at(0, 0, 0).x() + 10 && std::abs(at(1, 0, 0).y() - at(0, 0, 0).y()) < 0.5);
    QVERIFY(at(0, 0, 1).y() < at(0, 0, 0).y() - 10 && std::abs(at(0, 0, 1).x() - at(0, 0, 0).x()) < 0.5);
    w->viewSide();
    QVERIFY(at(0, 1, 0).x() > at(0, 0, 0).x() + 10 && std::abs(at(0, 1, 0).y() - at(0, 0, 0).y()) < 0.5);
    QVERIFY(at(0, 0, 1).y() < at(0, 0, 0).y() - 10);
    // Fit: the whole of the bounds is inside the view.
    const Eigen::AlignedBox3f b = w->scene().bounds();
    for (int k = 0; k < 8; ++k) {
      QPointF p = at(k & 1 ? b.max().x() : b.min().x(), k & 2 ? b.max().y() : b.min().y(), k & 4 ? b.max().z() : b.min().z());
      QVERIFY(p.x() >= 0 && p.y() >= 0 && p.x() < w->width() && p.y() < w->height());
    }
    // Left drag orbits: the yaw turns, the distance and the target stay.
    OrbitCamera& c = w->camera();
    const float yaw = c.yaw, dist = c.distance;
    const Eigen::Vector3f target = c.target;
    QTest::mousePress(w.get(), Qt::LeftButton, {}, QPoint(300, 300));
    for (int x = 310; x <= 400; x += 10) QTest::mouseMove(w.get(), QPoint(x, 300));
    QVERIFY(w->moving());
    QTest::mouseRelease(w.get(), Qt::LeftButton, {}, QPoint(400, 300));
    QVERIFY(!w->moving());
    QVERIFY(std::abs(c.yaw - yaw) > 0.3f);
    QCOMPARE(c.distance, dist);
    QCOMPARE(c.target, target);
    // Right drag pans: the target point follows the mouse.
    const QPointF before = at(c.target.x(), c.target.y(), c.target.z());
    const Eigen::Vector3f oldTarget = c.target;
    QTest::mousePress(w.get(), Qt::RightButton, {}, QPoint(400, 300));
    for (int k = 1; k <= 6; ++k) QTest::mouseMove(w.get(), QPoint(400 + 10 * k, 300 + 5 * k));
    QTest::mouseRelease(w.get(), Qt::RightButton, {}, QPoint(460, 330));
    const QPointF after = at(oldTarget.x(), oldTarget.y(), oldTarget.z());
    // The mouse moved by (60, 30) pixels: so does the point that was under it.
    QVERIFY2(std::abs(after.x() - before.x() - 60) < 1.0 && std::abs(after.y() - before.y() - 30) < 1.0,
             qPrintable(QString("moved by (%1, %2)").arg(after.x() - before.x()).arg(after.y() - before.y())));
    // The wheel zooms.
    const float d0 = c.distance;
    QWheelEvent wheel(QPointF(400, 300), w->mapToGlobal(QPointF(400, 300)), QPoint(), QPoint(0, 120), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(w.get(), &wheel);
    QVERIFY(std::abs(c.distance - d0 * 0.85f) < 1e-4f * d0);
    QVERIFY(w->moving());
    QTRY_VERIFY(!w->moving());  // the whole cloud again after the wheel stops
  }

  void panelKeepsStyleAndFollows() {
    View3DPanel panel;
    panel.resize(900, 600);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QVERIFY(panel.follow());
    const CameraModel cam = testCamera();
    auto pts = testPoints(cam);
    panel.showValue("a.cloud", cloudValue(pts, kColours));
    QCOMPARE(panel.layerKeys(), QStringList{"a.cloud"});
    // Following: the first layer fits the view around it.
    Eigen::AlignedBox3f b = panel.view()->scene().bounds();
    QVERIFY((panel.view()->camera().target - b.center()).norm() < 1e-4f);
    Layer* l = panel.view()->scene().layer("a.cloud");
    Style s = l->style;
    s.pointSize = 7;
    s.colorMode = ColorMode::Uniform;
    panel.view()->scene().setStyle("a.cloud", s);
    panel.view()->scene().setVisible("a.cloud", false);
    panel.view()->scene().setVisible("a.cloud", true);
    // A new result under the same key keeps style and visibility, and the view stays.
    panel.view()->camera().yaw = 0.3f;
    const Eigen::Vector3f target = panel.view()->camera().target;
    pts.push_back(Eigen::Vector3f(10, 10, 10));
    std::vector<cv::Vec3b> colours = kColours;
    colours.push_back({1, 2, 3});
    panel.showValue("a.cloud", cloudValue(pts, colours));
    l = panel.view()->scene().layer("a.cloud");
    QCOMPARE(l->style.pointSize, 7.0f);
    QCOMPARE(l->style.colorMode, ColorMode::Uniform);
    QCOMPARE(l->geometry.points.size(), pts.size());
    QCOMPARE(panel.view()->camera().yaw, 0.3f);
    QCOMPARE(panel.view()->camera().target, target);
    // Hiding by the check box in the layer list.
    QListWidgetItem* item = panel.layerList()->item(0);
    item->setCheckState(Qt::Unchecked);
    QVERIFY(!panel.view()->scene().layer("a.cloud")->visible);
    QVERIFY(panel.view()->scene().bounds().isEmpty());
    // Out of date: listed greyed and saying so, drawn as before; a new value makes it current.
    panel.setLayerOutOfDate("a.cloud", true);
    QVERIFY(panel.layerOutOfDate("a.cloud"));
    QVERIFY(panel.layerList()->item(0)->text().contains("out of date"));
    QCOMPARE(panel.view()->scene().layer("a.cloud")->geometry.points.size(), pts.size());
    panel.showValue("a.cloud", cloudValue(pts, colours));
    QVERIFY(!panel.layerOutOfDate("a.cloud"));
    QVERIFY(!panel.layerList()->item(0)->text().contains("out of date"));
    panel.removeLayer("a.cloud");
    QVERIFY(panel.layerKeys().isEmpty());
  }

  void styleEditorsAndCameraMenu() {
    View3DPanel panel;
    panel.resize(900, 600);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    const CameraModel cam = testCamera();
    panel.showValue("dots", cloudValue(testPoints(cam), kColours));
    panel.showValue("cam", Value::make<CameraModel>(type::Camera, cam));
    panel.selectLayer("dots");
    QCOMPARE(panel.selectedLayer(), QString("dots"));
    auto* size = panel.findChild<QDoubleSpinBox*>("view3d-pointSize");
    auto* mode = panel.findChild<QComboBox*>("view3d-colorMode");
    auto* depth = panel.findChild<QDoubleSpinBox*>("view3d-frustumDepth");
    QVERIFY(size && mode && depth);
    QVERIFY(size->isVisible() && !depth->isVisible());  // a cloud's editors only
    size->setValue(6);
    QCOMPARE(panel.view()->scene().layer("dots")->style.pointSize, 6.0f);
    mode->setCurrentText("Height");
    const Layer& dots = *panel.view()->scene().layer("dots");
    QCOMPARE(dots.style.colorMode, ColorMode::Height);
    // The highest point now has the colour map's last colour.
    cv::Mat ramp = (cv::Mat_<uchar>(1, 1) << 255), turbo;
    cv::applyColorMap(ramp, turbo, cv::COLORMAP_TURBO);
    auto top = std::max_element(dots.geometry.points.begin(), dots.geometry.points.end(),
                                [](auto& a, auto& b) { return a.z < b.z; });
    QCOMPARE(int(top->r), int(turbo.at<cv::Vec3b>(0, 0)[2]));
    // The camera's editors, and its frustum depth.
    panel.selectLayer("cam");
    QVERIFY(depth->isVisible() && !size->isVisible());
    depth->setValue(0.75);
    QCOMPARE(panel.view()->scene().layer("cam")->style.frustumDepth, 0.75f);
    // "From camera" lists the camera layers; choosing one takes its view.
    auto* button = panel.findChild<QToolButton*>("view3d-from-camera");
    QVERIFY(button && button->menu());
    QMetaObject::invokeMethod(button->menu(), "aboutToShow");
    const QList<QAction*> actions = button->menu()->actions();
    QCOMPARE(actions.size(), 1);
    QCOMPARE(actions.front()->text(), QString("cam"));
    actions.front()->trigger();
    QVERIFY(panel.view()->camera().fromCamera());
    // Clicking a point fills the status line.
    panel.view()->camera().setFromCamera(cam);
    QTest::qWait(30);
    QPointF at;
    QVERIFY(panel.view()->project(testPoints(cam)[2], at));
    QTest::mouseClick(panel.view(), Qt::LeftButton, {}, at.toPoint());
    QVERIFY2(panel.statusText().startsWith("dots: x "), qPrintable(panel.statusText()));
  }

  void badInputIsRefusedOrDrawnSafely() {
    View3DPanel panel;
    panel.resize(700, 500);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    panel.showValue("pose", Value::make<Pose>(type::Pose, Pose::Identity()));
    const QStringList before = panel.layerKeys();
    const std::uint64_t rev = panel.view()->scene().revision();
    const Value refused[] = {Value::make<int>(type::Int, 3), Value(), Value::make<Numbers>(type::Numbers, Numbers{1, 2, 3}),
                             Value::make<cv::Mat>(type::Image, cv::Mat(4, 4, CV_8UC3, cv::Scalar::all(9))),
                             Value::make<cv::Mat>(type::Matrix, cv::Mat::zeros(3, 7, CV_64F)),
                             Value::make<std::string>(type::String, "pose")};
    for (const Value& v : refused) {
      QVERIFY(!View3DPanel::canShow(v));
      panel.showValue("x", v);
      QCOMPARE(panel.layerKeys(), before);
      QCOMPARE(panel.view()->scene().revision(), rev);
    }
    QVERIFY(panel.statusText().contains("cannot be shown in 3D"));
    // An image on a layer that is not a camera is refused too.
    panel.setLayerImage("pose", Value::make<cv::Mat>(type::Image, cv::Mat(4, 4, CV_8UC3)));
    QVERIFY(panel.statusText().contains("no camera layer"));
    // A camera without image size: drawn with the principal point as the centre, and said so.
    CameraModel noSize;
    noSize.K = cv::Matx33d(400, 0, 160, 0, 400, 120, 0, 0, 1);
    panel.showValue("nosize", Value::make<CameraModel>(type::Camera, noSize));
    const Layer* l = panel.view()->scene().layer("nosize");
    QVERIFY(l && !l->note.empty());
    QCOMPARE(l->geometry.lines.size(), std::size_t(16 + 4));
    // K all zero and no size: only a frame, and a note.
    CameraModel broken;
    broken.K = cv::Matx33d::zeros();
    panel.showValue("broken", Value::make<CameraModel>(type::Camera, broken));
    l = panel.view()->scene().layer("broken");
    QVERIFY(l && !l->note.empty());
    QCOMPARE(l->geometry.lines.size(), std::size_t(6));
    panel.setLayerImage("broken", Value::make<cv::Mat>(type::Image, cv::Mat(8, 8, CV_16UC1, cv::Scalar(300))));
    QVERIFY(!panel.view()->scene().layer("broken")->geometry.hasQuad);
    // A plane with a zero normal: a note, nothing drawn.
    panel.showValue("plane", Value::make<Numbers>(type::Numbers, Numbers{0, 0, 0, 1}));
    QVERIFY(!panel.view()->scene().layer("plane")->note.empty());
    QVERIFY(panel.view()->scene().layer("plane")->geometry.transparent.empty());
    // All of it renders.
    QImage shot = panel.view()->grabFramebuffer();
    QVERIFY(!shot.isNull());
    QCOMPARE(panel.layerKeys(), (QStringList{"pose", "nosize", "broken", "plane"}));
  }

  void robotSceneNetShownWhole() {
    std::unique_ptr<Net> net = loadNet(kSource + "/nets/robot-scene.inet");
    Executor ex(*net, {});
    RunResult r = ex.run();
    QCOMPARE(int(r.status), int(RunStatus::Done));
    const Value robot = net->blockByName("kinematics")->output("robot");
    const Value pose = net->blockByName("kinematics")->output("pose");
    const Value cloud = net->blockByName("world")->output("cloud");
    const Value left = net->blockByName("left")->output("image");
    QVERIFY(robot.is<RobotModel>() && pose.is<Pose>() && cloud.is<PointCloud>() && left.is<cv::Mat>());
    // The gripper camera as a camera model: the net's focal length, the left image.
    CameraModel cam;
    const cv::Mat& image = left.get<cv::Mat>();
    cam.K = cv::Matx33d(3740, 0, image.cols / 2.0, 0, 3740, image.rows / 2.0, 0, 0, 1);
    cam.imageSize = image.size();
    cam.pose = pose.get<Pose>();

    View3DPanel panel;
    panel.resize(1200, 760);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    panel.showValue("kinematics.robot", robot);
    panel.showValue("kinematics.pose", pose);
    panel.showValue("world.cloud", cloud);
    panel.showValue("camera", Value::make<CameraModel>(type::Camera, cam));
    panel.setLayerImage("camera", left);
    QVERIFY(panel.view()->scene().layer("camera")->geometry.hasQuad);
    QCOMPARE(panel.layerKeys().size(), 4);
    View3DWindow* v = panel.view();
    Style cs = v->scene().layer("camera")->style;
    cs.frustumDepth = 0.6f;
    v->scene().setStyle("camera", cs);
    Style fs = v->scene().layer("kinematics.pose")->style;
    fs.axisLength = 0.25f;
    v->scene().setStyle("kinematics.pose", fs);
    panel.selectLayer("camera");
    v->fitView();
    v->camera().yaw = -2.5f;
    v->camera().pitch = 0.45f;
    v->camera().distance *= 0.7f;
    QTest::qWait(50);

    // The robot alone: its pixels.
    for (const char* k : {"kinematics.pose", "world.cloud", "camera"}) v->scene().setVisible(k, false);
    cv::Mat robotOnly = toMat(v->grabFramebuffer());
    for (const char* k : {"kinematics.pose", "world.cloud", "camera"}) v->scene().setVisible(k, true);
    v->setShowGrid(false);
    v->setShowAxes(false);
    cv::Mat empty = toMat(v->grabFramebuffer());  // background only where nothing is drawn
    v->setShowGrid(true);
    v->setShowAxes(true);
    QImage shot = v->grabFramebuffer();
    QVERIFY(shot.save(tempPath("robot-scene-view.png")));
    QImage whole = panel.snapshot();
    QVERIFY(whole.save(tempPath("designer-robot-scene.png")));
    if (const char* dir = std::getenv("INET_GUI_SCREENSHOT_DIR"))  // for the documentation
      QVERIFY(whole.save(QString(dir) + "/designer-robot-scene.png"));
    qInfo("screenshots in %s", qPrintable(QFileInfo(tempPath("x")).absolutePath()));

    const cv::Vec3b bg(46, 41, 38);  // the view's background (B G R)
    auto drawn = [&](const cv::Mat& m) {
      cv::Mat mask;
      cv::inRange(m, cv::Scalar(bg) - cv::Scalar::all(3), cv::Scalar(bg) + cv::Scalar::all(3), mask);
      return m.total() - static_cast<std::size_t>(cv::countNonZero(mask));
    };
    const std::size_t robotPixels = drawn(robotOnly);
    cv::Mat all = toMat(shot);
    std::set<int> colours;
    for (int y = 0; y < all.rows; ++y)
      for (int x = 0; x < all.cols; ++x) {
        cv::Vec3b c = all.at<cv::Vec3b>(y, x);
        colours.insert((c[0] >> 3) << 10 | (c[1] >> 3) << 5 | (c[2] >> 3));
      }
    qInfo("robot scene: %zu robot pixels, %zu pixels drawn, %zu distinct colours (5 bits a channel)", robotPixels,
          drawn(empty), colours.size());
    QVERIFY2(robotPixels > 2000, "the robot is drawn");
    QVERIFY2(drawn(empty) > robotPixels + 5000, "the cloud adds many pixels");
    QVERIFY2(colours.size() > 300, "the cloud's colours are shown");
    // Picking in the full view: the centre of the cloud's projected bounds finds a cloud point.
    const Layer& c = *v->scene().layer("world.cloud");
    QVERIFY(c.geometry.points.size() > 10000);
    QPointF at;
    const ColorVertex& p = c.geometry.points[c.geometry.points.size() / 2];
    QVERIFY(v->project({p.x, p.y, p.z}, at));
    PickResult hit = v->pick(at.toPoint(), 4);
    QVERIFY(hit.hit);
    QVERIFY(hit.pixelDistance <= 4);
  }
};

INET_GUI_TEST_CLASS(View3DGui)
#include "TestView3D.moc"
