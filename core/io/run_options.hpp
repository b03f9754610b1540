// DIR/run.json of an experiment's folder (core/experiments/experiment_run.hpp): what decides its saccades, which a
// resumed run must share, and the differences between two such records.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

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

// What run_options_json records, typed.
struct RunOptions {
  std::string experiment;
  Provenance provenance;
  std::string goals_hash;  // empty: the run has no goals file
  std::optional<FilterProvenance> filter;
};
// FILE (a folder's run.json) of `options`.
void write_run_options(const std::filesystem::path& file, const RunOptions& options);
// The differences between the options FILE holds and `now` (options_differences), the keys `unknown` (options not
// known yet) left out of both; nothing when FILE is not JSON.
std::optional<std::string> run_options_differences(const std::filesystem::path& file, const RunOptions& now,
                                                   const std::vector<std::string>& unknown);

}  // namespace eyeplant
