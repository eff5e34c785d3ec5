// Every block of the plug-in refuses bad images with a sentence naming the port, never a crash.

#include <gtest/gtest.h>

#include "SegTestUtil.h"

using namespace inet;
using namespace inet::test;

namespace {
struct BadCase {
  const char* type;
  const char* port;
  cv::Mat image;
  const char* message;
};
}  // namespace

TEST(SegmentationBadInput, EveryBlockNamesThePortAndWhatItExpected) {
  cv::Mat gray8(20, 20, CV_8UC1, cv::Scalar(0)), colour8(20, 20, CV_8UC3, cv::Scalar(0));
  cv::Mat gray16(20, 20, CV_16UC1, cv::Scalar(0)), gray32s(20, 20, CV_32SC1, cv::Scalar(0));
  cv::Mat empty;
  const BadCase cases[] = {
      {"Segmentation/AdaptiveThreshold", "image", empty, "input 'image' is empty"},
      {"Segmentation/AdaptiveThreshold", "image", colour8, "input 'image' must be CV_8UC1, got 20x20 CV_8UC3"},
      {"Segmentation/ConnectedComponents", "image", empty, "input 'image' is empty"},
      {"Segmentation/ConnectedComponents", "image", gray16, "input 'image' must be CV_8UC1, got 20x20 CV_16UC1"},
      {"Segmentation/DistanceTransform", "image", empty, "input 'image' is empty"},
      {"Segmentation/DistanceTransform", "image", colour8, "input 'image' must be CV_8UC1, got 20x20 CV_8UC3"},
      {"Segmentation/FloodFill", "image", empty, "input 'image' is empty"},
      {"Segmentation/FloodFill", "image", gray16, "input 'image' must have depth 8u, 32f, got 20x20 CV_16UC1"},
      {"Segmentation/GrabCut", "image", empty, "input 'image' is empty"},
      {"Segmentation/GrabCut", "image", gray8, "input 'image' must be CV_8UC3, got 20x20 CV_8UC1"},
      {"Edges/Canny", "image", empty, "input 'image' is empty"},
      {"Edges/Canny", "image", gray16, "input 'image' must have depth 8u, got 20x20 CV_16UC1"},
      {"Edges/Sobel", "image", empty, "input 'image' is empty"},
      {"Edges/Sobel", "image", gray32s, "input 'image' must have depth 8u, 16u, 16s, 32f, 64f, got 20x20 CV_32SC1"},
      {"Edges/Scharr", "image", empty, "input 'image' is empty"},
      {"Edges/Scharr", "image", gray32s, "input 'image' must have depth 8u, 16u, 16s, 32f, 64f, got 20x20 CV_32SC1"},
      {"Edges/Laplacian", "image", empty, "input 'image' is empty"},
      {"Edges/Laplacian", "image", gray32s, "input 'image' must have depth 8u, 16u, 16s, 32f, 64f, got 20x20 CV_32SC1"},
      {"Edges/HoughLines", "image", empty, "input 'image' is empty"},
      {"Edges/HoughLines", "image", colour8, "input 'image' must be CV_8UC1, got 20x20 CV_8UC3"},
      {"Edges/HoughLinesP", "image", empty, "input 'image' is empty"},
      {"Edges/HoughLinesP", "image", gray16, "input 'image' must be CV_8UC1, got 20x20 CV_16UC1"},
      {"Edges/HoughCircles", "image", empty, "input 'image' is empty"},
      {"Edges/HoughCircles", "image", colour8, "input 'image' must be CV_8UC1, got 20x20 CV_8UC3"},
  };
  for (const auto& c : cases) {
    Harness h(c.type);
    h.input(c.port, c.image);
    ASSERT_FALSE(h.run()) << c.type << " accepted " << cv::typeToString(c.image.type());
    EXPECT_TRUE(contains(h.error(), c.message)) << c.type << ": " << h.error();
  }
}

TEST(SegmentationBadInput, WatershedChecksBothInputs) {
  cv::Mat colour8(20, 20, CV_8UC3, cv::Scalar(0)), gray8(20, 20, CV_8UC1, cv::Scalar(0));
  cv::Mat markers(20, 20, CV_32SC1, cv::Scalar(0));
  struct Case {
    cv::Mat image, markers;
    const char* message;
  };
  for (const Case& c : {Case{cv::Mat(), markers, "input 'image' is empty"},
                        Case{gray8, markers, "input 'image' must be CV_8UC3, got 20x20 CV_8UC1"},
                        Case{colour8, cv::Mat(), "input 'markers' is empty"},
                        Case{colour8, gray8, "input 'markers' must be CV_32SC1, got 20x20 CV_8UC1"}}) {
    Harness h("Segmentation/Watershed");
    h.input("image", c.image).input("markers", c.markers);
    ASSERT_FALSE(h.run());
    EXPECT_TRUE(contains(h.error(), c.message)) << h.error();
  }
}
