#include "eyeplant/wire/fields.hpp"

namespace eyeplant::wire {

FeedbackMsg feedback_msg(const TrackedState& planned, const TrackingGain& k) {
  FeedbackMsg m{};
  for (int i = 0; i < 3; ++i) {
    m.r[i] = planned.r(i);
    m.w[i] = planned.w(i);
  }
  Eigen::Map<Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(m.k) = k;
  return m;
}

TrackedState feedback_state_from(const FeedbackMsg& m) {
  return {Vec3(m.r[0], m.r[1], m.r[2]), Vec3(m.w[0], m.w[1], m.w[2])};
}

TrackingGain feedback_gain_from(const FeedbackMsg& m) {
  return Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(m.k);
}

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

}  // namespace eyeplant::wire
