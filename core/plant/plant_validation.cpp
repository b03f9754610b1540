#include "plant/plant_validation.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace eyeplant {

namespace {
[[noreturn]] void refuse(const std::string& field, const std::string& why) {
  throw std::invalid_argument("plant configuration: '" + field + "' " + why);
}

std::string str(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void positive(const std::string& field, double v) {
  if (!std::isfinite(v) || v <= 0.0) refuse(field, "must be a positive number (got " + str(v) + ")");
}

void non_negative(const std::string& field, double v) {
  if (!std::isfinite(v) || v < 0.0) refuse(field, "must be a non-negative number (got " + str(v) + ")");
}

void positive3(const std::string& field, const Vec3& v) {
  for (int i = 0; i < 3; ++i) positive(field + "[" + std::to_string(i) + "]", v(i));
}

void non_negative3(const std::string& field, const Vec3& v) {
  for (int i = 0; i < 3; ++i) non_negative(field + "[" + std::to_string(i) + "]", v(i));
}

void finite3(const std::string& field, const Vec3& v) {
  if (!v.allFinite()) refuse(field, "must hold three finite numbers");
}

// Principal moments of a rigid body obey the triangle inequality (I_a <= I_b + I_c).
void inertia_tensor(const std::string& field, const Vec3& i) {
  positive3(field, i);
  for (int a = 0; a < 3; ++a) {
    if (i(a) > i((a + 1) % 3) + i((a + 2) % 3))
      refuse(field, "is no rigid body's inertia: each principal moment must not exceed the sum of the other two");
  }
}
}  // namespace

void validate_plant_params(const PlantParams& p) {
  inertia_tensor("eye.inertia_kg_m2", p.inertia);
  non_negative3("eye.damping_N_m_s", p.damping);
  positive("eye.radius_m", p.eye_radius);
  positive("cable_stiffness_N", p.cable_stiffness);
  positive("spindle_radius_m", p.spindle_radius);
  if (p.spindle_radius > p.eye_radius) refuse("spindle_radius_m", "is larger than the eye (radius " + str(p.eye_radius) + " m)");

  for (int m = 0; m < kCables; ++m) {
    const std::string name = "cables." + std::string(kCableNames[m]);
    const CableParams& c = p.cables[m];
    finite3(name + ".eye_insertion_mm", c.eye_insertion);
    finite3(name + ".head_insertion_mm", c.head_insertion);
    positive(name + ".rest_length_mm", c.rest_length);
    const double r = c.eye_insertion.norm();
    if (std::abs(r - p.eye_radius) > 0.05 * p.eye_radius)
      refuse(name + ".eye_insertion_mm", "must lie on the globe: it is " + str(1e3 * r) + " mm from the centre, the eye radius is " +
                                             str(1e3 * p.eye_radius) + " mm");
    if (c.head_insertion.norm() <= p.eye_radius)
      refuse(name + ".head_insertion_mm", "must lie outside the globe (it is " + str(1e3 * c.head_insertion.norm()) + " mm from the centre)");
  }

  if (p.pulleys.enabled) {
    if (!(p.pulleys.fraction >= 0.0 && p.pulleys.fraction <= 1.0)) refuse("pulleys.fraction", "must be within 0 (fixed in the head) .. 1");
    for (int m = 0; m < kRecti; ++m) {
      const std::string name = "pulleys.positions_mm." + std::string(kCableNames[m]);
      finite3(name, p.pulleys.position[m]);
      if (p.pulleys.position[m].norm() <= p.eye_radius)
        refuse(name, "must lie outside the globe (it is " + str(1e3 * p.pulleys.position[m].norm()) + " mm from the centre)");
    }
  }

  if (p.head.enabled) {
    inertia_tensor("head.inertia_kg_m2", p.head.inertia);
    non_negative3("head.neck_stiffness_N_m_per_rad", p.head.neck_stiffness);
    non_negative3("head.neck_damping_N_m_s", p.head.neck_damping);
  }

  const MotorNoiseParams& n = p.motor_noise;
  non_negative("motor_noise.multiplicative_sd", n.multiplicative_sd);
  if (n.multiplicative_sd > 1.0) refuse("motor_noise.multiplicative_sd", "must be at most 1 (an SD of 100 % of the command)");
  non_negative("motor_noise.additive_sd_rad", n.additive_sd);
  if (n.additive_sd > 1.0) refuse("motor_noise.additive_sd_rad", "must be at most 1 rad");
  if (n.hold_ms < 1 || n.hold_ms > 1000) refuse("motor_noise.hold_ms", "must be 1 to 1000 ms");

  const RangeParams& g = p.ranges;
  positive("ranges.goal_range_half_rad", g.goal_range);
  if (g.goal_range >= 1.0) refuse("ranges.goal_range_half_rad", "must be below 1 half-radian (90 deg)");
  positive("ranges.runaway_angle_deg", g.runaway_angle_deg);
  if (g.runaway_angle_deg >= 180.0) refuse("ranges.runaway_angle_deg", "must be below 180 deg");
  if (2.0 * std::atan(g.goal_range) * kDegPerRad >= g.runaway_angle_deg)
    refuse("ranges.runaway_angle_deg", "must exceed the goal range (" + str(2.0 * std::atan(g.goal_range) * kDegPerRad) + " deg)");
  non_negative("ranges.tension_floor_N", g.tension_floor);
  if (!std::isfinite(g.motor_min)) refuse("ranges.motor_min_rad", "must be a finite number");
  if (!std::isfinite(g.motor_max) || g.motor_max <= g.motor_min)
    refuse("ranges.motor_max_rad", "must be a finite number above ranges.motor_min_rad");
  non_negative("ranges.command_margin_rad", g.command_margin);
  if (g.command_margin > 100.0) refuse("ranges.command_margin_rad", "must be at most 100 rad (got " + str(g.command_margin) + ")");

  const IntegratorParams& it = p.integrator;
  positive("integrator.sample_time_s", it.sample_time);
  if (it.sample_time > 0.01) refuse("integrator.sample_time_s", "must be at most 0.01 s (the seeds sample at 1 ms)");
  if (it.rk4_substeps < 1 || it.rk4_substeps > 1000) refuse("integrator.rk4_substeps", "must be between 1 and 1000");
  positive("integrator.cvode_rtol", it.cvode_rtol);
  positive("integrator.cvode_atol", it.cvode_atol);
}

}  // namespace eyeplant
