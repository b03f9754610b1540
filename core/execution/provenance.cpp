#include "eyeplant/execution/provenance.hpp"

#include "eyeplant/common/version.hpp"
#include "eyeplant/planners/duration_search.hpp"

namespace eyeplant {

Provenance provenance(const PlantParams& plant, std::optional<unsigned> seed) {
  Provenance p;
  p.version = kVersion;
  p.isa = kIsa;
  p.plant = plant;
  p.seed = seed;
  return p;
}

Provenance provenance(const PlantParams& plant, const std::string& planner, const std::string& surrogate_hash,
                      unsigned seed, const PlanRequest& base) {
  Provenance p = provenance(plant, seed);
  p.surrogate_hash = surrogate_hash;
  PlanProvenance& plan = p.plan.emplace();
  plan.hold_ms = base.execution.hold_ms;
  plan.planner = planner;
  plan.goal = base.goal_kind;
  plan.durations_ms = candidate_durations_ms(base.durations_ms);
  if (const std::optional<PlannerKind> k = planner_kind(planner)) {
    plan.weights = base.weights.applied_to(default_weights(*k, plant.motor_noise.on(), base.goal_kind));
    const DurationStrategy own = planner_traits(*k).duration_strategy;
    plan.duration_search =
        base.durations_ms.empty() ? std::string(kDurationStrategyNames[static_cast<std::size_t>(own)]) : "named";
  }
  return p;
}

}  // namespace eyeplant
