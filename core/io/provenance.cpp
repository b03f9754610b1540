#include "eyeplant/io/provenance.hpp"

#include "eyeplant/common/version.hpp"
#include "eyeplant/io/plan_json.hpp"
#include "eyeplant/planners/duration_search.hpp"
#include "eyeplant/plant/plant_config.hpp"

namespace eyeplant {

nlohmann::json provenance(const PlantParams& plant, std::optional<unsigned> seed) {
  nlohmann::json j = {
      {"version", kVersion}, {"isa", kIsa}, {"plant_hash", plant_hash(plant)}, {"plant", plant_params_to_json(plant)}};
  if (seed) j["seed"] = *seed;
  return j;
}

nlohmann::json provenance(const PlantParams& plant, const std::string& planner, const std::string& surrogate_hash,
                          unsigned seed, const PlanRequest& base) {
  nlohmann::json j = provenance(plant, seed);
  j["hold_ms"] = base.execution.hold_ms;
  if (!planner.empty()) j["planner"] = planner;
  if (!surrogate_hash.empty()) j["surrogate_hash"] = surrogate_hash;
  j["goal"] = kGoalKindNames[static_cast<std::size_t>(base.goal_kind)];
  // the durations named, or the range the planner's own search (sweep or bracket, then refined) covers
  j["durations_ms"] = candidate_durations_ms(base.durations_ms);
  if (const std::optional<PlannerKind> k = planner_kind(planner)) {
    j["weights"] =
        weights_to_json(base.weights.applied_to(default_weights(*k, plant.motor_noise.on(), base.goal_kind)));
    const DurationStrategy own = planner_traits(*k).duration_strategy;
    j["duration_search"] = base.durations_ms.empty() ? kDurationStrategyNames[static_cast<std::size_t>(own)] : "named";
  }
  return j;
}

}  // namespace eyeplant
