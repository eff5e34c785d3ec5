// inet-run --save: each kind of value in the format its extension names.

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "TestUtil.h"
#include "logicnet/CameraModel.h"
#include "logicnet/Types.h"

using namespace inet;
using namespace inet::test;

namespace {
std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(ValueWriter, ImagesAreLosslessByExtension) {
  TempDir t;
  cv::Mat img(37, 53, CV_8UC3);
  cv::randu(img, cv::Scalar::all(0), cv::Scalar::all(256));
  cv::Mat deep(20, 30, CV_16UC1);
  cv::randu(deep, cv::Scalar(0), cv::Scalar(65536));
  std::string warn;
  for (const char* ext : {".png", ".tiff", ".bmp", ".ppm"}) {
    std::string f = t.file(std::string("a") + ext);
    ASSERT_EQ(writeValue(Value::make<cv::Mat>(type::Image, img), f, warn), "") << ext;
    EXPECT_EQ(cv::norm(cv::imread(f, cv::IMREAD_UNCHANGED), img, cv::NORM_INF), 0) << ext;
  }
  std::string f16 = t.file("d.png");
  ASSERT_EQ(writeValue(Value::make<cv::Mat>(type::Image, deep), f16, warn), "");
  EXPECT_EQ(cv::norm(cv::imread(f16, cv::IMREAD_UNCHANGED), deep, cv::NORM_INF), 0);
  warn.clear();
  EXPECT_EQ(writeValue(Value::make<cv::Mat>(type::Image, img), t.file("a.jpg"), warn), "");
  EXPECT_TRUE(contains(warn, "lossy"));
  EXPECT_TRUE(contains(writeValue(Value::make<cv::Mat>(type::Image, img), t.file("a.foo"), warn), "cannot tell an image format"));
}

TEST(ValueWriter, ScalarsAsTextMatricesAsYamlAndCsv) {
  TempDir t;
  std::string warn;
  ASSERT_EQ(writeValue(Value::make<double>(type::Double, 0.1), t.file("d.txt"), warn), "");
  EXPECT_EQ(slurp(t.file("d.txt")), "0.1\n");
  ASSERT_EQ(writeValue(Value::make<std::int64_t>(type::Int, -3), t.file("i.txt"), warn), "");
  EXPECT_EQ(slurp(t.file("i.txt")), "-3\n");
  ASSERT_EQ(writeValue(Value::make<std::string>(type::String, "hello"), t.file("s.txt"), warn), "");
  EXPECT_EQ(slurp(t.file("s.txt")), "hello\n");
  cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 2.5, 3, 4, 5, 6.25);
  ASSERT_EQ(writeValue(Value::make<cv::Mat>(type::Matrix, m), t.file("m.yml"), warn), "");
  cv::FileStorage fs(t.file("m.yml"), cv::FileStorage::READ);
  cv::Mat back;
  fs["matrix"] >> back;
  EXPECT_EQ(cv::norm(back, m, cv::NORM_INF), 0);
  ASSERT_EQ(writeValue(Value::make<cv::Mat>(type::Matrix, m), t.file("m.csv"), warn), "");
  EXPECT_EQ(slurp(t.file("m.csv")), "1,2.5,3\n4,5,6.25\n");
  EXPECT_TRUE(contains(writeValue(Value(), t.file("x.txt"), warn), "no value"));
}

TEST(ValueWriter, CameraModelsAsOpenCvYaml) {
  TempDir t;
  CameraModel c;
  c.K = cv::Matx33d(500, 0, 320, 0, 510, 240, 0, 0, 1);
  c.distortion = (cv::Mat_<double>(1, 5) << 0.1, -0.2, 0.001, 0.002, 0.05);
  c.imageSize = {640, 480};
  std::string warn;
  ASSERT_EQ(writeValue(Value::make<CameraModel>(type::Camera, c), t.file("cam.yml"), warn), "");
  cv::FileStorage fs(t.file("cam.yml"), cv::FileStorage::READ);
  cv::Mat K, d;
  fs["camera_matrix"] >> K;
  fs["distortion_coefficients"] >> d;
  EXPECT_EQ(cv::norm(K, cv::Mat(c.K), cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(d, c.distortion, cv::NORM_INF), 0);
  EXPECT_EQ(static_cast<int>(fs["image_width"]), 640);
  EXPECT_TRUE(contains(writeValue(Value::make<CameraModel>(type::Camera, c), t.file("cam.txt"), warn), "OpenCV YAML"));
}
