// The robot side without DDS: the safety layer, the emulated robot against the physics, the serial framing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <random>
#include <thread>

#include "bridge/feedback.hpp"
#include "bridge/serial_frame.hpp"
#include "bridge/serial_port.hpp"
#include "bridge/trajectory_player.hpp"
#include "bridge/transport.hpp"
#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/pretension/pretension.hpp"
#include "eyeplant/robot/emulated_robot.hpp"
#include "eyeplant/robot/safety.hpp"
#include "eyeplant/sim/simulation.hpp"
#include "eyeplant/surrogate/evaluation.hpp"
#include "eyeplant/surrogate/narx_file.hpp"
#include "eyeplant/surrogate/recorded_data.hpp"
#include "plant_helpers.hpp"

using namespace eyeplant;
using namespace eyeplant::bridge;

TEST(Safety, ClampsRangeAndSlewAndCountsEach) {
  SafetyLimits l;
  l.u_min = 0.0, l.u_max = 4.0, l.max_slew = 100.0, l.hold_timeout_ms = 50;  // 0.1 rad per 1 ms period
  const Vec6 hold = Vec6::Constant(2.0);
  SafetyFilter f(l, hold);
  EXPECT_EQ(f.mode(), RobotMode::Hold);
  Vec6 c = hold;
  c(LR) = 9.0;   // beyond the range
  c(MR) = 1.95;  // within a slew step
  Vec6 out = f.update(1.0, &c);
  EXPECT_EQ(f.mode(), RobotMode::Running);
  EXPECT_NEAR(out(LR), 2.1, 1e-12);  // slew-limited toward the clamped 4.0
  EXPECT_NEAR(out(MR), 1.95, 1e-12);
  EXPECT_EQ(f.counters().range_clamps, 1u);
  EXPECT_EQ(f.counters().slew_clamps, 1u);
  for (int t = 2; t < 30; ++t) out = f.update(t, &c);
  EXPECT_NEAR(out(LR), 4.0, 1e-12);  // reaches the range's end, never beyond
  Vec6 bad = hold;
  bad(IO) = std::nan("");
  out = f.update(30.0, &bad);
  EXPECT_EQ(f.counters().rejected, 1u);
  EXPECT_TRUE(out.allFinite());
}

TEST(Safety, HoldsAfterTheTimeoutAndResumesOnTheNextCommand) {
  SafetyLimits l;
  l.hold_timeout_ms = 20;
  const Vec6 hold = Vec6::Constant(2.0);
  SafetyFilter f(l, hold);
  Vec6 c = hold;
  c(SR) += 0.3;
  f.update(0.0, &c);
  for (int t = 1; t <= 20; ++t) f.update(t, nullptr);
  EXPECT_EQ(f.mode(), RobotMode::Running);  // 20 ms without a command: not yet
  f.update(21.0, nullptr);
  EXPECT_EQ(f.mode(), RobotMode::Hold);
  EXPECT_EQ(f.counters().holds, 1u);
  EXPECT_TRUE(f.output().isApprox(hold));  // 0.3 rad within one period at the default slew
  f.update(22.0, &c);
  EXPECT_EQ(f.mode(), RobotMode::Running);
}

TEST(Safety, EmergencyStopActsInTheNextPeriodAndLatchesUntilReset) {
  SafetyLimits l;
  const Vec6 hold = Vec6::Constant(2.0);
  SafetyFilter f(l, hold);
  Vec6 c = hold;
  c(LR) += 1.0;
  for (int t = 0; t < 5; ++t) f.update(t, &c);
  ASSERT_TRUE(f.output().isApprox(c));
  f.emergency_stop();
  EXPECT_TRUE(f.update(5.0, &c).isApprox(hold));  // commands keep coming: ignored
  for (int t = 6; t < 100; ++t) EXPECT_TRUE(f.update(t, &c).isApprox(hold));
  EXPECT_EQ(f.mode(), RobotMode::Estop);
  f.set_fault(true);
  f.set_fault(false);
  f.update(100.0, &c);
  EXPECT_EQ(f.mode(), RobotMode::Estop);  // a cleared fault does not end the stop
  f.reset();
  EXPECT_EQ(f.mode(), RobotMode::Hold);
  f.update(101.0, &c);
  EXPECT_EQ(f.mode(), RobotMode::Running);
}

