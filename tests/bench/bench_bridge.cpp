// The robot loop at 1 kHz in both modes, one after the other (printed figures, not pass/fail): `eyeplant bridge`
// with the emulated robot as its own process; first this process streams motor commands on its own 1 kHz clock
// (phase-locked to the bridge's), then sends the same commands as trajectories the bridge plays on its clock.
// Reported: period jitter, command-to-measured-state latency (stream), missed commands and states, the bridge's
// counters. --load keeps two threads of this process busy throughout (a loaded 2-core machine). --closed-loop: the
// trajectories carry the LQR gains along the nominal plant's run of the commands, and the bridge corrects each point
// (linearize/tracking_lqr.hpp); the bridge's log gives the time from the measured state to the corrected command.
//   build/bin/eyeplant_bench_bridge [--seconds 60] [--realtime] [--load] [--closed-loop]
#include <signal.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "controller/robot_run.hpp"
#include "eyeplant/sim/simulation.hpp"
#include "process.hpp"

using namespace eyeplant;

int main(int argc, char** argv) {
  double seconds = 60.0;
  bool realtime = false, load = false, closed_loop = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--seconds") && i + 1 < argc)
      seconds = std::stod(argv[++i]);
    else if (!std::strcmp(argv[i], "--realtime"))
      realtime = true;
    else if (!std::strcmp(argv[i], "--load"))
      load = true;
    else if (!std::strcmp(argv[i], "--closed-loop"))
      closed_loop = true;
    else {
      std::fprintf(stderr, "usage: %s [--seconds S] [--realtime] [--load] [--closed-loop]\n", argv[0]);
      return 2;
    }
  }
  std::atomic<bool> busy{load};
  std::vector<std::thread> loaders;
  for (int k = 0; k < (load ? 2 : 0); ++k)
    loaders.emplace_back([&busy] {
      volatile double x = 1.0;
      while (busy) x = x * 1.0000001 + 1e-9;
    });
  const int domain = 141;
  const std::string dir = test::test_dir("bench_bridge");
  std::vector<std::string> args = {EYEPLANT_BIN,           "bridge",       "--domain",
                                   std::to_string(domain), "--dds-config", EYEPLANT_DDS_CONFIG,
                                   "--hold-timeout-ms",    "1000"};
  if (realtime) args.push_back("--realtime");
  test::Process br(args, dir + "/bridge.log");
  controller::RobotStream robot(domain, EYEPLANT_DDS_CONFIG);
  const wire::RobotStatusInfo st = robot.wait_for_bridge(std::chrono::seconds(30));
  const Vec6 hold = st.hold;
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // states to phase-lock on
  const std::size_t n = static_cast<std::size_t>(seconds * 1000.0);
  std::vector<Vec6> u(n, hold);
  for (std::size_t t = 0; t < n; ++t) {  // a slow horizontal sweep, +-10 deg or so
    const double a = 0.4 * std::sin(2.0 * kPi * 0.5 * static_cast<double>(t) * 1e-3);
    u[t](LR) += a, u[t](MR) -= a;
  }
  std::printf("streaming %zu commands at 1 kHz to the emulated robot%s ...\n", n,
              realtime ? " (bridge asks for SCHED_FIFO)" : "");
  robot.take_states();
  const auto sent = robot.stream(u);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const auto states = robot.take_states();
  const controller::StreamStats s = controller::stream_stats(sent, states);
  const auto status = robot.status();
  auto line = [](const char* what, const controller::Percentiles& p) {
    std::printf("  %-44s p50 %8.1f  p99 %8.1f  max %8.1f us\n", what, p.p50, p.p99, p.max);
  };
  std::printf("\n%zu commands sent, %zu states received over %.0f s\n", s.commands_sent, states.size(), seconds);
  line("period jitter, bridge (|state interval - 1 ms|)", s.bridge_jitter_us);
  line("period jitter, our command clock (late by)", s.send_jitter_us);
  line("latency, command sent -> robot measured it", s.robot_latency_us);
  line("latency, command sent -> its state back here", s.loop_latency_us);
  std::printf(
      "  commands missed (never applied): %zu (%.3f %%); states missed (sequence gaps): %zu\n", s.commands_missed,
      100.0 * static_cast<double>(s.commands_missed) / static_cast<double>(std::max<std::size_t>(1, s.commands_sent)),
      s.states_missed);
  if (status)
    std::printf(
        "  bridge: %llu periods, %llu overruns (woke > 1 period late), %llu commands missed, %llu late, %llu deadline "
        "misses\n",
        static_cast<unsigned long long>(status->ticks), static_cast<unsigned long long>(status->overruns),
        static_cast<unsigned long long>(status->commands_missed),
        static_cast<unsigned long long>(status->commands_late),
        static_cast<unsigned long long>(status->deadline_missed));

  // the same commands as trajectories of at most 20 000 points, each sent once the last is done
  std::vector<wire::MotorTrajectory::Feedback> feedback;
  if (closed_loop) {  // the gains along the nominal plant's run of the commands, from rest at primary position
    const PlantModel model(default_plant_params());
    auto integrator = make_integrator(model);
    std::vector<TrackedState> planned;
    for (const Sample& x : simulate(*integrator, PlantState::at_rest(Vec3::Zero()), u).samples)
      planned.push_back({x.r, x.omega});
    const std::vector<TrackingGain> k = tracking_gains(model, planned, u);
    for (std::size_t t = 0; t < n; ++t) feedback.push_back({planned[t], k[t]});
  }
  std::printf("\nthe same %zu commands as trajectories played on the bridge's clock%s%s ...\n", n,
              closed_loop ? ", corrected by feedback" : "", load ? " (loaded)" : "");
  robot.take_states();
  const auto before = robot.status();
  std::size_t played = 0, refused = 0;
  std::vector<controller::SentCommand> all;
  for (std::size_t from = 0; from < n; from += wire::kMaxTrajectoryPoints) {
    const std::size_t to = std::min(n, from + wire::kMaxTrajectoryPoints);
    const auto part = robot.send_trajectory(
        std::span<const Vec6>(u.data() + from, to - from),
        closed_loop ? std::span<const wire::MotorTrajectory::Feedback>(feedback.data() + from, to - from)
                    : std::span<const wire::MotorTrajectory::Feedback>{});
    all.insert(all.end(), part.begin(), part.end());
    const auto done = robot.wait_for_trajectory(std::chrono::milliseconds(static_cast<long>(to - from) + 10000));
    if (done.trajectory_state == wire::TrajectoryState::Done)
      played += done.trajectory_point;
    else
      ++refused;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const auto tstates = robot.take_states();
  const controller::StreamStats t = controller::stream_stats(all, tstates);
  const auto after = robot.status();
  std::printf("  points applied by the bridge: %zu of %zu (%zu trajectories not done)\n", played, n, refused);
  line("period jitter, bridge (|state interval - 1 ms|)", t.bridge_jitter_us);
  std::printf("  points no state shows applied: %zu (states lost on the way back: %zu)\n", t.commands_missed,
              t.states_missed);
  if (before && after)
    std::printf("  bridge: %llu overruns, %llu points applied late (in a period that started late)\n",
                static_cast<unsigned long long>(after->overruns - before->overruns),
                static_cast<unsigned long long>(after->trajectory_points_late - before->trajectory_points_late));
  busy = false;
  for (auto& l : loaders) l.join();
  std::printf("goal: none missed and p99 latency (to the robot) under 1000 us on an idle 2-core machine\n");
  if (after && closed_loop)
    std::printf("  feedback: %llu points corrected, %llu clipped, %llu trajectories dropped to open loop\n",
                static_cast<unsigned long long>(after->feedback_points),
                static_cast<unsigned long long>(after->feedback_clips),
                static_cast<unsigned long long>(after->feedback_dropped));
  br.signal(SIGTERM);
  br.wait(std::chrono::seconds(10));
  if (closed_loop) {  // the bridge's own figure, from its last log line
    const std::string log = br.output();
    const auto at = log.find("measured state to corrected command");
    if (at != std::string::npos) std::printf("  bridge: %s\n", log.substr(at, log.find('\n', at) - at).c_str());
  }
  return 0;
}
