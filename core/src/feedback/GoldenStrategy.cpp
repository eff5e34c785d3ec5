#include "GoldenStrategy.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace inet {

namespace {
constexpr double kInvPhi = 0.6180339887498949;
constexpr double kInf = std::numeric_limits<double>::infinity();

class GoldenSearch : public FeedbackSearch {
 public:
  explicit GoldenSearch(FeedbackLoop& loop) : loop_(loop), p_(loop.rule().params.front()), lo_(p_.from), hi_(p_.to) {}

  std::optional<FeedbackLoop::Point> propose() override {
    if (!gridPhase_ && (hi_ - lo_) <= 3 * p_.step + 1e-12) startGrid();
    if (gridPhase_) {
      if (gridIndex_ < grid_.size()) return FeedbackLoop::Point{grid_[gridIndex_++]};
      return std::nullopt;
    }
    if (!haveC_) {
      c_ = loop_.snap(0, hi_ - (hi_ - lo_) * kInvPhi);
      haveC_ = true;
      return FeedbackLoop::Point{c_};
    }
    if (!haveD_) {
      d_ = loop_.snap(0, lo_ + (hi_ - lo_) * kInvPhi);
      haveD_ = true;
      return FeedbackLoop::Point{d_};
    }
    if (c_ >= d_) {  // snapping collapsed the bracket
      startGrid();
      return propose();
    }
    if (f(c_) <= f(d_)) {
      hi_ = d_;
      d_ = c_;
      haveC_ = false;
    } else {
      lo_ = c_;
      c_ = d_;
      haveD_ = false;
    }
    return propose();
  }

  // A unimodal score falls, then rises, over the values tried in parameter order: more than
  // one valley means it is not.
  void exhausted() override {
    std::vector<std::pair<double, double>> pts;  // (x, score)
    for (const FeedbackStep& s : loop_.history())
      if (s.valid && !s.ignored) pts.emplace_back(s.params.front(), loop_.score(s.params).value_or(kInf));
    std::sort(pts.begin(), pts.end());
    pts.erase(std::unique(pts.begin(), pts.end(), [](auto& a, auto& b) { return a.first == b.first; }), pts.end());
    int valleys = 0, dir = 0;  // dir: -1 falling, +1 rising
    for (std::size_t i = 1; i < pts.size(); ++i) {
      double d = pts[i].second - pts[i - 1].second;
      if (d == 0) continue;
      int nd = d < 0 ? -1 : 1;
      if (dir == -1 && nd == 1) ++valleys;
      dir = nd;
    }
    if (dir == -1) ++valleys;  // still falling at the top end
    if (valleys > 1)
      loop_.warn("feedback on " + loop_.who() + ": the criterion is not unimodal over '" + loop_.paramName(0) + "' (" +
                 std::to_string(valleys) + " separate " +
                 (loop_.rule().objective == Objective::Maximize ? "maxima" : "minima") +
                 " among the values tried); golden-section search may miss the best value: use strategy sweep");
  }

 private:
  double f(double x) const { return loop_.score(FeedbackLoop::Point{x}).value_or(kInf); }
  void startGrid() {
    gridPhase_ = true;
    for (double x = lo_; x <= hi_ + 1e-9 * p_.step; x += p_.step) grid_.push_back(loop_.snap(0, x));
  }

  FeedbackLoop& loop_;
  FeedbackParam p_;
  double lo_, hi_, c_ = 0, d_ = 0;
  bool haveC_ = false, haveD_ = false;
  // The last few grid values of the bracket, tried one by one.
  std::vector<double> grid_;
  std::size_t gridIndex_ = 0;
  bool gridPhase_ = false;
};
}  // namespace

std::string GoldenStrategy::check(const FeedbackRule& rule) const {
  if ((rule.objective != Objective::Minimize && rule.objective != Objective::Maximize) || rule.params.size() != 1)
    return "golden-section search needs minimize or maximize and exactly one parameter";
  return {};
}

std::unique_ptr<FeedbackSearch> GoldenStrategy::start(FeedbackLoop& loop) const {
  return std::make_unique<GoldenSearch>(loop);
}

}  // namespace inet
