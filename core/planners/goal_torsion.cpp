#include "eyeplant/planners/goal_torsion.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>

#include "eyeplant/common/printed.hpp"
#include "eyeplant/common/rotation.hpp"
#include "eyeplant/planners/duration_search.hpp"
#include "eyeplant/planners/fixation.hpp"
#include "eyeplant/pretension/equilibrium_map.hpp"

namespace eyeplant {

namespace {
constexpr double kBracketMargin = 1.0 / kDegPerRad;  // rad beyond 0 and tau_F
constexpr double kTorsionTol = 0.02 / kDegPerRad;    // rad: a refinement closer than this to a tried torsion stops
constexpr int kWidenings = 4, kRefinements = 3;

Pretension held_at(const PretensionSolver& solver, const EquilibriumMap* map, const Vec3& r) {
  return map ? map->solve(solver, r) : solver.solve(r);
}

// The first failure's reason, said of the goal the request named: a refusal of a torsion the search tried names that
// torsion's orientation, which the client never sent (a line of sight near the corner of the goal range, turned about
// itself, leaves the range).
Plan said_of_the_goal_asked(Plan failure, const PlanRequest& request, double lo, double hi) {
  if (failure.status != PlanStatus::InvalidRequest) return failure;
  std::ostringstream why;
  why.precision(4);
  why << "no end torsion of the 2D goal (azimuth " << printed(azimuth_deg(request.goal), 4) << " deg, elevation "
      << printed(elevation_deg(request.goal), 4) << " deg) that its search tries, " << lo * kDegPerRad << " to "
      << hi * kDegPerRad << " deg about its line of sight, can be planned: at " << lo * kDegPerRad << " deg, "
      << failure.message;
  failure.message = why.str();
  return failure;
}
}  // namespace

Vec3 turned_about_gaze(const Vec3& r, double tau) {
  return rvec_from_quat(Quat(Eigen::AngleAxisd(tau, gaze_line(r))) * quat_from_rvec(r));
}

std::optional<double> fixation_torsion(const PretensionSolver& solver, const EquilibriumMap* map, const Vec3& r) {
  // dF/dtau = dF/deta_x (a turn about the line of sight is a turn about the eye's own x axis); secant steps on it
  auto slope = [&](double tau) {
    return fixation_cost(solver, held_at(solver, map, turned_about_gaze(r, tau))).gradient_eta.x();
  };
  try {
    double t0 = 0.0, t1 = 0.5 / kDegPerRad, s0 = slope(t0), s1 = slope(t1);
    for (int i = 0; i < 12 && std::abs(t1 - t0) > 1e-7; ++i) {
      if (s1 == s0) break;
      const double t2 = std::clamp(t1 - s1 * (t1 - t0) / (s1 - s0), -0.3, 0.3);
      t0 = t1;
      s0 = s1;
      t1 = t2;
      s1 = slope(t1);
    }
    return t1;
  } catch (const PretensionError&) {
    return std::nullopt;
  }
}

Plan plan_gaze_goal(const Planner& planner, const PlanRequest& request) {
  const auto t0 = std::chrono::steady_clock::now();
  if (std::string why = validate_request(planner.pretension().model(), request); !why.empty()) {
    Plan refused;
    refused.status = PlanStatus::InvalidRequest;
    refused.message = std::move(why);
    return refused;
  }
  std::map<double, double> tried;  // tau -> J
  std::optional<Plan> best, first_failure;
  double best_tau = 0.0;
  PlanRequest at = request;
  auto attempt = [&](double tau) {
    for (const auto& [t, j] : tried)
      if (std::abs(t - tau) < kTorsionTol) return;
    at.goal = turned_about_gaze(request.goal, tau);
    Plan p = planner.plan_at(at);
    tried[tau] = p.ok() ? p.costs.total : INFINITY;
    if (!p.ok()) {
      if (!first_failure) first_failure = std::move(p);
      return;
    }
    if (!best || p.costs.total < best->costs.total) {
      best = std::move(p);
      best_tau = tau;
    }
  };
  const double tau_f = fixation_torsion(planner.pretension(), planner.equilibrium_map(), request.goal).value_or(0.0);
  const double lo = std::min(0.0, tau_f) - kBracketMargin, hi = std::max(0.0, tau_f) + kBracketMargin;
  for (double tau : {lo, 0.5 * (lo + hi), hi}) attempt(tau);
  if (!best) return said_of_the_goal_asked(std::move(*first_failure), request, lo, hi);  // every bracket torsion failed
  for (int i = 0; i < kWidenings && best; ++i) {  // the best at an edge: one spacing further out
    const double spacing = 0.5 * (hi - lo);
    if (best_tau == tried.begin()->first)
      attempt(best_tau - spacing);
    else if (best_tau == std::prev(tried.end())->first)
      attempt(best_tau + spacing);
    else
      break;
  }
  for (int r = 0; r < kRefinements && best; ++r) {
    const auto b = tried.find(best_tau);
    if (b == tried.begin() || std::next(b) == tried.end()) break;
    const auto l = std::prev(b), h = std::next(b);
    const double v = parabola_vertex(l->first, l->second, b->first, b->second, h->first, h->second);
    const std::size_t n = tried.size();
    attempt(v);
    if (tried.size() == n) break;
  }
  Plan res = std::move(*best);
  for (const auto& [tau, j] : tried) res.torsion_sweep.push_back({tau * kDegPerRad, j});
  res.plan_time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace eyeplant
