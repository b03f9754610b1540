#include "bridge/bridge.hpp"

#include <sched.h>
#include <spdlog/spdlog.h>
#include <sys/mman.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <vector>

#include "bridge/clock.hpp"
#include "bridge/transport.hpp"
#include "pretension/pretension.hpp"
#include "wire/reader_writer.hpp"
#include "wire/robot_convert.hpp"

namespace eyeplant::bridge {

const char* const kRecordHeader =
    "tick,t_ms,mode,cmd_seq,cmd_u_IR,cmd_u_MR,cmd_u_SR,cmd_u_LR,cmd_u_IO,cmd_u_SO,out_u_IR,out_u_MR,out_u_SR,out_u_LR,"
    "out_u_IO,out_u_SO,"
    "state_seq,robot_t_ms,r_x,r_y,r_z,w_x,w_y,w_z,motor_IR,motor_MR,motor_SR,motor_LR,motor_IO,motor_SO,T_IR,T_MR,T_SR,"
    "T_LR,T_IO,T_SO,"
    "applied_seq";

void append_recording_row(std::string& row, std::uint64_t tick, double t_ms, std::optional<RobotMode> mode,
                          const RecordedCommand* cmd, const Vec6& out, std::uint64_t state_seq,
                          const RobotMeasurement* m) {
  char buf[64];
  auto put = [&](const char* fmt, auto v) {
    std::snprintf(buf, sizeof buf, fmt, v);
    row += buf;
  };
  put("%llu", static_cast<unsigned long long>(tick));
  put(",%.3f,", t_ms);
  if (mode) put("%d", static_cast<int>(*mode));
  row += ',';
  if (cmd) {
    put("%llu", static_cast<unsigned long long>(cmd->sequence));
    for (int i = 0; i < kCables; ++i) put(",%.10g", cmd->u(i));
  } else {
    row += ",,,,,,";
  }
  for (int i = 0; i < kCables; ++i) put(",%.10g", out(i));
  if (!m) {
    row += ",,,,,,,,,,,,,,,,,,,,,\n";
    return;
  }
  put(",%llu", static_cast<unsigned long long>(state_seq));
  put(",%.3f", m->t_ms);
  for (int i = 0; i < 3; ++i) put(",%.12g", m->r(i));
  for (int i = 0; i < 3; ++i) put(",%.12g", m->w(i));
  for (int i = 0; i < kCables; ++i) put(",%.10g", m->motor(i));
  for (int i = 0; i < kCables; ++i) put(",%.10g", m->tension(i));
  put(",%llu\n", static_cast<unsigned long long>(m->command_sequence));
}

namespace {
using wire::Entity;
using wire::Qos;

void try_realtime() {
  sched_param p{};
  p.sched_priority = 50;
  if (sched_setscheduler(0, SCHED_FIFO, &p) != 0 || mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
    spdlog::warn(
        "--realtime: SCHED_FIFO or mlockall refused (needs CAP_SYS_NICE / CAP_IPC_LOCK); running at normal priority");
}

class Recorder {
 public:
  explicit Recorder(const std::string& path) {
    if (path.empty()) return;
    f_ = std::fopen(path.c_str(), "w");
    if (!f_) throw std::runtime_error("cannot write the recording '" + path + "'");
    std::setvbuf(f_, nullptr, _IOFBF, 1 << 20);
    std::fprintf(f_, "%s\n", kRecordHeader);
  }
  ~Recorder() {
    if (f_) std::fclose(f_);
  }
  explicit operator bool() const { return f_ != nullptr; }
  void row(std::uint64_t tick, double t_ms, RobotMode mode, const wire::MotorCommandMsg* cmd, const Vec6& out,
           std::uint64_t state_seq, const RobotMeasurement* m) {
    line_.clear();
    if (cmd) cmd_.sequence = cmd->sequence_number, cmd_.u = Eigen::Map<const Vec6>(cmd->u);
    append_recording_row(line_, tick, t_ms, mode, cmd ? &cmd_ : nullptr, out, state_seq, m);
    std::fwrite(line_.data(), 1, line_.size(), f_);
  }

 private:
  std::FILE* f_ = nullptr;
  std::string line_;  // reused: no allocation per period once it has grown
  RecordedCommand cmd_;
};

struct Counters {
  std::uint64_t ticks = 0, received = 0, missed = 0, late = 0, states = 0, states_missed = 0, overruns = 0;
};

// One bridge between the robot streams and a robot: set up once, then one step() per period.
class BridgeLoop {
 public:
  BridgeLoop(const PlantModel& model, const BridgeOptions& o)
      : o_(o),
        limits_(limits_for(model, o)),
        hold_(PretensionSolver(model).solve(Vec3::Zero()).u),  // the pretension hold at primary position
        safety_(limits_, hold_),
        feedback_(feedback_limits(o.feedback, limits_)),
        robot_(make_transport(o.robot, model, o.emulated, hold_)),
        rec_(o.record),
        participant_(o.domain, o.dds_config),
        topics_(participant_.get()) {
    Qos stream, status_q, control_q;
    wire::set_stream_qos(stream.get());
    wire::set_robot_status_qos(status_q.get(), 2000);
    wire::set_robot_control_qos(control_q.get());
    const dds_entity_t p = participant_.get();
    cmd_reader_ = {p, topics_.command.get(), stream, "creating the motor-command reader"};
    state_writer_ = {p, topics_.state.get(), stream, "creating the eye-state writer"};
    status_writer_ = {p, topics_.status.get(), status_q, "creating the robot-status writer"};
    control_reader_ = {p, topics_.control.get(), control_q, "creating the robot-control reader"};
    traj_reader_ = {p, topics_.trajectory.get(), control_q, "creating the trajectory reader"};
    status_.bridge_id = o.id;
    status_.robot = robot_->name();
    status_.u_min = limits_.u_min;
    status_.u_max = limits_.u_max;
    status_.max_slew = limits_.max_slew;
    status_.hold_timeout_ms = limits_.hold_timeout_ms;
    status_.rate_hz = o.rate_hz;
    status_.robot_plays_trajectories = robot_->plays_trajectories();
    status_.hold = hold_;
    got_.reserve(64);
    state_to_command_ns_.reserve(1 << 20);  // 17 minutes of feedback at 1 kHz; the loop never allocates
  }

  void run(const std::atomic<bool>& stop) {
    publish_status();
    if (o_.realtime) try_realtime();
    tighten_timer_slack();
    spdlog::info("bridge {} to the {} robot at {} Hz in domain {}: hold at the pretension of primary position", o_.id,
                 robot_->name(), o_.rate_hz, o_.domain);
    const std::uint64_t max_ticks =
        o_.seconds > 0 ? static_cast<std::uint64_t>(std::llround(o_.seconds * o_.rate_hz)) : 0;
    start_ = next_ = mono_ns();
    last_state_ = start_;
    last_mode_ = safety_.mode();
    while (!stop && (max_ticks == 0 || c_.ticks < max_ticks)) step();
    park();
    publish_status();
    spdlog::info("bridge stopped after {} periods: {} commands ({} missed, {} late), {} states, {} overruns", c_.ticks,
                 c_.received, c_.missed, c_.late, c_.states, c_.overruns);
    if (!state_to_command_ns_.empty()) {
      std::sort(state_to_command_ns_.begin(), state_to_command_ns_.end());
      const auto at = [&](double q) {
        return 1e-3 * static_cast<double>(state_to_command_ns_[static_cast<std::size_t>(
                          q * static_cast<double>(state_to_command_ns_.size() - 1))]);
      };
      spdlog::info(
          "feedback: {} points corrected, {} clipped, {} trajectories dropped to open loop; measured state to "
          "corrected command p50 {:.1f} us p99 {:.1f} us",
          feedback_.points(), feedback_.clips(), feedback_.dropped(), at(0.5), at(0.99));
    }
  }

 private:
  static SafetyLimits limits_for(const PlantModel& model, const BridgeOptions& o) {
    if (!(o.rate_hz >= 10.0 && o.rate_hz <= 10000.0)) throw std::invalid_argument("--rate must be within 10..10000 Hz");
    SafetyLimits l = o.limits;
    l.period_ms = 1e3 / o.rate_hz;
    if (o.robot == "emulated" && std::abs(l.period_ms - 1e3 * model.params().integrator.sample_time) > 1e-9)
      throw std::invalid_argument("the emulated robot advances one plant sample per period: --rate must be " +
                                  std::to_string(1.0 / model.params().integrator.sample_time) + " Hz for this plant");
    return l;
  }
  static FeedbackLimits feedback_limits(FeedbackLimits f, const SafetyLimits& l) {
    if (!(f.max_correction > 0.0 && f.region_deg > 0.0 && f.region_deg_s > 0.0))
      throw std::invalid_argument("the feedback limits must be positive");
    f.u_min = l.u_min;
    f.u_max = l.u_max;
    f.period_s = l.period_ms * 1e-3;
    return f;
  }
  std::int64_t period_ns() const { return static_cast<std::int64_t>(std::llround(1e6 * limits_.period_ms)); }

  // One period: wait for it, take control and the newest command, exchange with the robot, publish, record.
  void step() {
    next_ += period_ns();
    sleep_until_mono_ns(next_);
    const std::int64_t now = mono_ns();
    if (now - next_ > period_ns()) ++c_.overruns;
    const double t_ms = static_cast<double>(next_ - start_) * 1e-6;
    ++c_.ticks;
    take_control();  // first: an emergency stop acts in this very period
    take_trajectories(now);
    const bool have_cmd = next_command(next_, now - next_ > period_ns());
    const Vec6& u = safety_.update(t_ms, have_cmd ? &fresh_u_ : nullptr);
    if (safety_.mode() == RobotMode::Fault) abort_trajectory("the robot link failed");
    track_applied_command(have_cmd);
    exchange(u, now);
    publish_states();
    if (rec_) record(t_ms, have_cmd, u);
    if (safety_.mode() != last_mode_ || c_.ticks % status_every() == 0) {
      if (safety_.mode() != last_mode_) spdlog::info("mode: {}", robot_mode_name(safety_.mode()));
      last_mode_ = safety_.mode();
      publish_status();
    }
  }

  void take_control() {
    control_reader_.take_each([&](const wire::RobotControlMsg& m, const dds_sample_info_t& info) {
      if (!info.valid_data) return;
      switch (
          wire::robot_control_from(m.command).value_or(wire::RobotControl::EmergencyStop)) {  // unknown: the safe side
        case wire::RobotControl::EmergencyStop:
          safety_.emergency_stop();
          abort_trajectory("emergency stop");
          break;
        case wire::RobotControl::Reset:
          safety_.reset();
          break;
        case wire::RobotControl::Hold:
          safety_.hold_now();
          abort_trajectory("hold");
          break;
      }
    });
  }

  // Why a trajectory cannot be played (it is checked whole before its first point), or empty.
  std::string trajectory_violation(const wire::MotorTrajectory& t) const {
    if (safety_.mode() == RobotMode::Estop) return "the robot is in emergency stop (reset it first)";
    if (std::abs(t.period_ms - limits_.period_ms) > 1e-9)
      return "its period is " + std::to_string(t.period_ms) + " ms, the bridge's " + std::to_string(limits_.period_ms) +
             " ms";
    if (t.points.empty()) return "it has no points";
    if (std::string why = tracking_points_violation(t.feedback, t.points.size()); !why.empty()) return why;
    if (t.lead_ms < 0 || t.lead_ms >= limits_.hold_timeout_ms)
      return "its lead must be 0 to " + std::to_string(limits_.hold_timeout_ms - 1) + " ms (below the hold timeout)";
    const double step = limits_.max_slew * limits_.period_ms * 1e-3 * (1.0 + 1e-9);
    // a robot that plays it itself takes point 0 as it is: it must be one step from where the motors are
    if (robot_->plays_trajectories() && t.points[0].allFinite() &&
        (t.points[0] - safety_.output()).cwiseAbs().maxCoeff() > step)
      return "point 0 is further from the motors' present angles than the slew limit allows in one period";
    for (std::size_t k = 0; k < t.points.size(); ++k) {
      const Vec6& u = t.points[k];
      if (!u.allFinite()) return "point " + std::to_string(k) + " is not finite";
      if (u.minCoeff() < limits_.u_min || u.maxCoeff() > limits_.u_max)
        return "point " + std::to_string(k) + " leaves the motor range [" + std::to_string(limits_.u_min) + ", " +
               std::to_string(limits_.u_max) + "] rad";
      if (k > 0 && (u - t.points[k - 1]).cwiseAbs().maxCoeff() > step)
        return "point " + std::to_string(k) + " steps faster than the slew limit";
    }
    return {};
  }

  // A newer trajectory preempts the current one; one that fails the checks stops it too (the motors keep their
  // last command until the hold timeout brings the hold), and the status says why.
  void take_trajectories(std::int64_t now) {
    traj_reader_.take_each([&](const wire::MotorTrajectoryMsg& m, const dds_sample_info_t& info) {
      if (!info.valid_data) return;
      wire::MotorTrajectory t = wire::motor_trajectory_from(m);
      traj_id_ = t.id;
      traj_point_ = 0;
      if (const std::string why = trajectory_violation(t); !why.empty()) {
        spdlog::warn("trajectory {} refused: {}", t.id, why);
        traj_state_ = wire::TrajectoryState::Refused;
        traj_msg_ = why;
        control_ = wire::RobotControlSource::Stream;
        traj_.reset();
        feedback_.stop();
        robot_->stop_trajectory();
      } else {
        feedback_.start(std::move(t.feedback), t.first_sequence,
                        robot_->plays_trajectories()
                            ? "the robot plays trajectories from its own buffer: the bridge cannot correct them"
                            : "");
        traj_state_ = wire::TrajectoryState::Waiting;
        traj_msg_.clear();
        control_ = wire::RobotControlSource::Trajectory;
        traj_start_ = now + static_cast<std::int64_t>(t.lead_ms) * 1000000LL;
        last_seq_ = t.first_sequence + t.points.size() - 1;  // its points use up sequence numbers: no stream gap
        robot_underruns_before_ = robot_underruns_;
        if (robot_->plays_trajectories())
          robot_->start_trajectory({t.first_sequence, t.stamp_ns,
                                    static_cast<std::uint16_t>(std::ceil(t.lead_ms / limits_.period_ms - 1e-9)),
                                    t.points});
        traj_ = std::move(t);
      }
      publish_status();
    });
  }

  void abort_trajectory(const std::string& why) {
    if (traj_state_ != wire::TrajectoryState::Waiting && traj_state_ != wire::TrajectoryState::Playing) return;
    traj_state_ = wire::TrajectoryState::Aborted;
    traj_msg_ = why + " at point " + std::to_string(traj_point_);
    control_ = wire::RobotControlSource::Stream;
    traj_.reset();
    feedback_.stop();
    robot_->stop_trajectory();  // the next motor command aborts it on a robot that plays it
    publish_status();
  }

  // A trajectory the robot plays itself is here, waiting or playing.
  bool robot_playing() const {
    return robot_->plays_trajectories() && traj_ &&
           (traj_state_ == wire::TrajectoryState::Waiting || traj_state_ == wire::TrajectoryState::Playing);
  }

  // This period's command while the robot plays the trajectory: the point it reports applied (none before the first).
  bool robot_played_command() {
    const TrajectoryProgress p = robot_->progress();
    if (!p.known) return false;
    traj_point_ = p.played;
    robot_underruns_ = robot_underruns_before_ + p.underruns;
    if (p.state == ReportFrame::Aborted) {
      abort_trajectory("the robot aborted it");
      return false;
    }
    if (p.state == ReportFrame::Playing || p.state == ReportFrame::Done) traj_state_ = wire::TrajectoryState::Playing;
    if (p.played == 0) return false;
    const std::size_t k = std::min<std::size_t>(p.played, traj_->points.size()) - 1;
    fresh_u_ = traj_->points[k];
    for (int i = 0; i < 6; ++i) cmd_.u[i] = fresh_u_(i);
    cmd_.sequence_number = traj_->first_sequence + k;
    cmd_.stamp_ns = traj_->stamp_ns;
    if (p.state == ReportFrame::Done) {
      traj_state_ = wire::TrajectoryState::Done;
      publish_status();
    }
    return true;
  }

  // This period's command: the trajectory's point when one plays (a stream command meanwhile is ignored and
  // counted), its last point once it is done (until a stream command takes over), else the stream's newest.
  bool next_command(std::int64_t tick_ns, bool late) {
    const bool streamed = take_command();
    if (control_ != wire::RobotControlSource::Trajectory || !traj_) return streamed;
    if (streamed && traj_state_ == wire::TrajectoryState::Done) {
      control_ = wire::RobotControlSource::Stream;
      traj_.reset();
      return true;
    }
    if (streamed) ++ignored_;
    if (robot_playing()) return robot_played_command();
    if (traj_state_ == wire::TrajectoryState::Waiting && tick_ns >= traj_start_)
      traj_state_ = wire::TrajectoryState::Playing;
    if (traj_state_ == wire::TrajectoryState::Waiting) return false;
    const std::size_t k = traj_state_ == wire::TrajectoryState::Playing ? traj_point_ : traj_->points.size() - 1;
    if (traj_state_ == wire::TrajectoryState::Playing) {
      const wire::FeedbackState before = feedback_.state();
      const std::uint64_t corrected = feedback_.points();
      fresh_u_ = feedback_.apply(k, traj_->points[k], got_.empty() ? nullptr : &got_.back());
      if (feedback_.points() > corrected && state_to_command_ns_.size() < state_to_command_ns_.capacity())
        state_to_command_ns_.push_back(mono_ns() - state_received_ns_);
      if (feedback_.state() != before) {
        spdlog::warn("trajectory {}: {}", traj_->id, feedback_.message());
        publish_status();
      }
    } else {
      fresh_u_ = traj_->points[k];
    }
    for (int i = 0; i < 6; ++i) cmd_.u[i] = fresh_u_(i);
    cmd_.sequence_number = traj_->first_sequence + k;
    cmd_.stamp_ns = traj_->stamp_ns;
    if (traj_state_ == wire::TrajectoryState::Playing) {
      if (late) ++traj_late_;
      if (++traj_point_ == traj_->points.size()) {
        traj_state_ = wire::TrajectoryState::Done;
        publish_status();
      }
    }
    return true;
  }

  // The newest command (keep last 1): sequence gaps are missed commands.
  bool take_command() {
    bool have = false;
    cmd_reader_.take_each([&](const wire::MotorCommandMsg& m, const dds_sample_info_t& info) {
      if (!info.valid_data) return;
      have = true;
      ++c_.received;
      if (info.publication_handle != last_writer_) last_seq_ = 0;  // a new controller: its own sequence
      last_writer_ = info.publication_handle;
      if (last_seq_ > 0 && m.sequence_number > last_seq_ + 1) c_.missed += m.sequence_number - last_seq_ - 1;
      last_seq_ = m.sequence_number;
      if (wire::now_ns() - m.stamp_ns > 2 * period_ns()) ++c_.late;
      cmd_ = m;
      fresh_u_ = wire::motor_command_u(m);
    });
    return have;
  }

  // The command the motors now follow, for the robot to report back with its states.
  void track_applied_command(bool have_cmd) {
    if (safety_.mode() == RobotMode::Running && have_cmd && fresh_u_.allFinite()) {
      current_seq_ = cmd_.sequence_number;
      current_stamp_ = cmd_.stamp_ns;
    } else if (safety_.mode() != RobotMode::Running) {
      current_seq_ = 0;
      current_stamp_ = 0;
    }
  }

  // Sends u to the robot and takes what it measured; a link that fails or falls silent is a fault.
  void exchange(const Vec6& u, std::int64_t now) {
    got_.clear();
    try {
      if (robot_playing())
        robot_->pump();  // the robot plays it: no motor command, which would abort it
      else
        robot_->send({u, current_seq_, current_stamp_});
      robot_->receive(got_);
    } catch (const std::exception& e) {
      if (fault_ != e.what()) spdlog::error("robot fault: {}", e.what());
      fault_ = e.what();
      safety_.set_fault(true);
    }
    if (got_.empty()) {
      ++c_.states_missed;
      if (now - last_state_ > static_cast<std::int64_t>(o_.link_timeout_ms) * 1000000LL) {
        if (fault_.empty()) fault_ = "no state from the robot for " + std::to_string(o_.link_timeout_ms) + " ms";
        safety_.set_fault(true);
      }
      return;
    }
    last_state_ = now;
    state_received_ns_ = mono_ns();
    if (!fault_.empty()) spdlog::info("the robot answers again (after: {})", fault_);
    fault_.clear();
    safety_.set_fault(false);
  }

  void publish_states() {
    for (const RobotMeasurement& m : got_) {
      const wire::EyeStateMsg out = wire::eye_state_msg(++state_seq_, wire::now_ns(), m);
      state_writer_.write(out);
      ++c_.states;
    }
  }

  void record(double t_ms, bool have_cmd, const Vec6& u) {
    if (got_.empty()) rec_.row(c_.ticks, t_ms, safety_.mode(), have_cmd ? &cmd_ : nullptr, u, 0, nullptr);
    for (std::size_t k = 0; k < got_.size(); ++k)
      rec_.row(c_.ticks, t_ms, safety_.mode(), k == 0 && have_cmd ? &cmd_ : nullptr, u,
               state_seq_ - got_.size() + k + 1, &got_[k]);
  }

  std::uint64_t status_every() const { return static_cast<std::uint64_t>(std::max(1.0, o_.rate_hz / 10.0)); }

  void publish_status() {
    const SafetyCounters& s = safety_.counters();
    status_.mode = safety_.mode();
    status_.fault = fault_;
    status_.ticks = c_.ticks;
    status_.commands_received = c_.received;
    status_.commands_missed = c_.missed;
    status_.commands_late = c_.late;
    status_.commands_rejected = s.rejected;
    status_.range_clamps = s.range_clamps;
    status_.slew_clamps = s.slew_clamps;
    status_.holds = s.holds;
    status_.states_published = c_.states;
    status_.states_missed = c_.states_missed;
    status_.frames_rejected = robot_->frames_rejected();
    status_.overruns = c_.overruns;
    dds_requested_deadline_missed_status_t dl{};
    dds_get_requested_deadline_missed_status(cmd_reader_.get(), &dl);
    status_.deadline_missed = dl.total_count;
    status_.control = control_;
    status_.trajectory_id = traj_id_;
    status_.trajectory_state = traj_state_;
    status_.trajectory_point = traj_point_;
    status_.trajectory_message = traj_msg_;
    status_.trajectory_points_late = traj_late_;
    status_.stream_commands_ignored = ignored_;
    status_.trajectory_underruns = robot_underruns_;
    status_.feedback_state = feedback_.state();
    status_.feedback_points = feedback_.points();
    status_.feedback_clips = feedback_.clips();
    status_.feedback_dropped = feedback_.dropped();
    status_.feedback_message = feedback_.message();
    const wire::RobotStatusMsg m = wire::robot_status_msg(status_);
    status_writer_.write(m);
  }

  // Leaves the robot at the hold, at the slew limit, one period at a time.
  void park() {
    safety_.hold_now();
    for (int k = 1; k <= 5000 && (safety_.output() - hold_).cwiseAbs().maxCoeff() > 1e-12; ++k) {
      next_ += period_ns();
      sleep_until_mono_ns(next_);
      try {
        robot_->send({safety_.update(static_cast<double>(next_ - start_) * 1e-6, nullptr), 0, 0});
      } catch (const std::exception&) {
        break;
      }
    }
  }

  BridgeOptions o_;
  SafetyLimits limits_;
  Vec6 hold_;
  SafetyFilter safety_;
  TrajectoryFeedback feedback_;
  std::unique_ptr<RobotTransport> robot_;
  Recorder rec_;
  wire::Participant participant_;
  wire::RobotTopics topics_;
  wire::Reader<wire::MotorCommandMsg> cmd_reader_;
  wire::Writer<wire::EyeStateMsg> state_writer_;
  wire::Writer<wire::RobotStatusMsg> status_writer_;
  wire::Reader<wire::RobotControlMsg> control_reader_;
  wire::Reader<wire::MotorTrajectoryMsg> traj_reader_;
  std::optional<wire::MotorTrajectory> traj_;
  wire::RobotControlSource control_ = wire::RobotControlSource::Stream;
  wire::TrajectoryState traj_state_ = wire::TrajectoryState::None;
  std::string traj_msg_;
  std::size_t traj_point_ = 0;
  std::int64_t traj_start_ = 0;
  std::uint64_t traj_id_ = 0, traj_late_ = 0, ignored_ = 0, robot_underruns_ = 0, robot_underruns_before_ = 0;
  wire::RobotStatusInfo status_;
  Counters c_;
  std::string fault_;
  wire::MotorCommandMsg cmd_{};
  Vec6 fresh_u_ = Vec6::Zero();
  std::vector<RobotMeasurement> got_;
  std::vector<std::int64_t> state_to_command_ns_;  // of each corrected point: newest state received -> its command
  std::int64_t state_received_ns_ = 0;
  std::int64_t start_ = 0, next_ = 0, last_state_ = 0, current_stamp_ = 0;
  std::uint64_t last_seq_ = 0, current_seq_ = 0, state_seq_ = 0;
  dds_instance_handle_t last_writer_ = 0;
  RobotMode last_mode_ = RobotMode::Hold;
};
}  // namespace

void run_bridge(const PlantModel& model, const BridgeOptions& o, const std::atomic<bool>& stop) {
  BridgeLoop(model, o).run(stop);
}

}  // namespace eyeplant::bridge