TEST(EmulatedRobot, NoiseFreeRunIsThePhysicsOfTheAppliedCommandsShiftedByTheLatency) {
  const PlantModel model(default_plant_params());
  const Vec6 hold = PretensionSolver(model).solve(Vec3::Zero()).u;
  std::vector<Vec6> u(300, hold);
  for (int t = 20; t < 300; ++t)
    u[t](LR) = hold(LR) + 0.4 * std::sin(0.03 * t), u[t](MR) = hold(MR) - 0.4 * std::sin(0.03 * t);
  for (int latency : {0, 7}) {
    EmulatedRobotOptions o;
    o.latency_periods = latency;
    EmulatedRobot robot(model, o, Vec3::Zero(), hold);
    std::vector<RobotMeasurement> m;
    for (std::size_t t = 0; t < u.size(); ++t) m.push_back(robot.step({u[t], t + 1, 0}));
    std::vector<Vec6> applied(u.size(), hold);
    for (std::size_t t = latency; t < u.size(); ++t) applied[t] = u[t - latency];
    auto integrator = make_integrator(model);
    const Trajectory ref = simulate(*integrator, PlantState::at_rest(Vec3::Zero()), applied);
    for (std::size_t t = 0; t < u.size(); ++t) {
      ASSERT_LT((m[t].r - ref.samples[t + 1].r).norm(), 1e-14) << "latency " << latency << " t " << t;
      EXPECT_EQ(m[t].command_sequence, t >= static_cast<std::size_t>(latency) ? t + 1 - latency : 0u);
    }
  }
  EmulatedRobotOptions noisy;
  noisy.noise_r = 1e-3;
  EmulatedRobot a(model, noisy, Vec3::Zero(), hold), b(model, {}, Vec3::Zero(), hold);
  std::vector<double> e;
  for (int t = 0; t < 2000; ++t) e.push_back((a.step({hold, 1, 0}).r - b.step({hold, 1, 0}).r).x());
  double ss = 0;
  for (double x : e) ss += x * x;
  EXPECT_NEAR(std::sqrt(ss / static_cast<double>(e.size())), 1e-3, 1e-4);  // the set SD
}

TEST(SerialFrame, CrcMatchesTheStandardCheckValue) {
  const std::string check = "123456789";
  EXPECT_EQ(
      crc16_ccitt(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(check.data()), check.size())),
      0x29B1);
}

TEST(SerialFrame, RoundTripsAndSurvivesGarbageBadCrcTruncationAndSplitting) {
  StateFrame s;
  s.sequence = 7;
  s.command_sequence = 123456;
  s.time_us = 4000000;
  s.r = Vec3(0.01, -0.2, 0.3);
  s.w = Vec3(1, 2, -3);
  s.motor << 1, 2, 3, 4, 5, 6;
  s.tension << 3.5, 0, 2, 1, 4, 5;
  CommandFrame c;
  c.sequence = 9;
  c.command_sequence = 77;
  c.u << 2.0, 2.1, 1.9, 1.8, 2.2, 2.05;
  FrameBytes fs, fc;
  const std::size_t ns = encode(s, fs), nc = encode(c, fc);
  EXPECT_EQ(ns, 3 + 5 + kStatePayload + 2);
  EXPECT_EQ(nc, 3 + 5 + kCommandPayload + 2);

  std::vector<std::uint8_t> stream;
  std::mt19937 rng(1);
  for (int i = 0; i < 200; ++i) stream.push_back(static_cast<std::uint8_t>(rng() & 0x7F));  // garbage (no 0xA5)
  stream.insert(stream.end(), fs.begin(), fs.begin() + static_cast<std::ptrdiff_t>(ns));    // 1 good state
  FrameBytes bad = fs;
  bad[20] ^= 0x10;
  stream.insert(stream.end(), bad.begin(), bad.begin() + static_cast<std::ptrdiff_t>(ns));  // bad CRC
  stream.insert(stream.end(), fs.begin(), fs.begin() + 40);                                 // truncated
  stream.insert(stream.end(), fc.begin(), fc.begin() + static_cast<std::ptrdiff_t>(nc));    // 1 good command
  stream.push_back(kSync0), stream.push_back(kSync1), stream.push_back(200),
      stream.push_back(kStateFrame);                                                      // a length that does not fit
  stream.insert(stream.end(), fs.begin(), fs.begin() + static_cast<std::ptrdiff_t>(ns));  // 1 good state

  for (std::size_t piece : {std::size_t{1}, std::size_t{7}, std::size_t{4096}}) {
    FrameParser p;
    std::vector<StateFrame> states;
    std::vector<CommandFrame> commands;
    for (std::size_t i = 0; i < stream.size(); i += piece)
      p.feed(
          std::span<const std::uint8_t>(stream.data() + i, std::min(piece, stream.size() - i)),
          [&](const CommandFrame& f) { commands.push_back(f); }, [&](const StateFrame& f) { states.push_back(f); });
    ASSERT_EQ(states.size(), 2u) << piece;
    ASSERT_EQ(commands.size(), 1u) << piece;
    EXPECT_EQ(p.counters().frames, 3u);
    EXPECT_EQ(p.counters().bad_crc, 2u) << piece;  // the flipped bit and the truncated frame
    EXPECT_GE(p.counters().bad_length, 1u) << piece;
    const StateFrame& got = states.back();
    EXPECT_EQ(got.command_sequence, 123456u);
    EXPECT_EQ(got.time_us, 4000000u);
    EXPECT_LT((got.r - s.r).norm(), 1e-7);  // binary32
    EXPECT_LT((got.tension - s.tension).norm(), 1e-6);
    EXPECT_EQ(commands[0].command_sequence, 77u);
    EXPECT_LT((commands[0].u - c.u).norm(), 1e-6);
  }
}

