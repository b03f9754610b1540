// The robot bridge as a user runs it: eyeplant-server, `eyeplant bridge` and `eyeplant execute` (or this
// test as the controller) as separate processes over loopback DDS, each test in its own domain; the serial
// path over a pseudo-terminal against the emulated firmware, and against this test feeding it bad frames.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "bridge/serial_frame.hpp"
#include "bridge/serial_port.hpp"
#include "controller/robot_stream.hpp"
#include "eyeplant/analysis/population.hpp"
#include "eyeplant/common/rotation.hpp"
#include "eyeplant/identify/identification_data.hpp"
#include "eyeplant/io/analysis_json.hpp"
#include "eyeplant/io/csv.hpp"
#include "eyeplant/io/saccade_table.hpp"
#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/plant/plant_perturbation.hpp"
#include "eyeplant/sim/simulation.hpp"
#include "robot_env.hpp"

using namespace eyeplant;
using eyeplant::test::dds;
using eyeplant::test::Process;
using eyeplant::test::start;
using eyeplant::test::start_bridge;

namespace {
// The emulated firmware on a pseudo-terminal linked at `link`, once it says it is ready.
std::unique_ptr<Process> start_firmware(const std::string& link, const std::string& log) {
  auto fw = std::make_unique<Process>(std::vector<std::string>{EYEPLANT_BIN, "robot-firmware", "--link", link}, log);
  EXPECT_TRUE(
      test::eventually([&] { return fw->output().find("ready") != std::string::npos; }, std::chrono::seconds(20)))
      << fw->output();
  return fw;
}

// The rows of a CSV with empty cells as NaN.
std::vector<std::vector<double>> csv_rows(const std::string& path, std::vector<std::string>& header) {
  std::ifstream in(path);
  std::string line, cell;
  std::getline(in, line);
  std::istringstream h(line);
  header.clear();
  while (std::getline(h, cell, ',')) header.push_back(cell);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> r;
    std::istringstream c(line);
    while (std::getline(c, cell, ',')) r.push_back(cell.empty() ? std::nan("") : std::stod(cell));
    while (r.size() < header.size()) r.push_back(std::nan(""));
    rows.push_back(r);
  }
  return rows;
}

int column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}

Vec6 hold_of(const wire::RobotStatusInfo& st) { return st.hold; }

wire::RobotStatusInfo wait_status(controller::RobotStream& r,
                                  const std::function<bool(const wire::RobotStatusInfo&)>& pred,
                                  std::chrono::milliseconds timeout) {
  wire::RobotStatusInfo last;
  test::eventually(
      [&] {
        if (const auto st = r.status()) last = *st;
        return pred(last);
      },
      timeout);
  return last;
}

// A bridge recording replayed on the physics from rest at primary position with the motor angles each period
// reports: its rows, and the largest orientation gap to the replay and the largest excursion (half-radians).
struct Replay {
  std::size_t rows = 0;
  double worst = 0.0, moved = 0.0;
};
Replay replay_recording(const std::string& path) {
  std::vector<std::string> h;
  const auto rows = csv_rows(path, h);
  const int m0 = column(h, "motor_IR"), rx = column(h, "r_x");
  Replay out;
  if (m0 < 0 || rx < 0) return out;
  std::vector<Vec6> u;
  for (const auto& r : rows) u.push_back(Eigen::Map<const Vec6>(&r[static_cast<std::size_t>(m0)]));
  const PlantModel model(default_plant_params());
  auto integrator = make_integrator(model);
  const Trajectory replay = simulate(*integrator, PlantState::at_rest(Vec3::Zero()), u);
  if (replay.samples.size() != rows.size() + 1) return out;
  out.rows = rows.size();
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Vec3 r(rows[k][static_cast<std::size_t>(rx)], rows[k][static_cast<std::size_t>(rx) + 1],
                 rows[k][static_cast<std::size_t>(rx) + 2]);
    out.worst = std::max(out.worst, (r - replay.samples[k + 1].r).norm());
    out.moved = std::max(out.moved, r.norm());
  }
  return out;
}

// After an emergency stop at stop_ns: when the states first show the motors at the hold, and whether they leave it.
struct StopSeen {
  std::int64_t at_hold_ns = 0;
  bool left_hold_after = false;
};
// tolerance: 1e-6 rad over the serial line (binary32).
StopSeen stop_seen(const std::vector<controller::MeasuredState>& states, const Vec6& hold, std::int64_t stop_ns,
                   double tolerance = 1e-12) {
  StopSeen out;
  for (const auto& x : states) {
    if (x.stamp_ns < stop_ns) continue;
    const bool at_hold = (x.motor - hold).cwiseAbs().maxCoeff() < tolerance;
    if (at_hold && out.at_hold_ns == 0)
      out.at_hold_ns = x.stamp_ns;
    else if (out.at_hold_ns && !at_hold)
      out.left_hold_after = true;
  }
  return out;
}
}  // namespace

