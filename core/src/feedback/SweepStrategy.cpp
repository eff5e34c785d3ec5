#include "SweepStrategy.h"

#include <algorithm>
#include <cmath>

namespace inet {

namespace {
class SweepSearch : public FeedbackSearch {
 public:
  explicit SweepSearch(const FeedbackParam& p)
      : p_(p), count_(static_cast<long>(std::floor((p.to - p.from) / p.step + 1e-9)) + 1) {}

  std::optional<FeedbackLoop::Point> propose() override {
    if (index_ >= count_) return std::nullopt;
    return FeedbackLoop::Point{std::min(p_.to, p_.from + static_cast<double>(index_++) * p_.step)};
  }

 private:
  FeedbackParam p_;
  long index_ = 0, count_;
};
}  // namespace

std::string SweepStrategy::check(const FeedbackRule& rule) const {
  if (rule.params.size() != 1) return "a sweep drives exactly one parameter (use nelder-mead for several)";
  return {};
}

std::unique_ptr<FeedbackSearch> SweepStrategy::start(FeedbackLoop& loop) const {
  return std::make_unique<SweepSearch>(loop.rule().params.front());
}

}  // namespace inet
