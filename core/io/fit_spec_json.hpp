// What `eyeplant fit SPEC.json` fits (docs/fit.md): a table of measured saccades, the columns the fit uses, the
// planner, the free parameters with their bounds and the fixed ones, by the names a sweep's grid uses
// (io/sweep_spec_json.hpp, whose sweep_cell makes each evaluation's settings):
//   {"data": "human_duration.csv", "fit": ["duration_ms"], "planner": "narx",
//    "free": {"beta": [0.002, 0.02], "window": [2, 10]}, "fixed": {"weights.energy": 0.05}}
// The whole spec is checked before any work: names, bounds (each free parameter at both its bounds is a cell the
// plant and planner accept), the data's columns and every row's start and goal against the plant's range.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "eyeplant/analysis/fit_results.hpp"
#include "eyeplant/io/sweep_spec_json.hpp"

namespace eyeplant {

// A fit's spec: what it compares and searches (analysis/fit_results.hpp), the planner and the fixed parameters.
struct FitSpec : FitProblem {
  nlohmann::json source;  // the spec as given (with the data file made absolute)
  std::string planner;
  nlohmann::json fixed = nlohmann::json::object();
};

// Throws std::invalid_argument with a sentence for anything that would fail later.
FitSpec parse_fit_spec(const nlohmann::json& spec, const std::filesystem::path& base_dir = {});
// The data file is found relative to the spec's folder.
FitSpec load_fit_spec(const std::string& path);

// The free parameters' values as a sweep cell's parameters (whole ones as whole numbers).
nlohmann::json fit_parameters(const FitSpec& spec, std::span<const double> values);
// The settings of one evaluation: the fixed parameters, then the free ones at `values`.
SweepCell fit_cell(const FitSpec& spec, std::span<const double> values);
// One request per data row, from its start to start + amplitude along its direction, with the cell's settings.
std::vector<PlanRequest> fit_requests(const FitSpec& spec, const SweepCell& cell);

}  // namespace eyeplant
