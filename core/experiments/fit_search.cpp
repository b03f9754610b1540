// The search of `eyeplant fit` (experiments/fit.hpp): DIRECT-L, then BOBYQA restarted and a compass search over the
// continuous parameters, the whole-numbered ones a step at a time, and the profiles of the 95 % intervals.
#include <gsl/gsl_cdf.h>
#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <stdexcept>

#include "eyeplant/experiments/fit.hpp"

namespace eyeplant {

namespace {

// Minimizes f over the box [0, 1]^n (each parameter scaled to its bounds) from u, at most max_calls calls: BOBYQA
// (Powell's bounded quadratic model; NLopt's needs two dimensions or more), COBYLA for one.
double minimize_box(std::vector<double>& u, const std::function<double(const std::vector<double>&)>& f, int max_calls,
                    double xtol, bool global = false) {
  if (u.empty()) return f(u);
  struct Data {
    const std::function<double(const std::vector<double>&)>* f;
    std::exception_ptr failure;
  } data{&f, nullptr};
  const nlopt_algorithm how = global ? NLOPT_GN_DIRECT_L : u.size() >= 2 ? NLOPT_LN_BOBYQA : NLOPT_LN_COBYLA;
  nlopt_opt opt = nlopt_create(how, static_cast<unsigned>(u.size()));
  nlopt_set_lower_bounds1(opt, 0.0);
  nlopt_set_upper_bounds1(opt, 1.0);
  nlopt_set_xtol_abs1(opt, xtol);
  nlopt_set_maxeval(opt, std::max(1, max_calls));
  nlopt_set_initial_step1(opt, 0.15);
  nlopt_set_min_objective(
      opt,
      [](unsigned n, const double* x, double*, void* d) -> double {
        auto* held = static_cast<Data*>(d);
        try {
          return (*held->f)(std::vector<double>(x, x + n));
        } catch (...) {
          held->failure = std::current_exception();
          return HUGE_VAL;
        }
      },
      &data);
  double best = HUGE_VAL;
  for (double& x : u) x = std::clamp(x, 0.0, 1.0);
  const nlopt_result rc = nlopt_optimize(opt, u.data(), &best);
  nlopt_destroy(opt);
  if (data.failure) std::rethrow_exception(data.failure);
  if (rc < 0 && rc != NLOPT_ROUNDOFF_LIMITED && best == HUGE_VAL)
    throw std::runtime_error("the optimizer failed (NLopt status " + std::to_string(rc) + ")");
  return best;
}

// BOBYQA's restarts from its own result, at most; DIRECT-L's evaluations per continuous parameter before it (at most a
// third of the budget).
constexpr int kRestarts = 6;
constexpr int kGlobalCallsPerParameter = 40;

class Search {
 public:
  Search(const FitSpec& s, FitEvaluations& e) : s_(s), e_(e) {
    for (std::size_t k = 0; k < s.free.size(); ++k) (s.free[k].whole ? whole_ : cont_).push_back(k);
  }

  // The continuous parameters fitted with the others held at x (the ones in `held` also kept as x has them);
  // x comes back at the best found, the objective returned.
  double fit_continuous(std::vector<double>& x, const std::vector<std::size_t>& held, int max_calls,
                        bool global = false) {
    std::vector<std::size_t> moving;
    for (std::size_t k : cont_)
      if (std::find(held.begin(), held.end(), k) == held.end()) moving.push_back(k);
    std::vector<double> u;
    for (std::size_t k : moving) u.push_back((x[k] - s_.free[k].low) / (s_.free[k].high - s_.free[k].low));
    std::vector<double> best_x = x;
    double best = HUGE_VAL;
    auto scaled = [&](const std::vector<double>& v) {
      std::vector<double> at = x;
      for (std::size_t i = 0; i < moving.size(); ++i)
        at[moving[i]] = s_.free[moving[i]].low + v[i] * (s_.free[moving[i]].high - s_.free[moving[i]].low);
      const double f = e_.objective(at);
      if (f < best) best = f, best_x = at;
      return f;
    };
    if (global && !moving.empty()) {  // DIRECT-L over the whole box first: which basin of the stepped objective
      const std::size_t calls = e_.calls();
      std::vector<double> g = u;
      minimize_box(g, scaled, std::min(max_calls / 3, kGlobalCallsPerParameter * static_cast<int>(moving.size())),
                   s_.xtol, true);
      max_calls -= static_cast<int>(e_.calls() - calls);
      if (best < e_.objective(x))
        for (std::size_t i = 0; i < moving.size(); ++i)
          u[i] = (best_x[moving[i]] - s_.free[moving[i]].low) / (s_.free[moving[i]].high - s_.free[moving[i]].low);
    }
    // BOBYQA restarted from its result while that improves (the objective's flat steps stop a model-based search
    // early), within the budget
    for (int restart = 0; restart < kRestarts; ++restart) {
      const double before = best;
      const std::size_t calls = e_.calls();
      minimize_box(u, scaled, max_calls, s_.xtol);
      max_calls -= static_cast<int>(e_.calls() - calls);
      if (moving.empty() || max_calls < 2 || !(best < before)) break;
      for (std::size_t i = 0; i < moving.size(); ++i)
        u[i] = (best_x[moving[i]] - s_.free[moving[i]].low) / (s_.free[moving[i]].high - s_.free[moving[i]].low);
    }
    best = compass(moving, best_x, best, max_calls);
    x = best_x;
    return best;
  }

