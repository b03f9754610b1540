#include "bridge/bridge.hpp"

#include <sched.h>
#include <spdlog/spdlog.h>
#include <sys/mman.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "bridge/bridge_streams.hpp"
#include "bridge/recorder.hpp"
#include "bridge/trajectory_run.hpp"
#include "eyeplant/common/clock.hpp"
#include "eyeplant/pretension/pretension.hpp"

namespace eyeplant::bridge {

namespace {

void try_realtime() {
  sched_param p{};
  p.sched_priority = 50;
  if (sched_setscheduler(0, SCHED_FIFO, &p) != 0 || mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
    spdlog::warn(
        "--realtime: SCHED_FIFO or mlockall refused (needs CAP_SYS_NICE / CAP_IPC_LOCK); running at normal priority");
}

SafetyLimits limits_for(const PlantModel& model, const BridgeOptions& o) {
  if (!(o.rate_hz >= 10.0 && o.rate_hz <= 10000.0)) throw std::invalid_argument("--rate must be within 10..10000 Hz");
  SafetyLimits l = o.limits;
  l.period_ms = 1e3 / o.rate_hz;
  if (o.robot == "emulated" && std::abs(l.period_ms - 1e3 * model.params().integrator.sample_time) > 1e-9)
    throw std::invalid_argument("the emulated robot advances one plant sample per period: --rate must be " +
                                std::to_string(1.0 / model.params().integrator.sample_time) + " Hz for this plant");
  return l;
}

FeedbackLimits feedback_limits(FeedbackLimits f, const SafetyLimits& l) {
  if (!(f.max_correction > 0.0 && f.region_deg > 0.0 && f.region_deg_s > 0.0))
    throw std::invalid_argument("the feedback limits must be positive");
  f.u_min = l.u_min;
  f.u_max = l.u_max;
  f.period_s = l.period_ms * 1e-3;
  return f;
}

struct Counters {
  std::uint64_t ticks = 0, states_missed = 0, overruns = 0;
};

// One bridge between the robot streams and a robot: set up once, then one step() per period. The streams
// (bridge_streams.hpp), the trajectory playing (trajectory_run.hpp) and the recording (recorder.hpp) are its parts;
// the loop holds the clock, the safety layer (robot/safety.hpp) and the exchange with the robot.
class BridgeLoop {
 public:
  BridgeLoop(const PlantModel& model, const BridgeOptions& o)
      : o_(o),
        limits_(limits_for(model, o)),
        hold_(PretensionSolver(model).solve(Vec3::Zero()).u),  // the pretension hold at primary position
        safety_(limits_, hold_),
        robot_(make_transport(o.robot, model, o.emulated, hold_)),
        trajectory_(limits_, feedback_limits(o.feedback, limits_), *robot_),
        rec_(o.record),
        streams_(o.domain, o.dds_config) {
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
    const CommandCounts& n = streams_.counts();
    spdlog::info("bridge stopped after {} periods: {} commands ({} missed, {} late), {} states, {} overruns", c_.ticks,
                 n.received, n.missed, n.late, n.states, c_.overruns);
    if (!state_to_command_ns_.empty()) log_feedback_latency();
  }

 private:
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
    streams_.take_trajectories([&](wire::MotorTrajectory t) {
      if (const auto last = trajectory_.take(std::move(t), safety_.mode(), safety_.output(), now))
        streams_.sequence_used_up_to(*last);
    });
    const bool have_cmd = next_command(now - next_ > period_ns());
    const Vec6& u = safety_.update(t_ms, have_cmd ? &fresh_u_ : nullptr);
    if (safety_.mode() == RobotMode::Fault) trajectory_.abort("the robot link failed");
    track_applied_command(have_cmd);
    exchange(u, now);
    const std::uint64_t state_seq = streams_.publish_states(got_);
    if (rec_) record(t_ms, have_cmd, u, state_seq);
    const bool mode_changed = safety_.mode() != last_mode_;
    if (mode_changed) spdlog::info("mode: {}", robot_mode_name(safety_.mode()));
    last_mode_ = safety_.mode();
    if (trajectory_.take_changed() || mode_changed || c_.ticks % status_every() == 0) publish_status();
  }

  void take_control() {
    streams_.take_control([&](wire::RobotControl c) {
      switch (c) {
        case wire::RobotControl::EmergencyStop:
          safety_.emergency_stop();
          trajectory_.abort("emergency stop");
          break;
        case wire::RobotControl::Reset:
          safety_.reset();
          break;
        case wire::RobotControl::Hold:
          safety_.hold_now();
          trajectory_.abort("hold");
          break;
      }
    });
  }

  // This period's command: the trajectory's while one has control, else the stream's newest.
  bool next_command(bool late) {
    const bool streamed = streams_.take_command(cmd_, 2 * period_ns());
    if (streamed) fresh_u_ = wire::motor_command_u(cmd_);
    if (!trajectory_.has_control()) return streamed;
    if (streamed) trajectory_.stream_command_came();
    if (!trajectory_.has_control()) return true;
    const std::uint64_t corrected = trajectory_.feedback().points();
    const bool have = trajectory_.next(next_, late, got_.empty() ? nullptr : &got_.back(), fresh_u_, cmd_);
    if (trajectory_.feedback().points() > corrected && state_to_command_ns_.size() < state_to_command_ns_.capacity())
      state_to_command_ns_.push_back(mono_ns() - state_received_ns_);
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
      if (trajectory_.robot_playing())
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

  void record(double t_ms, bool have_cmd, const Vec6& u, std::uint64_t state_seq) {
    if (got_.empty()) rec_.row(c_.ticks, t_ms, safety_.mode(), have_cmd ? &cmd_ : nullptr, u, 0, nullptr);
    for (std::size_t k = 0; k < got_.size(); ++k)
      rec_.row(c_.ticks, t_ms, safety_.mode(), k == 0 && have_cmd ? &cmd_ : nullptr, u, state_seq - got_.size() + k + 1,
               &got_[k]);
  }

  std::uint64_t status_every() const { return static_cast<std::uint64_t>(std::max(1.0, o_.rate_hz / 10.0)); }

  void publish_status() {
    const SafetyCounters& s = safety_.counters();
    status_.mode = safety_.mode();
    status_.fault = fault_;
    status_.ticks = c_.ticks;
    status_.commands_rejected = s.rejected;
    status_.range_clamps = s.range_clamps;
    status_.slew_clamps = s.slew_clamps;
    status_.holds = s.holds;
    status_.states_missed = c_.states_missed;
    status_.frames_rejected = robot_->frames_rejected();
    status_.overruns = c_.overruns;
    trajectory_.fill(status_);
    streams_.publish_status(status_);
  }

  void log_feedback_latency() {
    std::sort(state_to_command_ns_.begin(), state_to_command_ns_.end());
    const auto at = [&](double q) {
      return 1e-3 * static_cast<double>(state_to_command_ns_[static_cast<std::size_t>(
                        q * static_cast<double>(state_to_command_ns_.size() - 1))]);
    };
    const TrajectoryFeedback& f = trajectory_.feedback();
    spdlog::info(
        "feedback: {} points corrected, {} clipped, {} trajectories dropped to open loop; measured state to "
        "corrected command p50 {:.1f} us p99 {:.1f} us",
        f.points(), f.clips(), f.dropped(), at(0.5), at(0.99));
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
  std::unique_ptr<RobotTransport> robot_;
  TrajectoryRun trajectory_;
  Recorder rec_;
  BridgeStreams streams_;
  wire::RobotStatusInfo status_;
  Counters c_;
  std::string fault_;
  wire::MotorCommandMsg cmd_{};
  Vec6 fresh_u_ = Vec6::Zero();
  std::vector<RobotMeasurement> got_;
  std::vector<std::int64_t> state_to_command_ns_;  // of each corrected point: newest state received -> its command
  std::int64_t state_received_ns_ = 0;
  std::int64_t start_ = 0, next_ = 0, last_state_ = 0, current_stamp_ = 0;
  std::uint64_t current_seq_ = 0;
  RobotMode last_mode_ = RobotMode::Hold;
};
}  // namespace

void run_bridge(const PlantModel& model, const BridgeOptions& o, const std::atomic<bool>& stop) {
  BridgeLoop(model, o).run(stop);
}

}  // namespace eyeplant::bridge
