// The nonlinear route (000 sections VI-B and VII-B, Alg. 1-2; 002 eqs. S6-S10): plan on the NARX surrogate
// with the commands on the normalized Gaussian basis (000 eqs. 24-27), gradients exact by backpropagation
// through time, an NLopt algorithm per candidate duration, the outer loop over D. Its default weights are the
// cost table's "narx" column.
#pragma once

#include "common/spare_threads.hpp"
#include "planners/duration_search.hpp"
#include "planners/planner.hpp"
#include "pretension/equilibrium_map.hpp"
#include "surrogate/narx.hpp"

namespace eyeplant {

enum class NarxAlgorithm { Lbfgs, Slsqp };

struct NarxPlannerOptions {
  NarxAlgorithm algorithm = NarxAlgorithm::Lbfgs;
  bool finite_differences = false;  // forward-difference gradients, as the seeds' fmincon did (benchmark only)
  // Each duration starts from the linear route's optimum for it (a QP of ~0.1 ms, resampled onto the 3 ms
  // basis); from there 15 evaluations reach errors at most 0.21 deg on the 24 targets, where a warm start
  // from the previous duration needed 60 (docs/model.md "Nonlinear planner").
  bool linear_warm_start = true;
  int max_evaluations = 15;         // objective evaluations per duration
  double ftol_rel = 1e-6;
  // The outer loop's candidates: a bracket of the best duration, or (the seeds' and this planner's before 019)
  // the sweep 30:20:210 ms; refined on the 3 ms grid either way.
  DurationStrategy duration_strategy = default_duration_strategy(PlannerKind::Narx);
  // Cores the plan may borrow to solve the duration the search will probably ask for next (none: one core).
  SpareThreads* spare_threads = nullptr;
  PretensionOptions pretension;
};

class NarxPlanner final : public Planner {
 public:
  // The surrogate must belong to this plant (its plant hash); `map` (optional) warm-starts the pretension.
  NarxPlanner(const PlantModel& model, const NarxModel& surrogate, NarxPlannerOptions options = {}, const EquilibriumMap* map = nullptr);
  std::string name() const override { return "narx"; }
  PlannerKind kind() const override { return PlannerKind::Narx; }
  Plan plan_at(const PlanRequest& request) const override;
  const PretensionSolver& pretension() const override { return pretension_; }
  const EquilibriumMap* equilibrium_map() const override { return map_; }
  const NarxPlannerOptions& options() const { return options_; }

 private:
  const PlantModel& model_;
  const NarxModel& surrogate_;
  NarxPlannerOptions options_;
  PretensionSolver pretension_;
  const EquilibriumMap* map_;
};

}  // namespace eyeplant
