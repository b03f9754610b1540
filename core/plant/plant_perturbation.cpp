#include "eyeplant/plant/plant_perturbation.hpp"

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>

namespace eyeplant {

std::string perturbation_violation(const PlantPerturbation& p) {
  if (!(p.relative >= 0.0 && p.relative <= 0.5)) return "the plant perturbation's relative spread must be 0..0.5";
  if (!(p.rest_length_m >= 0.0 && p.rest_length_m <= 5e-3))
    return "the plant perturbation's rest-length change must be 0..5 mm";
  if (p.rest_length_cables < 0 || p.rest_length_cables > kCables)
    return "the plant perturbation's number of cables whose rest length changes must be 0..6";
  return {};
}

PlantParams perturbed_plant(const PlantParams& nominal, const PlantPerturbation& p) {
  if (const std::string why = perturbation_violation(p); !why.empty()) throw std::invalid_argument(why);
  std::mt19937_64 rng(p.seed);
  std::uniform_real_distribution<double> e(-p.relative, p.relative), dl(-p.rest_length_m, p.rest_length_m);
  PlantParams q = nominal;
  q.cable_stiffness *= 1.0 + e(rng);
  q.spindle_radius *= 1.0 + e(rng);
  for (int i = 0; i < 3; ++i) q.damping(i) *= 1.0 + e(rng);
  for (int i = 0; i < 3; ++i) q.inertia(i) *= 1.0 + e(rng);
  std::array<int, kCables> order;
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  for (int k = 0; k < p.rest_length_cables; ++k) q.cables[static_cast<std::size_t>(order[k])].rest_length += dl(rng);
  return q;
}

}  // namespace eyeplant
