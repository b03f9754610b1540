#include "eyeplant/planners/planner.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "eyeplant/planners/duration_search.hpp"
#include "eyeplant/planners/goal_torsion.hpp"
#include "eyeplant/plant/plant_ranges.hpp"

namespace eyeplant {

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::Ok:
      return "ok";
    case PlanStatus::InvalidRequest:
      return "invalid_request";
    case PlanStatus::Unreachable:
      return "unreachable";
    case PlanStatus::SolverFailed:
      return "solver_failed";
    case PlanStatus::OutOfRange:
      return "out_of_range";
  }
  return "unknown";
}

Plan Planner::plan(const PlanRequest& request) const {
  return request.goal_kind == GoalKind::Gaze ? plan_gaze_goal(*this, request) : plan_at(request);
}

std::vector<int> default_durations_ms() {
  std::vector<int> d;
  for (int t = 30; t <= 210; t += 20) d.push_back(t);
  return d;
}

std::vector<int> candidate_durations_ms(const std::vector<int>& asked_ms) {
  return asked_ms.empty() ? default_durations_ms() : asked_ms;
}

DurationSearch duration_search_for(DurationStrategy own, const std::vector<int>& asked_ms, int grid_ms) {
  if (!asked_ms.empty()) return {grid_ms, 0, DurationStrategy::Sweep};
  return {grid_ms, kDurationRefinements, own};
}

double parabola_vertex(double x0, double f0, double x1, double f1, double x2, double f2) {
  // the minimum of the interpolating parabola: x1 - 1/2 ((x1-x0)^2 (f1-f2) - (x1-x2)^2 (f1-f0)) / ((x1-x0)(f1-f2) -
  // (x1-x2)(f1-f0))
  const double p = (x1 - x0) * (f1 - f2), q = (x1 - x2) * (f1 - f0);
  const double den = p - q;
  if (!(den < 0.0)) return x1;  // not convex (or flat): stay at the best
  const double v = x1 - 0.5 * ((x1 - x0) * p - (x1 - x2) * q) / den;
  return std::clamp(v, x0, x2);
}

std::string validate_request(const PlantModel& model, const PlanRequest& r) {
  const RangeParams& ranges = model.params().ranges;
  const double range = ranges.goal_range, range_deg = 2.0 * std::atan(range) * kDegPerRad;
  std::ostringstream why;
  why.precision(4);
  if (std::string s = orientation_range_violation(ranges, r.start, "the start"); !s.empty())
    why << s;
  else if (!r.goal.allFinite())
    why << "the goal orientation is not finite";
  else if (std::abs(r.goal.y()) > range || std::abs(r.goal.z()) > range)
    why << "the goal (azimuth " << azimuth_deg(r.goal) << " deg, elevation " << elevation_deg(r.goal)
        << " deg) lies outside the goal range of +-" << range_deg
        << " deg in each (ranges.goal_range_half_rad = " << range << " rad/2)";
  else if (std::abs(r.goal.x()) > range || std::abs(r.start.x()) > range)
    why << "the torsion of the start or goal exceeds +-" << range_deg << " deg";
  else if (r.execution.hold_ms < 100 || r.execution.hold_ms > 2000)
    why << "the hold after the saccade must be 100 to 2000 ms (got " << r.execution.hold_ms << ")";
  else
    for (int d : r.durations_ms)
      if (d < 10 || d > 1000) {
        why << "candidate durations must be 10 to 1000 ms (got " << d << ")";
        break;
      }
  if (why.tellp() == 0) why << cost_weights_violation(r.weights.applied_to(CostWeights{}));
  return why.str();
}

}  // namespace eyeplant
