// The linear route (000 sections VI-A and VII-A, eq. 23; 003 ch. 5): linearize at the saccade's start,
// discretize at 1 ms, and solve a QP over the commands for each candidate duration. The commands are
// condensed onto the Gaussian basis of the nonlinear planner (000 eqs. 24-26), so each QP has 6 N
// variables (N ~ D / 14 ms) bounded below by zero, solved exactly by the active-set BoxQp.
#pragma once

#include "linearize/linearization.hpp"
#include "planners/planner.hpp"
#include "pretension/equilibrium_map.hpp"

namespace eyeplant {

struct LinearPlannerOptions {
  CostWeights weights = default_weights();
  PretensionOptions pretension;
  // 000 Table II (linear): lambda_A 0.33, lambda_D 1, lambda_E 0.67; lambda_eq, lambda_uacc and beta
  // are this project's (README "Linear planner").
  static CostWeights default_weights();
};

class LinearPlanner final : public Planner {
 public:
  // `map` (optional, not owned) warm-starts the pretension solves.
  explicit LinearPlanner(const PlantModel& model, LinearPlannerOptions options = {}, const EquilibriumMap* map = nullptr);
  std::string name() const override { return "linear"; }
  PlanResult plan(const PlanRequest& request) const override;

 private:
  const PlantModel& model_;
  LinearPlannerOptions options_;
  PretensionSolver pretension_;
  const EquilibriumMap* map_;
};

}  // namespace eyeplant
