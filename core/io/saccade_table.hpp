// saccades.csv: one row per planned saccade, written as results arrive (so an interrupted batch keeps
// what it has and resumes from it), and trajectories/<index>.csv: the simulate columns of its physics
// run followed by the commands that drove it.
#pragma once

#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "planners/saccade.hpp"

namespace eyeplant {

// One row of saccades.csv, as read back (what an analysis or a sweep needs of it).
struct SaccadeRow {
  std::size_t index = 0;
  std::string name, status, source;
  double goal_az_deg = 0.0, goal_el_deg = 0.0;
  bool settles = false;
  double plan_time_ms = 0.0;
};
// The complete rows of DIR/saccades.csv (an interrupted write's partial last row is left out); throws when the
// file is missing or of another version.
std::vector<SaccadeRow> read_saccade_table(const std::filesystem::path& dir);

class SaccadeTable {
 public:
  // Opens DIR/saccades.csv for appending (writing the header when new) and creates DIR/trajectories/.
  explicit SaccadeTable(const std::filesystem::path& dir);
  ~SaccadeTable();
  SaccadeTable(const SaccadeTable&) = delete;
  SaccadeTable& operator=(const SaccadeTable&) = delete;

  // Indices already in the table (from an earlier, interrupted run).
  const std::set<std::size_t>& done() const { return done_; }
  // Appends one row and writes the trajectory file; flushed at once.
  void add(std::size_t index, const std::string& name, const PlanRequest& request, const Saccade& saccade,
           const std::string& source);

 private:
  std::filesystem::path dir_;
  std::FILE* f_ = nullptr;
  std::set<std::size_t> done_;
};

}  // namespace eyeplant
