#include "eyeplant/wire/service/convert.hpp"

#include <stdexcept>

namespace eyeplant::wire {

namespace {
eyeplant_interfaces_srv_dds__Vec3 vec_msg(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 vec_from(const eyeplant_interfaces_srv_dds__Vec3& v) { return Vec3(v.x, v.y, v.z); }

NamedMsg named(std::string_view name, double value) {
  NamedMsg n{};
  copy_string(n.name, std::string(name));
  n.value = value;
  return n;
}

std::vector<NamedMsg> weights_msg(const CostWeights& w) {
  std::vector<NamedMsg> v;
  for (const CostTermSpec& t : cost_terms()) v.push_back(named(t.name, w[t.term]));
  return v;
}

std::vector<NamedMsg> costs_msg(const Costs& c) {
  std::vector<NamedMsg> v;
  for (const CostTermSpec& t : cost_terms()) v.push_back(named(t.name, c[t.term]));
  return v;
}

// The values of the terms this side knows; a newer peer's other terms are left out.
template <class Seq, class Fn>
void read_named(const Seq& seq, Fn&& set) {
  each(seq, [&](const NamedMsg& n) {
    if (const std::optional<CostTerm> t = cost_term_named(read_string(n.name))) set(*t, n.value);
  });
}

Costs costs_from(const eyeplant_interfaces_srv_dds__Costs& m) {
  Costs c;
  read_named(m.terms, [&](CostTerm t, double v) { c[t] = v; });
  c.total = m.total;
  return c;
}

void bound(std::size_t n, std::size_t max, const std::string& what) {
  if (n > max)
    throw std::invalid_argument("a request holds at most " + std::to_string(max) + " " + what +
                                " (the wire's bound); this one has " + std::to_string(n));
}
}  // namespace

PlanRequestOut plan_request_msg(const PlanCall& c) {
  const PlanRequest& r = c.request;
  bound(r.durations_ms.size(), kMaxDurations, "candidate durations");
  if (c.planner.size() >= sizeof(PlanRequestMsg::planner))
    throw std::invalid_argument("a planner name has at most " + std::to_string(sizeof(PlanRequestMsg::planner) - 1) +
                                " characters on the wire ('" + c.planner + "' has " + std::to_string(c.planner.size()) +
                                ")");
  if (c.plant.size() > kMaxPlantConfig)
    throw std::invalid_argument("a plant configuration has at most " + std::to_string(kMaxPlantConfig) +
                                " characters on the wire (this one has " + std::to_string(c.plant.size()) + ")");
  PlanRequestOut out;
  out.durations.assign(r.durations_ms.begin(), r.durations_ms.end());
  for (const CostTermSpec& t : cost_terms())
    if (const auto& w = r.weights.lambda[static_cast<int>(t.term)]) out.weights.push_back(named(t.name, *w));
  PlanRequestMsg& m = out.msg;
  m.header = c.header;
  copy_string(m.planner, c.planner);
  m.start = vec_msg(r.start);
  m.goal = vec_msg(r.goal);
  m.goal_kind = r.goal_kind == GoalKind::Gaze ? eyeplant_interfaces_srv_dds__GOAL_GAZE
                                              : eyeplant_interfaces_srv_dds__GOAL_ORIENTATION;
  point(m.durations_ms, out.durations);
  m.hold_ms = r.execution.hold_ms;
  point(m.weights, out.weights);
  m.has_beta = r.weights.beta.has_value();
  m.beta = r.weights.beta.value_or(0.0);
  m.has_window = r.weights.window.has_value();
  m.window = r.weights.window.value_or(0);
  copy_string(m.plant, c.plant);
  m.noise_seed = r.execution.noise_seed;
  m.feedback_gains = r.feedback_gains;
  return out;
}

PlanCall plan_call_from(const PlanRequestMsg& m) {
  PlanCall c;
  c.header = m.header;
  c.planner = read_string(m.planner);
  PlanRequest& r = c.request;
  r.start = vec_from(m.start);
  r.goal = vec_from(m.goal);
  if (m.goal_kind == eyeplant_interfaces_srv_dds__GOAL_GAZE)
    r.goal_kind = GoalKind::Gaze;
  else if (m.goal_kind != eyeplant_interfaces_srv_dds__GOAL_ORIENTATION)
    c.refusal = "unknown goal kind " + std::to_string(m.goal_kind) +
                " (GOAL_ORIENTATION = 0, a 3D goal; GOAL_GAZE = 1, a 2D goal)";
  each(m.durations_ms, [&](int32_t d) { r.durations_ms.push_back(d); });
  r.execution.hold_ms = m.hold_ms;
  auto set = [&](const std::string& name, double value) {
    try {
      r.weights.set(name, value);
    } catch (const std::invalid_argument& e) {
      if (c.refusal.empty()) c.refusal = e.what();
    }
  };
  each(m.weights, [&](const NamedMsg& n) {
    const std::string name = read_string(n.name);
    if (cost_term_named(name))
      set(name, n.value);
    else if (c.refusal.empty())
      c.refusal = "unknown cost term '" + name + "' (the terms are " + cost_term_names() + ")";
  });
  if (m.has_beta) set("beta", m.beta);
  if (m.has_window) set("window", m.window);
  c.plant = read_string(m.plant);
  r.execution.noise_seed = m.noise_seed;
  r.feedback_gains = m.feedback_gains;
  return c;
}

PlanReplyOut plan_error_msg(const Header& h, ReplyStatus status, const std::string& message,
                            const std::string& server_id) {
  PlanReplyOut out;
  out.msg.header = h;
  out.msg.status = static_cast<int32_t>(status);
  copy_string(out.msg.message, message);
  copy_string(out.msg.server_id, server_id);
  return out;
}

PlanReplyOut plan_reply_msg(const Header& h, const Saccade& s, const std::string& server_id) {
  PlanReplyOut out = plan_error_msg(h, reply_status(s.status), s.message, server_id);
  PlanReplyMsg& m = out.msg;
  const Plan& p = s.plan;
  const SaccadeMetrics& x = s.execution.metrics;
  m.duration_ms = p.duration_ms;
  m.final_error_deg = x.final_error_deg;
  m.final_rotation_error_deg = x.final_rotation_error_deg;
  m.peak_velocity_deg_s = x.peak_velocity_deg_s;
  m.slack = x.slack;
  m.slack_samples = x.slack_samples;
  m.settles = x.settles;
  m.drift_deg = x.drift_deg;
  m.prediction_error_deg = s.prediction_error_deg;
  m.plan_time_ms = p.plan_time_ms;
  out.weights = weights_msg(p.weights);
  point(m.weights, out.weights);
  m.beta = p.weights.beta;
  m.window = p.weights.window;
  out.costs = costs_msg(p.costs);
  point(m.costs.terms, out.costs);
  m.costs.total = p.costs.total;
  const std::size_t sweep = std::min(p.sweep.size(), kMaxSweep);  // the request's durations are bounded the same
  out.sweep_terms.reserve(sweep);
  for (std::size_t i = 0; i < sweep; ++i) {
    out.sweep_terms.push_back(costs_msg(p.sweep[i].costs));
    DurationCostMsg d{};
    d.duration_ms = p.sweep[i].duration_ms;
    point(d.costs.terms, out.sweep_terms.back());
    d.costs.total = p.sweep[i].costs.total;
    out.sweep.push_back(d);
  }
  point(m.sweep, out.sweep);
  m.rest_start = motor_msg(p.rest_start);
  m.rest_goal = motor_msg(p.rest_goal);
  m.planned_goal = vec_msg(p.goal);
  for (const Vec6& u : p.commands) out.commands.push_back(motor_msg(u));
  for (const Sample& x2 : s.execution.trajectory.samples) out.trajectory.push_back(state_msg(x2));
  out.commands.resize(
      std::min(out.commands.size(), kMaxPlanCommands));  // validated plans stay far below (D + hold <= 3001 ms)
  out.trajectory.resize(std::min(out.trajectory.size(), kMaxPlanCommands + 1));
  point(m.commands, out.commands);
  point(m.trajectory, out.trajectory);
  const auto& samples = s.execution.trajectory.samples;
  for (std::size_t k = 0; k < std::min(s.gains.size(), out.commands.size()) && k < samples.size(); ++k)
    out.gains.push_back(feedback_msg({samples[k].r, samples[k].omega}, s.gains[k]));
  point(m.gains, out.gains);
  return out;
}

PlanAnswer plan_answer_from(const PlanReplyMsg& m) {
  PlanAnswer a;
  a.header = m.header;
  a.status = reply_status_from(m.status);
  a.server_id = read_string(m.server_id);
  Saccade& s = a.saccade;
  s.status = plan_status(a.status);
  s.message = read_string(m.message);
  Plan& p = s.plan;
  p.status = s.status;
  p.message = s.message;
  p.duration_ms = m.duration_ms;
  p.plan_time_ms = m.plan_time_ms;
  read_named(m.weights, [&](CostTerm t, double v) { p.weights[t] = v; });
  p.weights.beta = m.beta;
  p.weights.window = m.window;
  p.costs = costs_from(m.costs);
  each(m.sweep, [&](const DurationCostMsg& d) { p.sweep.push_back({d.duration_ms, costs_from(d.costs)}); });
  p.rest_start = motor_from(m.rest_start);
  p.rest_goal = motor_from(m.rest_goal);
  p.goal = vec_from(m.planned_goal);
  each(m.commands, [&](const MotorMsg& u) { p.commands.push_back(motor_from(u)); });
  each(m.gains, [&](const FeedbackMsg& g) { s.gains.push_back(feedback_gain_from(g)); });
  SaccadeMetrics& x = s.execution.metrics;
  x.final_error_deg = m.final_error_deg;
  x.final_rotation_error_deg = m.final_rotation_error_deg;
  x.peak_velocity_deg_s = m.peak_velocity_deg_s;
  x.slack = m.slack;
  x.slack_samples = m.slack_samples;
  x.settles = m.settles;
  x.drift_deg = m.drift_deg;
  s.prediction_error_deg = m.prediction_error_deg;
  each(m.trajectory, [&](const StateMsg& st) { s.execution.trajectory.samples.push_back(sample_from(st)); });
  s.execution.trajectory.slack_samples = m.slack_samples;
  return a;
}

StepRequestOut step_request_msg(const StepCall& c) {
  bound(c.commands.size(), kMaxStepCommands, "commands per step request");
  bound(c.feedback.size(), kMaxStepCommands, "feedback points per step request");
  if (c.plant.size() > kMaxPlantConfig)
    throw std::invalid_argument("a plant configuration has at most " + std::to_string(kMaxPlantConfig) +
                                " characters on the wire");
  StepRequestOut out;
  for (const Vec6& u : c.commands) out.commands.push_back(motor_msg(u));
  StepRequestMsg& m = out.msg;
  m.header = c.header;
  m.session = c.session;
  m.surrogate = c.surrogate;
  m.initial_rvec = vec_msg(c.initial);
  point(m.commands, out.commands);
  copy_string(m.plant, c.plant);
  m.noise_seed = c.noise_seed;
  for (const TrackingPoint& f : c.feedback) out.feedback.push_back(feedback_msg(f.planned, f.k));
  point(m.feedback, out.feedback);
  return out;
}

StepCall step_call_from(const StepRequestMsg& m) {
  StepCall c;
  c.header = m.header;
  c.session = m.session;
  c.surrogate = m.surrogate;
  c.initial = vec_from(m.initial_rvec);
  c.commands.reserve(m.commands._length);
  each(m.commands, [&](const MotorMsg& u) { c.commands.push_back(motor_from(u)); });
  c.plant = read_string(m.plant);
  c.noise_seed = m.noise_seed;
  each(m.feedback, [&](const FeedbackMsg& f) {
    c.feedback.push_back({feedback_state_from(f), feedback_gain_from(f)});
  });
  return c;
}

StepReplyOut step_reply_msg(const StepAnswer& a) {
  StepReplyOut out;
  StepReplyMsg& m = out.msg;
  m.header = a.header;
  m.status = static_cast<int32_t>(a.status);
  copy_string(m.message, a.message);
  copy_string(m.server_id, a.server_id);
  m.session = a.session;
  m.surrogate = a.surrogate;
  for (const Sample& s : a.states) out.states.push_back(state_msg(s));
  point(m.states, out.states);
  m.feedback_steps = a.feedback_steps;
  m.feedback_clips = a.feedback_clips;
  return out;
}

StepAnswer step_answer_from(const StepReplyMsg& m) {
  StepAnswer a;
  a.header = m.header;
  a.status = reply_status_from(m.status);
  a.message = read_string(m.message);
  a.server_id = read_string(m.server_id);
  a.session = m.session;
  a.surrogate = m.surrogate;
  each(m.states, [&](const StateMsg& s) { a.states.push_back(sample_from(s)); });
  a.feedback_steps = m.feedback_steps;
  a.feedback_clips = m.feedback_clips;
  return a;
}

namespace {
template <class Msg>
StatusOf<Msg> status_of(const ServerInfo& s) {
  StatusOf<Msg> out;
  Msg& m = out.msg;
  copy_string(m.server_id, s.id);
  copy_string(m.version, s.version);
  copy_string(m.partition, s.partition);
  copy_string(m.plant_hash, s.plant_hash);
  copy_string(m.surrogate_hash, s.surrogate_hash);
  copy_string(m.capabilities, s.capabilities);
  m.workers = s.workers;
  m.queued = s.queued;
  m.in_flight = s.in_flight;
  m.served = s.served;
  m.sessions = s.sessions;
  m.clients = s.clients;
  for (std::size_t i = 0; i < std::min(s.plants.size(), kMaxPlantsHeld); ++i) {
    eyeplant_interfaces_srv_dds__PlantHeld h{};
    copy_string(h.plant_hash, s.plants[i].plant_hash);
    h.surrogate = s.plants[i].surrogate;
    out.plants.push_back(h);
  }
  point(m.plants, out.plants);
  return out;
}
}  // namespace

StatusOut status_msg(const ServerInfo& s) { return status_of<StatusMsg>(s); }
RosStatusOut ros_status_msg(const ServerInfo& s) { return status_of<RosStatusMsg>(s); }

ServerInfo server_info_from(const StatusMsg& m) {
  ServerInfo s{read_string(m.server_id),
               read_string(m.version),
               read_string(m.partition),
               read_string(m.plant_hash),
               read_string(m.surrogate_hash),
               read_string(m.capabilities),
               m.workers,
               m.queued,
               m.in_flight,
               m.served,
               m.sessions,
               m.clients,
               {}};
  each(m.plants, [&](const eyeplant_interfaces_srv_dds__PlantHeld& h) {
    s.plants.push_back({read_string(h.plant_hash), h.surrogate});
  });
  return s;
}

}  // namespace eyeplant::wire
