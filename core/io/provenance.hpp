// Who made an output and from what, as written beside it (NAME.provenance.json) and into summary.json: the one
// builder the command line, the experiments, batch, sweep, fit and Python share.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "eyeplant/planners/planner.hpp"
#include "eyeplant/plant/plant_params.hpp"

namespace eyeplant {

// The program's version and instruction set, the plant (its hash and whole configuration) and the seed (none: not
// stated, as for a run that draws nothing).
nlohmann::json provenance(const PlantParams& plant, std::optional<unsigned> seed = std::nullopt);
// With a plan's request and planner: the hold, the goal's kind, the durations searched and how (the planner's own
// search, or named), the planner's effective weights, and the planner and its surrogate's hash when named.
nlohmann::json provenance(const PlantParams& plant, const std::string& planner, const std::string& surrogate_hash,
                          unsigned seed, const PlanRequest& base);

}  // namespace eyeplant
