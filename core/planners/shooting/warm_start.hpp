// Where a shooting plan may start instead of its cold path (the linear route's optimum per candidate, the bracket from
// 70 ms): a duration near the optimum and the basis weights there, as model-predictive control warm-starts from a table
// of solved problems (planners/atlas/). The planner still brackets the duration around it and refines every candidate
// with its optimizer, so a warm start changes where the plan starts, not where it ends.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "eyeplant/planners/cost_table.hpp"

namespace eyeplant {

struct WarmStart {
  int duration_ms = 0;      // the duration the search starts its bracket at
  Eigen::VectorXd weights;  // kCables x basis_size(duration_ms), channel-major: mu(c n + i)
};

class WarmStartProvider {
 public:
  virtual ~WarmStartProvider() = default;
  // For a saccade from rest at `start` to the end orientation `goal` (r, half-radians; a 2D goal's at a torsion its
  // search tries) planned at the planner's default weights over its own durations; empty: plan cold.
  virtual std::optional<WarmStart> warm_start(const Vec3& start, const Vec3& goal) const = 0;
};

}  // namespace eyeplant
