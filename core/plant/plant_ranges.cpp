#include "eyeplant/plant/plant_ranges.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>

namespace eyeplant {

double rotation_from_primary_deg(const Vec3& rvec) { return 2.0 * std::atan(rvec.norm()) * kDegPerRad; }
double rotation_from_primary_deg(const Quat& q) { return rotation_angle(q) * kDegPerRad; }

bool orientation_in_range(const RangeParams& ranges, const Vec3& rvec) {
  return rvec.allFinite() && rotation_from_primary_deg(rvec) <= ranges.runaway_angle_deg;
}

bool state_in_range(const RangeParams& ranges, const PlantState& s) {
  return s.eye_in_head.coeffs().allFinite() && s.eye_omega_body.allFinite() && s.head_in_world.coeffs().allFinite() &&
         s.head_omega_body.allFinite() && rotation_from_primary_deg(s.eye_in_head) <= ranges.runaway_angle_deg;
}

bool command_in_range(const RangeParams& ranges, const Vec6& u) {
  return u.allFinite() && u.minCoeff() >= ranges.motor_min - ranges.command_margin &&
         u.maxCoeff() <= ranges.motor_max + ranges.command_margin;
}

std::string command_range_violation(const RangeParams& ranges, const Vec6& u) {
  if (command_in_range(ranges, u)) return {};
  int m = 0;
  for (int i = 0; i < kCables; ++i)
    if (!std::isfinite(u(i)) || u(i) < ranges.motor_min - ranges.command_margin ||
        u(i) > ranges.motor_max + ranges.command_margin) {
      m = i;
      break;
    }
  std::ostringstream why;
  why << "the command u_" << kCableNames[m] << " = " << u(m) << " rad lies outside the accepted "
      << ranges.motor_min - ranges.command_margin << " .. " << ranges.motor_max + ranges.command_margin
      << " rad (ranges.motor_min_rad .. motor_max_rad, widened by ranges.command_margin_rad)";
  return why.str();
}

std::string orientation_range_violation(const RangeParams& ranges, const Vec3& r, const std::string& what) {
  if (orientation_in_range(ranges, r)) return {};
  std::ostringstream why;
  if (!r.allFinite()) {
    why << what << " orientation is not finite";
  } else {
    why << what << " [" << r.x() << ", " << r.y() << ", " << r.z() << "] lies " << rotation_from_primary_deg(r)
        << " deg from primary position, beyond ranges.runaway_angle_deg = " << ranges.runaway_angle_deg << " deg";
  }
  return why.str();
}

std::string state_range_violation(const RangeParams& ranges, const PlantState& s, double t_ms) {
  if (state_in_range(ranges, s)) return {};
  std::ostringstream why;
  why << "the eye left the configured range at t = " << t_ms << " ms: ";
  if (!s.eye_in_head.coeffs().allFinite() || !s.eye_omega_body.allFinite() || !s.head_in_world.coeffs().allFinite() ||
      !s.head_omega_body.allFinite())
    why << "its state is no longer finite (the commands drive it beyond what the model can integrate)";
  else
    why << "it turned " << rotation_from_primary_deg(s.eye_in_head)
        << " deg from primary position, beyond ranges.runaway_angle_deg = " << ranges.runaway_angle_deg
        << " deg (a runaway)";
  return why.str();
}

std::string goal_angle_violation(const RangeParams& ranges, double azimuth_deg, double elevation_deg) {
  const double range = 2.0 * std::atan(ranges.goal_range) * kDegPerRad;
  for (const auto& [what, v] : {std::pair<const char*, double>{"azimuth", azimuth_deg}, {"elevation", elevation_deg}})
    if (!std::isfinite(v) || std::abs(v) > range) {
      char why[256];
      std::snprintf(why, sizeof why,
                    "the %s %g deg lies outside the goal range of +-%.1f deg (ranges.goal_range_half_rad = %g rad/2)",
                    what, v, range, ranges.goal_range);
      return why;
    }
  return {};
}

}  // namespace eyeplant