TEST(Robot, ExecutedPlanMatchesThePlanAndAPhysicsReplayOfWhatTheRobotReceived) {
  const std::string dir = test::test_dir("robot_execute");
  const int domain = 121;
  setenv("XDG_CACHE_HOME", (dir + "/cache").c_str(), 1);
  auto server = start({EYEPLANT_SERVER_BIN, "--id", "s1", "--workers", "1", "--surrogate", EYEPLANT_TEST_SURROGATE},
                      domain, dir + "/server.log", "ready in domain");
  auto br = start_bridge(dir, domain, {"--record", dir + "/record.csv"});
  std::vector<std::string> argv = {EYEPLANT_BIN, "execute", "--goal-deg",         "12,-8",
                                   "--json",     "--out",   dir + "/measured.csv"};
  for (const auto& a : dds(domain)) argv.push_back(a);
  const auto [rc, out] = test::run(argv, dir + "/execute.log");
  ASSERT_EQ(rc, 0) << out;
  const nlohmann::json j = nlohmann::json::parse(out.substr(out.find('{'), out.rfind('}') - out.find('{') + 1));
  // the robot (noise-free, no latency) ends where the plan's physics ends when every command reached it in its
  // own period; one lost to clock jitter (two in one bridge period: the newest wins) leaves the previous one a
  // period longer, and the end moves by up to a few tenths of a degree
  const int sent = j["stream"]["commands_sent"], missed = j["stream"]["commands_missed"];
  EXPECT_GT(sent, 150);
  EXPECT_LT(missed, sent / 2) << j.dump(2);  // a busy machine costs commands (README: bench figures); not most of them
  EXPECT_LT(j["measured"]["end_vs_plan_deg"].get<double>(), missed == 0 ? 1e-3 : 1.0) << j.dump(2);
  EXPECT_LT(j["measured"]["final_error_deg"].get<double>(), 1.0);
  EXPECT_LT(j["measured"]["start_error_deg"].get<double>(), 0.01);
  EXPECT_NEAR(j["measured"]["peak_velocity_deg_s"].get<double>(), j["planned"]["peak_velocity_deg_s"].get<double>(),
              0.1 * j["planned"]["peak_velocity_deg_s"].get<double>());

  br->signal(SIGTERM);
  ASSERT_EQ(br->wait(std::chrono::seconds(10)), 0) << br->output();
  // replay: the emulated robot started at rest at primary position; each period's reported motor angles are
  // what it held over that period, with their timing (one row per period)
  const Replay replay = replay_recording(dir + "/record.csv");
  ASSERT_GT(replay.rows, 700u);  // the settle, the plan, the hold timeout
  EXPECT_GT(replay.moved, 0.1);  // the saccade is in the recording
  EXPECT_LT(replay.worst, 1e-7) << "half-radians between the measured and the replayed orientation";
}

// The bridge's own program (issue 29): bad options, a rate the emulated robot cannot run at and a missing plant file
// end with status 1 and a sentence naming the program, before any DDS participant exists.
TEST(Robot, TheBridgeProgramRefusesBadOptionsWithASentence) {
  const std::string dir = test::test_dir("robot_bridge_options");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--rat", "1000"}, "eyeplant-bridge: The following arguments were not expected: 1000 --rat"},
      {{"--rate", "500"}, "eyeplant-bridge: the emulated robot advances one plant sample per period"},
      {{"--rate", "5"}, "eyeplant-bridge: --rate must be within 10..10000 Hz"},
      {{"--config", dir + "/none.json"}, "eyeplant-bridge: --config: File does not exist"},
      {{"--robot", "serial:" + dir + "/no-such-tty"}, "eyeplant-bridge: cannot open the serial line"}};
  int k = 0;
  for (const auto& [args, said] : cases) {
    std::vector<std::string> argv = {EYEPLANT_BRIDGE_BIN, "--seconds", "1"};
    argv.insert(argv.end(), args.begin(), args.end());
    const auto [rc, out] = test::run(argv, dir + "/case" + std::to_string(k++) + ".log");
    EXPECT_EQ(rc, 1) << out;
    EXPECT_NE(out.find(said), std::string::npos) << out;
  }
}

TEST(Robot, StoppedCommandStreamBringsTheHoldWithinTheTimeout) {
  const std::string dir = test::test_dir("robot_hold");
  const int domain = 122;
  auto br = start_bridge(dir, domain, {"--hold-timeout-ms", "50"});
  controller::RobotStream r(domain, EYEPLANT_DDS_CONFIG);
  const wire::RobotStatusInfo st = r.wait_for_bridge(std::chrono::seconds(20));
  EXPECT_EQ(st.mode, RobotMode::Hold);  // nothing commanded yet
  const Vec6 hold = hold_of(st);
  Vec6 u = hold;
  u(LR) += 0.3;
  std::vector<Vec6> cmds(300, u);
  for (int k = 100; k < 105; ++k) cmds[k](IO) = std::nan("");  // broken commands among good ones: ignored and counted
  r.stream(cmds);
  const auto stopped = std::chrono::steady_clock::now();
  const wire::RobotStatusInfo held = wait_status(
      r, [](const auto& x) { return x.mode == RobotMode::Hold; }, std::chrono::seconds(2));
  const double after_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - stopped).count();
  ASSERT_EQ(held.mode, RobotMode::Hold);
  EXPECT_LT(after_ms, 50.0 + 100.0) << "the hold came " << after_ms << " ms after the last command";
  EXPECT_GE(held.holds, 1u);
  EXPECT_GE(held.commands_rejected, 1u);  // of the 5 (the newest-wins rule may drop some before they are looked at)
  EXPECT_LE(held.commands_rejected, 5u);
  EXPECT_GE(held.commands_received, 150u);  // of 300: the newest wins when two arrive in one period
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const auto states = r.take_states();
  ASSERT_FALSE(states.empty());
  bool followed = false;
  for (const auto& x : states) {
    followed = followed || std::abs(x.motor(LR) - u(LR)) < 1e-12;
    EXPECT_TRUE(x.motor.allFinite());
  }
  EXPECT_TRUE(followed);  // while commanded, the motors were where the commands said
  EXPECT_LT((states.back().motor - hold).norm(), 1e-12);
}

