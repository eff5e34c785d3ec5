#include "FeedbackController.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "logicnet/FeedbackStrategyRegistry.h"
#include "logicnet/Param.h"

namespace inet {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

FeedbackController::FeedbackController(const FeedbackRule& rule, std::vector<const ParamSpec*> specs,
                                       std::vector<double> current, Clock::time_point start)
    : rule_(rule), specs_(std::move(specs)), first_(current), last_(std::move(current)), start_(start) {
  for (const auto& p : rule_.params) result_.paramNames.push_back(p.name);
  strategy_ = FeedbackStrategyRegistry::global().find(rule_.strategy);
  // Net::validate() refuses both; a rule that skipped it fails here rather than crash.
  if (!strategy_)
    finish(FeedbackOutcome::Failed, first_, FeedbackStrategyRegistry::global().unknown(rule_.strategy));
  else if (rule_.params.empty())
    finish(FeedbackOutcome::Failed, first_, "the rule drives no parameter");
  else
    search_ = strategy_->start(*this);
}

FeedbackController::~FeedbackController() = default;

double FeedbackController::snap(std::size_t k, double x) const {
  const FeedbackParam& p = rule_.params[k];
  double n = std::round((x - p.from) / p.step);
  double top = std::floor((p.to - p.from) / p.step + 1e-9);
  return p.from + std::clamp(n, 0.0, top) * p.step;
}

bool FeedbackController::inGoal(double c) const { return c >= rule_.goalMin && c <= rule_.goalMax; }

bool FeedbackController::isIgnored(double c) const {
  return std::any_of(rule_.ignore.begin(), rule_.ignore.end(),
                     [&](double v) { return std::abs(v - c) <= 1e-12 * std::max(1.0, std::abs(v)); });
}

double FeedbackController::stepScore(const FeedbackStep& s) const {
  if (!s.valid || s.ignored) return kInf;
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

std::optional<double> FeedbackController::score(const Point& x) const {
  auto it = seen_.find(x);
  if (it == seen_.end()) return std::nullopt;
  return stepScore(result_.history[it->second]);
}

std::optional<double> FeedbackController::criterion(const Point& x) const {
  auto it = seen_.find(x);
  if (it == seen_.end() || !result_.history[it->second].valid) return std::nullopt;
  return result_.history[it->second].criterion;
}

std::string FeedbackController::who() const { return "'" + result_.blockName + "'"; }

std::string FeedbackController::paramName(std::size_t k) const {
  return k < result_.paramNames.size() ? result_.paramNames[k] : rule_.params[k].name;
}

void FeedbackController::warn(std::string text) { warnings_.push_back(std::move(text)); }

void FeedbackController::observe(std::optional<double> criterion) {
  FeedbackStep s;
  s.params = last_;
  if (criterion && std::isfinite(*criterion)) {
    s.valid = true;
    s.criterion = *criterion;
    s.ignored = isIgnored(*criterion);
  }
  seen_.emplace(last_, result_.history.size());
  result_.history.push_back(std::move(s));
  if (search_) search_->observe(result_.history.back());
}

FeedbackController::Point FeedbackController::best() const {
  if (rule_.objective == Objective::None || result_.history.empty()) return first_;
  std::size_t bi = 0;
  double bs = kInf;
  for (std::size_t i = 0; i < result_.history.size(); ++i) {
    double s = stepScore(result_.history[i]);
    if (s < bs) {
      bs = s;
      bi = i;
    }
  }
  if (!std::isfinite(bs)) return first_;
  return result_.history[bi].params;
}

void FeedbackController::finish(FeedbackOutcome outcome, Point chosen, std::string message) {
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
  while (auto x = search_->propose()) {
    if (seen_.count(*x)) continue;  // evaluated before: free
    last_ = std::move(*x);
    ++iterations_;
    return {true, last_};
  }
  // The strategy has nothing more to try.
  search_->exhausted();
  switch (rule_.objective) {
    case Objective::None: finish(FeedbackOutcome::Converged, first_, "the sweep is complete"); break;
    case Objective::Minimize:
    case Objective::Maximize: {
      bool any = std::any_of(result_.history.begin(), result_.history.end(),
                             [](const FeedbackStep& s) { return s.valid && !s.ignored; });
      if (any)
        finish(FeedbackOutcome::Converged, best(), search_->doneMessage());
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
