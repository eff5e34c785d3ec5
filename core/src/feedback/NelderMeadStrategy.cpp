#include "NelderMeadStrategy.h"

#include <algorithm>
#include <numeric>

namespace inet {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
using Point = FeedbackLoop::Point;

// The usual coefficients: reflection 1, expansion 2, contraction 1/2, shrink 1/2. Vertices
// move continuously inside the box of the parameters' ranges; each is evaluated at the grid
// point it snaps to, so values evaluated before cost nothing. When the simplex has shrunk
// below the grid, a pattern search over the grid neighbours of the best point (one step along
// each parameter) polishes it to a local optimum of the grid.
class NelderMeadSearch : public FeedbackSearch {
 public:
  explicit NelderMeadSearch(FeedbackLoop& loop) : loop_(loop), params_(loop.rule().params), n_(params_.size()) {}

  std::optional<Point> propose() override {
    for (int guard = 0; guard < 1000000; ++guard) {
      std::optional<Point> x;
      switch (state_) {
        case State::Start: start(); break;
        case State::Fill: x = fill(); break;
        case State::Order: order(); break;
        case State::Reflect: x = reflect(); break;
        case State::Expand: x = expand(); break;
        case State::Contract: x = contract(); break;
        case State::Polish: x = polish(); break;
        case State::Done: return std::nullopt;
      }
      if (x) return x;
    }
    return std::nullopt;
  }

  std::string doneMessage() const override { return "the simplex converged"; }

 private:
  enum class State { Start, Fill, Order, Reflect, Expand, Contract, Polish, Done };

  Point clampBox(Point x) const {
    for (std::size_t k = 0; k < n_; ++k) x[k] = std::clamp(x[k], params_[k].from, params_[k].to);
    return x;
  }
  std::optional<double> value(const Point& x) const { return loop_.score(loop_.snap(x)); }
  bool collapsed() const {
    for (std::size_t k = 0; k < n_; ++k) {
      double lo = kInf, hi = -kInf;
      for (const auto& v : simplex_) lo = std::min(lo, v[k]), hi = std::max(hi, v[k]);
      if (hi - lo >= 0.5 * params_[k].step) return false;
    }
    return true;
  }

  // The start and one vertex a quarter of each range away (at least one step).
  void start() {
    Point x0 = clampBox(loop_.first());
    simplex_.assign(1, x0);
    for (std::size_t k = 0; k < n_; ++k) {
      const FeedbackParam& p = params_[k];
      double delta = std::max(p.step, 0.25 * (p.to - p.from));
      Point v = x0;
      v[k] = x0[k] + delta <= p.to ? x0[k] + delta : x0[k] - delta;
      simplex_.push_back(clampBox(v));
    }
    fs_.assign(n_ + 1, std::nullopt);
    state_ = State::Fill;
  }

  // Vertices without a value yet are evaluated first.
  std::optional<Point> fill() {
    for (std::size_t i = 0; i <= n_; ++i)
      if (!fs_[i]) {
        auto v = value(simplex_[i]);
        if (!v) return loop_.snap(simplex_[i]);
        fs_[i] = v;
      }
    state_ = State::Order;
    return std::nullopt;
  }

  void order() {
    std::vector<std::size_t> idx(n_ + 1);
    std::iota(idx.begin(), idx.end(), 0);
    std::stable_sort(idx.begin(), idx.end(), [&](auto a, auto b) { return *fs_[a] < *fs_[b]; });
    std::vector<Point> s;
    std::vector<std::optional<double>> f;
    for (auto i : idx) s.push_back(simplex_[i]), f.push_back(fs_[i]);
    simplex_ = std::move(s);
    fs_ = std::move(f);
    if (collapsed()) {
      polish_ = loop_.best();
      polishDim_ = 0;
      polishSign_ = -1;
      state_ = State::Polish;
      return;
    }
    centroid_.assign(n_, 0.0);
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t k = 0; k < n_; ++k) centroid_[k] += simplex_[i][k] / static_cast<double>(n_);
    xr_ = centroid_;
    for (std::size_t k = 0; k < n_; ++k) xr_[k] += centroid_[k] - simplex_[n_][k];
    xr_ = clampBox(xr_);
    state_ = State::Reflect;
  }

