#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "TestUtil.h"
#include "logicnet/Types.h"
#include "logicnet/Value.h"

using namespace inet;

TEST(Types, BuiltInTypesAreRegisteredWithColours) {
  auto& reg = TypeRegistry::instance();
  for (const char* id : {type::Image, type::Int, type::Double, type::Bool, type::String, type::Points2D, type::Matrix,
                         type::Histogram, type::Camera, type::Pose, type::PointCloud}) {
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
