#include "eyeplant/sim/simulation.hpp"

#include <cstdio>
#include <stdexcept>

#include "eyeplant/plant/plant_ranges.hpp"

namespace eyeplant {

namespace {
std::string ms(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", t);
  return buf;
}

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

Trajectory simulate(Integrator& integrator, const PlantState& start, std::span<const Vec6> u,
                    std::span<const Vec3> tau_head, const Progress& progress, const CommandLaw& law) {
  const PlantModel& model = integrator.model();
  if (!tau_head.empty() && tau_head.size() != u.size())
    throw std::invalid_argument("simulate: head torques must be given for every command or for none");
  const double dt_ms = 1e3 * model.params().integrator.sample_time;
  const std::size_t n = u.size();
  Trajectory traj;
  traj.samples.reserve(n + 1);
  PlantData data;
  PlantState s = start, last_in_range = start;
  const Vec3 no_torque = Vec3::Zero();
  const std::size_t report_every = n / 20 + 1;

  for (std::size_t k = 0;; ++k) {
    Vec6 uk = n == 0 ? Vec6::Zero().eval() : u[k < n ? k : n - 1];
    if (std::string why = state_range_violation(model.params().ranges, s, static_cast<double>(k) * dt_ms);
        !why.empty()) {
      // a finite state beyond the range is kept, to show where the eye went; a non-finite one is not
      if (s.to_vector().allFinite())
        traj.samples.push_back(observe(model, s, uk, static_cast<double>(k) * dt_ms, data));
      traj.status = RunStatus::Runaway;
      traj.message = std::move(why);
      break;
    }
    last_in_range = s;
    if (law && k < n) uk = law(k, s, u[k]);
    traj.samples.push_back(observe(model, s, uk, static_cast<double>(k) * dt_ms, data));
    if (traj.samples.back().slack()) ++traj.slack_samples;
    if (k == n) break;
    if (std::string why = command_range_violation(model.params().ranges, uk); !why.empty()) {
      traj.status = RunStatus::CommandOutOfRange;
      traj.message = "at t = " + ms(static_cast<double>(k) * dt_ms) + " ms " + why;
      break;
    }
    try {
      integrator.advance(s, uk, tau_head.empty() ? no_torque : tau_head[k]);
    } catch (const std::runtime_error& e) {
      traj.status = RunStatus::Failed;
      traj.message = "the integration failed after t = " + ms(static_cast<double>(k) * dt_ms) + " ms: " + e.what();
      break;
    }
    if (progress && (k + 1) % report_every == 0) progress(k + 1, n);
  }
  traj.final_state = last_in_range;
  return traj;
}

}  // namespace eyeplant
