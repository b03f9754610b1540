// Training data from a robot's recording (the bridge's --record CSV), so that the NARX can learn the real
// robot as it learns the plant (001: "the NARX can learn the real robot"): the measured orientation and
// angular velocity, and the motor angles the robot reported holding, cut into episodes wherever a state is
// missing or the robot clock skips, and resampled to the surrogate's step (x at the start of each step, u the
// mean of the motor angles held over it).
#pragma once

#include <string>

#include "eyeplant/surrogate/training_data.hpp"

namespace eyeplant {

struct RecordedDataReport {
  std::size_t rows = 0, states = 0;
  int episodes = 0, gaps = 0;
  double kept_ms = 0.0;
};

// Episodes shorter than min_episode_ms are left out. Throws with a sentence when the file lacks the columns
// (robot_t_ms, r_x..w_z, motor_IR..motor_SO) or holds no usable episode.
TrainingData training_data_from_recording(const std::string& path, int step_ms = 3, int min_episode_ms = 300,
                                          RecordedDataReport* report = nullptr);

}  // namespace eyeplant
