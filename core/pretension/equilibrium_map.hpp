// The thesis' memory-based table (003 section 5.2): pretension solutions on a grid of zero-torsion
// orientations over the goal range, cached per plant, used to warm-start the solve anywhere in the range.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "eyeplant/pretension/pretension.hpp"

namespace eyeplant {

class EquilibriumMap {
 public:
  // Solves on an n x n grid of (r_y, r_z) in [-goal_range, goal_range]^2 with r_x = 0. Nodes that
  // cannot be held are left empty (counted by held()).
  static EquilibriumMap build(const PretensionSolver& solver, int n = 13);
  // Loads the cache file of this plant, theta and floor, or builds and writes it.
  static EquilibriumMap cached(const PretensionSolver& solver, int n = 13);

  // The nearest held node's motor angles, if any.
  const Vec6* nearest(const Vec3& r) const;
  // Pretension at r, warm-started from the nearest node.
  Pretension solve(const PretensionSolver& solver, const Vec3& r) const;

  int held() const;
  void save(const std::filesystem::path& path, const PretensionSolver& solver) const;
  // Throws std::runtime_error when the file is corrupt or belongs to another plant, theta or floor.
  static EquilibriumMap load(const std::filesystem::path& path, const PretensionSolver& solver);

 private:
  int n_ = 0;
  double range_ = 0.0;
  std::vector<std::optional<Vec6>> u_;  // row-major over (r_y index, r_z index)
  Vec3 node(int iy, int iz) const;
};

}  // namespace eyeplant
