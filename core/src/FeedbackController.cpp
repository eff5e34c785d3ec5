#include "FeedbackController.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "logicnet/Param.h"

namespace inet {

namespace {
constexpr double kInvPhi = 0.6180339887498949;
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

FeedbackController::FeedbackController(const FeedbackRule& rule, std::vector<const ParamSpec*> specs,
                                       std::vector<double> current, Clock::time_point start)
    : rule_(rule), specs_(std::move(specs)), first_(current), last_(std::move(current)), start_(start) {
  for (const auto& p : rule_.params) result_.paramNames.push_back(p.name);
  const FeedbackParam& p = rule_.params.front();
  sweepCount_ = static_cast<long>(std::floor((p.to - p.from) / p.step + 1e-9)) + 1;
  lo_ = p.from;
  hi_ = p.to;
}

double FeedbackController::snap(std::size_t k, double x) const {
  const FeedbackParam& p = rule_.params[k];
  double n = std::round((x - p.from) / p.step);
  double top = std::floor((p.to - p.from) / p.step + 1e-9);
  return p.from + std::clamp(n, 0.0, top) * p.step;
}

FeedbackController::Point FeedbackController::snap(const Point& x) const {
  Point s(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) s[k] = snap(k, x[k]);
  return s;
}

bool FeedbackController::inGoal(double c) const { return c >= rule_.goalMin && c <= rule_.goalMax; }

bool FeedbackController::isIgnored(double c) const {
  return std::any_of(rule_.ignore.begin(), rule_.ignore.end(),
                     [&](double v) { return std::abs(v - c) <= 1e-12 * std::max(1.0, std::abs(v)); });
}

double FeedbackController::score(const FeedbackStep& s) const {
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

std::optional<double> FeedbackController::cached(const Point& x) const {
  auto it = seen_.find(x);
  if (it == seen_.end()) return std::nullopt;
  return score(result_.history[it->second]);
}

std::optional<double> FeedbackController::criterionAt(double x) const {
  auto it = seen_.find(Point{x});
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
}

FeedbackController::Point FeedbackController::best() const {
  if (rule_.objective == Objective::None || result_.history.empty()) return first_;
  std::size_t bi = 0;
  double bs = kInf;
  for (std::size_t i = 0; i < result_.history.size(); ++i) {
    double s = score(result_.history[i]);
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

// Golden-section search finds the optimum of a unimodal criterion. Over the evaluated values,
// in parameter order, a unimodal score falls, then rises: more than one valley means it is not.
void FeedbackController::checkUnimodal() {
  std::vector<std::pair<double, double>> pts;  // (x, score)
  for (const auto& s : result_.history)
    if (s.valid && !s.ignored) pts.emplace_back(s.params.front(), score(s));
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
  if (valleys > 1 && !warnedShape_) {
    warnedShape_ = true;
    warn("feedback on " + who() + ": the criterion is not unimodal over '" + paramName(0) + "' (" +
         std::to_string(valleys) + " separate " + (rule_.objective == Objective::Maximize ? "maxima" : "minima") +
         " among the values tried); golden-section search may miss the best value: use strategy sweep");
  }
}

std::optional<FeedbackController::Point> FeedbackController::propose() {
  if (rule_.strategy == Strategy::NelderMead) return proposeNelderMead();
  const FeedbackParam& p = rule_.params.front();
  auto f = [&](double x) { return cached(x).value_or(kInf); };
  switch (rule_.strategy) {
    case Strategy::Sweep:
      if (sweepIndex_ < sweepCount_) return Point{std::min(p.to, p.from + static_cast<double>(sweepIndex_++) * p.step)};
      return std::nullopt;

    case Strategy::Bisect: {
      if (phase_ == 0) { phase_ = 1; return Point{lo_}; }
      if (phase_ == 1) { phase_ = 2; return Point{hi_}; }
      auto flo = criterionAt(lo_), fhi = criterionAt(hi_);
      if (!flo || !fhi) return std::nullopt;
      if (phase_ == 2) {
        phase_ = 3;
        double a = std::min(*flo, *fhi), b = std::max(*flo, *fhi);
        if (rule_.goalMax < a || rule_.goalMin > b)
          warn("feedback on " + who() + ": the goal range [" + formatParam(rule_.goalMin) + ", " +
               formatParam(rule_.goalMax) + "] lies outside the criterion's values at the ends of '" + paramName(0) +
               "' (" + formatParam(*flo) + " at " + formatParam(lo_) + ", " + formatParam(*fhi) + " at " +
               formatParam(hi_) + "); for a monotonic criterion no value in between can reach it");
      }
      bool increasing = *fhi >= *flo;
      if (haveMid_) {
        auto fm = criterionAt(mid_);
        if (!fm) return std::nullopt;
        if ((*fm < std::min(*flo, *fhi) || *fm > std::max(*flo, *fhi)) && !warnedShape_) {
          warnedShape_ = true;
          warn("feedback on " + who() + ": the criterion is not monotonic over '" + paramName(0) + "' (" +
               formatParam(*fm) + " at " + formatParam(mid_) + " is outside the values at " + formatParam(lo_) +
               " and " + formatParam(hi_) + "); bisection assumes it is: use strategy sweep or nelder-mead");
          result_.message = "the criterion is not monotonic over '" + paramName(0) + "' (bisection assumes it is)";
        }
        bool below = *fm < rule_.goalMin;
        if (below == increasing) lo_ = mid_; else hi_ = mid_;
        haveMid_ = false;
      }
      double m = snap(0, (lo_ + hi_) / 2);
      if (m <= lo_ || m >= hi_) return std::nullopt;
      mid_ = m;
      haveMid_ = true;
      return Point{m};
    }

    case Strategy::Golden: {
      if (!gridPhase_ && (hi_ - lo_) <= 3 * p.step + 1e-12) {
        gridPhase_ = true;
        for (double x = lo_; x <= hi_ + 1e-9 * p.step; x += p.step) grid_.push_back(snap(0, x));
      }
      if (gridPhase_) {
        if (gridIndex_ < grid_.size()) return Point{grid_[gridIndex_++]};
        return std::nullopt;
      }
      if (!haveC_) { c_ = snap(0, hi_ - (hi_ - lo_) * kInvPhi); haveC_ = true; return Point{c_}; }
      if (!haveD_) { d_ = snap(0, lo_ + (hi_ - lo_) * kInvPhi); haveD_ = true; return Point{d_}; }
      if (c_ >= d_) {  // snapping collapsed the bracket
        gridPhase_ = true;
        for (double x = lo_; x <= hi_ + 1e-9 * p.step; x += p.step) grid_.push_back(snap(0, x));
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
    case Strategy::NelderMead: break;
  }
  return std::nullopt;
}

// The downhill simplex (Nelder and Mead, 1965) with the usual coefficients: reflection 1,
// expansion 2, contraction 1/2, shrink 1/2. Vertices move continuously inside the box of the
// parameters' ranges; each is evaluated at the grid point it snaps to, so values evaluated
// before cost nothing. When the simplex has shrunk below the grid, a pattern search over the
// grid neighbours of the best point (one step along each parameter) polishes it to a local
// optimum of the grid.
std::optional<FeedbackController::Point> FeedbackController::proposeNelderMead() {
  const std::size_t n = rule_.params.size();
  auto clampBox = [&](Point x) {
    for (std::size_t k = 0; k < n; ++k) x[k] = std::clamp(x[k], rule_.params[k].from, rule_.params[k].to);
    return x;
  };
  auto value = [&](const Point& x) { return cached(snap(x)); };
  auto collapsed = [&] {
    for (std::size_t k = 0; k < n; ++k) {
      double lo = kInf, hi = -kInf;
      for (const auto& v : simplex_) lo = std::min(lo, v[k]), hi = std::max(hi, v[k]);
      if (hi - lo >= 0.5 * rule_.params[k].step) return false;
    }
    return true;
  };
  for (int guard = 0; guard < 1000000; ++guard) {
    switch (nm_) {
      case Nm::Start: {
        Point x0 = clampBox(first_);
        simplex_.assign(1, x0);
        for (std::size_t k = 0; k < n; ++k) {
          const FeedbackParam& p = rule_.params[k];
          double delta = std::max(p.step, 0.25 * (p.to - p.from));
          Point v = x0;
          v[k] = x0[k] + delta <= p.to ? x0[k] + delta : x0[k] - delta;
          simplex_.push_back(clampBox(v));
        }
        fs_.assign(n + 1, std::nullopt);
        nm_ = Nm::Fill;
        break;
      }
      case Nm::Fill:
        for (std::size_t i = 0; i <= n; ++i)
          if (!fs_[i]) {
            auto v = value(simplex_[i]);
            if (!v) return snap(simplex_[i]);
            fs_[i] = v;
          }
        nm_ = Nm::Order;
        break;
      case Nm::Order: {
        std::vector<std::size_t> order(n + 1);
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return *fs_[a] < *fs_[b]; });
        std::vector<Point> s;
        std::vector<std::optional<double>> f;
        for (auto i : order) s.push_back(simplex_[i]), f.push_back(fs_[i]);
        simplex_ = std::move(s);
        fs_ = std::move(f);
        if (collapsed()) {
          polish_ = best();
          polishDim_ = 0;
          polishSign_ = -1;
          nm_ = Nm::Polish;
          break;
        }
        centroid_.assign(n, 0.0);
        for (std::size_t i = 0; i < n; ++i)
          for (std::size_t k = 0; k < n; ++k) centroid_[k] += simplex_[i][k] / static_cast<double>(n);
        xr_ = centroid_;
        for (std::size_t k = 0; k < n; ++k) xr_[k] += centroid_[k] - simplex_[n][k];
        xr_ = clampBox(xr_);
        nm_ = Nm::Reflect;
        break;
      }
      case Nm::Reflect: {
        auto v = value(xr_);
        if (!v) return snap(xr_);
        fr_ = *v;
        if (fr_ < *fs_[0]) {
          xe_ = centroid_;
          for (std::size_t k = 0; k < n; ++k) xe_[k] += 2 * (xr_[k] - centroid_[k]);
          xe_ = clampBox(xe_);
          nm_ = Nm::Expand;
        } else if (fr_ < *fs_[n - 1]) {
          simplex_[n] = xr_;
          fs_[n] = fr_;
          nm_ = Nm::Order;
        } else {
          inside_ = !(fr_ < *fs_[n]);
          const Point& towards = inside_ ? simplex_[n] : xr_;
          xc_ = centroid_;
          for (std::size_t k = 0; k < n; ++k) xc_[k] += 0.5 * (towards[k] - centroid_[k]);
          nm_ = Nm::Contract;
        }
        break;
      }
      case Nm::Expand: {
        auto v = value(xe_);
        if (!v) return snap(xe_);
        if (*v < fr_) simplex_[n] = xe_, fs_[n] = *v;
        else simplex_[n] = xr_, fs_[n] = fr_;
        nm_ = Nm::Order;
        break;
      }
      case Nm::Contract: {
        auto v = value(xc_);
        if (!v) return snap(xc_);
        if (inside_ ? *v < *fs_[n] : *v <= fr_) {
          simplex_[n] = xc_;
          fs_[n] = *v;
        } else {  // shrink toward the best vertex
          for (std::size_t i = 1; i <= n; ++i) {
            for (std::size_t k = 0; k < n; ++k) simplex_[i][k] = simplex_[0][k] + 0.5 * (simplex_[i][k] - simplex_[0][k]);
            fs_[i].reset();
          }
          nm_ = Nm::Fill;
          break;
        }
        nm_ = Nm::Order;
        break;
      }
      case Nm::Polish: {
        if (polishDim_ >= n) {
          nm_ = Nm::Done;
          break;
        }
        const FeedbackParam& p = rule_.params[polishDim_];
        Point cand = polish_;
        cand[polishDim_] += polishSign_ * p.step;
        bool inRange = cand[polishDim_] >= p.from - 1e-9 * p.step && cand[polishDim_] <= p.to + 1e-9 * p.step;
        if (inRange) {
          cand = snap(cand);
          auto v = cached(cand);
          if (!v) return cand;
          if (*v < cached(polish_).value_or(kInf)) {  // better: move there, scan again
            polish_ = cand;
            polishDim_ = 0;
            polishSign_ = -1;
            break;
          }
        }
        if (polishSign_ < 0) polishSign_ = 1;
        else ++polishDim_, polishSign_ = -1;
        break;
      }
      case Nm::Done: return std::nullopt;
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
    if (seen_.count(*x)) continue;  // evaluated before: free
    last_ = std::move(*x);
    ++iterations_;
    return {true, last_};
  }
  // The strategy has nothing more to try.
  if (rule_.strategy == Strategy::Golden) checkUnimodal();
  switch (rule_.objective) {
    case Objective::None: finish(FeedbackOutcome::Converged, first_, "the sweep is complete"); break;
    case Objective::Minimize:
    case Objective::Maximize: {
      bool any = std::any_of(result_.history.begin(), result_.history.end(),
                             [](const FeedbackStep& s) { return s.valid && !s.ignored; });
      std::string done = rule_.strategy == Strategy::NelderMead ? "the simplex converged" : "the search is complete";
      if (any)
        finish(FeedbackOutcome::Converged, best(), result_.message.empty() ? done : result_.message);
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