  // A compass search from best_x over the `moving` parameters: a step of 5 % of each range up and down each in turn,
  // taken when it improves, halved when none does, down to the tolerance. It sees past the flat steps of the
  // objective (whole milliseconds, the planner's chosen D) on which BOBYQA's model stops.
  double compass(const std::vector<std::size_t>& moving, std::vector<double>& best_x, double best, int max_calls) {
    const std::size_t start = e_.calls();
    for (double step = 0.05; step >= s_.xtol && !moving.empty(); step *= 0.5) {
      for (bool improved = true; improved;) {
        improved = false;
        for (std::size_t k : moving)
          for (int dir : {+1, -1}) {
            if (static_cast<int>(e_.calls() - start) >= max_calls) return best;
            std::vector<double> at = best_x;
            const double range = s_.free[k].high - s_.free[k].low;
            at[k] = std::clamp(at[k] + dir * step * range, s_.free[k].low, s_.free[k].high);
            if (at[k] == best_x[k]) continue;
            const double f = e_.objective(at);
            if (f < best) best = f, best_x = at, improved = true;
          }
      }
    }
    return best;
  }

  int budget_left() const { return std::max(1, s_.max_evaluations - static_cast<int>(e_.calls())); }

  // The whole-numbered parameters a step at a time from the start (each value with the continuous ones fitted), until
  // no step improves; then x is the optimum.
  double fit(std::vector<double>& x) {
    double best = fit_continuous(x, {}, budget_left(), true);
    for (bool moved = true; moved && budget_left() > 1;) {
      moved = false;
      for (std::size_t k : whole_)
        for (int dir : {+1, -1}) {
          bool stepped = false;
          for (;;) {
            std::vector<double> y = x;
            y[k] += dir;
            if (y[k] < s_.free[k].low || y[k] > s_.free[k].high || budget_left() <= 1) break;
            const double j = fit_continuous(y, {}, budget_left() / 2);
            if (!(j < best)) break;
            best = j, x = y, moved = stepped = true;
          }
          if (stepped) break;  // the other way leads back
        }
    }
    return best;
  }

  // The calls of one point of k's profile, at most: 20 per continuous parameter fitted, and 10.
  int profile_calls(std::size_t k) const {
    return 20 * static_cast<int>(cont_.size() - (s_.free[k].whole ? 0 : 1)) + 10;
  }
  // The calls of every profile, at most (the outward walk of a continuous parameter doubles its step from 2 % of the
  // range: 6 steps reach the bound; then 6 bisections).
  std::size_t interval_calls() const {
    std::size_t n = 0;
    for (std::size_t k = 0; k < s_.free.size(); ++k) {
      const std::size_t points = s_.free[k].whole ? static_cast<std::size_t>(s_.free[k].high - s_.free[k].low) : 2 * 13;
      n += points * static_cast<std::size_t>(profile_calls(k));
    }
    return n;
  }

  // The profile at x[k] = v: the continuous parameters other than k fitted anew (whole ones held at the optimum).
  double profile(std::vector<double> x, std::size_t k, double v) {
    x[k] = v;
    if (s_.free[k].whole) return fit_continuous(x, {}, profile_calls(k));
    return fit_continuous(x, {k}, profile_calls(k));
  }

