// A sweep (`eyeplant sweep SPEC.json`): one experiment run in many cells, each with its own planner options, cost
// weights, plant configuration and seed. The spec names the experiment (or a goals file) and either a grid of
// values (their Cartesian product) or an explicit list of cells, plus what every cell shares:
//   {"experiment": "zero-initial", "planner": "narx", "seeds": [1, 2],
//    "fixed": {"durations": [30, 50, 70]},
//    "grid": {"beta": [0.0068, 0.01], "weights.energy": [0.05, 0], "plant.spindle_radius_m": [0.009, 0.01]}}
// Parameters: planner, seed, durations, hold_ms, beta, window, weights.<term> (the cost table's), plant.<field> (a
// dotted path into the plant configuration, e.g. plant.cable_stiffness_N, plant.head.enabled). A spec is checked
// whole, every cell's plant configuration included, before any work starts.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "eyeplant/planners/planner.hpp"

namespace eyeplant {

struct SweepCell {
  std::string id;          // "007-3fa2c1d9": its index and a hash of its parameters
  nlohmann::json params;   // the swept parameters' values in this cell (the grid's, or the list's)
  std::string experiment;  // or "goals"
  std::string goals_file;  // for "goals"
  std::string planner = default_planner_name();
  unsigned seed = 1;
  PlanRequest base;  // durations, hold and weights of every saccade
  PlantParams plant;
  std::string plant_json;  // what requests send for the plant; empty when the cell leaves the plant at the seeds'
};

struct SweepSpec {
  nlohmann::json source;  // the spec as given (its canonical form decides whether a directory holds this sweep)
  std::vector<std::string> swept;  // the parameters that vary, in the spec's order
  std::vector<SweepCell> cells;
};

// Throws std::invalid_argument with a sentence (which key, which cell) for anything that would fail later.
// `experiments`: the names the spec's "experiment" may give (core/experiments' experiment_names(), passed in since
// the experiments lie above io).
SweepSpec parse_sweep_spec(const nlohmann::json& spec, const std::vector<std::string>& experiments);
// A goals file the spec names is found relative to the spec's folder.
SweepSpec load_sweep_spec(const std::string& path, const std::vector<std::string>& experiments);
// Throws std::invalid_argument "unknown experiment 'NAME' (known: ...)" unless `name` is one of `experiments`.
void check_experiment_name(const std::string& name, const std::vector<std::string>& experiments);

// One cell's settings: `fixed`, then `params` over it (the parameters above, by the same names), on `planner`; its
// plant configuration and weights checked as --config and a request are. Throws std::invalid_argument with a sentence
// (which key, which value) for what it cannot use. `eyeplant fit` makes each evaluation's settings with it.
SweepCell sweep_cell(const std::string& planner, const nlohmann::json& fixed, const nlohmann::json& params);

// Makes DIR the folder of this spec (its spec.json), or throws std::invalid_argument when DIR holds another `what`
// ("sweep", "fit").
void hold_spec_in(const std::filesystem::path& dir, const nlohmann::json& source, const std::string& what);

// The parameter names a spec may use, for its sentences and docs/experiments.md.
std::string sweep_parameter_names();

}  // namespace eyeplant
