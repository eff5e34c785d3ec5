#include "FeedbackController.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace inet {

namespace {
constexpr double kInvPhi = 0.6180339887498949;
}

FeedbackController::FeedbackController(const FeedbackRule& rule, std::vector<const ParamSpec*> specs,
                                       std::vector<double> current, Clock::time_point start)
    : rule_(rule), specs_(std::move(specs)), first_(current), last_(std::move(current)), start_(start) {
  for (const auto& p : rule_.params) result_.paramNames.push_back(p.name);
  const FeedbackParam& p = rule_.params.front();
  sweepCount_ = static_cast<long>(std::floor((p.to - p.from) / p.step + 1e-9)) + 1;
  lo_ = p.from;
  hi_ = p.to;
}

double FeedbackController::snap(double x) const {
  const FeedbackParam& p = rule_.params.front();
  double k = std::round((x - p.from) / p.step);
  return std::clamp(p.from + k * p.step, p.from, p.to);
}

bool FeedbackController::inGoal(double c) const { return c >= rule_.goalMin && c <= rule_.goalMax; }

bool FeedbackController::isIgnored(double c) const {
  return std::any_of(rule_.ignore.begin(), rule_.ignore.end(),
                     [&](double v) { return std::abs(v - c) <= 1e-12 * std::max(1.0, std::abs(v)); });
}

double FeedbackController::score(const FeedbackStep& s) const {
  if (!s.valid || s.ignored) return std::numeric_limits<double>::infinity();
  switch (rule_.objective) {
    case Objective::Minimize: return s.criterion;
    case Objective::Maximize: return -s.criterion;
    case Objective::Goal:
      return s.criterion < rule_.goalMin ? rule_.goalMin - s.criterion
                                         : (s.criterion > rule_.goalMax ? s.criterion - rule_.goalMax : 0.0);
    case Objective::None: return 0;
  }
  return 0;
}

std::optional<double> FeedbackController::cached(double x) const {
  if (rule_.params.size() != 1) return std::nullopt;
  auto it = seen_.find(x);
  if (it == seen_.end()) return std::nullopt;
  return score(result_.history[it->second]);
}

void FeedbackController::observe(std::optional<double> criterion) {
  FeedbackStep s;
  s.params = last_;
  if (criterion && std::isfinite(*criterion)) {
    s.valid = true;
    s.criterion = *criterion;
    s.ignored = isIgnored(*criterion);
  }
  if (rule_.params.size() == 1) seen_.emplace(last_.front(), result_.history.size());
  result_.history.push_back(std::move(s));
}

std::vector<double> FeedbackController::best() const {
  if (rule_.objective == Objective::None || result_.history.empty()) return first_;
  std::size_t bi = 0;
  double bs = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < result_.history.size(); ++i) {
    double s = score(result_.history[i]);
    if (s < bs) { bs = s; bi = i; }
  }
  if (!std::isfinite(bs)) return first_;
  return result_.history[bi].params;
}

void FeedbackController::finish(FeedbackOutcome outcome, std::vector<double> chosen, std::string message) {
  finished_ = true;
  chosen_ = std::move(chosen);
  result_.outcome = outcome;
  result_.chosen = chosen_;
  result_.iterations = iterations_;
  result_.message = std::move(message);
  result_.criterion.reset();
  for (const auto& s : result_.history)
    if (s.params == chosen_ && s.valid) result_.criterion = s.criterion;
}

void FeedbackController::abort(FeedbackOutcome outcome, std::string message) {
  finish(outcome, best(), std::move(message));
}

