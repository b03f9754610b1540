#include "eyeplant/execution/saccade.hpp"

#include <stdexcept>
#include <string>

#include "eyeplant/integrate/integrator.hpp"
#include "eyeplant/sim/motor_noise.hpp"

namespace eyeplant {

Saccade join(Plan plan, Execution execution) {
  Saccade s;
  s.plan = std::move(plan);
  s.execution = std::move(execution);
  s.status = s.plan.status;
  s.message = s.plan.message;
  const Trajectory& run = s.execution.trajectory;
  if (!s.plan.ok()) return s;
  if (s.plan.predicted_at < run.samples.size())
    s.prediction_error_deg = rotation_between_deg(s.plan.predicted_end, run.samples[s.plan.predicted_at].r);
  if (!run.ok()) {
    s.status = run.status == RunStatus::Failed ? PlanStatus::SolverFailed : PlanStatus::OutOfRange;
    s.message = "the run of the plan stopped: " + run.message;
  }
  return s;
}

Execution execute_plan(const PlantModel& model, const PlanRequest& req, const Plan& plan) {
  auto integrator = make_integrator(model);
  const MotorNoiseParams& noise = model.params().motor_noise;
  if (!noise.on()) return execute(*integrator, req.start, req.goal, plan.commands);
  // the noisy motors deliver the plan's commands around the start's pretension (each request its own draw)
  std::vector<Vec6> delivered = noisy_commands(plan.commands, plan.rest_start, noise,
                                               1e3 * model.params().integrator.sample_time, req.execution.noise_seed);
  Execution e = execute(*integrator, req.start, req.goal, delivered);
  e.applied = std::move(delivered);
  return e;
}

std::vector<TrackingGain> feedback_gains(const PlantModel& model, const Saccade& s) {
  std::vector<TrackedState> states;
  states.reserve(s.execution.trajectory.samples.size());
  for (const Sample& x : s.execution.trajectory.samples) states.push_back({x.r, x.omega});
  return tracking_gains(model, states, s.plan.commands);
}

Saccade plan_and_execute(PlannerSet& set, const std::string& planner_name, const PlanRequest& request) {
  return plan_and_execute(set.planner(planner_name), set.model(), request);
}

Saccade plan_and_execute(const Planner& planner, const PlantModel& model, const PlanRequest& req) {
  Plan plan = planner.plan(req);
  if (!plan.ok()) return join(std::move(plan), {});
  Execution run = execute_plan(model, req, plan);
  Saccade s = join(std::move(plan), std::move(run));
  if (req.feedback_gains && s.ok()) s.gains = feedback_gains(model, s);
  return s;
}

std::vector<TrackingPoint> tracking_points(const Saccade& s) {
  const auto& samples = s.execution.trajectory.samples;
  const std::size_t n = s.plan.commands.size();
  if (s.gains.size() != n || samples.size() < n)
    throw std::invalid_argument("the plan carries " + std::to_string(s.gains.size()) + " feedback gains for " +
                                std::to_string(n) + " commands (ask with feedback_gains)");
  std::vector<TrackingPoint> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = {{samples[i].r, samples[i].omega}, s.gains[i]};
  return out;
}

}  // namespace eyeplant
