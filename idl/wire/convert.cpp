#include "wire/convert.hpp"

namespace eyeplant::wire {

namespace {
eyeplant_srv_dds__Vec3 vec_msg(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 vec_from(const eyeplant_srv_dds__Vec3& v) { return Vec3(v.x, v.y, v.z); }
}  // namespace

MotorMsg motor_msg(const Vec6& u) {
  MotorMsg m;
  for (int i = 0; i < 6; ++i) m.u[i] = u(i);
  return m;
}

Vec6 motor_from(const MotorMsg& m) { return Eigen::Map<const Vec6>(m.u); }

StateMsg state_msg(const Sample& s) {
  StateMsg m{};
  m.t_ms = s.t_ms;
  for (int i = 0; i < 3; ++i) m.r[i] = s.r(i), m.w[i] = s.omega(i);
  for (int i = 0; i < 6; ++i) m.tension[i] = s.tension(i);
  m.slack = s.slack();
  return m;
}

Sample sample_from(const StateMsg& m) {
  Sample s;
  s.t_ms = m.t_ms;
  s.r = Vec3(m.r[0], m.r[1], m.r[2]);
  s.omega = Vec3(m.w[0], m.w[1], m.w[2]);
  for (int i = 0; i < 6; ++i) {
    s.tension(i) = m.tension[i];
    if (m.slack && m.tension[i] == 0.0) s.slack_mask = static_cast<std::uint8_t>(s.slack_mask | (1u << i));
  }
  if (m.slack && s.slack_mask == 0) s.slack_mask = 1;
  return s;
}

int32_t status_code(PlanStatus s) {
  switch (s) {
    case PlanStatus::Ok: return eyeplant_srv_dds__STATUS_OK;
    case PlanStatus::InvalidRequest: return eyeplant_srv_dds__STATUS_INVALID_REQUEST;
    case PlanStatus::Unreachable: return eyeplant_srv_dds__STATUS_UNREACHABLE;
    case PlanStatus::SolverFailed: return eyeplant_srv_dds__STATUS_SOLVER_FAILED;
  }
  return eyeplant_srv_dds__STATUS_INTERNAL_ERROR;
}

PlanStatus plan_status_from(int32_t code) {
  switch (code) {
    case eyeplant_srv_dds__STATUS_OK: return PlanStatus::Ok;
    case eyeplant_srv_dds__STATUS_INVALID_REQUEST: return PlanStatus::InvalidRequest;
    case eyeplant_srv_dds__STATUS_UNREACHABLE: return PlanStatus::Unreachable;
    default: return PlanStatus::SolverFailed;
  }
}

PlanRequestOut plan_request_msg(const PlanRequest& r, const std::string& planner, const Header& h) {
  PlanRequestOut out;
  out.durations.assign(r.durations_ms.begin(), r.durations_ms.end());
  PlanRequestMsg& m = out.msg;
  m.header = h;
  copy_string(m.planner, planner);
  m.start = vec_msg(r.start);
  m.goal = vec_msg(r.goal);
  m.durations_ms._length = m.durations_ms._maximum = static_cast<uint32_t>(out.durations.size());
  m.durations_ms._buffer = out.durations.empty() ? nullptr : out.durations.data();
  m.durations_ms._release = false;
  m.hold_ms = r.hold_ms;
  m.has_weights = r.weights.has_value();
  if (r.weights) {
    const CostWeights& w = *r.weights;
    m.weights = {w.duration, w.accuracy, w.energy, w.equilibrium, w.last_input, w.beta, w.window};
  }
  return out;
}

PlanRequest plan_request_from(const PlanRequestMsg& m) {
  PlanRequest r;
  r.start = vec_from(m.start);
  r.goal = vec_from(m.goal);
  for (uint32_t i = 0; i < m.durations_ms._length; ++i) r.durations_ms.push_back(m.durations_ms._buffer[i]);
  r.hold_ms = m.hold_ms;
  if (m.has_weights) {
    CostWeights w;
    w.duration = m.weights.duration;
    w.accuracy = m.weights.accuracy;
    w.energy = m.weights.energy;
    w.equilibrium = m.weights.equilibrium;
    w.last_input = m.weights.last_input;
    w.beta = m.weights.beta;
    w.window = m.weights.window;
    r.weights = w;
  }
  return r;
}

PlanReplyOut plan_error_msg(const Header& h, int32_t status, const std::string& message, const std::string& server_id) {
  PlanReplyOut out;
  out.msg.header = h;
  out.msg.status = status;
  copy_string(out.msg.message, message);
  copy_string(out.msg.server_id, server_id);
  return out;
}

PlanReplyOut plan_reply_msg(const PlanResult& r, const Header& h, const std::string& server_id) {
  PlanReplyOut out = plan_error_msg(h, status_code(r.status), r.message, server_id);
  PlanReplyMsg& m = out.msg;
  const SaccadeMetrics& x = r.execution.metrics;
  m.duration_ms = r.duration_ms;
  m.final_error_deg = x.final_error_deg;
  m.final_rotation_error_deg = x.final_rotation_error_deg;
  m.peak_velocity_deg_s = x.peak_velocity_deg_s;
  m.slack = x.slack;
  m.slack_samples = x.slack_samples;
  m.settles = x.settles;
  m.drift_deg = x.drift_deg;
  m.prediction_error_deg = r.prediction_error_deg;
  m.plan_time_ms = r.plan_time_ms;
  m.costs = {r.costs.duration, r.costs.accuracy, r.costs.energy, r.costs.equilibrium, r.costs.last_input, r.costs.total};
  m.rest_start = motor_msg(r.rest_start);
  m.rest_goal = motor_msg(r.rest_goal);
  for (const Vec6& u : r.commands) out.commands.push_back(motor_msg(u));
  for (const Sample& s : r.execution.trajectory.samples) out.trajectory.push_back(state_msg(s));
  out.commands.resize(std::min<std::size_t>(out.commands.size(), 4096));  // the type's bounds; plans stay far below
  out.trajectory.resize(std::min<std::size_t>(out.trajectory.size(), 4097));
  m.commands = {static_cast<uint32_t>(out.commands.size()), static_cast<uint32_t>(out.commands.size()),
                out.commands.empty() ? nullptr : out.commands.data(), false};
  m.trajectory = {static_cast<uint32_t>(out.trajectory.size()), static_cast<uint32_t>(out.trajectory.size()),
                  out.trajectory.empty() ? nullptr : out.trajectory.data(), false};
  return out;
}

PlanResult plan_result_from(const PlanReplyMsg& m) {
  PlanResult r;
  r.status = plan_status_from(m.status);
  r.message = read_string(m.message);
  r.duration_ms = m.duration_ms;
  SaccadeMetrics& x = r.execution.metrics;
  x.final_error_deg = m.final_error_deg;
  x.final_rotation_error_deg = m.final_rotation_error_deg;
  x.peak_velocity_deg_s = m.peak_velocity_deg_s;
  x.slack = m.slack;
  x.slack_samples = m.slack_samples;
  x.settles = m.settles;
  x.drift_deg = m.drift_deg;
  r.prediction_error_deg = m.prediction_error_deg;
  r.plan_time_ms = m.plan_time_ms;
  r.costs = {m.costs.duration, m.costs.accuracy, m.costs.energy, m.costs.equilibrium, m.costs.last_input, m.costs.total};
  r.rest_start = motor_from(m.rest_start);
  r.rest_goal = motor_from(m.rest_goal);
  for (uint32_t i = 0; i < m.commands._length; ++i) r.commands.push_back(motor_from(m.commands._buffer[i]));
  for (uint32_t i = 0; i < m.trajectory._length; ++i) r.execution.trajectory.samples.push_back(sample_from(m.trajectory._buffer[i]));
  r.execution.trajectory.slack_samples = m.slack_samples;
  return r;
}

}  // namespace eyeplant::wire
