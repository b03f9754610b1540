// An atlas of solved plans (issue 33): the shooting planner's own optima on a grid over start and goal orientations
// within the oculomotor range, read back, interpolated, as the warm start of a plan, as model-predictive control
// warm-starts from a table of solved problems. The seeds' saccades are a smooth family in their start and goal
// (001 eqs. 7-8: D and the profile grow steadily with the amplitude), so a coarse grid is enough to start near the
// optimum; the planner then brackets the duration around the atlas' and refines every candidate as it does cold.
// Nodes lie at zero torsion, (r_y, r_z) on an n x n grid over [-goal_range, goal_range]^2 for the goal and an m x m
// one for the start; a query is interpolated multilinearly over the 16 nodes around its (start, goal), from those
// that were solved. A 2D goal's torsion search starts the plan of each torsion it tries from the atlas at that end
// orientation; the torsion it ends at is still the search's (the nodes hold no 2D goal's optimum).
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "eyeplant/planners/shooting/shooting_planner.hpp"

namespace eyeplant {

struct AtlasGrid {
  int start_nodes = 5;  // per axis of the start's (r_y, r_z), over the goal range (1: the primary position alone)
  int goal_nodes = 9;   // per axis of the goal's
};

// The grid of "START,GOAL" (1..64 start and 2..64 goal nodes per axis), or empty for "off"; throws
// std::invalid_argument with a sentence for another text.
std::optional<AtlasGrid> atlas_grid(const std::string& text);

// One solved plan: its duration and the basis weights there (empty weights: the planner found no plan).
struct AtlasNode {
  int duration_ms = 0;
  double cost = 0.0;  // the plan's total cost J
  Eigen::VectorXd weights;
  bool solved() const { return weights.size() > 0; }
};

// How far a build has come, 0..1.
using AtlasFraction = std::function<void(double)>;

// What an atlas of this planner must match to be used: the plant, the dynamics (the surrogate's hash for narx), the
// options that decide its plans, the default weights and the grid (a hash; see atlas_key_text).
std::string atlas_key(const ShootingPlanner& planner, const AtlasGrid& grid);
// The text that key hashes (for messages and tests).
std::string atlas_key_text(const ShootingPlanner& planner, const AtlasGrid& grid);

class PlanAtlas final : public WarmStartProvider {
 public:
  PlanAtlas(std::string key, AtlasGrid grid, double range, std::vector<AtlasNode> nodes, double build_seconds);

  // Plans every node with `planner` on `threads` threads (the planner must plan cold: no warm starts of its own).
  // Throws std::runtime_error when `cancel` is set before it ends.
  static PlanAtlas build(const ShootingPlanner& planner, const AtlasGrid& grid = {}, int threads = 1,
                         const AtlasFraction& fraction = {}, const std::atomic<bool>* cancel = nullptr);

  std::optional<WarmStart> warm_start(const Vec3& start, const Vec3& goal) const override;

  const std::string& key() const { return key_; }
  const AtlasGrid& grid() const { return grid_; }
  double range() const { return range_; }  // half-radians
  const std::vector<AtlasNode>& nodes() const { return nodes_; }
  int solved() const;
  double build_seconds() const { return build_seconds_; }
  // r_on and r_G of node i (start-major: start index s, goal index g at s * goal_nodes^2 + g).
  Vec3 start_of(std::size_t i) const;
  Vec3 goal_of(std::size_t i) const;

 private:
  std::string key_;
  AtlasGrid grid_;
  double range_ = 0.0;
  std::vector<AtlasNode> nodes_;
  double build_seconds_ = 0.0;
};

}  // namespace eyeplant
