// inet_oneshot_baseline IN OUT THRESHOLD: the paper's Table 4 task written by hand as a whole
// program (imread, cvtColor, threshold, imwrite), the baseline of a one-shot
// `inet-run nets/gray-threshold.inet --save threshold.image=OUT` in tests/bench/perfpage.py.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: inet_oneshot_baseline IN OUT THRESHOLD\n");
    return 2;
  }
  cv::Mat colour = cv::imread(argv[1], cv::IMREAD_COLOR);
  if (colour.empty()) {
    std::fprintf(stderr, "inet_oneshot_baseline: cannot read %s\n", argv[1]);
    return 1;
  }
  cv::Mat gray, binary;
  cv::cvtColor(colour, gray, cv::COLOR_BGR2GRAY);
  cv::threshold(gray, binary, std::atof(argv[3]), 255, cv::THRESH_BINARY);
  if (!cv::imwrite(argv[2], binary)) {
    std::fprintf(stderr, "inet_oneshot_baseline: cannot write %s\n", argv[2]);
    return 1;
  }
  return 0;
}