TEST(Robot, EmergencyStopActsWithinAPeriodAndLatchesUntilReset) {
  const std::string dir = test::test_dir("robot_estop");
  const int domain = 123;
  auto br = start_bridge(dir, domain, {});
  controller::RobotStream r(domain, EYEPLANT_DDS_CONFIG);
  const Vec6 hold = hold_of(r.wait_for_bridge(std::chrono::seconds(20)));
  Vec6 u = hold;
  u(MR) += 0.5;
  std::int64_t estop_ns = 0;
  std::thread streamer([&] { r.stream(std::vector<Vec6>(600, u)); });
  std::this_thread::sleep_for(std::chrono::milliseconds(250));
  estop_ns = wire::now_ns();
  r.control(wire::RobotControl::EmergencyStop);
  streamer.join();
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const auto states = r.take_states();
  bool commanded_before = false;
  for (const auto& x : states)
    commanded_before = commanded_before || (x.stamp_ns < estop_ns && (x.motor - hold).norm() >= 1e-12);
  const auto [at_hold_ns, left_hold_after] = stop_seen(states, hold, estop_ns);
  EXPECT_TRUE(commanded_before);
  ASSERT_GT(at_hold_ns, 0);
  // the stop's own delivery over reliable DDS, then one period (0.6-1.0 ms measured; the bound leaves room for a busy
  // machine)
  const double stop_ms = static_cast<double>(at_hold_ns - estop_ns) * 1e-6;
  std::printf("emergency stop to the motors at the hold: %.2f ms\n", stop_ms);
  EXPECT_LT(stop_ms, 20.0) << "ms from the stop to the hold";
  EXPECT_FALSE(left_hold_after);  // the commands that kept coming were ignored
  EXPECT_EQ(wait_status(
                r, [](const auto& x) { return x.mode == RobotMode::Estop; }, std::chrono::seconds(2))
                .mode,
            RobotMode::Estop);
  r.control(wire::RobotControl::Reset);
  EXPECT_EQ(wait_status(
                r, [](const auto& x) { return x.mode == RobotMode::Hold; }, std::chrono::seconds(2))
                .mode,
            RobotMode::Hold);
  r.take_states();
  r.stream(std::vector<Vec6>(100, u));
  std::this_thread::sleep_for(std::chrono::milliseconds(10));
  bool moving_again = false;
  for (const auto& x : r.take_states()) moving_again = moving_again || std::abs(x.motor(MR) - u(MR)) < 1e-12;
  EXPECT_TRUE(moving_again);
}

