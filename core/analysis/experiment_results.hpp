// What the experiments other than the paradigms find, as they return it (core/experiments: stimulation, preferred
// torsion, motor noise): the report step draws its figures from these (core/report/experiment_figures) and io writes
// them as summary.json (core/io/experiment_json). They live here, below io and report, so that both can read them.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "eyeplant/analysis/main_sequence.hpp"
#include "eyeplant/analysis/population.hpp"
#include "eyeplant/analysis/regression.hpp"
#include "eyeplant/plant/plant_params.hpp"

namespace eyeplant {

// Named figures of a run, as a sweep tabulates them (one column each).
using Headlines = std::vector<std::pair<std::string, double>>;

// LR and MR pulses from 13 elevations (001 Fig. 15): Delta r_x against the initial r_y for each muscle.
struct StimulationLrMrResult {
  struct Muscle {
    LineFit delta_rx_vs_ry;
    std::vector<double> start_ry, delta_rx;
    double horizontal_movement_deg_at_primary = 0.0;
  };
  Muscle lr, mr;
};

// SO pulses from 10 horizontal positions (002 Fig. S8): Delta r_x against r_z.
struct StimulationSoResult {
  LineFit delta_rx_vs_rz;
  std::vector<double> start_rz, delta_rx;
};

// The half-angle rule (002 Figs. S9-S10): the peak torsional velocity of the elicited movement and w_x / w_z there,
// against the initial r_y, for each muscle.
struct HalfAngleResult {
  struct Muscle {
    LineFit peak_wx_vs_ry, axis_tilt_vs_ry;
    std::vector<double> start_ry, peak_wx, axis_tilt;
  };
  Muscle lr, mr;
};

// The torsion of least pretension effort at each gaze of a grid, and the planes through those orientations.
struct PreferredTorsionResult {
  struct Gaze {
    double azimuth_deg = 0.0, elevation_deg = 0.0, r_y = 0.0, r_z = 0.0;
    double preferred_r_x = 0.0, effort_at_preferred = 0.0, effort_at_zero_torsion = 0.0;
    double line_of_sight_torsion_deg = 0.0;  // the turn about the fixed line of sight cheapest to hold
  };
  std::vector<Gaze> grid;
  // plane: r_x searched at fixed (r_y, r_z); line_of_sight_plane: the torsion about a fixed line of sight
  ListingFit plane, line_of_sight_plane;
};

// A plan's run on the noise-free physics: its measures and its speed around the movement.
struct SpeedProfile {
  std::string name;
  bool horizontal = false;
  int goal_amplitude_deg = 0;
  bool ok = false;
  std::string message;  // why the run stopped, when not ok
  double amplitude_deg = 0.0, duration_ms = 0.0, time_to_peak_ms = 0.0, time_to_peak_share = 0.0,
         peak_velocity_deg_s = 0.0;
  std::vector<std::pair<int, double>> speed;  // ms from onset, |w| in deg/s
};

// `runs` noisy executions of one plan: the end point's spread against the planner's prediction.
struct MonteCarloSpread {
  std::size_t runs = 0;
  double end_sd_deg = 0.0, predicted_end_sd_deg = 0.0, final_error_mean_deg = 0.0, duration_sd_ms = 0.0,
         peak_velocity_sd_deg_s = 0.0, duration_mean_ms = 0.0, peak_velocity_mean_deg_s = 0.0;
};

// What motor noise does to saccades (docs/motor-noise.md).
struct MotorNoiseResult {
  struct Saccade {
    std::string name;
    int planned_duration_ms = 0;
    SpeedProfile aware, unaware;
    std::optional<MonteCarloSpread> monte_carlo;  // none without noise
  };
  std::optional<MotorNoiseParams> noise;  // none: the plant has none
  int executions = 0;
  std::vector<Saccade> saccades;
  MainSequenceFit aware_main_sequence, unaware_main_sequence;
  std::vector<std::pair<double, double>> sensitivity_by_lag;  // lag (ms), deg per rad of command
  std::string sensitivity_of;                                 // the saccade whose sensitivity it is
};

// One experiment's own result: a paradigm's analysis, or another experiment's.
using ExperimentData = std::variant<SaccadeAnalysis, StimulationLrMrResult, StimulationSoResult, HalfAngleResult,
                                    PreferredTorsionResult, MotorNoiseResult>;

// What an experiment finds, as summary.json states it (io/experiment_json); core/experiments' ExperimentResult adds
// what made the run.
struct ExperimentFindings {
  std::string experiment;                  // its name, or "goals" (a goals file)
  ExperimentData data;                     // a paradigm's SaccadeAnalysis of `records`, or the experiment's own result
  std::vector<SeedComparison> comparison;  // beside the seeds
  Headlines headlines;                     // what a sweep tabulates, when the experiment names its own (motor-noise)
  std::size_t planned = 0;                 // a paradigm's saccades, those whose plan failed included
  std::vector<SaccadeRecord> records;      // a paradigm's, as analysed (a measured run's filtered)
};

}  // namespace eyeplant
