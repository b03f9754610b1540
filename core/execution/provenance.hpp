// Who made an output and from what, as a typed value: the one builder the command line, the experiments, batch,
// sweep, fit and Python share. io/provenance writes it beside an output (NAME.provenance.json) and into summary.json
// and fit.json.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "eyeplant/planners/planner.hpp"
#include "eyeplant/plant/plant_params.hpp"

namespace eyeplant {

// What a plan's request and planner decide.
struct PlanProvenance {
  int hold_ms = 0;
  std::string planner;  // empty: none named (a run that plans nothing)
  GoalKind goal = GoalKind::Orientation;
  std::vector<int> durations_ms;       // the durations named, or the range the planner's own search covers
  std::optional<CostWeights> weights;  // the planner's effective weights, when it is named
  std::string duration_search;         // the planner's own (sweep or bracket) or "named"; empty with no planner
};

// A Savitzky-Golay filter a measured run's analysis saw its samples through (analysis/velocity_filter.hpp).
struct FilterProvenance {
  int window_samples = 0, order = 0;
};

struct Provenance {
  std::string version, isa;  // the program's
  PlantParams plant;         // written with its hash
  std::optional<unsigned> seed;
  std::optional<PlanProvenance> plan;
  std::string surrogate_hash;  // the planner's surrogate, when known
  // who ran it, where the command says
  std::string from;  // "python"
  std::optional<std::vector<std::string>> servers;
  std::string robot;
  std::string sweep_cell, claimed_by;
  std::string sweep_params;  // the cell's parameters as the sweep's spec gives them (its JSON)
  std::optional<FilterProvenance> velocity_filter;
};

// The program's version and instruction set, the plant and the seed (none: not stated, as for a run that draws
// nothing).
Provenance provenance(const PlantParams& plant, std::optional<unsigned> seed = std::nullopt);
// With a plan's request and planner: the hold, the goal's kind, the durations searched and how (the planner's own
// search, or named), the planner's effective weights, and the planner and its surrogate's hash when named.
Provenance provenance(const PlantParams& plant, const std::string& planner, const std::string& surrogate_hash,
                      unsigned seed, const PlanRequest& base);

}  // namespace eyeplant
