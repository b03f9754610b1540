// The plant's parameters identification fits, by index: k, D per axis, r_sp (002 eqs. S2, S4, S5), I_y and I_z (eq.
// S1; I_x holds the scale), each cable's rest length l0, and each cable's head insertion (x, y, z).
#pragma once

#include "plant/plant_params.hpp"

namespace eyeplant {

// The parameters fitted: k, D per axis, r_sp, I_y, I_z and each cable's rest length l0 (kFitParameters); with
// IdentifyOptions::insertions also each cable's head insertion (x, y, z, after them: kAllFitParameters in all).
inline constexpr int kFitParameters = 7 + kCables;
inline constexpr int kAllFitParameters = kFitParameters + 3 * kCables;
inline constexpr int kFirstRestLength = 7;
inline constexpr int kInertiaShape[2] = {5, 6};  // inertia_y, inertia_z: hold both to hold the inertia whole
// cable_stiffness, damping_x .. damping_z, spindle_radius, inertia_y, inertia_z, rest_length_IR .. rest_length_SO,
// head_insertion_IR_x .. head_insertion_SO_z
const char* fit_parameter_name(int p);
// A parameter's value in the plant, in SI units.
double fit_parameter(const PlantParams& plant, int p);
void set_fit_parameter(PlantParams& plant, int p, double value);
// The cable of an insertion coordinate p >= kFitParameters, and its coordinate (0 x, 1 y, 2 z).
inline int insertion_cable(int p) { return (p - kFitParameters) / 3; }
inline int insertion_coordinate(int p) { return (p - kFitParameters) % 3; }

}  // namespace eyeplant
