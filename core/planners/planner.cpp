#include "planners/planner.hpp"

#include <cmath>
#include <sstream>

#include "planners/duration_search.hpp"

namespace eyeplant {

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::Ok: return "ok";
    case PlanStatus::InvalidRequest: return "invalid_request";
    case PlanStatus::Unreachable: return "unreachable";
    case PlanStatus::SolverFailed: return "solver_failed";
  }
  return "unknown";
}

std::vector<int> default_durations_ms() {
  std::vector<int> d;
  for (int t = 30; t <= 210; t += 20) d.push_back(t);
  return d;
}

std::string validate_request(const PlantModel& model, const PlanRequest& r) {
  const double range = model.params().ranges.goal_range;
  std::ostringstream why;
  if (!r.start.allFinite()) why << "the start orientation is not finite";
  else if (!r.goal.allFinite()) why << "the goal orientation is not finite";
  else if (std::abs(r.goal.y()) > range || std::abs(r.goal.z()) > range)
    why << "the goal [" << r.goal.x() << ", " << r.goal.y() << ", " << r.goal.z() << "] lies outside the goal range of +-"
        << range << " rad/2 (ranges.goal_range_half_rad)";
  else if (2.0 * std::atan(r.start.norm()) * kDegPerRad > model.params().ranges.runaway_angle_deg)
    why << "the start [" << r.start.x() << ", " << r.start.y() << ", " << r.start.z() << "] lies beyond ranges.runaway_angle_deg = "
        << model.params().ranges.runaway_angle_deg << " deg";
  else if (std::abs(r.goal.x()) > range || std::abs(r.start.x()) > range)
    why << "the torsion of the start or goal exceeds +-" << range << " rad/2";
  else if (r.hold_ms < 100 || r.hold_ms > 2000) why << "the hold after the saccade must be 100 to 2000 ms (got " << r.hold_ms << ")";
  else
    for (int d : r.durations_ms)
      if (d < 10 || d > 1000) {
        why << "candidate durations must be 10 to 1000 ms (got " << d << ")";
        break;
      }
  if (r.weights) {
    const CostWeights& w = *r.weights;
    for (double v : {w.duration, w.accuracy, w.energy, w.equilibrium, w.last_input, w.beta, w.accuracy_scale})
      if (!std::isfinite(v) || v < 0.0) {
        why << "cost weights and beta must be finite and non-negative";
        break;
      }
    if (w.window < 1 || w.window > 100) why << "the accuracy window W must be 1 to 100 samples";
  }
  return why.str();
}

}  // namespace eyeplant
