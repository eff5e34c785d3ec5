#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <sstream>

#include "TestUtil.h"
#include "logicnet/CameraModel.h"
#include "logicnet/Param.h"
#include "logicnet/Payloads.h"
#include "logicnet/Pose.h"
#include "logicnet/Types.h"
#include "logicnet/Value.h"

using namespace inet;

TEST(Types, BuiltInTypesAreRegisteredWithColours) {
  auto& reg = TypeRegistry::instance();
  for (const char* id : {type::Image, type::Int, type::Double, type::Bool, type::String, type::Points2D, type::Matrix,
                         type::Histogram, type::Camera, type::Pose, type::Numbers, type::Table}) {
    ASSERT_TRUE(reg.contains(id)) << id;
    EXPECT_EQ(reg.info(id).color.size(), 7u) << id;
    EXPECT_FALSE(reg.info(id).name.empty()) << id;
  }
}

TEST(Types, AcceptanceRules) {
  auto& reg = TypeRegistry::instance();
  EXPECT_TRUE(reg.accepts(type::Double, type::Int));
  EXPECT_TRUE(reg.accepts(type::Double, type::Bool));
  EXPECT_FALSE(reg.accepts(type::Int, type::Double)) << "no silent truncation";
  EXPECT_FALSE(reg.accepts(type::Image, type::String));
  EXPECT_TRUE(reg.accepts(type::Any, type::PointCloud));
  EXPECT_TRUE(reg.accepts(type::Matrix, type::Table)) << "a feedback history into a matrix input";
  EXPECT_TRUE(reg.accepts(type::Image, type::Image));
}

TEST(Types, PluginsCanAddTypes) {
  auto& reg = TypeRegistry::instance();
  EXPECT_TRUE(reg.add({"test-depth", "Depth", "#123456", "a depth map", {type::Image}}));
  EXPECT_TRUE(reg.accepts("test-depth", type::Image));
  EXPECT_FALSE(reg.add({"", "nameless", "#000000", "", {}}));
}

TEST(Values, CopiesShareThePayload) {
  cv::Mat m(100, 100, CV_8UC1, cv::Scalar(7));
  Value a = Value::make<cv::Mat>(type::Image, m);
  Value b = a;
  EXPECT_EQ(a.identity(), b.identity());
  EXPECT_EQ(a.get<cv::Mat>().data, m.data) << "wrapping a Mat shares its pixels";
  EXPECT_EQ(std::string(b.type()), "image");
  EXPECT_TRUE(b.is<cv::Mat>());
  EXPECT_FALSE(b.is<double>());
  EXPECT_THROW(b.get<double>(), std::bad_cast);
  double d = 0;
  EXPECT_FALSE(b.toDouble(d));
  EXPECT_EQ(b.describe(), "image 100x100 CV_8UC1");
}

TEST(Values, NumericViews) {
  double d = 0;
  EXPECT_TRUE(Value::make<std::int64_t>(type::Int, 5).toDouble(d));
  EXPECT_EQ(d, 5);
  EXPECT_TRUE(Value::make<bool>(type::Bool, true).toDouble(d));
  EXPECT_EQ(d, 1);
  EXPECT_EQ(Value::make<double>(type::Double, 0.5).describe(), "0.5");
  EXPECT_TRUE(Value().empty());
}

// ---- types that describe themselves ----

