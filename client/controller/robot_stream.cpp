#include "controller/robot_stream.hpp"

#include <random>
#include <stdexcept>

#include "eyeplant/common/clock.hpp"

namespace eyeplant::controller {

namespace {
using wire::Entity;
using wire::Qos;
}  // namespace

RobotStream::RobotStream(dds_domainid_t domain, const std::string& dds_config)
    : participant_(domain, dds_config), topics_(participant_.get()) {
  // sequence numbers and trajectory ids from a random start, so that a state's command_sequence names a command
  // of this process only (not the previous controller's); within 30 bits, as the serial frame carries 32
  std::random_device seed;
  next_sequence_ = (seed() & 0x3fffffffu) + 1;
  next_trajectory_ = (seed() & 0x3fffffffu) + 1;
  Qos stream, states_q, status_q, control_q;
  wire::set_stream_qos(stream.get());
  // the states' reader keeps what arrives between two takes of the receiving thread (a thread kept from running a
  // few periods on a loaded machine would otherwise lose all but the newest)
  wire::set_stream_qos(states_q.get());
  dds_qset_history(states_q.get(), DDS_HISTORY_KEEP_LAST, 256);
  wire::set_robot_status_qos(status_q.get(), 2000);
  wire::set_robot_control_qos(control_q.get());
  const dds_entity_t p = participant_.get();
  cmd_writer_ = {p, topics_.command, stream, "creating the motor-command writer"};
  state_reader_ = {p, topics_.state, states_q, "creating the eye-state reader"};
  status_reader_ = {p, topics_.status, status_q, "creating the robot-status reader"};
  control_writer_ = {p, topics_.control, control_q, "creating the robot-control writer"};
  traj_writer_ = {p, topics_.trajectory, control_q, "creating the trajectory writer"};
  waitset_ = Entity(dds_create_waitset(p), "creating a waitset");
  guard_ = Entity(dds_create_guardcondition(p), "creating a guard condition");
  read_cond_ = Entity(dds_create_readcondition(state_reader_.get(), DDS_ANY_STATE), "creating a read condition");
  wire::check(dds_waitset_attach(waitset_.get(), read_cond_.get(), 0), "attaching the state reader");
  wire::check(dds_waitset_attach(waitset_.get(), guard_.get(), 1), "attaching the guard");
  receiver_ = std::thread([this] { receive_loop(); });
}

RobotStream::~RobotStream() {
  stop_ = true;
  dds_set_guardcondition(guard_.get(), true);
  if (receiver_.joinable()) receiver_.join();
}

void RobotStream::receive_loop() {
  while (!stop_) {
    dds_waitset_wait(waitset_.get(), nullptr, 0, DDS_MSECS(100));
    state_reader_.take_each([&](const wire::EyeStateMsg& m, const dds_sample_info_t& info) {
      if (!info.valid_data) return;
      MeasuredState s;
      static_cast<wire::EyeState&>(s) = wire::eye_state_from(m);
      s.received_ns = wire::now_ns();
      std::lock_guard lock(mu_);
      states_.push_back(s);
      recent_stamps_[recent_count_++ % recent_stamps_.size()] = s.stamp_ns;
    });
  }
}

std::optional<wire::RobotStatusInfo> RobotStream::status() {
  // keep last 1, transient local: read (not take) the newest
  const std::optional<wire::RobotStatusMsg> m = status_reader_.read_newest();
  if (!m) return std::nullopt;
  return wire::robot_status_from(*m);
}

wire::RobotStatusInfo RobotStream::wait_for_bridge(std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto st = status();
    if (st && wire::matched_readers(cmd_writer_.get()) > 0 && wire::matched_readers(control_writer_.get()) > 0 &&
        wire::matched_readers(traj_writer_.get()) > 0)
      return *st;
    if (std::chrono::steady_clock::now() > until)
      throw std::runtime_error("no robot bridge answered within " + std::to_string(timeout.count()) +
                               " ms (is `eyeplant bridge` running in this DDS domain?)");
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

std::vector<SentCommand> RobotStream::send_trajectory(std::span<const Vec6> points,
                                                      std::span<const wire::MotorTrajectory::Feedback> feedback,
                                                      std::chrono::milliseconds lead, double period_ms) {
  wire::MotorTrajectory t;
  t.id = next_trajectory_++;
  t.first_sequence = next_sequence_;
  t.stamp_ns = wire::now_ns();
  t.lead_ms = static_cast<int32_t>(lead.count());
  t.period_ms = period_ms;
  t.points.assign(points.begin(), points.end());
  t.feedback.assign(feedback.begin(), feedback.end());
  const wire::MotorTrajectoryOut out = wire::motor_trajectory_msg(t);
  wire::check(traj_writer_.write(out.msg), "sending a trajectory");
  std::vector<SentCommand> sent(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) sent[k] = {t.first_sequence + k, t.stamp_ns, 0, 0};
  next_sequence_ += points.size();
  last_trajectory_ = t.id;
  return sent;
}

wire::RobotStatusInfo RobotStream::wait_for_trajectory(std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto st = status();
    if (st && st->trajectory_id == last_trajectory_ && st->trajectory_state != wire::TrajectoryState::Waiting &&
        st->trajectory_state != wire::TrajectoryState::Playing && st->trajectory_state != wire::TrajectoryState::None)
      return *st;
    if (std::chrono::steady_clock::now() > until)
      throw std::runtime_error("the bridge did not finish trajectory " + std::to_string(last_trajectory_) + " within " +
                               std::to_string(timeout.count()) + " ms");
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

std::vector<SentCommand> RobotStream::stream(std::span<const Vec6> u, std::chrono::microseconds period) {
  std::vector<SentCommand> sent;
  sent.reserve(u.size());
  tighten_timer_slack();
  const std::int64_t p = std::chrono::duration_cast<std::chrono::nanoseconds>(period).count();
  std::int64_t next = mono_ns() + p;
  {
    std::lock_guard lock(mu_);
    if (recent_count_ >= recent_stamps_.size()) {
      // the bridge ticks where its stamps fall earliest within a period (the least delayed of the recent ones)
      std::int64_t tick_phase = p;
      for (std::int64_t t : recent_stamps_) tick_phase = std::min(tick_phase, t % p);
      const std::int64_t offset = wire::now_ns() - mono_ns();  // realtime - monotonic
      const std::int64_t phase_now = (next + offset) % p;
      next += ((tick_phase + p / 2 - phase_now) % p + p) % p;
    }
  }
  for (const Vec6& x : u) {
    sleep_until_mono_ns(next);
    SentCommand s;
    s.scheduled_ns = next;
    s.sent_mono_ns = mono_ns();
    s.sequence = next_sequence_++;
    s.stamp_ns = wire::now_ns();
    const wire::MotorCommandMsg msg = wire::motor_command_msg(s.sequence, s.stamp_ns, x);
    wire::check(cmd_writer_.write(msg), "writing a motor command");
    sent.push_back(s);
    next += p;
  }
  return sent;
}

void RobotStream::control(wire::RobotControl command) {
  const wire::RobotControlMsg msg = wire::robot_control_msg(command, control_sequence_++, wire::now_ns());
  wire::check(control_writer_.write(msg), "writing a robot control command");
}

std::vector<MeasuredState> RobotStream::take_states() {
  std::lock_guard lock(mu_);
  std::vector<MeasuredState> out;
  out.swap(states_);
  return out;
}

}  // namespace eyeplant::controller
