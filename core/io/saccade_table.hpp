// saccades.csv: one row per planned saccade, written as results arrive (so an interrupted batch keeps
// what it has and resumes from it), and trajectories/<index>.csv: the simulate columns of its physics
// run followed by the commands that drove it. A primary saccade's corrective saccades (a robot's closed loop) are rows
// of their own after it, kind `corrective`, linked by `primary` to its index.
#pragma once

#include <cstdio>
#include <filesystem>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "eyeplant/execution/saccade.hpp"

namespace eyeplant {

// One row of saccades.csv, as read back (what an analysis or a sweep needs of it).
struct SaccadeRow {
  std::size_t index = 0;
  std::string name, status, source;
  double goal_az_deg = 0.0, goal_el_deg = 0.0;
  bool settles = false;
  double plan_time_ms = 0.0;
  bool corrective = false;  // kind: primary, or a corrective saccade of the primary saccade `primary`
  std::size_t primary = 0;  // a primary's own index
  bool feedback = false;    // a robot's run, corrected by the plan's gains
};
// The complete rows of DIR/saccades.csv (an interrupted write's partial last row is left out); throws when the
// file is missing or of another version. A table of the version before corrective saccades (no kind, primary,
// feedback) reads as primaries without feedback.
std::vector<SaccadeRow> read_saccade_table(const std::filesystem::path& dir);
// How many of the rows are primary saccades (the paradigm's goals done).
std::size_t primary_rows(const std::vector<SaccadeRow>& rows);

// Rows of every saccade table are appended under one process-wide lock: whoever must count what is written while
// rows may still come (an interrupt's report of what is kept, just before the process ends) holds it, so that no row
// is added between the count and the exit.
std::unique_lock<std::mutex> hold_saccade_rows();

class SaccadeTable {
 public:
  // Opens DIR/saccades.csv for appending (writing the header when new; a table of the version before corrective
  // saccades is rewritten in this one first) and creates DIR/trajectories/.
  explicit SaccadeTable(const std::filesystem::path& dir);
  ~SaccadeTable();
  SaccadeTable(const SaccadeTable&) = delete;
  SaccadeTable& operator=(const SaccadeTable&) = delete;

  // Indices of the primary saccades already in the table (from an earlier, interrupted run).
  const std::set<std::size_t>& done() const { return done_; }
  // How many corrective saccades the table holds.
  std::size_t corrective_rows() const { return corrective_; }
  // Appends one row and writes the trajectory file; flushed at once. `corrects`: the primary's index when the saccade
  // is a corrective one (its own index is then one no primary has).
  void add(std::size_t index, const std::string& name, const PlanRequest& request, const Saccade& saccade,
           const std::string& source, std::optional<std::size_t> corrects = std::nullopt);

 private:
  std::filesystem::path dir_;
  std::FILE* f_ = nullptr;
  std::set<std::size_t> done_;
  std::size_t corrective_ = 0;
};

}  // namespace eyeplant
