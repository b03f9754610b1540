// The linear route (000 sections VI-A and VII-A, eq. 23; 003 ch. 5): linearize at the saccade's start,
// discretize at 1 ms, and solve a QP over the commands for each candidate duration. The commands are
// condensed onto the Gaussian basis of the nonlinear planner (000 eqs. 24-26), so each QP has 6 N
// variables (N ~ D / 14 ms) bounded below by zero, solved exactly by the active-set BoxQp. Its default
// weights are the cost table's "linear" column.
#pragma once

#include "eyeplant/linearize/linearization.hpp"
#include "eyeplant/planners/planner.hpp"
#include "eyeplant/pretension/equilibrium_map.hpp"

namespace eyeplant {

struct LinearPlannerOptions {
  PretensionOptions pretension;
};

class LinearPlanner final : public Planner {
 public:
  // `map` (optional, not owned) warm-starts the pretension solves.
  explicit LinearPlanner(const PlantModel& model, LinearPlannerOptions options = {},
                         const EquilibriumMap* map = nullptr);
  PlannerKind kind() const override { return PlannerKind::Linear; }
  Plan plan_at(const PlanRequest& request) const override;
  const PretensionSolver& pretension() const override { return pretension_; }
  const EquilibriumMap* equilibrium_map() const override { return map_; }

 private:
  const PlantModel& model_;
  LinearPlannerOptions options_;
  PretensionSolver pretension_;
  const EquilibriumMap* map_;
};

}  // namespace eyeplant
