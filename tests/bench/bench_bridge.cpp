// The robot loop for a minute at 1 kHz (printed figures, not pass/fail): `eyeplant bridge` with the emulated
// robot as its own process, this process streaming motor commands on its own 1 kHz clock (phase-locked to the
// bridge's) and taking every eye state. Reported: period jitter of both clocks, command-to-measured-state
// latency (to the robot, and back to us), missed commands and states by sequence number, the bridge's counters.
//   build/bin/eyeplant_bench_bridge [--seconds 60] [--realtime]
#include <signal.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>

#include "process.hpp"
#include "bridge/robot_run.hpp"

using namespace eyeplant;

int main(int argc, char** argv) {
  double seconds = 60.0;
  bool realtime = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--seconds") && i + 1 < argc) seconds = std::stod(argv[++i]);
    else if (!std::strcmp(argv[i], "--realtime")) realtime = true;
    else {
      std::fprintf(stderr, "usage: %s [--seconds S] [--realtime]\n", argv[0]);
      return 2;
    }
  }
  const int domain = 141;
  const std::string dir = test::test_dir("bench_bridge");
  std::vector<std::string> args = {EYEPLANT_BIN, "bridge", "--domain", std::to_string(domain), "--dds-config", EYEPLANT_DDS_CONFIG,
                                   "--hold-timeout-ms", "1000"};
  if (realtime) args.push_back("--realtime");
  test::Process br(args, dir + "/bridge.log");
  bridge::RobotStream robot(domain, EYEPLANT_DDS_CONFIG);
  const wire::RobotStatusInfo st = robot.wait_for_bridge(std::chrono::seconds(30));
  const Vec6 hold = st.hold;
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // states to phase-lock on
  const std::size_t n = static_cast<std::size_t>(seconds * 1000.0);
  std::vector<Vec6> u(n, hold);
  for (std::size_t t = 0; t < n; ++t) {  // a slow horizontal sweep, +-10 deg or so
    const double a = 0.4 * std::sin(2.0 * kPi * 0.5 * static_cast<double>(t) * 1e-3);
    u[t](LR) += a, u[t](MR) -= a;
  }
  std::printf("streaming %zu commands at 1 kHz to the emulated robot%s ...\n", n, realtime ? " (bridge asks for SCHED_FIFO)" : "");
  robot.take_states();
  const auto sent = robot.stream(u);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const auto states = robot.take_states();
  const bridge::StreamStats s = bridge::stream_stats(sent, states);
  const auto status = robot.status();
  auto line = [](const char* what, const bridge::Percentiles& p) {
    std::printf("  %-44s p50 %8.1f  p99 %8.1f  max %8.1f us\n", what, p.p50, p.p99, p.max);
  };
  std::printf("\n%zu commands sent, %zu states received over %.0f s\n", s.commands_sent, states.size(), seconds);
  line("period jitter, bridge (|state interval - 1 ms|)", s.bridge_jitter_us);
  line("period jitter, our command clock (late by)", s.send_jitter_us);
  line("latency, command sent -> robot measured it", s.robot_latency_us);
  line("latency, command sent -> its state back here", s.loop_latency_us);
  std::printf("  commands missed (never applied): %zu (%.3f %%); states missed (sequence gaps): %zu\n", s.commands_missed,
              100.0 * static_cast<double>(s.commands_missed) / static_cast<double>(std::max<std::size_t>(1, s.commands_sent)), s.states_missed);
  if (status)
    std::printf("  bridge: %llu periods, %llu overruns (woke > 1 period late), %llu commands missed, %llu late, %llu deadline misses\n",
                static_cast<unsigned long long>(status->ticks), static_cast<unsigned long long>(status->overruns),
                static_cast<unsigned long long>(status->commands_missed), static_cast<unsigned long long>(status->commands_late),
                static_cast<unsigned long long>(status->deadline_missed));
  std::printf("goal: none missed and p99 latency (to the robot) under 1000 us on an idle 2-core machine\n");
  br.signal(SIGTERM);
  br.wait(std::chrono::seconds(10));
  return 0;
}
