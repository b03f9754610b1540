// One named experiment, whoever does its work: the paradigms of 001 through a SaccadeService, the stimulation
// experiments through a PhysicsRun, the plant's preferred torsion in this process. `eyeplant experiment`,
// `eyeplant batch` and every cell of `eyeplant sweep` run it, so that they write the same files and the same analysis.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "eyeplant/analysis/velocity_filter.hpp"
#include "eyeplant/experiments/experiment.hpp"
#include "eyeplant/experiments/experiment_report.hpp"
#include "eyeplant/experiments/stimulation.hpp"

namespace eyeplant {

// Every experiment's name: the paradigms (paradigm_names()), then stimulation-lr-mr, stimulation-so, half-angle,
// preferred-torsion, motor-noise.
const std::vector<std::string>& experiment_names();
bool is_paradigm(const std::string& name);
// Whether the experiment plans saccades (a paradigm, goals or motor-noise): run_experiment needs a SaccadeService.
bool plans_saccades(const std::string& name);
// Throws std::invalid_argument listing every experiment for an unknown name.
void check_experiment_name(const std::string& name);

// A goals file (columns goal_az_deg, goal_el_deg; one saccade per row from primary position) as a paradigm
// named "goals". Throws std::invalid_argument with a sentence (which row) for a file it cannot be.
Paradigm goals_paradigm(const std::string& path);

struct ExperimentSetup {
  std::string name;  // an experiment, or "goals" for goals_file's
  std::string goals_file;
  unsigned seed = 1;  // of a paradigm's goals
  std::filesystem::path out;
  PlanRequest base;       // durations, weights and hold of every saccade
  PlantParams plant;      // the pretension of the static experiments (stimulation holds, preferred torsion), the
                          // motor noise of motor-noise (the plant its saccades are planned on)
  Provenance provenance;  // what made the run
  // Measured runs (a robot's): the analyses and figures see the samples through this filter (the trajectory files
  // keep what was measured); physics runs leave it off.
  VelocityFilter measured_filter;
  // A folder that holds saccades of a run with other options is refused (one table would mix two runs); with restart
  // its results are removed first and the run starts over.
  bool restart = false;
};

// How many saccades the run plans (a paradigm's or a goals file's goals); 0 for the experiments whose count is not
// one table's (motor-noise) or that plan none.
std::size_t saccades_planned(const ExperimentSetup& setup);

// Makes setup.out this run's: writes DIR/run.json (what decides its saccades, the part of the provenance a resumed
// run must share: io/run_options.hpp) for a new folder, removes the results first with restart, and
// throws std::invalid_argument naming the differences (or the missing record of an older folder) when it holds
// saccades of a run with other options. Returns how many saccades an earlier run already did there.
std::size_t own_run_directory(const ExperimentSetup& setup);
// The same refusal, without writing anything, before what is slow to make (a surrogate, servers): `unknown` names
// the options not known yet (surrogate_hash), left out of the comparison. Nothing to check with restart.
void check_run_directory(const ExperimentSetup& setup, const std::vector<std::string>& unknown = {});

// Runs the experiment and returns its result, with the comparison beside the seeds: into setup.out go only what the
// run keeps as it goes (a paradigm's saccades.csv, trajectories/ and run.json; another experiment's CSV of its runs);
// write_experiment_report renders the rest. `saccades` may be null for the experiments that plan nothing.
ExperimentResult run_experiment(const ExperimentSetup& setup, SaccadeService* saccades, const PhysicsRun& physics,
                                const ExperimentProgress& progress = {});

}  // namespace eyeplant
