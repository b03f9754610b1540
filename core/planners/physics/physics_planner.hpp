// Planning on the physics itself (016's sibling 019): the Gaussian basis, the cost table and the outer duration loop of
// the nonlinear route, with the rollout on the plant (RK4 at 1 ms, as `simulate` runs it) instead of the surrogate
// and the gradient by the discrete adjoint of that scheme (physics_objective.hpp). No surrogate to train, no
// prediction error, and any plant the configuration allows (wrapping, pulleys, the head). Its default weights are
// the cost table's "physics" column (narx's: the same state units).
#pragma once

#include "common/spare_threads.hpp"
#include "planners/planner.hpp"
#include "pretension/equilibrium_map.hpp"

namespace eyeplant {

struct PhysicsPlannerOptions {
  int max_evaluations = 15;  // objective evaluations per duration, from the linear route's optimum (as narx)
  double ftol_rel = 1e-6;
  // Cores the plan may borrow to solve the duration the search will probably ask for next (none: one core).
  SpareThreads* spare_threads = nullptr;
  PretensionOptions pretension;
};

class PhysicsPlanner final : public Planner {
 public:
  explicit PhysicsPlanner(const PlantModel& model, PhysicsPlannerOptions options = {}, const EquilibriumMap* map = nullptr);
  std::string name() const override { return "physics"; }
  PlannerKind kind() const override { return PlannerKind::Physics; }
  Plan plan_at(const PlanRequest& request) const override;
  const PretensionSolver& pretension() const override { return pretension_; }
  const EquilibriumMap* equilibrium_map() const override { return map_; }

 private:
  const PlantModel& model_;
  PhysicsPlannerOptions options_;
  PretensionSolver pretension_;
  const EquilibriumMap* map_;
};

}  // namespace eyeplant
