// robot-app NET IMAGE OUT: runs NET on IMAGE through the LogicNet embedding API.
#include <logicnet/Session.h>

#include <iostream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: robot-app NET IMAGE OUT\n";
    return 2;
  }
  try {
    inet::Session session(argv[1]);  // loads the plug-ins once, then the net
    session.set("load.path", argv[2]);
    session.set("threshold.value", "97");
    inet::RunResult r = session.run();
    if (r.status != inet::RunStatus::Done) {
      for (const auto& f : r.failures) std::cerr << f.text << "\n";
      for (const auto& p : r.problems) std::cerr << p.text << "\n";
      return 1;
    }
    const cv::Mat& mask = session.output("threshold.image").get<cv::Mat>();
    std::cout << "foreground pixels: " << cv::countNonZero(mask) << " of " << mask.total() << "\n";
    cv::imwrite(argv[3], mask);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
