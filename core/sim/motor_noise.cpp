#include "eyeplant/sim/motor_noise.hpp"

#include <algorithm>
#include <cmath>

namespace eyeplant {

MotorNoise::MotorNoise(const MotorNoiseParams& params, const Vec6& rest, double sample_ms, std::uint64_t seed)
    : p_(params), rest_(rest), samples_per_draw_(std::max(1L, std::lround(params.hold_ms / sample_ms))), rng_(seed) {}

Vec6 MotorNoise::next(const Vec6& u) {
  if (!p_.on()) return u;
  if (sample_++ % samples_per_draw_ == 0)
    for (int m = 0; m < kCables; ++m) {
      eps_(m) = p_.multiplicative_sd * normal_(rng_);
      add_(m) = p_.additive_sd * normal_(rng_);
    }
  const Vec6 scaled = p_.scales == NoiseScales::Absolute ? u : Vec6(u - rest_);
  return u + eps_.cwiseProduct(scaled) + add_;
}

std::vector<Vec6> noisy_commands(std::span<const Vec6> u, const Vec6& rest, const MotorNoiseParams& params,
                                 double sample_ms, std::uint64_t seed) {
  std::vector<Vec6> out(u.begin(), u.end());
  if (!params.on()) return out;
  MotorNoise n(params, rest, sample_ms, seed);
  for (Vec6& x : out) x = n.next(x);
  return out;
}

std::uint64_t derived_seed(std::uint64_t seed, std::uint64_t index) {
  // splitmix64 of the pair
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + index + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace eyeplant
