#include "bridge/bridge.hpp"

#include <sched.h>
#include <spdlog/spdlog.h>
#include <sys/mman.h>
#include <time.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "bridge/clock.hpp"
#include "bridge/transport.hpp"
#include "pretension/pretension.hpp"
#include "wire/convert.hpp"

namespace eyeplant::bridge {

const char* const kRecordHeader =
    "tick,t_ms,mode,cmd_seq,cmd_u_IR,cmd_u_MR,cmd_u_SR,cmd_u_LR,cmd_u_IO,cmd_u_SO,out_u_IR,out_u_MR,out_u_SR,out_u_LR,out_u_IO,out_u_SO,"
    "state_seq,robot_t_ms,r_x,r_y,r_z,w_x,w_y,w_z,motor_IR,motor_MR,motor_SR,motor_LR,motor_IO,motor_SO,T_IR,T_MR,T_SR,T_LR,T_IO,T_SO,"
    "applied_seq";

namespace {
using wire::Entity;
using wire::Qos;

void try_realtime() {
  sched_param p{};
  p.sched_priority = 50;
  if (sched_setscheduler(0, SCHED_FIFO, &p) != 0 || mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
    spdlog::warn("--realtime: SCHED_FIFO or mlockall refused (needs CAP_SYS_NICE / CAP_IPC_LOCK); running at normal priority");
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
  void row(std::uint64_t tick, double t_ms, RobotMode mode, const wire::MotorCommandMsg* cmd, const Vec6& out, std::uint64_t state_seq,
           const RobotMeasurement* m) {
    std::fprintf(f_, "%llu,%.3f,%d,", static_cast<unsigned long long>(tick), t_ms, static_cast<int>(mode));
    if (cmd) {
      std::fprintf(f_, "%llu", static_cast<unsigned long long>(cmd->sequence_number));
      for (double u : cmd->u) std::fprintf(f_, ",%.10g", u);
    } else {
      std::fputs(",,,,,,", f_);
    }
    for (int i = 0; i < 6; ++i) std::fprintf(f_, ",%.10g", out(i));
    if (m) {
      std::fprintf(f_, ",%llu,%.3f", static_cast<unsigned long long>(state_seq), m->t_ms);
      for (int i = 0; i < 3; ++i) std::fprintf(f_, ",%.12g", m->r(i));
      for (int i = 0; i < 3; ++i) std::fprintf(f_, ",%.12g", m->w(i));
      for (int i = 0; i < 6; ++i) std::fprintf(f_, ",%.10g", m->motor(i));
      for (int i = 0; i < 6; ++i) std::fprintf(f_, ",%.10g", m->tension(i));
      std::fprintf(f_, ",%llu\n", static_cast<unsigned long long>(m->command_sequence));
    } else {
      std::fputs(",,,,,,,,,,,,,,,,,,,,,\n", f_);
    }
  }

 private:
  std::FILE* f_ = nullptr;
};

struct Counters {
  std::uint64_t ticks = 0, received = 0, missed = 0, late = 0, states = 0, states_missed = 0, overruns = 0;
};
}  // namespace

void run_bridge(const PlantModel& model, const BridgeOptions& o, const std::atomic<bool>& stop) {
  if (!(o.rate_hz >= 10.0 && o.rate_hz <= 10000.0)) throw std::invalid_argument("--rate must be within 10..10000 Hz");
  const double period_ms = 1e3 / o.rate_hz;
  SafetyLimits limits = o.limits;
  limits.period_ms = period_ms;
  if (o.robot == "emulated" && std::abs(period_ms - 1e3 * model.params().integrator.sample_time) > 1e-9)
    throw std::invalid_argument("the emulated robot advances one plant sample per period: --rate must be " +
                                std::to_string(1.0 / model.params().integrator.sample_time) + " Hz for this plant");

  const Vec6 hold = PretensionSolver(model).solve(Vec3::Zero()).u;  // the pretension hold at primary position
  SafetyFilter safety(limits, hold);
  std::unique_ptr<RobotTransport> robot = make_transport(o.robot, model, o.emulated, hold);
  Recorder rec(o.record);

  wire::Participant participant(o.domain, o.dds_config);
  wire::RobotTopics topics(participant.get());
  Qos stream, status_q, control_q;
  wire::set_stream_qos(stream.get());
  wire::set_robot_status_qos(status_q.get(), 2000);
  wire::set_robot_control_qos(control_q.get());
  Entity cmd_reader(dds_create_reader(participant.get(), topics.command.get(), stream.get(), nullptr), "creating the motor-command reader");
  Entity state_writer(dds_create_writer(participant.get(), topics.state.get(), stream.get(), nullptr), "creating the eye-state writer");
  Entity status_writer(dds_create_writer(participant.get(), topics.status.get(), status_q.get(), nullptr), "creating the robot-status writer");
  Entity control_reader(dds_create_reader(participant.get(), topics.control.get(), control_q.get(), nullptr), "creating the robot-control reader");

  wire::RobotStatusMsg status{};
  wire::copy_string(status.bridge_id, o.id);
  wire::copy_string(status.robot, robot->name());
  status.u_min = limits.u_min;
  status.u_max = limits.u_max;
  status.max_slew = limits.max_slew;
  status.hold_timeout_ms = limits.hold_timeout_ms;
  status.rate_hz = o.rate_hz;
  for (int i = 0; i < 6; ++i) status.hold[i] = hold(i);

  Counters c;
  std::string fault;
  auto publish_status = [&] {
    const SafetyCounters& s = safety.counters();
    status.mode = static_cast<int32_t>(safety.mode());
    wire::copy_string(status.fault, fault);
    status.ticks = c.ticks;
    status.commands_received = c.received;
    status.commands_missed = c.missed;
    status.commands_late = c.late;
    status.commands_rejected = s.rejected;
    status.range_clamps = s.range_clamps;
    status.slew_clamps = s.slew_clamps;
    status.holds = s.holds;
    status.states_published = c.states;
    status.states_missed = c.states_missed;
    status.frames_rejected = robot->frames_rejected();
    status.overruns = c.overruns;
    dds_requested_deadline_missed_status_t dl{};
    dds_get_requested_deadline_missed_status(cmd_reader.get(), &dl);
    status.deadline_missed = dl.total_count;
    dds_write(status_writer.get(), &status);
  };
  publish_status();
  if (o.realtime) try_realtime();
  tighten_timer_slack();
  spdlog::info("bridge {} to the {} robot at {} Hz in domain {}: hold at the pretension of primary position", o.id, robot->name(), o.rate_hz,
               o.domain);

  wire::MotorCommandMsg cmd{};
  wire::RobotControlMsg ctl{};
  wire::EyeStateMsg out{};
  dds_sample_info_t info;
  std::vector<RobotMeasurement> got;
  got.reserve(64);
  const std::int64_t period_ns = static_cast<std::int64_t>(std::llround(1e6 * period_ms));
  const std::int64_t start = mono_ns();
  std::int64_t next = start, last_state = start;
  std::uint64_t last_seq = 0, current_seq = 0, state_seq = 0;
  std::int64_t current_stamp = 0;
  RobotMode last_mode = safety.mode();
  const std::uint64_t status_every = static_cast<std::uint64_t>(std::max(1.0, o.rate_hz / 10.0));
  const std::uint64_t max_ticks = o.seconds > 0 ? static_cast<std::uint64_t>(std::llround(o.seconds * o.rate_hz)) : 0;

  while (!stop && (max_ticks == 0 || c.ticks < max_ticks)) {
    next += period_ns;
    sleep_until_mono_ns(next);
    const std::int64_t now = mono_ns();
    if (now - next > period_ns) ++c.overruns;
    const double t_ms = static_cast<double>(next - start) * 1e-6;
    ++c.ticks;

    // control first: an emergency stop acts in this very period
    void* cptr = &ctl;
    while (dds_take(control_reader.get(), &cptr, &info, 1, 1) > 0)
      if (info.valid_data) {
        if (ctl.command == eyeplant_msg_dds__ROBOT_CONTROL_ESTOP) safety.emergency_stop();
        else if (ctl.command == eyeplant_msg_dds__ROBOT_CONTROL_RESET) safety.reset();
        else if (ctl.command == eyeplant_msg_dds__ROBOT_CONTROL_HOLD) safety.hold_now();
      }

    // the newest command (keep last 1): sequence gaps are missed commands
    const Vec6* fresh = nullptr;
    Vec6 fresh_u;
    void* ptr = &cmd;
    bool have_cmd = false;
    if (dds_take(cmd_reader.get(), &ptr, &info, 1, 1) > 0 && info.valid_data) {
      have_cmd = true;
      ++c.received;
      if (last_seq > 0 && cmd.sequence_number > last_seq + 1) c.missed += cmd.sequence_number - last_seq - 1;
      last_seq = cmd.sequence_number;  // a restarted writer begins again at 1
      if (wire::now_ns() - cmd.stamp_ns > 2 * period_ns) ++c.late;
      fresh_u = Eigen::Map<const Vec6>(cmd.u);
      fresh = &fresh_u;
    }
    const Vec6& u = safety.update(t_ms, fresh);
    if (safety.mode() == RobotMode::Running && have_cmd && fresh_u.allFinite()) {
      current_seq = cmd.sequence_number;
      current_stamp = cmd.stamp_ns;
    } else if (safety.mode() != RobotMode::Running) {
      current_seq = 0;
      current_stamp = 0;
    }

    got.clear();
    try {
      robot->send({u, current_seq, current_stamp});
      robot->receive(got);
    } catch (const std::exception& e) {
      if (fault != e.what()) spdlog::error("robot fault: {}", e.what());
      fault = e.what();
      safety.set_fault(true);
    }
    if (got.empty()) {
      ++c.states_missed;
      if (now - last_state > static_cast<std::int64_t>(o.link_timeout_ms) * 1000000LL) {
        if (fault.empty()) fault = "no state from the robot for " + std::to_string(o.link_timeout_ms) + " ms";
        safety.set_fault(true);
      }
    } else {
      last_state = now;
      if (!fault.empty()) spdlog::info("the robot answers again (after: {})", fault);
      fault.clear();
      safety.set_fault(false);
    }
    for (const RobotMeasurement& m : got) {
      out.sequence_number = ++state_seq;
      out.stamp_ns = wire::now_ns();
      out.command_sequence = m.command_sequence;
      out.command_stamp_ns = m.command_stamp_ns;
      for (int i = 0; i < 3; ++i) out.r[i] = m.r(i), out.w[i] = m.w(i);
      for (int i = 0; i < 6; ++i) out.motor[i] = m.motor(i), out.tension[i] = m.has_tension ? m.tension(i) : 0.0;
      out.has_tension = m.has_tension;
      dds_write(state_writer.get(), &out);
      ++c.states;
    }
    if (rec) {
      if (got.empty()) rec.row(c.ticks, t_ms, safety.mode(), have_cmd ? &cmd : nullptr, u, 0, nullptr);
      for (std::size_t k = 0; k < got.size(); ++k)
        rec.row(c.ticks, t_ms, safety.mode(), k == 0 && have_cmd ? &cmd : nullptr, u, state_seq - got.size() + k + 1, &got[k]);
    }
    if (safety.mode() != last_mode || c.ticks % status_every == 0) {
      if (safety.mode() != last_mode) spdlog::info("mode: {}", robot_mode_name(safety.mode()));
      last_mode = safety.mode();
      publish_status();
    }
  }
  // leave the robot at the hold, at the slew limit, one period at a time
  safety.hold_now();
  for (int k = 1; k <= 5000 && (safety.output() - hold).cwiseAbs().maxCoeff() > 1e-12; ++k) {
    next += period_ns;
    sleep_until_mono_ns(next);
    try {
      robot->send({safety.update(static_cast<double>(next - start) * 1e-6, nullptr), 0, 0});
    } catch (const std::exception&) {
      break;
    }
  }
  publish_status();
  spdlog::info("bridge stopped after {} periods: {} commands ({} missed, {} late), {} states, {} overruns", c.ticks, c.received, c.missed,
               c.late, c.states, c.overruns);
}

}  // namespace eyeplant::bridge
