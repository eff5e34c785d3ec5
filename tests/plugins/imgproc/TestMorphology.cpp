// Morphology blocks against the same OpenCV calls.

#include <opencv2/imgproc.hpp>

#include "ImgprocFunctions.h"
#include "ImgprocTest.h"

using namespace inet;
using namespace inet::test;

TEST(Morphology, EveryOperationMatchesForEveryShape) {
  cv::Mat gray = sample("sudoku.png", cv::IMREAD_GRAYSCALE), binary, bgr = sample("fruits.jpg");
  cv::threshold(gray, binary, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
  struct Op {
    const char* type;
    int op;
  };
  const Op ops[] = {{"Morphology/Erode", cv::MORPH_ERODE},       {"Morphology/Dilate", cv::MORPH_DILATE},
                    {"Morphology/Open", cv::MORPH_OPEN},         {"Morphology/Close", cv::MORPH_CLOSE},
                    {"Morphology/Gradient", cv::MORPH_GRADIENT}, {"Morphology/TopHat", cv::MORPH_TOPHAT},
                    {"Morphology/BlackHat", cv::MORPH_BLACKHAT}};
  for (const Op& op : ops)
    for (auto [shape, cvShape] :
         {std::pair{"rect", cv::MORPH_RECT}, {"ellipse", cv::MORPH_ELLIPSE}, {"cross", cv::MORPH_CROSS}})
      for (auto [in, k, it] : {std::tuple{binary, 3, 1}, {binary, 7, 2}, {bgr, 5, 1}}) {
        Harness h(op.type);
        h.setText("shape", shape).set("ksize", std::int64_t{k}).set("iterations", std::int64_t{it});
        cv::Mat e = cv::getStructuringElement(cvShape, cv::Size(k, k)), want;
        if (op.op == cv::MORPH_ERODE)
          cv::erode(in, want, e, cv::Point(-1, -1), it);
        else if (op.op == cv::MORPH_DILATE)
          cv::dilate(in, want, e, cv::Point(-1, -1), it);
        else
          cv::morphologyEx(in, want, op.op, e, cv::Point(-1, -1), it);
        EXPECT_TRUE(sameMat(runOn(h, in), want)) << op.type << " " << shape << " " << k << " x" << it;
      }
}

TEST(Morphology, SkeletonIsTheSkeletonFunction) {
  cv::Mat gray = sample("pic1.png", cv::IMREAD_GRAYSCALE), binary;
  cv::threshold(gray, binary, 128, 255, cv::THRESH_BINARY);
  for (auto [shape, cvShape] : {std::pair{"cross", cv::MORPH_CROSS}, {"rect", cv::MORPH_RECT}}) {
    Harness h("Morphology/Skeleton");
    h.setText("shape", shape);
    cv::Mat want = imgproc::morphologicalSkeleton(binary, cv::getStructuringElement(cvShape, cv::Size(3, 3)));
    cv::Mat got = runOn(h, binary);
    EXPECT_TRUE(sameMat(got, want)) << shape;
    EXPECT_GT(cv::countNonZero(got), 0);
  }
}
