// Plain numeric CSV files: the command files `simulate` reads and the trajectory files it writes.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "eyeplant/sim/simulation.hpp"

namespace eyeplant {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const;  // -1 when absent
};

// Every cell must be a finite number; errors name the file, line and column.
CsvTable read_csv(const std::string& path);

struct CommandSequence {
  double t0_ms = 0.0;
  std::vector<Vec6> u;         // motor angles, rad, order IR MR SR LR IO SO
  std::vector<Vec3> tau_head;  // N m, empty without the head
};

// Header t_ms,u_IR,u_MR,u_SR,u_LR,u_IO,u_SO (then tau_hx,tau_hy,tau_hz when with_head), one row per
// sample: t must rise by exactly sample_ms from row to row.
CommandSequence read_commands_csv(const std::string& path, bool with_head, double sample_ms);

// A trajectory file as write_trajectory_csv writes it, read by column name: t_ms, r_x..r_z and w_x..w_z are needed;
// T_IR..T_SO (a cable with zero tension is slack), slack (1: some cable is; 0: none, whatever the tensions say),
// h_x..h_z and u_IR..u_SO are read when present.
struct TrajectoryFile {
  std::vector<Sample> samples;
  std::vector<Vec6> commands;  // one per sample, or empty
  bool has_tensions = false;
};
TrajectoryFile read_trajectory_csv(const std::string& path);

// Header t_ms,r_x,r_y,r_z,w_x,w_y,w_z,T_IR..T_SO,slack (then h_x,h_y,h_z, the head's rotation vector,
// when with_head; then u_IR..u_SO when commands are given, the command of each row, the last one repeated).
// Without `tensions` (a surrogate predicts none) the tension and slack cells are left empty. Written whole or not at
// all (common/atomic_file.hpp: WriteError on a full disk).
void write_trajectory_csv(const std::string& path, const Trajectory& traj, double t0_ms, bool with_head,
                          std::span<const Vec6> commands = {}, bool tensions = true);

}  // namespace eyeplant
