#include "eyeplant/execution/execution.hpp"

#include <algorithm>
#include <cmath>

namespace eyeplant {

double gaze_angle_deg(const Vec3& a, const Vec3& b) {
  const Vec3 ga = quat_from_rvec(a) * Vec3::UnitX(), gb = quat_from_rvec(b) * Vec3::UnitX();
  return std::atan2(ga.cross(gb).norm(), ga.dot(gb)) * kDegPerRad;
}

double rotation_between_deg(const Vec3& a, const Vec3& b) {
  return 2.0 * std::atan(rvec_rotation_between(a, b).norm()) * kDegPerRad;
}

SaccadeMetrics measure_run(const Trajectory& run, const Vec3& goal, double dt_ms, const SettleCriterion& settle) {
  SaccadeMetrics m;
  const auto& s = run.samples;
  if (s.empty()) return m;
  for (const Sample& x : s) {
    m.peak_velocity_deg_s = std::max(m.peak_velocity_deg_s, x.omega.norm() * kDegPerRad);
    m.slack_samples += x.slack();
  }
  m.slack = m.slack_samples > 0;
  const Vec3 end = s.back().r;
  m.final_error_deg = gaze_angle_deg(end, goal);
  m.final_rotation_error_deg = rotation_between_deg(end, goal);
  const std::size_t window = static_cast<std::size_t>(std::lround(settle.window_ms / dt_ms));
  const std::size_t from = s.size() > window ? s.size() - 1 - window : 0;
  m.drift_deg = rotation_between_deg(s[from].r, end);
  m.settles = run.ok() && m.drift_deg <= settle.max_drift_deg;
  return m;
}

Execution execute(Integrator& integrator, const Vec3& start, const Vec3& goal, const std::vector<Vec6>& commands,
                  const SettleCriterion& settle) {
  Execution ex;
  ex.trajectory = simulate(integrator, PlantState::at_rest(start), commands);
  ex.metrics = measure_run(ex.trajectory, goal, 1e3 * integrator.model().params().integrator.sample_time, settle);
  return ex;
}

}  // namespace eyeplant
