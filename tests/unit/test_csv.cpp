// Command and trajectory files: the formats of `eyeplant simulate`.
#include <gtest/gtest.h>

#include <fstream>

#include "io/csv.hpp"

using namespace eyeplant;

namespace {
std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/eyeplant_csv_" + name;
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
  const auto seq = read_commands_csv(write_file("ok.csv", "u_SO,t_ms,u_IR,u_MR,u_SR,u_LR,u_IO\n6,0,1,2,3,4,5\n6,1,1,2,3,4.5,5\n"), false, 1.0);
  ASSERT_EQ(seq.u.size(), 2u);
  EXPECT_EQ(seq.u[0](IR), 1.0);
  EXPECT_EQ(seq.u[0](SO), 6.0);
  EXPECT_EQ(seq.u[1](LR), 4.5);
  EXPECT_TRUE(seq.tau_head.empty());
}

TEST(Csv, ReadsHeadTorques) {
  const auto seq = read_commands_csv(
      write_file("head.csv", "t_ms,u_IR,u_MR,u_SR,u_LR,u_IO,u_SO,tau_hx,tau_hy,tau_hz\n0,2,2,2,2,2,2,0.1,0.2,0.3\n"), true, 1.0);
  ASSERT_EQ(seq.tau_head.size(), 1u);
  EXPECT_EQ(seq.tau_head[0], Vec3(0.1, 0.2, 0.3));
}

TEST(Csv, RefusesBadCommandFiles) {
  EXPECT_NE(error_of("t_ms,u_IR,u_MR,u_SR,u_LR,u_IO\n0,1,1,1,1,1\n").find("no column 'u_SO'"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "0,1,1,nan,1,1,1\n").find("column 'u_SR': 'nan' is not a finite number"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "0,1,1,1,1,1,inf\n").find("not a finite number"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "0,1,1,1,1,1,1\n1,1,1,1,1,1\n").find("line 3: 6 values"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "0,1,1,1,1,1,1\n2,1,1,1,1,1,1\n1,1,1,1,1,1,1\n").find("line 3: t_ms goes from"), std::string::npos);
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
  const std::vector<std::string> expected = {"t_ms", "r_x", "r_y", "r_z", "w_x", "w_y", "w_z", "T_IR",
                                             "T_MR", "T_SR", "T_LR", "T_IO", "T_SO", "slack"};
  EXPECT_EQ(back.header, expected);
  ASSERT_EQ(back.rows.size(), 3u);
  EXPECT_EQ(back.rows[1][13], 1.0);
  EXPECT_EQ(back.rows[2][2], -0.2);
}
