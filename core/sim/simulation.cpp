#include "sim/simulation.hpp"

#include <sstream>
#include <stdexcept>

namespace eyeplant {

namespace {
Sample observe(const PlantModel& model, const PlantState& s, const Vec6& u, double t_ms, PlantData& data) {
  model.eval_cables(s.eye_in_head.toRotationMatrix(), u, data);
  Sample out;
  out.t_ms = t_ms;
  out.r = s.eye_rvec();
  out.omega = s.eye_omega_head();
  out.tension = data.tension;
  out.slack_mask = data.slack_mask;
  if (model.has_head()) out.head_r = s.head_rvec();
  return out;
}
}  // namespace

bool is_runaway(const PlantModel& model, const PlantState& s) {
  const double angle_deg = rotation_angle(s.eye_in_head) * kDegPerRad;
  return !(angle_deg <= model.params().ranges.runaway_angle_deg);  // NaN counts as a runaway too
}

Trajectory simulate(Integrator& integrator, const PlantState& start, std::span<const Vec6> u,
                    std::span<const Vec3> tau_head, const Progress& progress) {
  const PlantModel& model = integrator.model();
  if (!tau_head.empty() && tau_head.size() != u.size())
    throw std::invalid_argument("simulate: head torques must be given for every command or for none");
  const double dt_ms = 1e3 * model.params().integrator.sample_time;
  const std::size_t n = u.size();
  Trajectory traj;
  traj.samples.reserve(n + 1);
  PlantData data;
  PlantState s = start;
  const Vec3 no_torque = Vec3::Zero();
  const std::size_t report_every = n / 20 + 1;

  for (std::size_t k = 0;; ++k) {
    const Vec6& uk = n == 0 ? Vec6::Zero().eval() : u[k < n ? k : n - 1];
    traj.samples.push_back(observe(model, s, uk, static_cast<double>(k) * dt_ms, data));
    if (traj.samples.back().slack()) ++traj.slack_samples;
    if (is_runaway(model, s)) {
      std::ostringstream msg;
      msg << "the eye left the configured range at t = " << static_cast<double>(k) * dt_ms << " ms: it turned "
          << rotation_angle(s.eye_in_head) * kDegPerRad << " deg from primary position, beyond ranges.runaway_angle_deg = "
          << model.params().ranges.runaway_angle_deg << " deg (a runaway)";
      traj.status = RunStatus::Runaway;
      traj.message = msg.str();
      break;
    }
    if (k == n) break;
    try {
      integrator.advance(s, u[k], tau_head.empty() ? no_torque : tau_head[k]);
    } catch (const std::runtime_error& e) {
      traj.status = RunStatus::Failed;
      traj.message = "the integration failed after t = " + std::to_string(static_cast<double>(k) * dt_ms) + " ms: " + e.what();
      break;
    }
    if (progress && (k + 1) % report_every == 0) progress(k + 1, n);
  }
  traj.final_state = s;
  return traj;
}

}  // namespace eyeplant
