// `eyeplant robot-firmware`: an emulated motor firmware on a pseudo-terminal that speaks the bridge's serial
// framing: it takes motor-command frames and trajectory chunks, drives the emulated robot on its own 1 kHz clock
// (playing a buffered trajectory one point per period) and answers each period with an eye-state frame and, while it
// has a trajectory, a trajectory report. It stands in for the prototype's firmware in tests.
#include <spdlog/spdlog.h>

#include <atomic>
#include <cstdio>
#include <filesystem>

#include "bridge/bridge_command.hpp"
#include "bridge/serial_frame.hpp"
#include "bridge/serial_port.hpp"
#include "bridge/trajectory_player.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "eyeplant/common/clock.hpp"
#include "eyeplant/pretension/pretension.hpp"
#include "eyeplant/robot/emulated_robot.hpp"

namespace eyeplant::cli {

namespace {

struct FirmwareCmd {
  std::string link, config;
  EmulatedRobotOptions emulated;
  double seconds = 0.0;
};

void run(const FirmwareCmd& o) {
  const PlantModel model(plant_params_or_default(o.config));
  const Vec6 hold = PretensionSolver(model).solve(Vec3::Zero()).u;
  EmulatedRobot robot(model, o.emulated, Vec3::Zero(), hold);
  const bridge::PtyPair pty = bridge::open_pty();
  bridge::SerialPort port(pty.master);
  std::filesystem::remove(o.link);
  std::filesystem::create_symlink(pty.slave_path, o.link);
  const std::atomic<bool>& stop = stop_flag_on_signals();
  spdlog::info("robot firmware on {} ({}), ready", o.link, pty.slave_path);

  bridge::FrameParser parser;
  bridge::TrajectoryPlayer player;
  RobotCommand latest{hold, 0, 0};
  std::uint32_t frames_out = 0, last_in = 0;
  std::uint64_t lost_in = 0, periods = 0;
  const auto count_in = [&](std::uint32_t sequence) {  // the bridge numbers every frame it sends: gaps are lost frames
    if (last_in > 0 && sequence > last_in + 1) lost_in += sequence - last_in - 1;
    last_in = sequence;
  };
  std::array<std::uint8_t, 1024> buf;
  std::int64_t next = mono_ns();
  tighten_timer_slack();
  const std::uint64_t max_periods = o.seconds > 0 ? static_cast<std::uint64_t>(o.seconds * 1000) : 0;
  while (!stop && (max_periods == 0 || periods < max_periods)) {
    next += 1000000;
    sleep_until_mono_ns(next);
    for (std::size_t n; (n = port.read_some(buf)) > 0;)
      parser.feed(
          std::span<const std::uint8_t>(buf.data(), n),
          [&](const bridge::CommandFrame& f) {
            count_in(f.sequence);
            if (f.u.allFinite()) latest = {f.u, f.command_sequence, 0};
            player.command_came();
          },
          [](const bridge::StateFrame&) {},
          [&](const bridge::ChunkFrame& c) {
            count_in(c.sequence);
            player.take(c);
          },
          [](const bridge::ReportFrame&) {});
    if (const auto point = player.tick()) latest = *point;  // in an underrun the motors keep the last point
    ++periods;
    RobotMeasurement m;
    try {
      m = robot.step(latest);
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string("the emulated robot failed: ") + e.what());
    }
    bridge::StateFrame s;
    s.sequence = ++frames_out;
    s.command_sequence = static_cast<std::uint32_t>(m.command_sequence);
    s.time_us = static_cast<std::uint32_t>(periods * 1000);
    s.r = m.r;
    s.w = m.w;
    s.motor = m.motor;
    s.tension = m.tension;
    bridge::FrameBytes bytes;
    const std::size_t len = bridge::encode(s, bytes);
    port.write_all(std::span<const std::uint8_t>(bytes.data(), len));  // nobody listening yet: dropped
    if (player.report().id != 0) {
      bridge::ReportFrame r = player.report();
      r.sequence = ++frames_out;
      port.write_all(std::span<const std::uint8_t>(bytes.data(), bridge::encode(r, bytes)));
    }
  }
  std::filesystem::remove(o.link);
  const auto& c = parser.counters();
  const auto& t = player.totals();
  std::printf(
      "firmware: %llu periods, %llu frames in, %llu rejected (%llu bad CRC, %llu bad length), %llu lost; "
      "%llu trajectories (%llu aborted), %llu points played, %llu underruns, %llu chunks dropped\n",
      static_cast<unsigned long long>(periods), static_cast<unsigned long long>(c.frames),
      static_cast<unsigned long long>(c.rejected()), static_cast<unsigned long long>(c.bad_crc),
      static_cast<unsigned long long>(c.bad_length), static_cast<unsigned long long>(lost_in),
      static_cast<unsigned long long>(t.trajectories), static_cast<unsigned long long>(t.aborted),
      static_cast<unsigned long long>(t.points), static_cast<unsigned long long>(t.underruns),
      static_cast<unsigned long long>(t.chunks_dropped));
}
}  // namespace

void add_firmware_command(CLI::App& app) {
  auto o = std::make_shared<FirmwareCmd>();
  auto* cmd = app.add_subcommand("robot-firmware",
                                 "Emulated robot firmware on a pseudo-terminal, speaking the bridge's serial framing");
  cmd->add_option("--link", o->link, "make this path a symlink to the pseudo-terminal the bridge opens (serial:PATH)")
      ->required();
  cmd->add_option("--seconds", o->seconds, "stop after this long (default: at SIGINT / SIGTERM)")
      ->check(non_negative());
  bridge::add_emulated_robot_options(*cmd, o->emulated);
  add_config_option(*cmd, o->config);
  cmd->callback([o] { run(*o); });
}

}  // namespace eyeplant::cli
