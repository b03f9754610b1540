// The narrow interface every saccade planner implements (one folder per planner), what it is asked and what a
// plan is. A plan is not its execution: execution/saccade.hpp runs a plan on the physics (a robot runs it on
// itself) and joins the two.
#pragma once

#include <string>
#include <vector>

#include "eyeplant/planners/cost_table.hpp"
#include "eyeplant/plant/plant_model.hpp"

namespace eyeplant {

// How a plan is executed, apart from the problem it solves (as acados keeps its solver and execution options apart
// from the optimal control problem): the fixation its commands end with and the motor noise's draw.
struct ExecutionOptions {
  int hold_ms = 150;             // fixation after D in the executed commands (100 to 2000 ms)
  std::uint64_t noise_seed = 1;  // the motor noise's draw when the plant has motor noise (sim/motor_noise.hpp)
};

struct PlanRequest {
  Vec3 start = Vec3::Zero();  // r_on: the saccade starts at rest here (half-radians)
  Vec3 goal =
      Vec3::Zero();  // r_G: absolute goal orientation; for a 2D goal its line of sight (the torsion is then searched)
  GoalKind goal_kind = GoalKind::Orientation;
  std::vector<int> durations_ms;  // candidate durations D; empty: the planner's default sweep
  CostOverrides weights;          // what the request changes of the planner's default weights
  ExecutionOptions execution;     // how the plan's commands are played on the physics
  bool feedback_gains = false;    // also the LQR gains along the planned run (linearize/tracking_lqr.hpp)
};

enum class PlanStatus { Ok, InvalidRequest, Unreachable, SolverFailed, OutOfRange };
const char* to_string(PlanStatus s);

// J(D) of one candidate duration, as the planner's own model predicts it.
struct DurationCost {
  int duration_ms = 0;
  Costs costs;
};

// A 2D goal's trial of one end torsion: the total cost of the plan that ends there.
struct TorsionCost {
  double torsion_deg = 0.0;  // about the goal's line of sight, from the request's goal
  double total = 0.0;        // infinite when no plan ends there
};

struct Plan {
  PlanStatus status = PlanStatus::Ok;
  std::string message;
  int duration_ms = 0;  // the chosen D
  CostWeights weights;  // the weights it was planned with (the planner's defaults and the request's changes)
  Costs costs;          // at the chosen D
  std::vector<DurationCost> sweep;
  std::vector<Vec6> commands;                                // one row per ms from onset through the hold
  Vec6 rest_start = Vec6::Zero(), rest_goal = Vec6::Zero();  // pretension at r_on and at r_G
  Vec3 goal = Vec3::Zero();  // the end orientation planned: the request's goal, or a 2D goal's at the torsion chosen
  std::vector<TorsionCost> torsion_sweep;  // a 2D goal's torsions tried (empty for a 3D goal)
  Vec3 predicted_end = Vec3::Zero();       // the planner's model's orientation at sample predicted_at (D + W)
  std::size_t predicted_at = 0;
  double plan_time_ms = 0.0;  // the planner's own time (pretension, model, optimization)
  // The nonlinear planners' basis weights at the chosen D (kCables x basis_size(D), channel-major; empty for linear),
  // and whether the plan started from a warm start (planners/shooting/warm_start.hpp) rather than its cold path.
  Eigen::VectorXd basis_weights;
  bool warm_started = false;
  bool ok() const { return status == PlanStatus::Ok; }
};

class PretensionSolver;
class EquilibriumMap;

class Planner {
 public:
  virtual ~Planner() = default;
  virtual PlannerKind kind() const = 0;
  std::string name() const { return std::string(planner_name(kind())); }
  // Deterministic for the same request; safe to call from several threads at once. A 2D goal searches the end
  // torsion over plans that end at fixed torsions (planners/goal_torsion.hpp).
  Plan plan(const PlanRequest& request) const;
  // The pretension the planner holds the ends with (000 eq. 28), and its warm start (may be null).
  virtual const PretensionSolver& pretension() const = 0;
  virtual const EquilibriumMap* equilibrium_map() const = 0;
  // The plan that ends at request.goal as given, its torsion included (for a 2D goal the accuracy still measures
  // the line of sight alone).
  virtual Plan plan_at(const PlanRequest& request) const = 0;
};

// Checks a request against the plant's ranges and the cost table; an empty string when it is acceptable.
std::string validate_request(const PlantModel& model, const PlanRequest& request);

}  // namespace eyeplant
