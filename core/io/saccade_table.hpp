// saccades.csv: one row per planned saccade, written as results arrive (so an interrupted batch keeps
// what it has and resumes from it), and trajectories/<index>.csv: the simulate columns of its physics
// run followed by the commands that drove it.
#pragma once

#include <cstdio>
#include <filesystem>
#include <set>
#include <string>

#include "planners/saccade.hpp"

namespace eyeplant {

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
