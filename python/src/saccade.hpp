// A planned and executed saccade as Python sees it.
#pragma once

#include "convert.hpp"
#include "eyeplant/execution/saccade.hpp"
#include "eyeplant/experiments/experiment_run.hpp"

namespace eyeplant::py {

// The plan's JSON (io/plan_json.hpp: status, duration, metrics, weights, costs, duration sweep) with
// `commands` (N, 6), the commands that drove the run, and `trajectory` (trajectory_to_python) as arrays.
pyb::dict saccade_to_python(const PlanRequest& req, const Saccade& s, const std::string& planner);

// An experiment of `name` into `out` as eyeplant.experiment and remote.Client.batch run it: the plant, the
// weights by name, the goal kind ('3d' or '2d'), and the provenance (version, plant, seed, planner, its weights and
// durations).
ExperimentSetup experiment_setup(const std::string& name, const std::string& out, const std::string& planner,
                                 unsigned seed, const pyb::object& plant, const pyb::handle& weights,
                                 const pyb::handle& beta, const pyb::handle& window, const std::string& goal);
// Writes the result's report into its folder (summary.json, results.mat, figures/) and returns what Python gets: the
// summary, with a paradigm's `planned`.
nlohmann::json reported(const ExperimentSetup& setup, const ExperimentResult& result);

}  // namespace eyeplant::py