namespace {
/// A payload known only to this test, as a plug-in's would be.
struct Ring {
  double radius = 0;
  int spokes = 0;
};

TypeInfo ringType() {
  TypeInfo t{"test.ring", "Ring", "#abcdef", "a ring with spokes", {}};
  t.describe = [](const Value& v) {
    const Ring& r = v.get<Ring>();
    return "ring r=" + formatParam(ParamValue{r.radius}) + " with " + std::to_string(r.spokes) + " spokes";
  };
  t.formats = {{{".ring", ".txt"}, "ring text", [](const Value& v, const std::string& path, std::string& warning) {
                  std::ofstream o(path);
                  o << v.get<Ring>().radius << ' ' << v.get<Ring>().spokes << '\n';
                  warning = "rings are rounded";
                  return std::string();
                }}};
  t.views = {{viewkind::Table,
              [](const Value& v) {
                Table tab;
                tab.columns = {"radius", "spokes"};
                tab.rows = {{v.get<Ring>().radius, static_cast<double>(v.get<Ring>().spokes)}};
                return Value::make<Table>(type::Table, tab);
              }},
             {viewkind::Shapes, [](const Value& v) {
                if (v.get<Ring>().spokes == 0) return Value();  // nothing to draw
                Overlay o;
                o.circles.emplace_back(50.f, 50.f, static_cast<float>(v.get<Ring>().radius));
                o.count = 1;
                return Value::make<Overlay>(type::Any, o);
              }}};
  return t;
}

std::string slurpFile(const std::string& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(Types, ATypeOfItsOwnDescribesWritesAndShowsItself) {
  auto& reg = TypeRegistry::instance();
  ASSERT_TRUE(reg.add(ringType()));
  const Value v = Value::make<Ring>("test.ring", Ring{2.5, 6});
  EXPECT_EQ(v.describe(), "ring r=2.5 with 6 spokes");

  const auto dir = std::filesystem::temp_directory_path() / ("inet-types-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::string warning;
  EXPECT_EQ(writeValue(v, (dir / "a.RING").string(), warning), "") << "extensions match in any case";
  EXPECT_EQ(slurpFile((dir / "a.RING").string()), "2.5 6\n");
  EXPECT_EQ(warning, "rings are rounded");
  const std::string refused = writeValue(v, (dir / "a.png").string(), warning);
  EXPECT_EQ(refused, "cannot tell a ring format from '.png': use .ring .txt (ring text)");
  EXPECT_FALSE(std::filesystem::exists(dir / "a.png"));
  std::filesystem::remove_all(dir);

  EXPECT_EQ(viewKinds(v), (std::vector<std::string>{viewkind::Table, viewkind::Shapes}));
  const Value table = viewAs(v, viewkind::Table);
  ASSERT_TRUE(table.is<Table>());
  EXPECT_EQ(table.get<Table>().rows.at(0).at(1), 6.0);
  EXPECT_TRUE(viewAs(v, viewkind::Image).empty()) << "no image view";
  // The first of the kinds asked for that converts, in the type's order of preference.
  auto [kind, shown] = firstView(v, {viewkind::Image, viewkind::Shapes});
  EXPECT_EQ(kind, viewkind::Shapes);
  ASSERT_TRUE(shown.is<Overlay>());
  EXPECT_EQ(shown.get<Overlay>().circles.at(0)[2], 2.5f);
  // A conversion that gives nothing for this value: the next kind is tried.
  const Value bare = Value::make<Ring>("test.ring", Ring{1.0, 0});
  EXPECT_TRUE(viewAs(bare, viewkind::Shapes).empty());
  EXPECT_EQ(firstView(bare, {viewkind::Shapes}).first, "");
  EXPECT_EQ(firstView(bare, {viewkind::Shapes, viewkind::Table}).first, viewkind::Table);
}

TEST(Types, ATypeLikeAnotherUsesWhatItDoesNotBringItself) {
  auto& reg = TypeRegistry::instance();
  TypeInfo depth{"test.depth", "Depth", "#102030", "a depth map", {type::Image}};
  depth.like = type::Image;
  ASSERT_TRUE(reg.add(depth));
  cv::Mat m(4, 6, CV_32F, cv::Scalar(1.5f));
  const Value v = Value::make<cv::Mat>("test.depth", m);
  EXPECT_EQ(v.describe(), "test.depth 6x4 CV_32FC1") << "the image's description, under its own id";
  EXPECT_EQ(viewKinds(v), (std::vector<std::string>{viewkind::Image}));
  EXPECT_FALSE(fileFormats("test.depth").empty());
  // Its own description wins over the one it is like.
  depth.describe = [](const Value&) { return std::string("a depth map"); };
  ASSERT_TRUE(reg.add(depth));
  EXPECT_EQ(v.describe(), "a depth map");
}

TEST(Types, APayloadThatIsNotItsTypesIsDescribedByTheTypeId) {
  // A plug-in's mistake: an int payload under the image type. Nothing throws.
  const Value wrong = Value::make<int>(type::Image, 3);
  EXPECT_EQ(wrong.describe(), "image value");
  EXPECT_TRUE(viewAs(Value::make<int>(type::Matrix, 3), viewkind::Table).empty());
  std::string warning;
  EXPECT_FALSE(writeValue(wrong, "/nonexistent-dir/x.png", warning).empty());
  EXPECT_EQ(Value::make<int>("test.unknown-type", 1).describe(), "test.unknown-type value");
}

TEST(Types, BuiltInTypesDescribeThemselves) {
  EXPECT_EQ(Value::make<std::int64_t>(type::Int, -4).describe(), "-4");
  EXPECT_EQ(Value::make<bool>(type::Bool, false).describe(), "false");
  EXPECT_EQ(Value::make<std::string>(type::String, "abc").describe(), "abc");
  EXPECT_EQ(Value::make<Numbers>(type::Numbers, Numbers{0.25, 2}).describe(), "2 numbers: 0.25 2");
  EXPECT_EQ(Value::make<Numbers>(type::Numbers, Numbers(9, 1.5)).describe(), "9 numbers (first 1.5)");
  EXPECT_EQ(Value::make<Contours>(type::Contours, Contours(3)).describe(), "3 contours");
  EXPECT_EQ(Value::make<Rects>(type::Rects, Rects(1)).describe(), "1 rectangle");
  EXPECT_EQ(Value::make<Histogram>(type::Histogram, Histogram{{1, 2, 3}, 0, 3}).describe(), "histogram of 3 bins");
  CameraModel cam;
  cam.K = cv::Matx33d(500, 0, 320, 0, 510, 240, 0, 0, 1);
  cam.imageSize = {640, 480};
  EXPECT_EQ(Value::make<CameraModel>(type::Camera, cam).describe(), "camera 640x480, fx 500 fy 510");
  Pose p = Pose::Identity();
  p.translation() = Eigen::Vector3d(1, 2, 3);
  EXPECT_EQ(Value::make<Pose>(type::Pose, p).describe(), "pose: rotation 0\u00b0 about (1, 0, 0), translation (1, 2, 3)");
  Table t;
  t.columns = {"a", "b"};
  t.rows = {{1, 2}, {3}};
  EXPECT_EQ(Value::make<Table>(type::Table, t).describe(), "table of 2 rows x 2 columns");
}

TEST(Types, ShapesBecomeOverlaysOfTheirOwnPrimitives) {
  const Value rects = Value::make<Rects>(type::Rects, Rects{{1, 2, 3, 4}, {5, 6, 7, 8}});
  const Value o = viewAs(rects, viewkind::Shapes);
  ASSERT_TRUE(o.is<Overlay>());
  EXPECT_EQ(o.get<Overlay>().rects.size(), 2u);
  EXPECT_EQ(o.get<Overlay>().count, 2u);
  const Value rot = Value::make<RotatedRects>(type::RotatedRects, RotatedRects{cv::RotatedRect({10, 10}, {4, 2}, 30)});
  const Value rotShown = viewAs(rot, viewkind::Shapes);
  const Overlay& r = rotShown.get<Overlay>();
  ASSERT_EQ(r.lines.size(), 4u) << "a rotated rectangle is its four sides";
  cv::Point2f c[4];
  cv::RotatedRect({10, 10}, {4, 2}, 30).points(c);
  EXPECT_EQ(r.lines[1], cv::Vec4f(c[1].x, c[1].y, c[2].x, c[2].y));
  cv::KeyPoint k({20, 30}, 10.f, 90.f);
  const Value kpShown = viewAs(Value::make<KeyPoints>(type::KeyPoints, KeyPoints{k}), viewkind::Shapes);
  const Overlay& kp = kpShown.get<Overlay>();
  ASSERT_EQ(kp.circles.size(), 1u);
  EXPECT_EQ(kp.circles[0], cv::Vec3f(20, 30, 5));  // radius max(1, round(size / 2))
  ASSERT_EQ(kp.lines.size(), 1u) << "the keypoint's angle";
  EXPECT_NEAR(kp.lines[0][3], 35.f, 1e-4);
  // Matrices: a table always, 3-D points or boxes only with 3 or 15 columns.
  const Value m3 = Value::make<cv::Mat>(type::Matrix, cv::Mat(5, 3, CV_32F, cv::Scalar(1)));
  EXPECT_EQ(firstView(m3, {viewkind::Points3D, viewkind::Boxes}).first, viewkind::Points3D);
  const Value m4 = Value::make<cv::Mat>(type::Matrix, cv::Mat(5, 4, CV_64F, cv::Scalar(1)));
  EXPECT_EQ(firstView(m4, {viewkind::Points3D, viewkind::Boxes}).first, "");
  const Value tabShown = viewAs(m4, viewkind::Table);
  const Table& tab = tabShown.get<Table>();
  EXPECT_EQ(tab.rows.size(), 5u);
  EXPECT_EQ(tab.rows[4].size(), 4u);
  EXPECT_EQ(firstView(Value::make<Numbers>(type::Numbers, Numbers{0, 0, 1, -2}), {viewkind::Plane}).first, viewkind::Plane);
  EXPECT_EQ(firstView(Value::make<Numbers>(type::Numbers, Numbers{0, 1}), {viewkind::Plane}).first, "");
}

TEST(Types, TablesAndNumbersAreWrittenAsCsv) {
  const auto dir = std::filesystem::temp_directory_path() / ("inet-tables-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  Table t;
  t.columns = {"x", "y"};
  t.rows = {{1, 0.5}, {2}};
  std::string warning;
  ASSERT_EQ(writeValue(Value::make<Table>(type::Table, t), (dir / "t.csv").string(), warning), "");
  EXPECT_EQ(slurpFile((dir / "t.csv").string()), "x,y\n1,0.5\n2,\n");
  ASSERT_EQ(writeValue(Value::make<Numbers>(type::Numbers, Numbers{3, 4.25}), (dir / "n.csv").string(), warning), "");
  EXPECT_EQ(slurpFile((dir / "n.csv").string()), "index,value\n0,3\n1,4.25\n");
  EXPECT_EQ(writeValue(Value::make<Table>(type::Table, t), (dir / "t.png").string(), warning),
            "cannot tell a table format from '.png': use .csv (CSV with a header row)");
  std::filesystem::remove_all(dir);
}
