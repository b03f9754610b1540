// What motor noise does to saccades (issue 15; 001 section 4, 000 section VIII): horizontal (rightward) and
// vertical (upward) saccades of 5-30 deg from primary position, each planned twice through the service, knowing
// the plant's motor noise (the expected-accuracy term, the default with noise) and not knowing it (the mean's
// accuracy only), and measured on the noise-free physics (the planned profile: time to peak, its share of the
// duration, the main sequence), and on `executions` noisy runs of the noise-aware plan (a Monte Carlo: the end
// point's spread against the planner's prediction, the mean error, the spread of durations and peak velocities).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "eyeplant/analysis/experiment_results.hpp"
#include "eyeplant/experiments/experiment.hpp"

namespace eyeplant {

struct MotorNoiseOptions {
  int executions = 200;
  std::vector<int> amplitudes_deg = {5, 10, 15, 20, 25, 30};
};

// `plant`: the plant the service plans on (its motor noise is the one measured); `seed` draws the noise; `progress`
// hears of every plan. Writes DIR/motor_noise.csv (a row per saccade); the report step draws its figure.
MotorNoiseResult motor_noise_experiment(SaccadeService& saccades, const PlantParams& plant,
                                        const std::filesystem::path& dir, const PlanRequest& base, std::uint64_t seed,
                                        const MotorNoiseOptions& o = {}, const ExperimentProgress& progress = {});
// Its figures beside the human ones the issue names (time to peak 15-35 ms across 10-30 deg, its share <= 0.4 at
// 20-30 deg, Vpk D slope 1.4-1.7) and its own prediction, as worded rows of compare_with_seeds without a source.
std::vector<SeedComparison> compare_motor_noise(const MotorNoiseResult& result);
// What a sweep tabulates of it (motor_noise.csv has every saccade): for H10, H20, H30 and V20 the time to peak, its
// share, duration, peak velocity and the Monte Carlo's end-point SD; the mean share over H10-H30; the main sequence's
// slopes.
Headlines motor_noise_headlines(const MotorNoiseResult& result);

}  // namespace eyeplant