TEST(Robot, SerialFramingSurvivesGarbageBadCrcAndTruncatedFramesAndCountsThem) {
  const std::string dir = test::test_dir("robot_serial_garbage");
  const int domain = 124;
  const bridge::PtyPair pty = bridge::open_pty();
  bridge::SerialPort line(pty.master);  // this test is the robot's end
  auto br = start_bridge(dir, domain, {"--robot", "serial:" + pty.slave_path, "--link-timeout-ms", "5000"});
  controller::RobotStream r(domain, EYEPLANT_DDS_CONFIG);
  const Vec6 hold = hold_of(r.wait_for_bridge(std::chrono::seconds(20)));

  bridge::StateFrame f;
  f.r = Vec3(0.0, 0.01, -0.02);
  f.motor = hold;
  bridge::FrameBytes b;
  auto send = [&](std::size_t cut, bool corrupt) {
    const std::size_t n = bridge::encode(f, b);
    if (corrupt) b[30] ^= 0x40;
    line.write_all(std::span<const std::uint8_t>(b.data(), std::min(cut, n)));
  };
  std::vector<std::uint8_t> garbage(700);
  for (std::size_t i = 0; i < garbage.size(); ++i) garbage[i] = static_cast<std::uint8_t>((i * 37) % 251);
  line.write_all(garbage);
  for (int k = 0; k < 5; ++k) ++f.sequence, send(1000, true);  // bad CRC
  for (int k = 0; k < 3; ++k) ++f.sequence, send(30, false);   // truncated, each followed by the next frame
  for (int k = 0; k < 60; ++k) {
    ++f.sequence;
    send(1000, false);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const wire::RobotStatusInfo st = wait_status(
      r, [](const auto& x) { return x.states_published >= 60 && x.frames_rejected >= 8; }, std::chrono::seconds(3));
  EXPECT_GE(st.frames_rejected, 8u);
  EXPECT_GE(st.states_published, 60u);
  EXPECT_TRUE(br->running());
  // what the bridge sent meanwhile: whole, valid command frames at the hold
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  bridge::FrameParser p;
  std::size_t commands = 0;
  std::array<std::uint8_t, 4096> buf;
  for (std::size_t n; (n = line.read_some(buf)) > 0;)
    p.feed(
        std::span<const std::uint8_t>(buf.data(), n),
        [&](const bridge::CommandFrame& c) {
          ++commands;
          EXPECT_LT((c.u - hold).norm(), 1e-5);
        },
        [](const bridge::StateFrame&) {});
  EXPECT_GT(commands, 20u);
  EXPECT_EQ(p.counters().rejected(), 0u);
  br->signal(SIGTERM);
  EXPECT_EQ(br->wait(std::chrono::seconds(10)), 0) << br->output();
}

TEST(Robot, EmulatedFirmwareOverAPseudoTerminalFollowsTheStreamAndIsFoundAgainAfterARestart) {
  const std::string dir = test::test_dir("robot_firmware");
  const int domain = 125;
  const std::string link = dir + "/robot.pty";
  auto fw = start_firmware(link, dir + "/firmware.log");
  auto br = start_bridge(dir, domain, {"--robot", "serial:" + link});
  controller::RobotStream r(domain, EYEPLANT_DDS_CONFIG);
  const Vec6 hold = hold_of(r.wait_for_bridge(std::chrono::seconds(20)));
  std::vector<Vec6> u(400, hold);
  for (std::size_t t = 0; t < u.size(); ++t)
    u[t](LR) += 0.3 * std::sin(0.02 * static_cast<double>(t)),
        u[t](MR) -= 0.3 * std::sin(0.02 * static_cast<double>(t));
  r.take_states();
  const auto sent = r.stream(u);
  // the states of the last commands come back over the line and DDS after the stream: gathered until the last
  // command's state arrives (at most a second), not for a fixed time
  std::vector<controller::MeasuredState> states;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  do {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    for (const auto& x : r.take_states()) states.push_back(x);
  } while ((states.empty() || states.back().command_sequence < sent.back().sequence) &&
           std::chrono::steady_clock::now() < until);
  std::size_t matched = 0;
  double moved = 0.0;
  for (const auto& x : states) {
    if (x.command_sequence < sent.front().sequence || x.command_sequence > sent.back().sequence) continue;
    const Vec6& want = u[x.command_sequence - sent.front().sequence];
    EXPECT_LT((x.motor - want).cwiseAbs().maxCoeff(), 1e-6);  // binary32 on the line
    moved = std::max(moved, std::abs(x.r.z()));
    ++matched;
  }
  EXPECT_GT(matched, 350u);
  EXPECT_GT(moved, 0.01);  // the eye turned
  const auto st = r.status();
  ASSERT_TRUE(st);
  EXPECT_EQ(st->frames_rejected, 0u);
  EXPECT_NE(std::string(st->robot).find("serial:"), std::string::npos);

  // the firmware goes away: a fault, with the reason; it comes back on the same link: found again
  fw->signal(SIGTERM);
  ASSERT_EQ(fw->wait(std::chrono::seconds(10)), 0) << fw->output();
  const auto down = wait_status(
      r, [](const auto& x) { return x.mode == RobotMode::Fault; }, std::chrono::seconds(3));
  ASSERT_EQ(down.mode, RobotMode::Fault);
  EXPECT_FALSE(down.fault.empty());
  fw = std::make_unique<Process>(std::vector<std::string>{EYEPLANT_BIN, "robot-firmware", "--link", link},
                                 dir + "/firmware2.log");
  const auto up = wait_status(
      r, [](const auto& x) { return x.mode == RobotMode::Hold; }, std::chrono::seconds(5));
  ASSERT_EQ(up.mode, RobotMode::Hold) << up.fault;
  r.take_states();
  std::size_t flowing = 0;  // states flow again: more than 20, within half a second
  for (const auto by = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
       flowing <= 20 && std::chrono::steady_clock::now() < by;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    flowing += r.take_states().size();
  }
  EXPECT_GT(flowing, 20u);
  EXPECT_TRUE(br->running());
}

// 021: over the serial line the firmware plays a trajectory on its own clock from the chunks it buffers: every point
// applied once, in order (no underrun, no frame lost), the measured motors at the points, the bridge's status and the
// firmware's own counters agree; an emergency stop mid-trajectory reaches the motors within a few periods.
TEST(Robot, SerialFirmwarePlaysTrajectoriesFromItsBufferAndStopsOnAnEmergencyStop) {
  const std::string dir = test::test_dir("robot_serial_trajectory");
  const int domain = 132;
  const std::string link = dir + "/robot.pty";
  auto fw = start_firmware(link, dir + "/firmware.log");
  auto br = start_bridge(dir, domain, {"--robot", "serial:" + link});
  controller::RobotStream r(domain, EYEPLANT_DDS_CONFIG);
  const Vec6 hold = hold_of(r.wait_for_bridge(std::chrono::seconds(20)));
  std::vector<Vec6> u(1500, hold);  // longer than the firmware's buffer of 1024 points
  for (std::size_t t = 0; t < u.size(); ++t) {
    const double d = 0.4 * std::sin(0.01 * static_cast<double>(t));
    u[t](LR) += d, u[t](MR) -= d;
  }
  r.take_states();
  const auto sent = r.send_trajectory(u);
  const auto done = r.wait_for_trajectory(std::chrono::seconds(10));
  ASSERT_EQ(done.trajectory_state, wire::TrajectoryState::Done) << done.trajectory_message;
  EXPECT_EQ(done.trajectory_point, u.size());
  EXPECT_EQ(done.trajectory_underruns, 0u);
  EXPECT_EQ(done.frames_rejected, 0u);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  std::set<std::uint64_t> applied;
  std::size_t twice = 0;
  for (const auto& x : r.take_states()) {
    if (x.command_sequence < sent.front().sequence || x.command_sequence > sent.back().sequence) continue;
    EXPECT_LT((x.motor - u[x.command_sequence - sent.front().sequence]).cwiseAbs().maxCoeff(),
              1e-6);  // binary32 on the line
    if (!applied.insert(x.command_sequence).second && x.command_sequence != sent.back().sequence) ++twice;
  }
  EXPECT_GT(applied.size(), 1000u);  // states lost on the way back excepted (best effort: a loaded machine loses some)
  EXPECT_EQ(twice, 0u);              // each point in a period of its own (the last is held after the end)

  Vec6 away = hold;
  away(LR) += 0.3, away(MR) -= 0.3;
  r.send_trajectory(std::vector<Vec6>(3000, away));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  r.take_states();
  const std::int64_t estop_ns = wire::now_ns();
  r.control(wire::RobotControl::EmergencyStop);
  const auto aborted = r.wait_for_trajectory(std::chrono::seconds(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_EQ(aborted.trajectory_state, wire::TrajectoryState::Aborted);
  const auto [at_hold_ns, left_hold_after] = stop_seen(r.take_states(), hold, estop_ns, 1e-6);
  ASSERT_GT(at_hold_ns, 0);
  const double stop_ms = static_cast<double>(at_hold_ns - estop_ns) * 1e-6;
  std::printf("emergency stop mid-trajectory over the serial line, to the motors at the hold: %.2f ms\n", stop_ms);
  EXPECT_LT(stop_ms, 20.0);
  EXPECT_FALSE(left_hold_after);

  fw->signal(SIGTERM);
  ASSERT_EQ(fw->wait(std::chrono::seconds(10)), 0) << fw->output();
  std::printf("%s", fw->output().substr(fw->output().find("firmware:")).c_str());
  EXPECT_NE(fw->output().find("2 trajectories (1 aborted), "), std::string::npos) << fw->output();
  EXPECT_NE(fw->output().find(" 0 underruns"), std::string::npos) << fw->output();
  EXPECT_NE(fw->output().find(" 0 lost;"), std::string::npos) << fw->output();
}

// The noise-free physics of what a robot run's motors held: each saccade of DIR (targets-24: from rest at primary
// position) replayed with the applied commands of its trajectory file, analysed as a physics run is.
nlohmann::json replayed_summary(const std::string& dir) {
  std::vector<SaccadeRecord> records;
  const PlantModel model(default_plant_params());
  auto integrator = make_integrator(model);
  for (const SaccadeRow& row : read_saccade_table(dir)) {
    const CsvTable t = read_csv(dir + "/trajectories/" + std::to_string(row.index) + ".csv");
    SaccadeRecord r;
    r.name = row.name;
    r.goal = rvec_from_az_el_deg(row.goal_az_deg, row.goal_el_deg);
    const auto u0 = static_cast<std::size_t>(t.column("u_IR"));
    for (std::size_t k = 0; k + 1 < t.rows.size(); ++k) r.commands.push_back(Eigen::Map<const Vec6>(&t.rows[k][u0]));
    r.samples = simulate(*integrator, PlantState::at_rest(r.start), r.commands).samples;
    records.push_back(std::move(r));
  }
  return analysis_json(analyze_saccades(records));  // as summary.json carries it
}

// 021: the analyses of the 24-target set executed on a robot whose orientation sensor is noisy (0.0005 half-rad,
// 0.06 deg: less than a search coil's), and separately whose velocity sensor is, agree with the noise-free physics
// once the measured samples go through the velocity filter (Savitzky-Golay, execute's default).
TEST(Robot, AnalysesOfANoisyRobotAgreeWithThePhysicsThroughTheVelocityFilter) {
  const std::string dir = test::test_dir("robot_noise");
  const int domain = 126;
  setenv("XDG_CACHE_HOME", (dir + "/cache").c_str(), 1);
  auto server = start({EYEPLANT_SERVER_BIN, "--id", "s1", "--workers", "1", "--surrogate", EYEPLANT_TEST_SURROGATE},
                      domain, dir + "/server.log", "ready in domain");
  for (const auto& [name, noise] :
       {std::pair<std::string, std::vector<std::string>>{"noise_r", {"--noise-r", "0.0005"}},
        {"noise_w", {"--noise-w", "0.05"}}}) {
    auto br = start_bridge(dir, domain, noise);
    std::vector<std::string> argv = {EYEPLANT_BIN, "execute", "--experiment", "targets-24",
                                     "--planner",  "linear",  "--out-dir",    dir + "/" + name};
    for (const auto& a : dds(domain)) argv.push_back(a);
    const auto [rc, out] = test::run(argv, dir + "/" + name + ".log");
    ASSERT_EQ(rc, 0) << out;
    const nlohmann::json robot = nlohmann::json::parse(std::ifstream(dir + "/" + name + "/summary.json"));
    // against the physics of the commands the robot's motors held (a command lost to the 1 kHz stream under load
    // changes the movement, not the sensor: that is the stream's business, not the filter's)
    const nlohmann::json physics = replayed_summary(dir + "/" + name);
    EXPECT_EQ(robot["provenance"]["velocity_filter"]["window_samples"], 21) << name;
    const double hv = robot["hv_velocity_correlation"]["mean"], hv0 = physics["hv_velocity_correlation"]["mean"];
    const double m = robot["main_sequence"]["vpk_times_d_deg"]["m"],
                 m0 = physics["main_sequence"]["vpk_times_d_deg"]["m"];
    const double width = robot["listing_plane"]["width_deg"], width0 = physics["listing_plane"]["width_deg"];
    std::printf(
        "%s: H-V correlation %.3f (physics %.3f), Vpk D slope %.4f (%.4f), Listing's plane width %.3f deg (%.3f)\n",
        name.c_str(), hv, hv0, m, m0, width, width0);
    EXPECT_NEAR(hv, hv0, 0.05) << name;
    EXPECT_NEAR(m, m0, 0.05 * m0) << name;
    EXPECT_NEAR(width, width0, 0.1) << name;
    br->signal(SIGTERM);
    ASSERT_EQ(br->wait(std::chrono::seconds(10)), 0) << br->output();
  }
}

// 021: a trajectory is played on the bridge's own clock: an emergency stop mid-way acts within a period (as in
// stream mode) and aborts it at the point reached; a trajectory that fails the checks is refused with why; a
// stream command while one plays is ignored and counted.
TEST(Robot, TrajectoryPlaysOnTheBridgeClockAndAnEmergencyStopAbortsItWithinAPeriod) {
  const std::string dir = test::test_dir("robot_trajectory");
  const int domain = 128;
  auto br = start_bridge(dir, domain, {});
  controller::RobotStream r(domain, EYEPLANT_DDS_CONFIG);
  const Vec6 hold = hold_of(r.wait_for_bridge(std::chrono::seconds(20)));
  Vec6 u = hold;
  u(MR) += 0.5;
  Vec6 far = hold;
  far(LR) += 3.0;  // one period: 3 rad, beyond the 1.5 rad slew of a period
  r.send_trajectory(std::vector<Vec6>{hold, far});
  const auto refused = r.wait_for_trajectory(std::chrono::seconds(5));
  EXPECT_EQ(refused.trajectory_state, wire::TrajectoryState::Refused);
  EXPECT_NE(refused.trajectory_message.find("point 1 steps faster than the slew limit"), std::string::npos)
      << refused.trajectory_message;

  r.take_states();
  r.send_trajectory(std::vector<Vec6>(2000, u));
  std::this_thread::sleep_for(std::chrono::milliseconds(250));
  r.stream(std::vector<Vec6>(5, hold));  // the stream cannot take over a trajectory by accident
  const std::int64_t estop_ns = wire::now_ns();
  r.control(wire::RobotControl::EmergencyStop);
  const auto aborted = r.wait_for_trajectory(std::chrono::seconds(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(aborted.trajectory_state, wire::TrajectoryState::Aborted);
  EXPECT_NE(aborted.trajectory_message.find("emergency stop at point"), std::string::npos)
      << aborted.trajectory_message;
  EXPECT_GT(aborted.trajectory_point, 100u);
  EXPECT_LT(aborted.trajectory_point, 2000u);
  EXPECT_GE(aborted.stream_commands_ignored, 1u);  // of 5: two in one period, the stream's keep-last-1 keeps the newest
  EXPECT_LE(aborted.stream_commands_ignored, 5u);
  const auto states = r.take_states();
  bool followed_before = false;
  for (const auto& x : states)
    followed_before = followed_before || (x.stamp_ns < estop_ns && std::abs(x.motor(MR) - u(MR)) < 1e-12);
  const auto [at_hold_ns, left_hold_after] = stop_seen(states, hold, estop_ns);
  EXPECT_TRUE(followed_before);  // the trajectory drove the motors, through the stream commands sent meanwhile
  ASSERT_GT(at_hold_ns, 0);
  const double stop_ms = static_cast<double>(at_hold_ns - estop_ns) * 1e-6;
  std::printf("emergency stop mid-trajectory to the motors at the hold: %.2f ms\n", stop_ms);
  EXPECT_LT(stop_ms, 20.0);
  EXPECT_FALSE(left_hold_after);
  r.send_trajectory(std::vector<Vec6>(10, u));  // refused while the stop latches
  EXPECT_EQ(r.wait_for_trajectory(std::chrono::seconds(5)).trajectory_state, wire::TrajectoryState::Refused);
}

// 021: execute sends each plan as one trajectory: with a 2-worker server planning a batch beside it on this
// 2-core machine, the bridge applies every point of every trajectory (none missed; a point in a period that starts
// late is applied late, counted), and the recorded run is the physics of what the robot received.
namespace {
struct BusyRun {
  wire::RobotStatusInfo status;
  std::uint64_t points = 0;
  bool overlapped = false;
  std::unique_ptr<Process> server, bridge;  // still running
};
// Three executions (trajectories) on the bridge started with `bridge_args` while a 2-worker server plans zero-initial.
BusyRun execute_beside_a_batch(const std::string& dir, int domain, const std::vector<std::string>& bridge_args) {
  setenv("XDG_CACHE_HOME", (dir + "/cache").c_str(), 1);
  BusyRun run;
  run.server = start({EYEPLANT_SERVER_BIN, "--id", "s1", "--workers", "2", "--surrogate", EYEPLANT_TEST_SURROGATE},
                     domain, dir + "/server.log", "ready in domain");
  run.bridge = start_bridge(dir, domain, bridge_args);
  std::vector<std::string> batch = {EYEPLANT_BIN, "batch", "--experiment", "zero-initial",
                                    "--planner",  "narx",  "--out",        dir + "/batch"};
  for (const auto& a : dds(domain)) batch.push_back(a);
  Process busy(batch, dir + "/batch.log");
  EXPECT_TRUE(test::eventually([&] { return busy.output().find("server(s) found") != std::string::npos; },
                               std::chrono::seconds(30)))
      << busy.output();  // the batch is planning when the first trajectory goes out
  controller::RobotStream r(domain, EYEPLANT_DDS_CONFIG);
  for (const char* goal : {"15,10", "-12,5", "8,-14"}) {
    std::vector<std::string> argv = {EYEPLANT_BIN, "execute", "--goal-deg", goal, "--planner", "linear", "--json"};
    for (const auto& a : dds(domain)) argv.push_back(a);
    const auto [rc, out] = test::run(argv, dir + "/execute.log");
    EXPECT_EQ(rc, 0) << out;
    if (rc != 0) return run;
    const nlohmann::json j = nlohmann::json::parse(out.substr(out.find('{'), out.rfind('}') - out.find('{') + 1));
    EXPECT_EQ(j["stream"]["delivery"], "trajectory");
    const auto st = r.wait_for_bridge(std::chrono::seconds(5));
    EXPECT_EQ(st.trajectory_state, wire::TrajectoryState::Done) << goal;
    run.points += st.trajectory_point;
  }
  run.overlapped = busy.running();  // 199 plans on 2 workers take about as long as the three executions
  run.status = r.wait_for_bridge(std::chrono::seconds(5));
  const auto& st = run.status;
  std::printf(
      "bridge beside a batch (%s at the end): %llu periods, %llu overruns, %llu trajectory points (%llu late, %llu "
      "underruns), "
      "%llu stream commands missed\n",
      run.overlapped ? "still planning" : "done", static_cast<unsigned long long>(st.ticks),
      static_cast<unsigned long long>(st.overruns), static_cast<unsigned long long>(run.points),
      static_cast<unsigned long long>(st.trajectory_points_late),
      static_cast<unsigned long long>(st.trajectory_underruns), static_cast<unsigned long long>(st.commands_missed));
  return run;
}
}  // namespace

TEST(Robot, TrajectoriesLoseNoCommandWhileTheServerPlansABatchBeside) {
  const std::string dir = test::test_dir("robot_busy");
  const BusyRun run = execute_beside_a_batch(dir, 129, {"--record", dir + "/record.csv"});
  EXPECT_EQ(run.status.commands_missed, 0u);
  run.bridge->signal(SIGTERM);
  ASSERT_EQ(run.bridge->wait(std::chrono::seconds(10)), 0) << run.bridge->output();
  const Replay replay = replay_recording(dir + "/record.csv");
  ASSERT_GT(replay.rows, 1000u);
  EXPECT_LT(replay.worst, 1e-7) << "half-radians between the measured and the replayed orientation";
}

// The same over the serial line: the firmware plays each trajectory from its buffer on its own clock, and neither the
// bridge nor the firmware misses a point (no underrun, no frame lost on the line).
TEST(Robot, SerialFirmwareLosesNoPointWhileTheServerPlansABatchBeside) {
  const std::string dir = test::test_dir("robot_busy_serial");
  const std::string link = dir + "/robot.pty";
  auto fw = start_firmware(link, dir + "/firmware.log");
  const BusyRun run = execute_beside_a_batch(dir, 133, {"--robot", "serial:" + link});
  EXPECT_EQ(run.status.commands_missed, 0u);
  EXPECT_EQ(run.status.trajectory_underruns, 0u);
  EXPECT_GT(run.points, 300u);
  fw->signal(SIGTERM);  // before the bridge closes the line
  ASSERT_EQ(fw->wait(std::chrono::seconds(10)), 0) << fw->output();
  std::printf("%s", fw->output().substr(fw->output().find("firmware:")).c_str());
  EXPECT_NE(fw->output().find("3 trajectories (0 aborted), "), std::string::npos) << fw->output();
  EXPECT_NE(fw->output().find(" 0 underruns"), std::string::npos) << fw->output();
  EXPECT_NE(fw->output().find(" 0 lost;"), std::string::npos) << fw->output();
}

// Issue 30: a robot whose plant is drawn from a seed (stiffness, spindle, each axis's damping and inertia 5 %, every
// rest length 1 mm; 3 periods late, noisy sensors), identified through the bridge by `eyeplant identify` (an 8 s
// excitation), then targets-24 executed on it planned on the nominal and on the identified plant (physics planner).
namespace {
// The primaries' end off the goal, p50 and max (deg), of an `execute --experiment` directory (its summary).
std::pair<double, double> primary_miss(const std::string& dir) {
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(dir + "/summary.json"));
  const nlohmann::json& e = j.at("corrective_saccades").at("primary_error_deg");
  return {e.at("p50").get<double>(), e.at("max").get<double>()};
}
}  // namespace

TEST(Robot, IdentifyThroughTheBridgeRecoversARobotDrawnFromASeedAndItsSaccadesLandOnTheIdentifiedPlant) {
  const std::string dir = test::test_dir("robot_identify");
  const int domain = 221;
  setenv("XDG_CACHE_HOME", (dir + "/cache").c_str(), 1);
  auto server = start({EYEPLANT_SERVER_BIN, "--id", "s1", "--workers", "1", "--surrogate", EYEPLANT_TEST_SURROGATE},
                      domain, dir + "/server.log", "ready in domain");
  auto br = start_bridge(dir, domain,
                         {"--latency-ms", "3", "--noise-r", "0.0005", "--noise-w", "0.05", "--robot-plant-seed", "7",
                          "--robot-plant-spread", "5", "--robot-plant-rest-cables", "6"});
  std::vector<std::string> id = {EYEPLANT_BIN, "identify", "--out",         dir + "/robot.json",
                                 "--seconds",  "8",        "--max-latency", "5"};
  for (const auto& a : dds(domain)) id.push_back(a);
  const auto [rc, out] = test::run(id, dir + "/identify.log");
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("latency: 3 periods"), std::string::npos) << out;
  EXPECT_NE(out.find("exciting: "), std::string::npos) << out;
  EXPECT_TRUE(std::filesystem::exists(dir + "/robot-figures/held_out.dat"));
  EXPECT_GT(identification_data_from_recording(dir + "/robot-recording.csv").periods(), 7000u);

  const PlantParams robot = perturbed_plant(default_plant_params(), {7, 0.05, 1e-3, kCables});
  const PlantParams fitted = load_plant_config(dir + "/robot.json"), nominal = default_plant_params();
  auto rel = [](double a, double b) { return std::abs(a / b - 1.0); };
  for (int a = 0; a < 3; ++a) {
    const double k_i = robot.cable_stiffness / robot.inertia(a), d_i = robot.damping(a) / robot.inertia(a);
    std::printf("axis %d: k/I %.5g (robot %.5g, nominal %.5g), D/I %.5g (robot %.5g, nominal %.5g)\n", a,
                fitted.cable_stiffness / fitted.inertia(a), k_i, nominal.cable_stiffness / nominal.inertia(a),
                fitted.damping(a) / fitted.inertia(a), d_i, nominal.damping(a) / nominal.inertia(a));
    EXPECT_LT(rel(fitted.cable_stiffness / fitted.inertia(a), k_i), 0.03) << a;
    EXPECT_LT(rel(fitted.damping(a) / fitted.inertia(a), d_i), 0.03) << a;
  }
  std::printf("r_sp %.6g (robot %.6g, nominal %.6g)\n", fitted.spindle_radius, robot.spindle_radius,
              nominal.spindle_radius);
  EXPECT_LT(rel(fitted.spindle_radius, robot.spindle_radius), 0.03);
  for (int m = 0; m < kCables; ++m) {
    const auto c = static_cast<std::size_t>(m);
    std::printf("l0[%d] off the robot's by %.3f mm (nominal's by %.3f mm)\n", m,
                1e3 * (fitted.cables[c].rest_length - robot.cables[c].rest_length),
                1e3 * (nominal.cables[c].rest_length - robot.cables[c].rest_length));
    EXPECT_LT(std::abs(fitted.cables[c].rest_length - robot.cables[c].rest_length), 0.3e-3) << m;
  }

  std::map<std::string, std::pair<double, double>> miss;
  for (const std::string name : {"nominal", "identified"}) {
    std::vector<std::string> ex = {EYEPLANT_BIN, "execute", "--experiment", "targets-24",
                                   "--planner",  "physics", "--out-dir",    dir + "/" + name};
    if (name == "identified") ex.insert(ex.end(), {"--config", dir + "/robot.json"});
    for (const auto& a : dds(domain)) ex.push_back(a);
    const auto [erc, eout] = test::run(ex, dir + "/" + name + ".log");
    ASSERT_EQ(erc, 0) << eout;
    miss[name] = primary_miss(dir + "/" + name);
    std::printf("targets-24 planned on the %s plant: end off the goal p50 %.3f deg, max %.3f deg\n", name.c_str(),
                miss[name].first, miss[name].second);
  }
  // the targets, on the planner that plans on the plant itself (narx's own error is up to ~0.2 deg)
  EXPECT_LE(miss["identified"].first, 0.1);
  EXPECT_LE(miss["identified"].second, 0.3);
  EXPECT_LT(miss["identified"].first, 0.2 * miss["nominal"].first);
  br->signal(SIGTERM);
  ASSERT_EQ(br->wait(std::chrono::seconds(10)), 0) << br->output();
}

// No bridge: a sentence and a non-zero exit. A bridge stopped mid-excitation: the recording so far is kept, its path
// said, and `--from-recording` fits it.
TEST(Robot, IdentifyWithoutABridgeSaysSoAndABridgeStoppedMidExcitationLeavesAFittableRecording) {
  const std::string dir = test::test_dir("robot_identify_stop");
  const int domain = 222;
  std::vector<std::string> id = {EYEPLANT_BIN, "identify",      "--out", dir + "/robot.json",   "--seconds",
                                 "8",          "--max-latency", "2",     "--bridge-timeout-ms", "1000"};
  for (const auto& a : dds(domain)) id.push_back(a);
  const auto [rc0, out0] = test::run(id, dir + "/none.log");
  EXPECT_NE(rc0, 0);
  EXPECT_NE(out0.find("no robot bridge answered"), std::string::npos) << out0;
  EXPECT_FALSE(std::filesystem::exists(dir + "/robot.json"));

  auto br = start_bridge(dir, domain, {"--noise-r", "0.0005"});
  test::Process ident(id, dir + "/stopped.log");
  std::this_thread::sleep_for(std::chrono::seconds(4));
  br->signal(SIGTERM);
  ASSERT_EQ(br->wait(std::chrono::seconds(10)), 0) << br->output();
  EXPECT_NE(ident.wait(std::chrono::seconds(30)), 0);
  const std::string rec = dir + "/robot-recording.csv";
  EXPECT_NE(ident.output().find("is kept in " + rec), std::string::npos) << ident.output();
  EXPECT_FALSE(std::filesystem::exists(dir + "/robot.json"));
  const std::size_t periods = identification_data_from_recording(rec).periods();
  std::printf("recorded before the bridge stopped: %zu periods\n", periods);
  EXPECT_GT(periods, 1000u);
  const auto [rc, out] =
      test::run({EYEPLANT_BIN, "identify", "--from-recording", rec, "--out", dir + "/robot.json", "--max-latency", "2"},
                dir + "/refit.log");
  EXPECT_EQ(rc, 0) << out;
  EXPECT_TRUE(std::filesystem::exists(dir + "/robot.json"));
}

// A robot that plays the points on its own clock (the emulated firmware over a pseudo-terminal, its plant drawn from
// seed 11, 3 periods late behind its report): the recording lines each state up with the point the robot reports its
// motors held, so the latency found is 0, and the fit recovers the robot's plant within the tolerances.
TEST(Robot, IdentifyThroughASerialRobotThatPlaysItsOwnPointsRecoversItsPlant) {
  const std::string dir = test::test_dir("robot_identify_serial");
  const int domain = 223;
  const std::string link = dir + "/robot.pty";
  auto fw =
      std::make_unique<Process>(std::vector<std::string>{EYEPLANT_BIN, "robot-firmware", "--link", link, "--latency-ms",
                                                         "3", "--noise-r", "0.0005", "--robot-plant-seed", "11",
                                                         "--robot-plant-spread", "5", "--robot-plant-rest-cables", "6"},
                                dir + "/firmware.log");
  ASSERT_TRUE(
      test::eventually([&] { return fw->output().find("ready") != std::string::npos; }, std::chrono::seconds(20)))
      << fw->output();
  auto br = start_bridge(dir, domain, {"--robot", "serial:" + link});
  std::vector<std::string> id = {EYEPLANT_BIN, "identify", "--out",         dir + "/robot.json",
                                 "--seconds",  "6",        "--max-latency", "3"};
  for (const auto& a : dds(domain)) id.push_back(a);
  const auto [rc, out] = test::run(id, dir + "/identify.log");
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("latency: 0 periods"), std::string::npos) << out;
  const PlantParams robot = perturbed_plant(default_plant_params(), {11, 0.05, 1e-3, kCables});
  const PlantParams fitted = load_plant_config(dir + "/robot.json");
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(fitted.cable_stiffness / fitted.inertia(a), robot.cable_stiffness / robot.inertia(a),
                0.03 * robot.cable_stiffness / robot.inertia(a))
        << a;
    EXPECT_NEAR(fitted.damping(a) / fitted.inertia(a), robot.damping(a) / robot.inertia(a),
                0.03 * robot.damping(a) / robot.inertia(a))
        << a;
  }
  EXPECT_NEAR(fitted.spindle_radius, robot.spindle_radius, 0.03 * robot.spindle_radius);
  for (std::size_t c = 0; c < kCables; ++c)
    EXPECT_NEAR(fitted.cables[c].rest_length, robot.cables[c].rest_length, 0.3e-3) << c;
  fw->signal(SIGTERM);  // before the bridge closes the line
  ASSERT_EQ(fw->wait(std::chrono::seconds(10)), 0) << fw->output();
  br->signal(SIGTERM);
  ASSERT_EQ(br->wait(std::chrono::seconds(10)), 0) << br->output();
}
