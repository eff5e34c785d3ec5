#include "BisectStrategy.h"

#include <algorithm>

#include "logicnet/Param.h"

namespace inet {

namespace {
class BisectSearch : public FeedbackSearch {
 public:
  explicit BisectSearch(FeedbackLoop& loop)
      : loop_(loop), lo_(loop.rule().params.front().from), hi_(loop.rule().params.front().to) {}

  std::optional<FeedbackLoop::Point> propose() override {
    if (phase_ == 0) {
      phase_ = 1;
      return FeedbackLoop::Point{lo_};
    }
    if (phase_ == 1) {
      phase_ = 2;
      return FeedbackLoop::Point{hi_};
    }
    auto flo = at(lo_), fhi = at(hi_);
    if (!flo || !fhi) return std::nullopt;
    const FeedbackRule& rule = loop_.rule();
    if (phase_ == 2) {
      phase_ = 3;
      double a = std::min(*flo, *fhi), b = std::max(*flo, *fhi);
      if (rule.goalMax < a || rule.goalMin > b)
        loop_.warn("feedback on " + loop_.who() + ": the goal range [" + formatParam(rule.goalMin) + ", " +
                   formatParam(rule.goalMax) + "] lies outside the criterion's values at the ends of '" +
                   loop_.paramName(0) + "' (" + formatParam(*flo) + " at " + formatParam(lo_) + ", " +
                   formatParam(*fhi) + " at " + formatParam(hi_) +
                   "); for a monotonic criterion no value in between can reach it");
    }
    bool increasing = *fhi >= *flo;
    if (haveMid_) {
      auto fm = at(mid_);
      if (!fm) return std::nullopt;
      if ((*fm < std::min(*flo, *fhi) || *fm > std::max(*flo, *fhi)) && !warnedShape_) {
        warnedShape_ = true;
        loop_.warn("feedback on " + loop_.who() + ": the criterion is not monotonic over '" + loop_.paramName(0) +
                   "' (" + formatParam(*fm) + " at " + formatParam(mid_) + " is outside the values at " +
                   formatParam(lo_) + " and " + formatParam(hi_) +
                   "); bisection assumes it is: use strategy sweep or nelder-mead");
      }
      bool below = *fm < rule.goalMin;
      if (below == increasing)
        lo_ = mid_;
      else
        hi_ = mid_;
      haveMid_ = false;
    }
    double m = loop_.snap(0, (lo_ + hi_) / 2);
    if (m <= lo_ || m >= hi_) return std::nullopt;
    mid_ = m;
    haveMid_ = true;
    return FeedbackLoop::Point{m};
  }

  std::string doneMessage() const override {
    return warnedShape_ ? "the criterion is not monotonic over '" + loop_.paramName(0) + "' (bisection assumes it is)"
                        : FeedbackSearch::doneMessage();
  }

 private:
  std::optional<double> at(double x) const { return loop_.criterion(FeedbackLoop::Point{x}); }

  FeedbackLoop& loop_;
  int phase_ = 0;  // 0: propose the low end, 1: the high end, 2: check the ends, 3: halve
  double lo_, hi_, mid_ = 0;
  bool haveMid_ = false, warnedShape_ = false;
};
}  // namespace

std::string BisectStrategy::check(const FeedbackRule& rule) const {
  if (rule.objective != Objective::Goal || rule.params.size() != 1)
    return "bisection needs a goal range and exactly one parameter";
  return {};
}

std::unique_ptr<FeedbackSearch> BisectStrategy::start(FeedbackLoop& loop) const {
  return std::make_unique<BisectSearch>(loop);
}

}  // namespace inet
