// A provenance (execution/provenance.hpp) as JSON: beside an output (NAME.provenance.json), in summary.json and in
// fit.json.
#pragma once

#include <nlohmann/json.hpp>

#include "eyeplant/execution/provenance.hpp"

namespace eyeplant {

// {version, isa, plant_hash, plant, seed, hold_ms, planner, surrogate_hash, goal, durations_ms, weights,
// duration_search, and who ran it: from, servers, robot, sweep_cell, sweep_params, claimed_by, velocity_filter},
// each when stated.
nlohmann::json provenance_json(const Provenance& p);

}  // namespace eyeplant