namespace {
ChunkFrame chunk(std::uint32_t id, std::uint32_t total, std::uint32_t first, std::uint8_t n, std::uint16_t lead = 2) {
  ChunkFrame c;
  c.id = id;
  c.first_sequence = 1000;
  c.total = total;
  c.lead = lead;
  c.first_point = first;
  c.n = n;
  for (std::size_t k = 0; k < n; ++k) c.u[k] = Vec6::Constant(static_cast<double>(first + k));
  return c;
}
}  // namespace

// 021: the trajectory frames round-trip through the parser in pieces of any size; a chunk whose count byte disagrees
// with its length is rejected.
TEST(SerialFrame, TrajectoryChunksAndReportsRoundTrip) {
  const ChunkFrame c = chunk(5, 100, 16, 8);
  ReportFrame r;
  r.id = 5, r.received = 24, r.played = 3, r.underruns = 1, r.state = ReportFrame::Playing;
  FrameBytes fc, fr;
  const std::size_t nc = encode(c, fc), nr = encode(r, fr);
  EXPECT_EQ(nc, 3 + 5 + kChunkHeader + 24 * 8 + 2);
  EXPECT_EQ(nr, 3 + 5 + kReportPayload + 2);
  std::vector<std::uint8_t> stream(fc.begin(), fc.begin() + static_cast<std::ptrdiff_t>(nc));
  FrameBytes lying = fc;
  lying[8 + 18] = 7;  // says 7 points, holds 8
  const std::uint16_t crc = crc16_ccitt(std::span<const std::uint8_t>(&lying[2], nc - 4));
  lying[nc - 2] = static_cast<std::uint8_t>(crc & 0xFF), lying[nc - 1] = static_cast<std::uint8_t>(crc >> 8);
  stream.insert(stream.end(), lying.begin(), lying.begin() + static_cast<std::ptrdiff_t>(nc));
  stream.insert(stream.end(), fr.begin(), fr.begin() + static_cast<std::ptrdiff_t>(nr));
  for (std::size_t piece : {std::size_t{1}, std::size_t{13}, std::size_t{4096}}) {
    FrameParser p;
    std::vector<ChunkFrame> chunks;
    std::vector<ReportFrame> reports;
    for (std::size_t i = 0; i < stream.size(); i += piece)
      p.feed(
          std::span<const std::uint8_t>(stream.data() + i, std::min(piece, stream.size() - i)),
          [](const CommandFrame&) {}, [](const StateFrame&) {}, [&](const ChunkFrame& f) { chunks.push_back(f); },
          [&](const ReportFrame& f) { reports.push_back(f); });
    ASSERT_EQ(chunks.size(), 1u) << piece;
    ASSERT_EQ(reports.size(), 1u) << piece;
    EXPECT_GE(p.counters().bad_length, 1u);
    EXPECT_EQ(chunks[0].id, 5u);
    EXPECT_EQ(chunks[0].total, 100u);
    EXPECT_EQ(chunks[0].first_point, 16u);
    EXPECT_EQ(chunks[0].lead, 2u);
    ASSERT_EQ(chunks[0].n, 8u);
    for (std::size_t k = 0; k < 8; ++k) EXPECT_EQ(chunks[0].u[k], c.u[k]);  // small integers: exact in binary32
    EXPECT_EQ(reports[0].received, 24u);
    EXPECT_EQ(reports[0].played, 3u);
    EXPECT_EQ(reports[0].underruns, 1u);
    EXPECT_EQ(reports[0].state, ReportFrame::Playing);
  }
}

