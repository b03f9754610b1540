// Planning on the physics itself (019): the shooting planner (planners/shooting/) of the nonlinear route over the
// plant's own RK4 at 1 ms with its discrete adjoint (physics_dynamics.hpp) instead of the surrogate. No surrogate to
// train, no prediction error, and any plant the configuration allows (wrapping, pulleys, the head). Its default
// weights are the cost table's "physics" column (narx's: the same state units).
#pragma once

#include "eyeplant/planners/physics/physics_dynamics.hpp"
#include "eyeplant/planners/shooting/shooting_planner.hpp"

namespace eyeplant {

class PhysicsPlanner final : public ShootingPlanner {
 public:
  explicit PhysicsPlanner(const PlantModel& model, ShootingOptions options = {}, const EquilibriumMap* map = nullptr)
      : ShootingPlanner(PlannerKind::Physics, model, std::make_unique<PhysicsDynamics>(model), options, map) {}
};

}  // namespace eyeplant
