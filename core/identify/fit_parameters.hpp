// The plant's parameters identification fits, by index: k, D per axis, r_sp (002 eqs. S2, S4, S5), I_y and I_z (eq.
// S1; I_x holds the scale), each cable's rest length l0, each cable's head insertion (x, y, z) and its eye insertion
// on the globe (azimuth and elevation).
#pragma once

#include "eyeplant/plant/plant_params.hpp"

namespace eyeplant {

// The parameters fitted: k, D per axis, r_sp, I_y, I_z and each cable's rest length l0 (kFitParameters); with
// IdentifyOptions::insertions also each cable's head insertion (x, y, z, after them: kFirstEyeInsertion in all), with
// IdentifyOptions::eye_insertions each cable's eye insertion too, where it sits on the globe: its azimuth atan2(y, x)
// and elevation asin(z / |Q|) in the eye frame, its distance from the centre held (after those: kAllFitParameters).
// The distance is held because motion cannot fix it: every length (Q, P, l0, r_sp) scaled by s with k by 1 / s leaves
// every tension's torque, and so every motion, unchanged (002 eqs. S3-S5); the globe's radius as built fixes the scale.
inline constexpr int kFitParameters = 7 + kCables;
inline constexpr int kFirstEyeInsertion = kFitParameters + 3 * kCables;
inline constexpr int kAllFitParameters = kFirstEyeInsertion + 2 * kCables;
inline constexpr int kFirstRestLength = 7;
inline constexpr int kInertiaShape[2] = {5, 6};  // inertia_y, inertia_z: hold both to hold the inertia whole
// cable_stiffness, damping_x .. damping_z, spindle_radius, inertia_y, inertia_z, rest_length_IR .. rest_length_SO,
// head_insertion_IR_x .. head_insertion_SO_z, eye_insertion_IR_azimuth, eye_insertion_IR_elevation, ..
// eye_insertion_SO_elevation
const char* fit_parameter_name(int p);
// A parameter's value in the plant, in SI units (rad for an eye insertion's angles).
double fit_parameter(const PlantParams& plant, int p);
void set_fit_parameter(PlantParams& plant, int p, double value);
// Whether an insertion coordinate p >= kFitParameters is on the globe (an eye insertion's angle) rather than in the
// head, its cable, and its coordinate (0 x, 1 y, 2 z of a head insertion; 0 azimuth, 1 elevation of an eye insertion).
inline bool eye_insertion(int p) { return p >= kFirstEyeInsertion; }
inline int insertion_cable(int p) { return eye_insertion(p) ? (p - kFirstEyeInsertion) / 2 : (p - kFitParameters) / 3; }
inline int insertion_coordinate(int p) {
  return eye_insertion(p) ? (p - kFirstEyeInsertion) % 2 : (p - kFitParameters) % 3;
}
// d Q / d angle of an eye insertion Q (eye frame) for its coordinate (0 azimuth, 1 elevation); its norm is the metres
// on the globe per radian.
Vec3 eye_insertion_tangent(const Vec3& q, int coordinate);

}  // namespace eyeplant
