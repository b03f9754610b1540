// Training of the NARX (002 S11): first for one-step prediction (series-parallel: true histories), then
// for free-run prediction (parallel: the network's own predictions fed back over windows), both by
// full-batch L-BFGS (NLopt LD_LBFGS) on exact gradients, split over threads. The seeds used
// Levenberg-Marquardt; its Jacobian (6 rows per sample x 1711 weights) does not fit the data sizes here.
#pragma once

#include <atomic>
#include <functional>
#include <string>

#include "eyeplant/surrogate/narx.hpp"
#include "eyeplant/surrogate/training_data.hpp"

namespace eyeplant {

struct NarxTrainingOptions {
  int hidden = 55;
  int one_step_evaluations = 400;  // L-BFGS evaluations of the one-step fit
  int free_run_evaluations = 200;  // ... and of the free-run fit (0: skip it)
  int window_steps = 40;           // free-run windows of 120 ms, longer than a saccade's 70 steps / 2
  int windows = 4000;              // drawn uniformly over the episodes (seeded)
  int threads = 2;
  unsigned seed = 1;
  // Set (by another thread): the fit stops at its next evaluation and train_narx throws TrainingCancelled.
  const std::atomic<bool>* cancel = nullptr;
};

struct NarxTrainingReport {
  int samples = 0;                                  // one-step samples
  double one_step_loss = 0.0, free_run_loss = 0.0;  // normalized mean squares at the end of each stage
  double seconds = 0.0;
};

using TrainingProgress = std::function<void(const std::string& stage, int evaluation, double loss)>;

NarxModel train_narx(const TrainingData& data, const NarxTrainingOptions& options, const std::string& plant_hash,
                     const TrainingProgress& progress = {}, NarxTrainingReport* report = nullptr);

// The normalization of a data set (inputs, step changes and states), as train_narx sets it.
void set_normalization(NarxModel& model, const TrainingData& data);

}  // namespace eyeplant
