#include "logicnet/Value.h"

#include <opencv2/core.hpp>
#include <sstream>
#include <vector>

#include "logicnet/Param.h"
#include "logicnet/Payloads.h"

namespace inet {

bool Value::toDouble(double& out) const {
  if (is<double>()) { out = get<double>(); return true; }
  if (is<std::int64_t>()) { out = static_cast<double>(get<std::int64_t>()); return true; }
  if (is<bool>()) { out = get<bool>() ? 1.0 : 0.0; return true; }
  return false;
}

std::string Value::describe() const {
  if (empty()) return "(empty)";
  std::ostringstream s;
  if (is<double>()) {
    s << formatParam(ParamValue{get<double>()});
  } else if (is<std::int64_t>()) {
    s << get<std::int64_t>();
  } else if (is<bool>()) {
    s << (get<bool>() ? "true" : "false");
  } else if (is<std::string>()) {
    s << get<std::string>();
  } else if (is<cv::Mat>()) {
    const cv::Mat& m = get<cv::Mat>();
    s << type() << ' ' << m.cols << 'x' << m.rows << ' ' << cv::typeToString(m.type());
  } else if (is<Points2D>()) {
    s << get<Points2D>().size() << " points";
  } else if (is<KeyPoints>()) {
    s << get<KeyPoints>().size() << " keypoints";
  } else if (is<Matches>()) {
    s << get<Matches>().size() << " matches";
  } else if (is<Contours>()) {
    s << get<Contours>().size() << " contours";
  } else if (is<Rects>()) {
    s << get<Rects>().size() << " rectangles";
  } else if (is<RotatedRects>()) {
    s << get<RotatedRects>().size() << " rotated rectangles";
  } else if (is<Segments>()) {
    s << get<Segments>().size() << " segments";
  } else if (is<Circles>()) {
    s << get<Circles>().size() << " circles";
  } else if (is<Numbers>()) {
    const auto& n = get<Numbers>();
    s << n.size() << " numbers";
    if (!n.empty()) s << " (first " << formatParam(ParamValue{n.front()}) << ")";
  } else if (is<Histogram>()) {
    s << "histogram of " << get<Histogram>().bins.size() << " bins";
  } else {
    s << type() << " value";
  }
  return s.str();
}

}  // namespace inet
