// The nonlinear route (000 sections VI-B and VII-B, Alg. 1-2; 002 eqs. S6-S10), written once over its dynamics:
// the commands on the normalized Gaussian basis (000 eqs. 24-27), the cost table's terms with their exact gradient
// through the dynamics' backward pass (shooting_problem.hpp), an NLopt algorithm per candidate duration from the
// linear route's optimum, and the outer loop over D (duration_search.hpp). narx is this planner over the surrogate
// (planners/narx/), physics over the plant itself (planners/physics/). Its default weights are the cost table's
// column of its kind.
#pragma once

#include <atomic>
#include <memory>
#include <optional>

#include "eyeplant/common/spare_threads.hpp"
#include "eyeplant/common/workspace_pool.hpp"
#include "eyeplant/planners/duration_search.hpp"
#include "eyeplant/planners/planner.hpp"
#include "eyeplant/planners/shooting/gauss_newton.hpp"
#include "eyeplant/planners/shooting/shooting_problem.hpp"
#include "eyeplant/planners/shooting/warm_start.hpp"
#include "eyeplant/pretension/equilibrium_map.hpp"
#include "eyeplant/qp/box_qp.hpp"

namespace eyeplant {

struct ShootingOptions {
  std::optional<BasisAlgorithm> algorithm;  // the inner solver; empty: the planner's own (planner_kind.hpp)
  bool finite_differences = false;          // forward-difference gradients, as the seeds' fmincon did (benchmark only)
  // Each duration starts from the linear route's optimum for it (a QP of ~0.1 ms, resampled onto the basis); from
  // there 15 evaluations reach errors at most 0.21 deg on the 24 targets with narx, where a warm start from the
  // previous duration needed 60 (docs/model.md "Nonlinear planner").
  bool linear_warm_start = true;
  int max_evaluations = 15;  // objective evaluations per duration
  // GaussNewton: linearizations per duration, cold (with 2, the 24 targets' and the zero-initial set's J p50 came
  // within 0.4 % of those with 4 or 8, as accurate, in half the time: docs/model.md "Gauss-Newton")
  int gauss_newton_iterations = 2;
  double ftol_rel = 1e-6;
  // The outer loop's candidates; empty: the planner's own (planner_kind.hpp). Refined on the dynamics' grid either way.
  std::optional<DurationStrategy> duration_strategy;
  // From a warm start (ShootingPlanner::use_warm_starts): the bracket's first step around its duration, the
  // evaluations per candidate from its weights, and the parabolic refinements after the bracket.
  int warm_step_ms = 6;
  int warm_evaluations = 15;
  int warm_gauss_newton_iterations = 1;  // ... and its linearizations per candidate (GaussNewton)
  int warm_refinements = kDurationRefinements;
  // ... and whether each candidate then also tries the linear route's optimum, starting from the cheaper of the two
  // (docs/model.md "Plan atlas": what these cost and save, measured).
  bool warm_linear_too = true;
  // Cores the plan may borrow to solve the duration the search will probably ask for next (none: one core).
  SpareThreads* spare_threads = nullptr;
  PretensionOptions pretension;
};

class ShootingPlanner : public Planner {
 public:
  // `map` (optional, not owned) warm-starts the pretension solves.
  ShootingPlanner(PlannerKind kind, const PlantModel& model, std::unique_ptr<const ShootingDynamics> dynamics,
                  ShootingOptions options = {}, const EquilibriumMap* map = nullptr);
  PlannerKind kind() const override { return kind_; }
  Plan plan_at(const PlanRequest& request) const override;
  const PretensionSolver& pretension() const override { return pretension_; }
  const EquilibriumMap* equilibrium_map() const override { return map_; }
  const ShootingOptions& options() const { return options_; }
  // The inner solver it plans with: the options', else its kind's (planner_kind.hpp).
  BasisAlgorithm algorithm() const { return options_.algorithm.value_or(*planner_traits(kind_).basis_algorithm); }
  const ShootingDynamics& dynamics() const { return *dynamics_; }
  // Plans that the provider (not owned; it must outlive the planner or be replaced first) has a warm start for start
  // from it: requests at the default weights and durations; the others, and every plan while there is none, plan
  // cold. Set at any time, by any thread.
  void use_warm_starts(const WarmStartProvider* provider) { warm_.store(provider); }
  const WarmStartProvider* warm_starts() const { return warm_.load(); }

 private:
  // One candidate's workspace: the rollout's data, the problem and the warm start's QP solver.
  struct Workspace {
    std::unique_ptr<RolloutData> data;
    ShootingProblem problem;
    BoxQp box_qp;
    GaussNewtonWorkspace gauss_newton;
  };
  PlannerKind kind_;
  const PlantModel& model_;
  std::unique_ptr<const ShootingDynamics> dynamics_;
  ShootingOptions options_;
  PretensionSolver pretension_;
  const EquilibriumMap* map_;
  std::atomic<const WarmStartProvider*> warm_{nullptr};
  mutable WorkspacePool<Workspace> workspaces_;  // one per plan under way (and per candidate solved ahead)
};

}  // namespace eyeplant
