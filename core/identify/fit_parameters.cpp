#include "identify/fit_parameters.hpp"

namespace eyeplant {

namespace {
const char* const kNames[kAllFitParameters] = {
    "cable_stiffness",     "damping_x",           "damping_y",           "damping_z",           "spindle_radius",
    "inertia_y",           "inertia_z",           "rest_length_IR",      "rest_length_MR",      "rest_length_SR",
    "rest_length_LR",      "rest_length_IO",      "rest_length_SO",      "head_insertion_IR_x", "head_insertion_IR_y",
    "head_insertion_IR_z", "head_insertion_MR_x", "head_insertion_MR_y", "head_insertion_MR_z", "head_insertion_SR_x",
    "head_insertion_SR_y", "head_insertion_SR_z", "head_insertion_LR_x", "head_insertion_LR_y", "head_insertion_LR_z",
    "head_insertion_IO_x", "head_insertion_IO_y", "head_insertion_IO_z", "head_insertion_SO_x", "head_insertion_SO_y",
    "head_insertion_SO_z"};
}  // namespace

const char* fit_parameter_name(int p) { return kNames[p]; }

double fit_parameter(const PlantParams& plant, int p) {
  if (p == 0) return plant.cable_stiffness;
  if (p <= 3) return plant.damping(p - 1);
  if (p == 4) return plant.spindle_radius;
  if (p <= 6) return plant.inertia(p - 4);
  if (p < kFitParameters) return plant.cables[static_cast<std::size_t>(p - kFirstRestLength)].rest_length;
  return plant.cables[static_cast<std::size_t>(insertion_cable(p))].head_insertion(insertion_coordinate(p));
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
  else
    plant.cables[static_cast<std::size_t>(insertion_cable(p))].head_insertion(insertion_coordinate(p)) = value;
}

}  // namespace eyeplant