// 021: the robot's player waits its lead, plays one point per period in order, holds through an underrun (counted),
// drops a chunk out of order, ends at the last point, and is aborted by a command or preempted by a new trajectory.
TEST(TrajectoryPlayer, PlaysInOrderOnItsClockAndCountsUnderruns) {
  TrajectoryPlayer p;
  p.take(chunk(1, 20, 0, 8, 2));
  p.take(chunk(1, 20, 16, 4));  // out of order: dropped
  EXPECT_EQ(p.report().received, 8u);
  EXPECT_FALSE(p.tick());  // lead: 1 of 2 periods
  std::vector<double> played;
  for (int k = 0; k < 8; ++k) {
    const auto c = p.tick();
    ASSERT_TRUE(c);
    EXPECT_EQ(c->sequence, 1000u + static_cast<std::uint64_t>(k));
    played.push_back(c->u(0));
  }
  EXPECT_FALSE(p.tick());  // point 8 has not come: an underrun, the motors keep point 7
  EXPECT_EQ(p.report().underruns, 1u);
  p.take(chunk(1, 20, 8, 8));
  p.take(chunk(1, 20, 16, 4));
  while (const auto c = p.tick()) played.push_back(c->u(0));
  ASSERT_EQ(played.size(), 20u);
  for (std::size_t k = 0; k < played.size(); ++k) EXPECT_EQ(played[k], static_cast<double>(k));
  EXPECT_EQ(p.report().state, ReportFrame::Done);
  EXPECT_EQ(p.report().played, 20u);
  EXPECT_EQ(p.totals().chunks_dropped, 1u);

  p.take(chunk(2, 2000, 0, 8, 0));
  EXPECT_TRUE(p.tick());
  p.command_came();
  EXPECT_EQ(p.report().state, ReportFrame::Aborted);
  EXPECT_FALSE(p.tick());
  p.take(chunk(2, 2000, 8, 8));  // a late chunk of the aborted one: dropped
  EXPECT_EQ(p.report().received, 8u);
  p.take(chunk(3, 3000, 0, 8, 0));  // a new one starts
  EXPECT_EQ(p.report().id, 3u);
  EXPECT_TRUE(p.tick());
  const std::uint64_t dropped = p.totals().chunks_dropped;
  for (std::uint32_t first = 8; first < kTrajectoryBuffer + 8; first += 8) p.take(chunk(3, 3000, first, 8));
  // 1 played, so room for 1025: the chunk of points 1024..1031 would overflow the buffer and is dropped
  EXPECT_EQ(p.report().received, kTrajectoryBuffer);
  EXPECT_EQ(p.totals().chunks_dropped, dropped + 1);
  EXPECT_EQ(p.totals().aborted, 1u);
}

// 021: the serial transport sends a trajectory ahead in chunks over a line that loses one of them; from the robot's
// reports it sends again from what the robot has, and every point is played once, in order.
TEST(TrajectoryPlayer, SerialTransportResendsWhatTheLineLost) {
  const PtyPair pty = open_pty();
  SerialPort robot_side(pty.master);
  SerialTransport transport(pty.slave_path);
  std::vector<Vec6> points(300);
  for (std::size_t k = 0; k < points.size(); ++k) points[k] = Vec6::Constant(0.01 * static_cast<double>(k));
  transport.start_trajectory({5000, 0, 3, points});
  TrajectoryPlayer player;
  FrameParser parser;
  std::vector<double> played;
  int chunks_seen = 0;
  std::array<std::uint8_t, 4096> buf;
  std::vector<RobotMeasurement> ignored;
  for (int period = 0; period < 400 && player.report().state != ReportFrame::Done; ++period) {
    transport.pump();
    for (std::size_t n; (n = robot_side.read_some(buf)) > 0;)
      parser.feed(
          std::span<const std::uint8_t>(buf.data(), n), [](const CommandFrame&) {}, [](const StateFrame&) {},
          [&](const ChunkFrame& c) {
            if (++chunks_seen != 3) player.take(c);  // the third chunk is lost on the line
          },
          [](const ReportFrame&) {});
    if (const auto c = player.tick()) played.push_back(c->u(0));
    ReportFrame r = player.report();
    FrameBytes bytes;
    robot_side.write_all(std::span<const std::uint8_t>(bytes.data(), encode(r, bytes)));
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    transport.receive(ignored);
  }
  ASSERT_EQ(player.report().state, ReportFrame::Done);
  ASSERT_EQ(played.size(), points.size());
  for (std::size_t k = 0; k < played.size(); ++k) EXPECT_NEAR(played[k], points[k](0), 1e-6) << k;
  EXPECT_GT(player.totals().chunks_dropped, 0u);  // what came after the lost chunk, until the transport went back
  EXPECT_EQ(transport.progress().state, ReportFrame::Done);
  EXPECT_EQ(transport.progress().played, points.size());
}

