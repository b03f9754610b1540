// Runs a paradigm with a planner in process, every plan executed on the physics; what an interrupted run
// already wrote into the output directory is read back, not redone. The same directory layout and the
// same analysis serve `eyeplant batch`.
#pragma once

#include <filesystem>
#include <functional>
#include <vector>

#include "analysis/population.hpp"
#include "io/saccade_table.hpp"
#include "paradigms/paradigms.hpp"

namespace eyeplant {

using ExperimentProgress = std::function<void(std::size_t index, const std::string& name, const Saccade* result)>;

// A plan that fails is recorded in saccades.csv with its status and left out of the returned records. Every
// request is `base` (durations, weights, hold) with the paradigm's start and goal.
std::vector<SaccadeRecord> run_paradigm(const Planner& planner, const PlantModel& model, const Paradigm& paradigm,
                                        const std::filesystem::path& dir, const ExperimentProgress& progress = {},
                                        const PlanRequest& base = {});

// The same with any way of planning and executing a saccade (e.g. through a server, or on a robot): `run` returns
// the plan joined with the run to analyse; `source` names it in saccades.csv.
using SaccadeRunner = std::function<Saccade(const PlanRequest&)>;
std::vector<SaccadeRecord> run_paradigm(const SaccadeRunner& run, const std::string& source, const Paradigm& paradigm,
                                        const std::filesystem::path& dir, const ExperimentProgress& progress = {},
                                        const PlanRequest& base = {});

// The records of the saccades in DIR (saccades.csv and trajectories/), in index order.
std::vector<SaccadeRecord> load_records(const std::filesystem::path& dir);

// DIR/summary.json (every figure, and each beside the seeds'), DIR/results.mat (the same for MATLAB, with the
// per-saccade measures), DIR/figures/*.png (gnuplot); returns the summary.
nlohmann::json write_results(const std::filesystem::path& dir, const std::vector<SaccadeRecord>& records, const std::string& paradigm);

}  // namespace eyeplant