std::optional<double> FeedbackController::propose() {
  const FeedbackParam& p = rule_.params.front();
  auto f = [&](double x) { return cached(x).value_or(std::numeric_limits<double>::infinity()); };
  switch (rule_.strategy) {
    case Strategy::Sweep:
      if (sweepIndex_ < sweepCount_) return std::min(p.to, p.from + static_cast<double>(sweepIndex_++) * p.step);
      return std::nullopt;

    case Strategy::Bisect: {
      if (phase_ == 0) { phase_ = 1; return lo_; }
      if (phase_ == 1) { phase_ = 2; return hi_; }
      auto crit = [&](double x) -> std::optional<double> {
        auto it = seen_.find(x);
        if (it == seen_.end() || !result_.history[it->second].valid) return std::nullopt;
        return result_.history[it->second].criterion;
      };
      auto flo = crit(lo_), fhi = crit(hi_);
      if (!flo || !fhi) return std::nullopt;
      bool increasing = *fhi >= *flo;
      if (haveMid_) {
        auto fm = crit(mid_);
        if (!fm) return std::nullopt;
        if (*fm < std::min(*flo, *fhi) || *fm > std::max(*flo, *fhi))
          result_.message = "the criterion is not monotonic over '" + p.name + "' (bisection assumes it is)";
        bool below = *fm < rule_.goalMin;
        if (below == increasing) lo_ = mid_; else hi_ = mid_;
        haveMid_ = false;
      }
      double m = snap((lo_ + hi_) / 2);
      if (m <= lo_ || m >= hi_) return std::nullopt;
      mid_ = m;
      haveMid_ = true;
      return m;
    }

    case Strategy::Golden: {
      if (!gridPhase_ && (hi_ - lo_) <= 3 * p.step + 1e-12) {
        gridPhase_ = true;
        for (double x = lo_; x <= hi_ + 1e-9 * p.step; x += p.step) grid_.push_back(snap(x));
      }
      if (gridPhase_) {
        if (gridIndex_ < grid_.size()) return grid_[gridIndex_++];
        return std::nullopt;
      }
      if (!haveC_) { c_ = snap(hi_ - (hi_ - lo_) * kInvPhi); haveC_ = true; return c_; }
      if (!haveD_) { d_ = snap(lo_ + (hi_ - lo_) * kInvPhi); haveD_ = true; return d_; }
      if (c_ >= d_) {  // snapping collapsed the bracket
        gridPhase_ = true;
        for (double x = lo_; x <= hi_ + 1e-9 * p.step; x += p.step) grid_.push_back(snap(x));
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
  }
  return std::nullopt;
}

FeedbackController::Step FeedbackController::next() {
  if (finished_) return {false, chosen_};
  if (rule_.objective == Objective::Goal && !result_.history.empty()) {
    const FeedbackStep& s = result_.history.back();
    if (s.valid && !s.ignored && inGoal(s.criterion)) {
      finish(FeedbackOutcome::Converged, last_, "the criterion entered the goal range");
      return {false, chosen_};
    }
  }
  if (iterations_ >= rule_.maxIterations) {
    finish(FeedbackOutcome::LimitReached, best(),
           "stopped at the iteration bound (" + std::to_string(rule_.maxIterations) + ")");
    return {false, chosen_};
  }
  if (rule_.timeLimit > 0 && std::chrono::duration<double>(Clock::now() - start_).count() >= rule_.timeLimit) {
    finish(FeedbackOutcome::LimitReached, best(), "stopped at the time limit");
    return {false, chosen_};
  }
  while (auto x = propose()) {
    if (rule_.params.size() == 1 && seen_.count(*x)) continue;  // evaluated before: free
    last_ = {*x};
    ++iterations_;
    return {true, last_};
  }
  // The strategy has nothing more to try.
  switch (rule_.objective) {
    case Objective::None: finish(FeedbackOutcome::Converged, first_, "the sweep is complete"); break;
    case Objective::Minimize:
    case Objective::Maximize: {
      bool any = std::any_of(result_.history.begin(), result_.history.end(),
                             [](const FeedbackStep& s) { return s.valid && !s.ignored; });
      if (any)
        finish(FeedbackOutcome::Converged, best(), result_.message.empty() ? "the search is complete" : result_.message);
      else
        finish(FeedbackOutcome::Failed, first_, "no iteration produced a criterion that counts");
      break;
    }
    case Objective::Goal:
      finish(FeedbackOutcome::LimitReached, best(), "the goal range was not reached within the parameter range");
      break;
  }
  return {false, chosen_};
}

}  // namespace inet
