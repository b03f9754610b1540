// Command and trajectory files: the formats of `eyeplant simulate`.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>

#include "eyeplant/io/csv.hpp"

using namespace eyeplant;

namespace {
// named after the test too: CTest runs the tests of this file in parallel processes
std::string write_file(const std::string& name, const std::string& text) {
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::string path = ::testing::TempDir() + "/eyeplant_csv_" + test + "_" + name;
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& text, bool head = false) {
  try {
    read_commands_csv(write_file("bad.csv", text), head, 1.0);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

const std::string kHeader = "t_ms,u_IR,u_MR,u_SR,u_LR,u_IO,u_SO\n";
}  // namespace

TEST(Csv, ReadsCommandsInAnyColumnOrder) {
  const auto seq = read_commands_csv(
      write_file("ok.csv", "u_SO,t_ms,u_IR,u_MR,u_SR,u_LR,u_IO\n6,0,1,2,3,4,5\n6,1,1,2,3,4.5,5\n"), false, 1.0);
  ASSERT_EQ(seq.u.size(), 2u);
  EXPECT_EQ(seq.u[0](IR), 1.0);
  EXPECT_EQ(seq.u[0](SO), 6.0);
  EXPECT_EQ(seq.u[1](LR), 4.5);
  EXPECT_TRUE(seq.tau_head.empty());
}

TEST(Csv, ReadsHeadTorques) {
  const auto seq = read_commands_csv(
      write_file("head.csv", "t_ms,u_IR,u_MR,u_SR,u_LR,u_IO,u_SO,tau_hx,tau_hy,tau_hz\n0,2,2,2,2,2,2,0.1,0.2,0.3\n"),
      true, 1.0);
  ASSERT_EQ(seq.tau_head.size(), 1u);
  EXPECT_EQ(seq.tau_head[0], Vec3(0.1, 0.2, 0.3));
}

TEST(Csv, RefusesBadCommandFiles) {
  EXPECT_NE(error_of("t_ms,u_IR,u_MR,u_SR,u_LR,u_IO\n0,1,1,1,1,1\n").find("no column 'u_SO'"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "0,1,1,nan,1,1,1\n").find("column 'u_SR': 'nan' is not a finite number"),
            std::string::npos);
  EXPECT_NE(error_of(kHeader + "0,1,1,1,1,1,inf\n").find("not a finite number"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "0,1,1,1,1,1,1\n1,1,1,1,1,1\n").find("line 3: 6 values"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "0,1,1,1,1,1,1\n2,1,1,1,1,1,1\n1,1,1,1,1,1,1\n").find("line 3: t_ms goes from"),
            std::string::npos);
  EXPECT_NE(error_of(kHeader + "0,1,1,1,1,1,1\n0,1,1,1,1,1,1\n").find("one sample"), std::string::npos);
  EXPECT_NE(error_of(kHeader).find("holds no commands"), std::string::npos);
  EXPECT_NE(error_of("").find("empty"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "0,1,1,1,1,1,1\n", true).find("no column 'tau_hx'"), std::string::npos);
  EXPECT_NE(error_of("t_ms,u_IR,u_MR,u_SR,u_LR,u_IO,u_SO,tau_hx,tau_hy,tau_hz\n0,1,1,1,1,1,1,0,0,0\n").find("no head"),
            std::string::npos);
}

TEST(Csv, TrajectoryHasOneRowPerSampleWithTheSimulateColumns) {
  Trajectory t;
  t.samples.resize(3);
  t.samples[1].t_ms = 1;
  t.samples[1].slack_mask = 4;
  t.samples[2].t_ms = 2;
  t.samples[2].r = Vec3(0.1, -0.2, 0.3);
  const std::string path = ::testing::TempDir() + "/eyeplant_csv_traj.csv";
  write_trajectory_csv(path, t, 0.0, false);
  const CsvTable back = read_csv(path);
  const std::vector<std::string> expected = {"t_ms", "r_x",  "r_y",  "r_z",  "w_x",  "w_y",  "w_z",
                                             "T_IR", "T_MR", "T_SR", "T_LR", "T_IO", "T_SO", "slack"};
  EXPECT_EQ(back.header, expected);
  ASSERT_EQ(back.rows.size(), 3u);
  EXPECT_EQ(back.rows[1][13], 1.0);
  EXPECT_EQ(back.rows[2][2], -0.2);
}

// The trajectory writer prints every number so that it reads back as the same double (a resumed run analyses
// exactly what it computed), and no longer than printf's %.17g, which always round-trips.
TEST(Csv, TrajectoryCellsReadBackAsTheSameDoubles) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-12, 12);
  const auto value = [&](std::size_t i) {
    const double special[] = {0.0, -0.0, 1e-300, -123456789.123456789, 5e-7, 0.1, 1.0 / 3.0, 1e15};
    return i < std::size(special) ? special[i] : mantissa(rng) * std::pow(10.0, exponent(rng));
  };
  Trajectory t;
  std::vector<Vec6> u;
  for (std::size_t k = 0; k < 40; ++k) {
    Sample s;
    s.t_ms = static_cast<double>(k) + value(k);
    s.r = Vec3(value(k), value(k + 1), value(k + 2));
    s.omega = Vec3(value(k + 3), value(k + 4), value(k + 5));
    for (int m = 0; m < kCables; ++m) s.tension(m) = value(k + 6 + static_cast<std::size_t>(m));
    s.slack_mask = k % 3 == 0 ? 2 : 0;
    s.head_r = Vec3(value(k + 1), value(k), value(k + 7));
    t.samples.push_back(s);
    Vec6 c;
    for (int m = 0; m < kCables; ++m) c(m) = value(k + static_cast<std::size_t>(m));
    u.push_back(c);
  }
  const std::string path = ::testing::TempDir() + "/eyeplant_csv_roundtrip.csv";
  write_trajectory_csv(path, t, 1.5, true, u);
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  for (std::size_t k = 0; k < t.samples.size(); ++k) {
    const Sample& s = t.samples[k];
    std::vector<double> expected = {1.5 + s.t_ms, s.r.x(), s.r.y(), s.r.z(), s.omega.x(), s.omega.y(), s.omega.z()};
    for (int m = 0; m < kCables; ++m) expected.push_back(s.tension(m));
    expected.push_back(s.slack() ? 1 : 0);
    for (int i = 0; i < 3; ++i) expected.push_back(s.head_r(i));
    for (int m = 0; m < kCables; ++m) expected.push_back(u[k](m));
    ASSERT_TRUE(std::getline(in, line));
    std::stringstream cells(line);
    std::string cell;
    for (std::size_t c = 0; c < expected.size(); ++c) {
      ASSERT_TRUE(std::getline(cells, cell, ',')) << "row " << k << " has " << c << " cells";
      const double back = std::strtod(cell.c_str(), nullptr);
      EXPECT_EQ(std::memcmp(&back, &expected[c], sizeof back), 0)
          << "row " << k << " cell " << c << ": '" << cell << "'";
      char printf17[40];
      std::snprintf(printf17, sizeof printf17, "%.17g", expected[c]);
      EXPECT_LE(cell.size(), std::strlen(printf17)) << cell << " against " << printf17;
    }
    EXPECT_FALSE(std::getline(cells, cell, ',')) << "row " << k << " has more cells";
  }
}

