// A plant drawn at random about another one, from a seed: the robot that differs from the model a planner was given
// (issue 31's emulated robot, issue 30's identification). Each of the cable stiffness k, the spindle radius r_sp
// (002 eqs. S4-S5), the damping D and the inertia I (002 eqs. S1-S2, per axis) is scaled by 1 + e, e uniform in
// [-relative, +relative]; the rest lengths l0 of `rest_length_cables` cables, chosen at random, change by a length
// uniform in [-rest_length_m, +rest_length_m]. The same seed always draws the same plant.
#pragma once

#include <cstdint>
#include <string>

#include "eyeplant/plant/plant_params.hpp"

namespace eyeplant {

struct PlantPerturbation {
  std::uint64_t seed = 1;
  double relative = 0.03;       // 3 %: the spread of a prototype's springs and its mass properties' estimate
  double rest_length_m = 1e-3;  // 1 mm: a cable's length as it is cut and clamped
  int rest_length_cables = 2;   // 0..6
};

// Why the perturbation is meaningless (relative outside [0, 0.5], rest_length_m outside [0, 5 mm], cables outside
// 0..6), or empty.
std::string perturbation_violation(const PlantPerturbation& p);

// The perturbed plant; throws std::invalid_argument with perturbation_violation's sentence.
PlantParams perturbed_plant(const PlantParams& nominal, const PlantPerturbation& p);

}  // namespace eyeplant
