// Runs a paradigm with a planner in process, every plan executed on the physics; what an interrupted run
// already wrote into the output directory is read back, not redone. The same directory layout and the
// same analysis serve `eyeplant batch`; the report step (experiments/experiment_report.hpp) renders what it returns.
#pragma once

#include <filesystem>
#include <functional>
#include <vector>

#include "eyeplant/analysis/population.hpp"
#include "eyeplant/experiments/saccade_service.hpp"
#include "eyeplant/io/saccade_table.hpp"
#include "eyeplant/paradigms/paradigms.hpp"

namespace eyeplant {

// Called once per saccade: with its result and who made it, or (a saccade an earlier run did) with none.
using ExperimentProgress =
    std::function<void(std::size_t index, const std::string& name, const Saccade* result, const std::string& source)>;

// Plans and executes the paradigm's saccades through `service` into DIR: saccades.csv and trajectories/ as
// results arrive. Every request is `base` (durations, weights, hold) with the paradigm's start and goal. An
// independent paradigm hands the service every saccade still to do at once; a chained one (continuous) one at a
// time, each starting where the last ended on the physics (or the robot). A plan that fails is recorded with its
// status and left out of the records, which come back in index order, resumed ones (read back from DIR) included.
// A saccade's corrective saccades (Saccade::corrections, a robot's closed loop) are rows after it, indexed past the
// paradigm's goals.
std::vector<SaccadeRecord> run_paradigm(SaccadeService& service, const Paradigm& paradigm,
                                        const std::filesystem::path& dir, const ExperimentProgress& progress = {},
                                        const PlanRequest& base = {});

// The name of a primary saccade's n-th corrective saccade (1, 2, ...) in saccades.csv: "t07-c1".
std::string corrective_name(const std::string& primary, std::size_t n);

// The records of the primary saccades in DIR (saccades.csv and trajectories/), in index order, each with its
// corrective saccades.
std::vector<SaccadeRecord> load_records(const std::filesystem::path& dir);

}  // namespace eyeplant
