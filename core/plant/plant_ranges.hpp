// The range the plant may be in (PHYSICS.md "Ranges"), checked in one place for every caller: simulations,
// plan requests, the pretension solver, step sessions and the emulated robot.
#pragma once

#include <string>

#include "eyeplant/plant/plant_params.hpp"
#include "eyeplant/plant/plant_state.hpp"

namespace eyeplant {

// Rotation from primary position, deg: 2 atan |r| for a rotation vector, the angle of a unit quaternion.
double rotation_from_primary_deg(const Vec3& rvec);
double rotation_from_primary_deg(const Quat& q);

// An orientation within ranges.runaway_angle_deg of primary position (false for a non-finite one).
bool orientation_in_range(const RangeParams& ranges, const Vec3& rvec);
// A state whose every number is finite and whose eye is within the runaway angle.
bool state_in_range(const RangeParams& ranges, const PlantState& s);

// The commands the plant accepts: every angle finite and within [motor_min - command_margin, motor_max +
// command_margin].
bool command_in_range(const RangeParams& ranges, const Vec6& u);
// Why a command is refused (which motor, its value and the range), or empty.
std::string command_range_violation(const RangeParams& ranges, const Vec6& u);

// Why `rvec` (named `what`, e.g. "the start") is out of range, as a sentence; empty when it is in range.
std::string orientation_range_violation(const RangeParams& ranges, const Vec3& rvec, const std::string& what);
// The same for a simulated state at time t_ms (a runaway, or numbers that stopped being finite).
// Why an azimuth or elevation given in degrees (a user's goal or start) lies outside the goal range, in degrees,
// before any angle could wrap; empty when both lie within it.
std::string goal_angle_violation(const RangeParams& ranges, double azimuth_deg, double elevation_deg);
std::string state_range_violation(const RangeParams& ranges, const PlantState& s, double t_ms);

}  // namespace eyeplant
