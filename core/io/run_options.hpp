// DIR/run.json of an experiment's folder (core/experiments/experiment_run.hpp): what decides its saccades, which a
// resumed run must share, and the differences between two such records.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "eyeplant/execution/provenance.hpp"

namespace eyeplant {

// The experiment, its goals file's hash (when it has one), the measured filter (when on) and of the provenance the
// planner, plant hash, surrogate hash, seed, goal kind, hold, durations and their search, weights and robot: not the
// version, instruction set, servers or sweep claim, which may differ between the processes that do one run's saccades.
nlohmann::json run_options_json(const std::string& experiment, const Provenance& provenance,
                                const std::string& goals_hash, const std::optional<FilterProvenance>& filter);
// The differences between the options a folder was made with and `now`, as "planner narx (now linear)", joined by
// "; " (an object's keys as "weights.energy"); empty when there are none.
std::string options_differences(const nlohmann::json& held, const nlohmann::json& now);

}  // namespace eyeplant
