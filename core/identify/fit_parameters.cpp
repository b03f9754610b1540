#include "eyeplant/identify/fit_parameters.hpp"

#include <array>
#include <cmath>
#include <string>

namespace eyeplant {

namespace {
const char* const kNames[kFitParameters] = {"cable_stiffness", "damping_x",      "damping_y",      "damping_z",
                                            "spindle_radius",  "inertia_y",      "inertia_z",      "rest_length_IR",
                                            "rest_length_MR",  "rest_length_SR", "rest_length_LR", "rest_length_IO",
                                            "rest_length_SO"};

// head_insertion_IR_x .. eye_insertion_SO_elevation, made once
struct InsertionNames {
  InsertionNames() {
    for (int p = kFitParameters; p < kAllFitParameters; ++p) {
      const std::string cable(kCableNames[static_cast<std::size_t>(insertion_cable(p))]);
      const int c = insertion_coordinate(p);
      names[static_cast<std::size_t>(p - kFitParameters)] =
          eye_insertion(p) ? "eye_insertion_" + cable + (c == 0 ? "_azimuth" : "_elevation")
                           : "head_insertion_" + cable + "_" + "xyz"[c];
    }
  }
  std::array<std::string, kAllFitParameters - kFitParameters> names;
};

// an eye insertion's azimuth and elevation on the globe
double eye_angle(const Vec3& q, int coordinate) {
  return coordinate == 0 ? std::atan2(q.y(), q.x()) : std::asin(q.z() / q.norm());
}
}  // namespace

const char* fit_parameter_name(int p) {
  static const InsertionNames insertions;
  return p < kFitParameters ? kNames[p] : insertions.names[static_cast<std::size_t>(p - kFitParameters)].c_str();
}

double fit_parameter(const PlantParams& plant, int p) {
  if (p == 0) return plant.cable_stiffness;
  if (p <= 3) return plant.damping(p - 1);
  if (p == 4) return plant.spindle_radius;
  if (p <= 6) return plant.inertia(p - 4);
  if (p < kFitParameters) return plant.cables[static_cast<std::size_t>(p - kFirstRestLength)].rest_length;
  const CableParams& c = plant.cables[static_cast<std::size_t>(insertion_cable(p))];
  return eye_insertion(p) ? eye_angle(c.eye_insertion, insertion_coordinate(p))
                          : c.head_insertion(insertion_coordinate(p));
}

void set_fit_parameter(PlantParams& plant, int p, double value) {
  if (p == 0)
    plant.cable_stiffness = value;
  else if (p <= 3)
    plant.damping(p - 1) = value;
  else if (p == 4)
    plant.spindle_radius = value;
  else if (p <= 6)
    plant.inertia(p - 4) = value;
  else if (p < kFitParameters)
    plant.cables[static_cast<std::size_t>(p - kFirstRestLength)].rest_length = value;
  else if (!eye_insertion(p))
    plant.cables[static_cast<std::size_t>(insertion_cable(p))].head_insertion(insertion_coordinate(p)) = value;
  else {  // at the same distance from the centre
    Vec3& q = plant.cables[static_cast<std::size_t>(insertion_cable(p))].eye_insertion;
    double azimuth = eye_angle(q, 0), elevation = eye_angle(q, 1);
    (insertion_coordinate(p) == 0 ? azimuth : elevation) = value;
    q = q.norm() *
        Vec3(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
  }
}

Vec3 eye_insertion_tangent(const Vec3& q, int coordinate) {
  const double rho = q.norm(), a = eye_angle(q, 0), e = eye_angle(q, 1);
  if (coordinate == 0) return rho * Vec3(-std::cos(e) * std::sin(a), std::cos(e) * std::cos(a), 0.0);
  return rho * Vec3(-std::sin(e) * std::cos(a), -std::sin(e) * std::sin(a), std::cos(e));
}

}  // namespace eyeplant