  std::optional<Point> reflect() {
    auto v = value(xr_);
    if (!v) return loop_.snap(xr_);
    fr_ = *v;
    if (fr_ < *fs_[0]) {
      xe_ = centroid_;
      for (std::size_t k = 0; k < n_; ++k) xe_[k] += 2 * (xr_[k] - centroid_[k]);
      xe_ = clampBox(xe_);
      state_ = State::Expand;
    } else if (fr_ < *fs_[n_ - 1]) {
      simplex_[n_] = xr_;
      fs_[n_] = fr_;
      state_ = State::Order;
    } else {
      inside_ = !(fr_ < *fs_[n_]);
      const Point& towards = inside_ ? simplex_[n_] : xr_;
      xc_ = centroid_;
      for (std::size_t k = 0; k < n_; ++k) xc_[k] += 0.5 * (towards[k] - centroid_[k]);
      state_ = State::Contract;
    }
    return std::nullopt;
  }

  std::optional<Point> expand() {
    auto v = value(xe_);
    if (!v) return loop_.snap(xe_);
    if (*v < fr_) simplex_[n_] = xe_, fs_[n_] = *v;
    else simplex_[n_] = xr_, fs_[n_] = fr_;
    state_ = State::Order;
    return std::nullopt;
  }

  std::optional<Point> contract() {
    auto v = value(xc_);
    if (!v) return loop_.snap(xc_);
    if (inside_ ? *v < *fs_[n_] : *v <= fr_) {
      simplex_[n_] = xc_;
      fs_[n_] = *v;
      state_ = State::Order;
    } else {  // shrink toward the best vertex
      for (std::size_t i = 1; i <= n_; ++i) {
        for (std::size_t k = 0; k < n_; ++k) simplex_[i][k] = simplex_[0][k] + 0.5 * (simplex_[i][k] - simplex_[0][k]);
        fs_[i].reset();
      }
      state_ = State::Fill;
    }
    return std::nullopt;
  }

  // One grid step down and up along each parameter; a better neighbour starts the scan again.
  std::optional<Point> polish() {
    if (polishDim_ >= n_) {
      state_ = State::Done;
      return std::nullopt;
    }
    const FeedbackParam& p = params_[polishDim_];
    Point cand = polish_;
    cand[polishDim_] += polishSign_ * p.step;
    bool inRange = cand[polishDim_] >= p.from - 1e-9 * p.step && cand[polishDim_] <= p.to + 1e-9 * p.step;
    if (inRange) {
      cand = loop_.snap(cand);
      auto v = loop_.score(cand);
      if (!v) return cand;
      if (*v < loop_.score(polish_).value_or(kInf)) {
        polish_ = cand;
        polishDim_ = 0;
        polishSign_ = -1;
        return std::nullopt;
      }
    }
    if (polishSign_ < 0) polishSign_ = 1;
    else ++polishDim_, polishSign_ = -1;
    return std::nullopt;
  }

  FeedbackLoop& loop_;
  const std::vector<FeedbackParam>& params_;
  const std::size_t n_;
  State state_ = State::Start;
  std::vector<Point> simplex_;
  std::vector<std::optional<double>> fs_;
  Point centroid_, xr_, xe_, xc_, polish_;
  double fr_ = 0;
  bool inside_ = false;
  std::size_t polishDim_ = 0;
  int polishSign_ = 0;
};
}  // namespace

std::string NelderMeadStrategy::check(const FeedbackRule& rule) const {
  if (rule.objective == Objective::None) return "nelder-mead needs an objective (minimize, maximize or goal)";
  return {};
}

std::unique_ptr<FeedbackSearch> NelderMeadStrategy::start(FeedbackLoop& loop) const {
  return std::make_unique<NelderMeadSearch>(loop);
}

}  // namespace inet
