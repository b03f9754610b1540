#include "eyeplant/plant/plant_validation.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace eyeplant {

void refuse_plant_field(const std::string& field, const std::string& why) {
  throw std::invalid_argument("plant configuration: '" + field + "' " + why);
}

namespace {
std::string str(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void positive(const std::string& field, double v) {
  if (!std::isfinite(v) || v <= 0.0) refuse_plant_field(field, "must be a positive number (got " + str(v) + ")");
}

void non_negative(const std::string& field, double v) {
  if (!std::isfinite(v) || v < 0.0) refuse_plant_field(field, "must be a non-negative number (got " + str(v) + ")");
}

// The range's refusal, when the value lies outside it.
void within(const std::string& name, double v, std::string_view field) {
  if (std::string why = plant_range_violation(plant_field_range(field), name, v); !why.empty())
    throw std::invalid_argument(why);
}

void within3(const std::string& name, const Vec3& v, std::string_view field, double scale = 1.0) {
  for (int i = 0; i < 3; ++i) within(name + "[" + std::to_string(i) + "]", scale * v(i), field);
}

void positive3(const std::string& field, const Vec3& v) {
  for (int i = 0; i < 3; ++i) positive(field + "[" + std::to_string(i) + "]", v(i));
}

void non_negative3(const std::string& field, const Vec3& v) {
  for (int i = 0; i < 3; ++i) non_negative(field + "[" + std::to_string(i) + "]", v(i));
}

void finite3(const std::string& field, const Vec3& v) {
  if (!v.allFinite()) refuse_plant_field(field, "must hold three finite numbers");
}

// Principal moments of a rigid body obey the triangle inequality (I_a <= I_b + I_c).
void inertia_tensor(const std::string& field, const Vec3& i) {
  positive3(field, i);
  for (int a = 0; a < 3; ++a) {
    if (i(a) > i((a + 1) % 3) + i((a + 2) % 3))
      refuse_plant_field(field,
                         "is no rigid body's inertia: each principal moment must not exceed the sum of the other two");
  }
}
// Beyond the bounds a 1 ms RK4 step stays stable, a double stays finite through the cable forces, and the
// training data's command levels are motor angles a spindle turns through (docs: README "Plant configuration").
const std::vector<PlantFieldRange> kRanges = {
    {"eye.inertia_kg_m2", "kg m^2", 1e-6, 1.0},
    {"eye.damping_N_m_s", "N m s", 0.0, 10.0},
    {"eye.radius_m", "m", 0.005, 0.2},
    {"cable_stiffness_N", "N", 0.1, 1000.0},
    {"spindle_radius_m", "m", 0.001, 0.1},
    {"cables.<cable>.rest_length_mm", "mm", 1.0, 1000.0},
    {"cables.<cable>.head_insertion_mm", "mm", -1000.0, 1000.0},
    {"pulleys.positions_mm.<cable>", "mm", -1000.0, 1000.0},
    {"head.inertia_kg_m2", "kg m^2", 1e-4, 100.0},
    {"head.neck_stiffness_N_m_per_rad", "N m/rad", 0.0, 1e4},
    {"head.neck_damping_N_m_s", "N m s", 0.0, 1000.0},
    {"motor_noise.hold_ms", "ms", 1.0, 1000.0},
    {"ranges.tension_floor_N", "N", 0.0, 100.0},
    {"ranges.motor_min_rad", "rad", -50.0, 50.0},
    {"ranges.motor_max_rad", "rad", -50.0, 50.0},
    {"ranges.command_margin_rad", "rad", 0.0, 100.0},
    // the planners plan and execute on a grid of whole milliseconds: a shorter sample would run their
    // commands faster than planned (1 us: plans 8 deg off)
    {"integrator.sample_time_s", "s", 0.001, 0.01},
    {"integrator.rk4_substeps", "", 1.0, 1000.0},
    {"integrator.cvode_rtol", "", 1e-14, 1e-2},
    {"integrator.cvode_atol", "", 1e-16, 1e-2},
};
}  // namespace

const std::vector<PlantFieldRange>& plant_field_ranges() { return kRanges; }

const PlantFieldRange& plant_field_range(std::string_view field) {
  for (const PlantFieldRange& r : kRanges)
    if (r.field == field) return r;
  throw std::logic_error("no range for the plant field '" + std::string(field) + "'");
}

std::string plant_range_violation(const PlantFieldRange& r, const std::string& name, double v) {
  if (std::isfinite(v) && v >= r.min && v <= r.max) return {};
  std::ostringstream why;  // a stream: GCC 12 warns falsely (-Wrestrict) on "..." + std::string(unit)
  why << "plant configuration: '" << name << "' is " << v << ", outside the accepted " << r.min << " .. " << r.max;
  if (!r.unit.empty()) why << " " << r.unit;
  return why.str();
}

void validate_plant_params(const PlantParams& p) {
  inertia_tensor("eye.inertia_kg_m2", p.inertia);
  within3("eye.inertia_kg_m2", p.inertia, "eye.inertia_kg_m2");
  non_negative3("eye.damping_N_m_s", p.damping);
  within3("eye.damping_N_m_s", p.damping, "eye.damping_N_m_s");
  positive("eye.radius_m", p.eye_radius);
  within("eye.radius_m", p.eye_radius, "eye.radius_m");
  positive("cable_stiffness_N", p.cable_stiffness);
  within("cable_stiffness_N", p.cable_stiffness, "cable_stiffness_N");
  positive("spindle_radius_m", p.spindle_radius);
  within("spindle_radius_m", p.spindle_radius, "spindle_radius_m");
  if (p.spindle_radius > p.eye_radius)
    refuse_plant_field("spindle_radius_m", "is larger than the eye (radius " + str(p.eye_radius) + " m)");

  for (int m = 0; m < kCables; ++m) {
    const std::string name = "cables." + std::string(kCableNames[m]);
    const CableParams& c = p.cables[m];
    finite3(name + ".eye_insertion_mm", c.eye_insertion);
    finite3(name + ".head_insertion_mm", c.head_insertion);
    positive(name + ".rest_length_mm", c.rest_length);
    within(name + ".rest_length_mm", 1e3 * c.rest_length, "cables.<cable>.rest_length_mm");
    within3(name + ".head_insertion_mm", c.head_insertion, "cables.<cable>.head_insertion_mm", 1e3);
    const double r = c.eye_insertion.norm();
    if (std::abs(r - p.eye_radius) > 0.05 * p.eye_radius)
      refuse_plant_field(name + ".eye_insertion_mm", "must lie on the globe: it is " + str(1e3 * r) +
                                                         " mm from the centre, the eye radius is " +
                                                         str(1e3 * p.eye_radius) + " mm");
    if (c.head_insertion.norm() <= p.eye_radius)
      refuse_plant_field(name + ".head_insertion_mm", "must lie outside the globe (it is " +
                                                          str(1e3 * c.head_insertion.norm()) + " mm from the centre)");
  }

  if (p.pulleys.enabled) {
    if (!(p.pulleys.fraction >= 0.0 && p.pulleys.fraction <= 1.0))
      refuse_plant_field("pulleys.fraction", "must be within 0 (fixed in the head) .. 1");
    for (int m = 0; m < kRecti; ++m) {
      const std::string name = "pulleys.positions_mm." + std::string(kCableNames[m]);
      finite3(name, p.pulleys.position[m]);
      within3(name, p.pulleys.position[m], "pulleys.positions_mm.<cable>", 1e3);
      if (p.pulleys.position[m].norm() <= p.eye_radius)
        refuse_plant_field(name, "must lie outside the globe (it is " + str(1e3 * p.pulleys.position[m].norm()) +
                                     " mm from the centre)");
    }
  }

  if (p.head.enabled) {
    inertia_tensor("head.inertia_kg_m2", p.head.inertia);
    within3("head.inertia_kg_m2", p.head.inertia, "head.inertia_kg_m2");
    non_negative3("head.neck_stiffness_N_m_per_rad", p.head.neck_stiffness);
    within3("head.neck_stiffness_N_m_per_rad", p.head.neck_stiffness, "head.neck_stiffness_N_m_per_rad");
    non_negative3("head.neck_damping_N_m_s", p.head.neck_damping);
    within3("head.neck_damping_N_m_s", p.head.neck_damping, "head.neck_damping_N_m_s");
  }

  const MotorNoiseParams& n = p.motor_noise;
  non_negative("motor_noise.multiplicative_sd", n.multiplicative_sd);
  if (n.multiplicative_sd > 1.0)
    refuse_plant_field("motor_noise.multiplicative_sd", "must be at most 1 (an SD of 100 % of the command)");
  non_negative("motor_noise.additive_sd_rad", n.additive_sd);
  if (n.additive_sd > 1.0) refuse_plant_field("motor_noise.additive_sd_rad", "must be at most 1 rad");
  within("motor_noise.hold_ms", n.hold_ms, "motor_noise.hold_ms");

  const RangeParams& g = p.ranges;
  positive("ranges.goal_range_half_rad", g.goal_range);
  if (g.goal_range >= 1.0) refuse_plant_field("ranges.goal_range_half_rad", "must be below 1 half-radian (90 deg)");
  positive("ranges.runaway_angle_deg", g.runaway_angle_deg);
  if (g.runaway_angle_deg >= 180.0) refuse_plant_field("ranges.runaway_angle_deg", "must be below 180 deg");
  if (2.0 * std::atan(g.goal_range) * kDegPerRad >= g.runaway_angle_deg)
    refuse_plant_field("ranges.runaway_angle_deg",
                       "must exceed the goal range (" + str(2.0 * std::atan(g.goal_range) * kDegPerRad) + " deg)");
  non_negative("ranges.tension_floor_N", g.tension_floor);
  within("ranges.tension_floor_N", g.tension_floor, "ranges.tension_floor_N");
  if (!std::isfinite(g.motor_min)) refuse_plant_field("ranges.motor_min_rad", "must be a finite number");
  within("ranges.motor_min_rad", g.motor_min, "ranges.motor_min_rad");
  if (!std::isfinite(g.motor_max) || g.motor_max <= g.motor_min)
    refuse_plant_field("ranges.motor_max_rad", "must be a finite number above ranges.motor_min_rad");
  within("ranges.motor_max_rad", g.motor_max, "ranges.motor_max_rad");
  within("ranges.command_margin_rad", g.command_margin, "ranges.command_margin_rad");

  const IntegratorParams& it = p.integrator;
  within("integrator.sample_time_s", it.sample_time, "integrator.sample_time_s");
  if (const double ms = 1e3 * it.sample_time; std::abs(ms - std::round(ms)) > 1e-9)
    refuse_plant_field("integrator.sample_time_s",
                       "is " + str(it.sample_time) + " s, not a whole number of milliseconds (the planners' grid)");
  within("integrator.rk4_substeps", it.rk4_substeps, "integrator.rk4_substeps");
  within("integrator.cvode_rtol", it.cvode_rtol, "integrator.cvode_rtol");
  within("integrator.cvode_atol", it.cvode_atol, "integrator.cvode_atol");
}

}  // namespace eyeplant
