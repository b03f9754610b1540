// How well the surrogate predicts held-out plant data: one-step and free-run RMSE and R^2 per state
// component (000 Fig. 8 reports RMSE 0.06 and R^2 0.97 for r_y), and where in the range it is worst.
#pragma once

#include <array>
#include <string>

#include "eyeplant/surrogate/narx.hpp"
#include "eyeplant/surrogate/training_data.hpp"

namespace eyeplant {

struct ComponentFit {
  double rmse = 0.0;  // half-radians for r, rad/s for w
  double r2 = 0.0;
};

struct NarxEvaluation {
  std::array<ComponentFit, 6> one_step, free_run;  // r_x, r_y, r_z, w_x, w_y, w_z
  int steps = 0;
  double free_run_rms_deg = 0.0;  // the free run's orientation error over every step, RMS (deg)
  // Free-run orientation error (deg, RMS) in the worst of nine regions of the range (left / centre / right
  // by azimuth beyond +-10 deg, times down / centre / up by elevation beyond +-10 deg).
  std::string worst_region;
  double worst_region_rmse_deg = 0.0;
  int worst_region_samples = 0;
};

// Free runs start from the true history at the third step of each episode and never see the data again.
NarxEvaluation evaluate_narx(const NarxModel& model, const TrainingData& test);

}  // namespace eyeplant
