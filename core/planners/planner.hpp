// The narrow interface every saccade planner implements (one folder per planner), and what a plan returns.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "planners/costs.hpp"
#include "planners/execution.hpp"

namespace eyeplant {

struct PlanRequest {
  Vec3 start = Vec3::Zero();  // r_on: the saccade starts at rest here (half-radians)
  Vec3 goal = Vec3::Zero();   // r_G: absolute goal orientation (zero torsion for a 2D goal)
  std::vector<int> durations_ms;  // candidate durations D; empty: the planner's default sweep
  std::optional<CostWeights> weights;  // empty: the planner's defaults
  int hold_ms = 150;  // fixation after D in the executed commands (at least 100 ms)
};

enum class PlanStatus { Ok, InvalidRequest, Unreachable, SolverFailed };
const char* to_string(PlanStatus s);

// J(D) of one candidate duration, as the planner's own model predicts it.
struct DurationCost {
  int duration_ms = 0;
  Costs costs;
};

struct PlanResult {
  PlanStatus status = PlanStatus::Ok;
  std::string message;
  int duration_ms = 0;          // the chosen D
  Costs costs;                  // at the chosen D
  std::vector<DurationCost> sweep;
  std::vector<Vec6> commands;   // one row per ms from onset through the hold: what the physics was driven with
  Vec6 rest_start = Vec6::Zero(), rest_goal = Vec6::Zero();  // pretension at r_on and at r_G
  Execution execution;          // the physics run of `commands` and its metrics
  double prediction_error_deg = 0.0;  // the planner's model against the physics at D + W
  double plan_time_ms = 0.0;    // the planner's own time (pretension, model, optimization; not the execution)
  bool ok() const { return status == PlanStatus::Ok; }
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  // Deterministic for the same request; safe to call from several threads at once.
  virtual PlanResult plan(const PlanRequest& request) const = 0;
};

// Checks a request against the plant's ranges; an empty string when it is acceptable.
std::string validate_request(const PlantModel& model, const PlanRequest& request);

}  // namespace eyeplant
