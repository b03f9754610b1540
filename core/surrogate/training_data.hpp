// Pseudo-random command data from the physics plant (000 section VII-B, Fig. 9; 002 S11): each motor
// independently takes levels uniform in [motor_min, motor_max] (default [0, 3] rad), each held for a
// time uniform over 30, 33, ..., 300 ms (on the 3 ms grid, so the command is constant over every
// surrogate step); 1 ms physics (RK4), down-sampled to 3 ms. The data come in episodes of 21 s, each
// from rest at primary position; an episode that leaves the configured range is a runaway: it is
// dropped and counted, never trained on.
// The seeds' levels keep the eye within about +-20 deg (1-99 %), while planners move it over the whole goal
// range (+-33 deg) with commands near the pretension of each orientation. So a fraction of the episodes
// (`goal_directed`, default one half) holds, instead of uniform levels, the pretension of a random
// orientation of the goal range (000 eq. 28) plus independent noise uniform in +-`goal_noise` rad per
// motor, with the same hold times.
#pragma once

#include <atomic>
#include <functional>
#include <stdexcept>
#include <vector>

#include "eyeplant/plant/plant_model.hpp"

namespace eyeplant {

struct TrainingDataOptions {
  double samples_ms = 4.0e5;  // total simulated time asked for
  int episode_ms = 21000;     // 7000 steps of 3 ms
  int hold_min_ms = 30, hold_max_ms = 300;
  int step_ms = 3;
  unsigned seed = 1;
  int threads = 2;
  double goal_directed = 0.5;  // fraction of the episodes (every other one at 0.5)
  double goal_noise = 0.6;     // rad
  // Set (by another thread): the generation stops after the episodes under way and throws TrainingCancelled.
  // Null: never cancelled. Must outlive the generation.
  const std::atomic<bool>* cancel = nullptr;
};

// A training or its data generation given up because its cancel flag was set (a server stopping).
struct TrainingCancelled : std::runtime_error {
  TrainingCancelled() : std::runtime_error("the surrogate training was cancelled (the process is stopping)") {}
};

// One episode at the surrogate step: x[k] = [r, w] at t = k step_ms, u[k] held over [k, k + 1).
struct Sequence {
  std::vector<Vec6> x;  // K + 1 states
  std::vector<Vec6> u;  // K commands
  int steps() const { return static_cast<int>(u.size()); }
};

struct TrainingData {
  std::vector<Sequence> episodes;
  int runaway_episodes = 0;  // dropped
  double kept_ms = 0.0;
  double seconds = 0.0;  // wall time of the generation
};

TrainingData generate_training_data(const PlantModel& model, const TrainingDataOptions& options,
                                    const std::function<void(int done, int total)>& progress = {});

}  // namespace eyeplant
