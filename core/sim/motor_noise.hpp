// Motor noise as the motors deliver it (plant/plant_params.hpp MotorNoiseParams): for each motor m and each
// hold window w, eps_{w,m} ~ N(0, sigma^2) and a_{w,m} ~ N(0, additive^2), drawn from a seeded stream, and
//   change_from_rest:  u~_t = u_t + eps (u_t - u_rest) + a     (001's u~ = (1 + eps) u on the saccade's own command)
//   absolute:          u~_t = (1 + eps) u_t + a                (001's form on the absolute motor angle)
// The draws depend on the seed and the sample's index alone, so a run is the same however it is cut into requests.
#pragma once

#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "eyeplant/plant/plant_params.hpp"

namespace eyeplant {

class MotorNoise {
 public:
  // `rest`: the resting command the run starts from; `sample_ms`: the commands' sample time.
  MotorNoise(const MotorNoiseParams& params, const Vec6& rest, double sample_ms, std::uint64_t seed);
  // The delivered command of the next sample.
  Vec6 next(const Vec6& u);

 private:
  MotorNoiseParams p_;
  Vec6 rest_;
  long samples_per_draw_;
  long sample_ = 0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Vec6 eps_ = Vec6::Zero(), add_ = Vec6::Zero();
};

// Every command of a run through one MotorNoise (the commands unchanged when the noise is off).
std::vector<Vec6> noisy_commands(std::span<const Vec6> u, const Vec6& rest, const MotorNoiseParams& params,
                                 double sample_ms, std::uint64_t seed);

// A seed of its own for item `index` of a run seeded `seed` (each saccade of a paradigm its own draw).
std::uint64_t derived_seed(std::uint64_t seed, std::uint64_t index);

}  // namespace eyeplant