namespace {
// A recording as `eyeplant bridge --record` writes it, of the emulated robot under pseudo-random held levels
// about the hold, with the states of `gap_at` .. gap_at + 5 missing.
std::vector<RobotMeasurement> write_recording(const std::string& path, int periods, int gap_at) {
  const PlantModel model(default_plant_params());
  const Vec6 hold = PretensionSolver(model).solve(Vec3::Zero()).u;
  EmulatedRobot robot(model, {}, Vec3::Zero(), hold);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> level(-0.6, 0.6);
  std::uniform_int_distribution<int> hold_ms(30, 300);
  Vec6 u = hold;
  std::ofstream f(path);
  f << "tick,t_ms,mode,state_seq,robot_t_ms,r_x,r_y,r_z,w_x,w_y,w_z,motor_IR,motor_MR,motor_SR,motor_LR,motor_IO,motor_"
       "SO,applied_seq\n";
  std::vector<RobotMeasurement> all;
  for (int t = 0, next = 0; t < periods; ++t) {
    if (t == next) {
      for (int m = 0; m < kCables; ++m) u(m) = hold(m) + level(rng);
      next += hold_ms(rng);
    }
    const RobotMeasurement m = robot.step({u, static_cast<std::uint64_t>(t + 1), 0});
    all.push_back(m);
    f << t + 1 << "," << t + 1 << ",0,";
    if (t >= gap_at && t < gap_at + 5) {
      f << ",,,,,,,,,,,,,,\n";
      continue;
    }
    f << t + 1 << "," << m.t_ms;
    for (int i = 0; i < 3; ++i) f << "," << std::setprecision(17) << m.r(i);
    for (int i = 0; i < 3; ++i) f << "," << m.w(i);
    for (int i = 0; i < 6; ++i) f << "," << m.motor(i);
    f << "," << t + 1 << "\n";
  }
  return all;
}
}  // namespace

TEST(RecordedData, CutsEpisodesAtGapsAndResamplesToTheSurrogateStep) {
  const std::string path = ::testing::TempDir() + "/eyeplant_recording.csv";
  const auto truth = write_recording(path, 3000, 1500);
  RecordedDataReport rep;
  const TrainingData d = training_data_from_recording(path, 3, 300, &rep);
  EXPECT_EQ(rep.rows, 3000u);
  EXPECT_EQ(rep.states, 2995u);
  ASSERT_EQ(d.episodes.size(), 2u);
  const Sequence& e = d.episodes[0];  // rows 0..1499
  ASSERT_EQ(e.steps(), 499);
  for (int k = 0; k < e.steps(); ++k) {
    const std::size_t i = static_cast<std::size_t>(3 * k);
    EXPECT_LT((e.x[k].head<3>() - truth[i].r).norm(), 1e-15);
    const Vec6 mean = (truth[i + 1].motor + truth[i + 2].motor + truth[i + 3].motor) / 3.0;
    EXPECT_LT((e.u[k] - mean).norm(), 1e-12);
  }
  EXPECT_THROW(training_data_from_recording(path, 3, 100000), std::runtime_error);  // no episode long enough
}

TEST(RecordedData, SurrogateTrainedFromARecordingPredictsTheRobot) {
  const std::string dir = ::testing::TempDir();
  const std::string rec = dir + "/eyeplant_recording_long.csv", out = dir + "/eyeplant_robot_narx.json";
  write_recording(rec, 60000, 30000);
  const std::string cmd = std::string(EYEPLANT_BIN) + " surrogate train --quick --from-recording " + rec + " --out " +
                          out + " > " + dir + "/eyeplant_recording_train.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const PlantModel model(default_plant_params());
  const NarxModel net = load_narx(out, plant_hash(model.params()));
  const NarxEvaluation e = evaluate_narx(net, training_data_from_recording(rec));
  EXPECT_GT(e.free_run[2].r2, 0.9);  // r_z, the horizontal component
  EXPECT_GT(e.free_run[1].r2, 0.9);
  EXPECT_NE(std::system(
                (std::string(EYEPLANT_BIN) + " surrogate train --from-recording " + rec + " > /dev/null 2>&1").c_str()),
            0);  // needs --out
}