  // Where the profile of parameter k crosses `threshold` on each side of the optimum.
  FitInterval interval(const std::vector<double>& opt, std::size_t k, double threshold) {
    const FitParameter& p = s_.free[k];
    FitInterval out{opt[k], opt[k], false, false};
    for (int side : {-1, +1}) {
      const double bound = side < 0 ? p.low : p.high;
      double inside = opt[k], edge = inside;
      if (p.whole) {
        for (double v = opt[k] + side; side < 0 ? v >= p.low : v <= p.high; v += side) {
          if (profile(opt, k, v) > threshold) break;
          inside = v;
        }
        edge = inside;
        if (inside == bound) (side < 0 ? out.at_low_bound : out.at_high_bound) = true;
      } else {
        const double range = p.high - p.low;
        double step = 0.02 * range, outside = std::numeric_limits<double>::quiet_NaN();
        for (;;) {  // outward, the step doubling, until the profile passes the threshold or the bound is reached
          const double v = std::clamp(inside + side * step, p.low, p.high);
          if (profile(opt, k, v) > threshold) {
            outside = v;
            break;
          }
          inside = v;
          if (v == bound) break;
          step *= 2.0;
        }
        if (std::isnan(outside)) {
          (side < 0 ? out.at_low_bound : out.at_high_bound) = true;
          edge = bound;
        } else {
          for (int i = 0; i < 6; ++i) {  // bisection: the edge within 1/64 of the last step
            const double mid = 0.5 * (inside + outside);
            (profile(opt, k, mid) > threshold ? outside : inside) = mid;
          }
          edge = 0.5 * (inside + outside);
        }
      }
      (side < 0 ? out.low : out.high) = edge;
    }
    return out;
  }

 private:
  const FitSpec& s_;
  FitEvaluations& e_;
  std::vector<std::size_t> whole_, cont_;
};
}  // namespace

FitResult run_fit(const FitSpec& s, FitEvaluations& e) {
  FitResult r;
  for (const FitParameter& p : s.free) r.start.push_back(p.start);
  e.expect_calls(static_cast<std::size_t>(s.max_evaluations));
  r.objective_start = e.objective(r.start);
  Search search(s, e);
  r.optimum = r.start;
  r.objective_optimum = s.max_evaluations > 1 ? search.fit(r.optimum) : r.objective_start;  // 1: the start's alone
  // a point the search passed by (or a later profile finds) that is better: the search goes on from there
  auto better_seen = [&] {
    bool found = false;
    for (const auto& [x, j] : e.history())
      if (j < r.objective_optimum) r.optimum = x, r.objective_optimum = j, found = true;
    return found;
  };
  for (int round = 0; better_seen() && round < 3; ++round) r.objective_optimum = search.fit(r.optimum);
  r.calls = e.calls();
  r.predictions = e.at(r.optimum);
  std::vector<double> residuals;
  fit_objective(s, r.predictions, &residuals);
  r.residuals = static_cast<int>(residuals.size());
  const int dof = r.residuals - static_cast<int>(s.free.size());
  if (!s.intervals) {
    r.intervals_note = "not asked for (\"intervals\": false)";
  } else if (dof < 1) {
    r.intervals_note = "no profile: " + std::to_string(r.residuals) + " measured value(s) for " +
                       std::to_string(s.free.size()) + " free parameter(s) leave no residual degree of freedom";
  } else {
    const double t = gsl_cdf_tdist_Pinv(0.975, dof);
    r.threshold = r.objective_optimum * (1.0 + t * t / dof);
    e.expect_calls(e.calls() + search.interval_calls());
    for (std::size_t k = 0; k < s.free.size(); ++k) r.intervals.push_back(search.interval(r.optimum, k, r.threshold));
    r.calls_for_intervals = e.calls() - r.calls;
    if (better_seen())
      r.intervals_note =
          "a profile passed a point better than the optimum, which is reported instead; the intervals "
          "are those around the search's optimum";
  }
  r.reused = e.reused();
  r.computed = e.computed();
  r.seconds_computing = e.seconds_computing();
  return r;
}

}  // namespace eyeplant