TEST(Csv, NumbersMayCarrySpacesAndAPlusButNothingElse) {
  const auto seq = read_commands_csv(write_file("plus.csv", kHeader + " 0 ,+1,1e-3, -2 ,3.5,+0,4\n"), false, 1.0);
  ASSERT_EQ(seq.u.size(), 1u);
  EXPECT_EQ(seq.u[0](IR), 1.0);
  EXPECT_EQ(seq.u[0](MR), 1e-3);
  EXPECT_EQ(seq.u[0](SR), -2.0);
  EXPECT_NE(error_of(kHeader + "0,+-1,1,1,1,1,1\n").find("'+-1' is not a finite number"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "0,1,1e999,1,1,1,1\n").find("'1e999' is not a finite number"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "0,1,1,2x,1,1,1\n").find("'2x' is not a finite number"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "0,1,1,,1,1,1\n").find("column 'u_SR': '' is not a finite number"), std::string::npos);
}

// A trajectory file read back by column name: the states, the commands, and which cable is slack (zero tension).
TEST(Csv, TrajectoryFileReadsBackWithItsCommandsAndSlackCables) {
  Trajectory t;
  std::vector<Vec6> u;
  for (int k = 0; k < 5; ++k) {
    Sample s;
    s.t_ms = k;
    s.r = Vec3(0.001 * k, -0.002 * k, 0.003 * k);
    s.omega = Vec3(k, 2.0 * k, -k);
    s.tension << 1, 2, 3, 4, 5, 6;
    if (k == 3) s.tension(LR) = 0.0, s.slack_mask = 1u << LR;
    t.samples.push_back(s);
    u.push_back(Vec6::Constant(2.0 + k));
  }
  const std::string path = write_file("trajectory.csv", "");
  write_trajectory_csv(path, t, 0.0, false, u);
  const TrajectoryFile f = read_trajectory_csv(path);
  ASSERT_EQ(f.samples.size(), 5u);
  ASSERT_EQ(f.commands.size(), 5u);
  EXPECT_TRUE(f.has_tensions);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(f.samples[k].r, t.samples[k].r);
    EXPECT_EQ(f.samples[k].omega, t.samples[k].omega);
    EXPECT_EQ(f.samples[k].slack_mask, t.samples[k].slack_mask) << k;
    EXPECT_EQ(f.commands[k], u[k]);
  }
  // a command file is not a trajectory, and says so
  try {
    read_trajectory_csv(write_file("commands.csv", kHeader + "0,2,2,2,2,2,2\n"));
    FAIL() << "a command file read as a trajectory";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("is not a trajectory"), std::string::npos) << e.what();
  }
}