// The bridge's feedback (bridge/feedback.hpp): a measured state is the one planned after the point its command
// sequence names, predicted forward to the point played at its velocity error, and u = point - K dx; a state beyond
// the region turns feedback off for the rest of the trajectory; a measurement of another trajectory is not used.
TEST(TrajectoryFeedback, CorrectsByTheStateOfThePointAppliedPredictedForwardAndGuardsItsRegion) {
  FeedbackLimits l;
  l.period_s = 1e-3;
  TrajectoryFeedback f(l);
  std::vector<wire::MotorTrajectory::Feedback> fb(10);
  for (std::size_t k = 0; k < fb.size(); ++k) {
    fb[k].planned.r = Vec3(0.0, 0.0, 1e-3 * static_cast<double>(k));  // the plan turns about z
    fb[k].k(0, 2) = 2.0;                                              // motor 0 on eta_z
  }
  f.start(fb, 100);
  EXPECT_EQ(f.state(), wire::FeedbackState::On);
  const Vec6 point = Vec6::Constant(3.0);
  RobotMeasurement m;
  m.command_sequence = 99;  // of the stream before the trajectory: not used
  m.r = Vec3(0.0, 0.0, 0.5);
  EXPECT_EQ(f.apply(0, point, &m), point);
  EXPECT_EQ(f.points(), 0u);
  // a point without a gain: the state measured before it is neither used nor judged (5 deg off stays on)
  fb[2].k.setZero();
  f.start(fb, 100);
  m.command_sequence = 101;
  EXPECT_EQ(f.apply(3, point, &m), point);
  EXPECT_EQ(f.state(), wire::FeedbackState::On);
  // point 3 applied: the state planned before point 4, here 0.5 deg further about z and turning at 10 deg/s more
  m.command_sequence = 103;
  const double eta = 0.5 / kDegPerRad, dw = 10.0 / kDegPerRad;
  const Quat q = quat_from_rvec(fb[4].planned.r) * Quat(Eigen::AngleAxisd(eta, Vec3::UnitZ()));
  m.r = rvec_from_quat(q);
  m.w = Vec3(0.0, 0.0, dw);
  const Vec6 u = f.apply(6, point, &m);  // two periods later: eta + 2 ms dw
  EXPECT_NEAR(u(0), point(0) - 2.0 * (eta + 2e-3 * dw), 1e-9);
  EXPECT_EQ((u.tail<5>() - point.tail<5>()).norm(), 0.0);
  EXPECT_EQ(f.points(), 1u);
  EXPECT_EQ(f.clips(), 0u);
  // a correction beyond max_correction is clipped and counted
  fb[7].k(0, 2) = 1e4;
  f.start(fb, 200);
  m.command_sequence = 205;
  m.w = Vec3::Zero();
  m.r = rvec_from_quat(quat_from_rvec(fb[6].planned.r) * Quat(Eigen::AngleAxisd(-eta, Vec3::UnitZ())));
  EXPECT_NEAR(f.apply(7, point, &m)(0), point(0) + l.max_correction, 1e-12);
  EXPECT_EQ(f.clips(), 1u);
  // beyond the region: open loop from here on, with the reason
  m.r = Vec3(0.0, 0.0, std::tan(0.5 * (l.region_deg + 1.0) / kDegPerRad));
  EXPECT_EQ(f.apply(8, point, &m), point);
  EXPECT_EQ(f.state(), wire::FeedbackState::OpenLoop);
  EXPECT_EQ(f.dropped(), 1u);
  EXPECT_NE(f.message().find("left the gains' region at point 6"), std::string::npos) << f.message();
  m.r = fb[6].planned.r;
  EXPECT_EQ(f.apply(9, point, &m), point);
  // gains the bridge cannot apply: open loop, said so
  f.start(fb, 300, "the robot plays trajectories from its own buffer");
  EXPECT_EQ(f.state(), wire::FeedbackState::OpenLoop);
  EXPECT_EQ(f.apply(1, point, &m), point);
}
