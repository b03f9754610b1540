// Stimulation experiments on the physics (001 Fig. 15; 002 Figs. S8-S10). Choices the seeds leave open,
// fixed here: the eye starts at rest at the pretension of each position (where a zero-torsion saccade ends),
// the pulse adds A exp(-(t - t0)^2 / (2 sigma^2)) to one motor with A = 8 rad and sigma = 21 ms / 2.355
// (21 ms full width at half maximum), t0 = 50 ms, over 400 ms; the torsion change Delta r_x = integral of
// dr_x/dt is taken from the pulse's onset (t0 - 3 sigma) to the end of the horizontal movement it elicits
// (the first sample after the peak horizontal speed where that speed falls below 10 % of its peak).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "eyeplant/analysis/experiment_results.hpp"
#include "eyeplant/pretension/pretension.hpp"
#include "eyeplant/sim/simulation.hpp"

namespace eyeplant {

struct StimulationOptions {
  double amplitude_rad = 8.0;  // elicits about 10 deg (LR) and 16 deg (MR) of horizontal movement from straight ahead
  double fwhm_ms = 21.0;
  double t0_ms = 50.0;
  int run_ms = 400;
};

// A physics run of commands from rest at `start`, one per sample: in this process (simulate) or on a server (a step
// session). Every stimulation experiment runs through one.
using PhysicsRun = std::function<Trajectory(const Vec3& start, const std::vector<Vec6>& u)>;
// simulate() on the solver's plant, in this process.
PhysicsRun local_physics(const PlantModel& model);

// Each writes the runs' samples into DIR (stimulation.csv, half_angle.csv) and returns what it found; the report step
// (experiments/experiment_report.hpp) draws its figures.

// LR and MR stimulation from 13 elevations (-30:5:30 deg, straight ahead horizontally): Delta r_x against
// the initial r_y for each muscle (001: 0.16 r_y for LR, -0.23 r_y for MR, r^2 > 0.995).
StimulationLrMrResult stimulation_lr_mr(const PretensionSolver& pretension, const PhysicsRun& run,
                                        const std::filesystem::path& dir, const StimulationOptions& o = {});
// SO stimulation from 10 horizontal positions (-22.5:5:22.5 deg azimuth): Delta r_x against r_z
// (002 Fig. S8: -0.04 + 0.15 r_z, r^2 = 0.992).
StimulationSoResult stimulation_so(const PretensionSolver& pretension, const PhysicsRun& run,
                                   const std::filesystem::path& dir, const StimulationOptions& o = {});
// Half-angle rule (002 Figs. S9-S10): LR and MR pulses from 13 elevations; the peak torsional angular
// velocity of the elicited horizontal movement against the initial r_y.
HalfAngleResult half_angle(const PretensionSolver& pretension, const PhysicsRun& run, const std::filesystem::path& dir,
                           const StimulationOptions& o = {});

// The fits of one of the three results above beside the seeds' (the rows of compare_with_seeds, without a source).
std::vector<SeedComparison> compare_stimulation_with_seeds(const StimulationLrMrResult& result);
std::vector<SeedComparison> compare_stimulation_with_seeds(const StimulationSoResult& result);
std::vector<SeedComparison> compare_stimulation_with_seeds(const HalfAngleResult& result);

}  // namespace eyeplant
