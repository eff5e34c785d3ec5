// robot-app [--isolated] NET IMAGE OUT: runs NET on IMAGE through the LogicNet embedding API.
// --isolated: in an engine process of its own (inet::remote::IsolatedSession), which a block
// that crashes takes down instead of this program.
#include <logicnet/IsolatedSession.h>
#include <logicnet/Session.h>

#include <iostream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

namespace {

int report(const cv::Mat& mask, const char* out) {
  std::cout << "foreground pixels: " << cv::countNonZero(mask) << " of " << mask.total() << "\n";
  return cv::imwrite(out, mask) ? 0 : 1;
}

int inProcess(const char* net, const char* image, const char* out) {
  inet::Session session(net);  // loads the plug-ins once, then the net
  session.set("load.path", image);
  session.set("threshold.value", "97");
  inet::RunResult r = session.run();
  if (r.status != inet::RunStatus::Done) {
    for (const auto& f : r.failures) std::cerr << f.text << "\n";
    for (const auto& p : r.problems) std::cerr << p.text << "\n";
    return 1;
  }
  return report(session.output("threshold.image").get<cv::Mat>(), out);
}

int isolated(const char* net, const char* image, const char* out) {
  inet::remote::IsolatedSession session(net, {.engine = {.memoryLimitMiB = 2048}});
  session.set("load.path", image);
  session.set("threshold.value", "97");
  inet::remote::IsolatedPass p = session.run();
  if (p.status != "done") {
    if (p.crash) std::cerr << p.crashText << "\n";  // the block that crashed, and how
    for (const auto& f : p.failures) std::cerr << f << "\n";
    for (const auto& f : p.problems) std::cerr << f << "\n";
    return 1;
  }
  return report(session.output("threshold.image").get<cv::Mat>(), out);
}

}  // namespace

int main(int argc, char** argv) {
  const bool isolate = argc > 1 && std::string(argv[1]) == "--isolated";
  if (argc != 4 + isolate) {
    std::cerr << "usage: robot-app [--isolated] NET IMAGE OUT\n";
    return 2;
  }
  char** a = argv + isolate;
  try {
    return isolate ? isolated(a[1], a[2], a[3]) : inProcess(a[1], a[2], a[3]);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
