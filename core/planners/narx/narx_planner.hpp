// The nonlinear route on the NARX surrogate (000 sections VI-B and VII-B, Alg. 1-2; 002 eqs. S6-S10): the shooting
// planner (planners/shooting/) over the surrogate's rollout with BPTT (narx_dynamics.hpp). Its default weights are
// the cost table's "narx" column.
#pragma once

#include "eyeplant/planners/narx/narx_dynamics.hpp"
#include "eyeplant/planners/shooting/shooting_planner.hpp"

namespace eyeplant {

class NarxPlanner final : public ShootingPlanner {
 public:
  // The surrogate must belong to this plant (its plant hash): std::invalid_argument otherwise.
  NarxPlanner(const PlantModel& model, const NarxModel& surrogate, ShootingOptions options = {},
              const EquilibriumMap* map = nullptr)
      : ShootingPlanner(PlannerKind::Narx, model, std::make_unique<NarxDynamics>(model, surrogate), options, map) {}
};

}  // namespace eyeplant
