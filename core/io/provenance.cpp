#include "eyeplant/io/provenance.hpp"

#include "eyeplant/io/plan_json.hpp"
#include "eyeplant/plant/plant_config.hpp"

namespace eyeplant {

nlohmann::json provenance_json(const Provenance& p) {
  nlohmann::json j = {{"version", p.version},
                      {"isa", p.isa},
                      {"plant_hash", plant_hash(p.plant)},
                      {"plant", plant_params_to_json(p.plant)}};
  if (p.seed) j["seed"] = *p.seed;
  if (p.plan) {
    j["hold_ms"] = p.plan->hold_ms;
    if (!p.plan->planner.empty()) j["planner"] = p.plan->planner;
    j["goal"] = kGoalKindNames[static_cast<std::size_t>(p.plan->goal)];
    j["durations_ms"] = p.plan->durations_ms;
    if (p.plan->weights) j["weights"] = weights_to_json(*p.plan->weights);
    if (!p.plan->duration_search.empty()) j["duration_search"] = p.plan->duration_search;
  }
  if (!p.surrogate_hash.empty()) j["surrogate_hash"] = p.surrogate_hash;
  if (!p.from.empty()) j["from"] = p.from;
  if (p.servers) j["servers"] = *p.servers;
  if (!p.robot.empty()) j["robot"] = p.robot;
  if (!p.sweep_cell.empty()) j["sweep_cell"] = p.sweep_cell;
  if (!p.sweep_params.empty()) j["sweep_params"] = nlohmann::json::parse(p.sweep_params);
  if (!p.claimed_by.empty()) j["claimed_by"] = p.claimed_by;
  if (p.velocity_filter)
    j["velocity_filter"] = {{"kind", "savitzky-golay"},
                            {"window_samples", p.velocity_filter->window_samples},
                            {"order", p.velocity_filter->order}};
  return j;
}

}  // namespace eyeplant
