#include "plant/plant_ranges.hpp"

#include <cmath>
#include <sstream>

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
    why << "it turned " << rotation_from_primary_deg(s.eye_in_head) << " deg from primary position, beyond ranges.runaway_angle_deg = "
        << ranges.runaway_angle_deg << " deg (a runaway)";
  return why.str();
}

}  // namespace eyeplant
