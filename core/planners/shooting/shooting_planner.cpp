#include "eyeplant/planners/shooting/shooting_planner.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <string>

#include "eyeplant/common/rotation.hpp"
#include "eyeplant/planners/basis.hpp"
#include "eyeplant/planners/basis_solve.hpp"
#include "eyeplant/planners/candidates_ahead.hpp"
#include "eyeplant/planners/duration_search.hpp"
#include "eyeplant/planners/linear/linear_qp.hpp"
#include "eyeplant/planners/noise_sensitivity.hpp"
#include "eyeplant/planners/plan_steps.hpp"

namespace eyeplant {

namespace {
struct ShootingCandidate {
  int steps = 0;
  Eigen::MatrixXd phi;
  Eigen::VectorXd mu;
  Costs costs;
  Vec6 predicted_end;  // the dynamics' y_{K+W}
};

// Weights for a basis of n functions, resampled from `from` (the linear route's optimum, a warm start, or a
// neighbouring duration's solution), or without one a step from the start's to the goal's pretension.
Eigen::VectorXd initial_weights(const Eigen::VectorXd* from, int n, const Vec6& u_start, const Vec6& u_goal) {
  if (from) return resampled_weights(*from, n).cwiseMax(0.0);
  Eigen::VectorXd mu(kCables * n);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < kCables; ++c) mu(c * n + i) = std::max(0.0, 2 * i < n - 1 ? u_start(c) : u_goal(c));
  return mu;
}

// The problem's saccade for this plan: everything but the duration (set per candidate).
void begin_saccade(ShootingProblem& p, const ShootingDynamics& dynamics, RolloutData& data, const CostWeights& w,
                   const PlanRequest& req, const Plan& res, bool finite_differences) {
  p.dynamics = &dynamics;
  p.data = &data;
  p.w = &w;
  p.start = req.start;
  p.setup = CostSetup{};
  p.setup.x_goal = stacked(req.goal, Vec3::Zero());
  p.setup.u_start = res.rest_start;
  p.setup.u_goal = res.rest_goal;
  if (req.goal_kind == GoalKind::Gaze) p.setup.gaze = GazeGoal{gaze_line(req.goal), false, Quat::Identity(), 0.5};
  p.finite_differences = finite_differences;
}
}  // namespace

ShootingPlanner::ShootingPlanner(PlannerKind kind, const PlantModel& model,
                                 std::unique_ptr<const ShootingDynamics> dynamics, ShootingOptions options,
                                 const EquilibriumMap* map)
    : kind_(kind),
      model_(model),
      dynamics_(std::move(dynamics)),
      options_(options),
      pretension_(model, options.pretension),
      map_(map),
      workspaces_([this] {
        auto ws = std::make_unique<Workspace>();
        // the longest candidate the requests allow (1000 ms) and the widest window the cost table accepts
        ws->data = dynamics_->create_data(1000 / dynamics_->step_ms() + kMaxWindow + 2);
        return ws;
      }) {}

Plan ShootingPlanner::plan_at(const PlanRequest& req) const {
  const auto t0 = std::chrono::steady_clock::now();
  Plan res;
  if (!prepare_saccade(model_, pretension_, map_, kind_, req, res)) return res;
  const CostWeights& w = res.weights;
  const int step = dynamics_->step_ms();
  std::vector<int> durations = candidate_durations_ms(req.durations_ms);
  std::sort(durations.begin(), durations.end());
  // The warm start is the linear route's optimum at its default weights; when the plan weighs the motor noise, of
  // its expected accuracy over the same window in ms (15 evaluations from a noise-unaware start stay near that
  // start's symmetric profile: docs/motor-noise.md).
  const bool noisy = model_.params().motor_noise.on() && w[CostTerm::ExpectedAccuracy] > 0.0;
  CostWeights linear_weights = default_weights(PlannerKind::Linear, noisy);
  if (noisy) linear_weights.window = w.window * step;
  // A warm start, when the provider has one for this request (its default weights and durations): the bracket starts
  // at its duration instead of 70 ms, and each candidate from its weights (or the linear route's optimum, the cold
  // path's start, when that is cheaper and warm_linear_too).
  std::optional<WarmStart> warm;
  if (const WarmStartProvider* provider = warm_.load(); provider && req.durations_ms.empty() && req.weights.empty())
    warm = provider->warm_start(req.start, req.goal);
  res.warm_started = warm.has_value();
  const bool linear_start = options_.linear_warm_start && (!warm || options_.warm_linear_too);
  LinearSaccade linear{};
  if (linear_start) linear = linearized_saccade(model_, req.start, req.goal, res.rest_start, res.rest_goal);
  std::optional<NoisePropagation> noise;  // the motor noise's effect in the dynamics' units (r, w) at the goal
  if (noisy) noise = noise_propagation(model_, req.goal, res.rest_goal, res.rest_start, step, rvec_units_at(req.goal));
  // One workspace here and one for a candidate solved ahead on a spare core, borrowed when first used.
  std::array<WorkspacePool<Workspace>::Lease, 2> leases;
  auto workspace = [&](int slot) -> Workspace& {
    if (!leases[slot]) {
      leases[slot] = workspaces_.acquire();
      begin_saccade(leases[slot]->problem, *dynamics_, *leases[slot]->data, w, req, res, options_.finite_differences);
    }
    return *leases[slot];
  };
  std::optional<Eigen::VectorXd> previous;  // the start of the next candidate without the linear warm start
  const BasisSolve how{algorithm() == BasisAlgorithm::Slsqp ? NLOPT_LD_SLSQP : NLOPT_LD_LBFGS,
                       warm ? options_.warm_evaluations : options_.max_evaluations, options_.ftol_rel};
  const GaussNewtonSolve gauss_newton{warm ? options_.warm_gauss_newton_iterations : options_.gauss_newton_iterations,
                                      options_.ftol_rel};
  // d: a whole number of the dynamics' steps, in ms
  auto solve_in = [&](int d, int slot) -> Solved<ShootingCandidate> {
    Workspace& ws = workspace(slot);
    ShootingProblem& p = ws.problem;
    ShootingCandidate c;
    c.steps = std::max(3, d / step);
    const int n = basis_size(c.steps * step);
    p.set_duration(c.steps, n);
    if (noise) p.setup.noise = noise_sensitivity(*noise, c.steps, w.window);
    c.phi = p.phi;
    p.evaluations = 0;
    if (linear_start) {
      // the linear route's optimum for this duration (a QP, ~0.1 ms), resampled onto this basis
      const LinearQp qp = assemble_linear_qp(linear, linear_weights, c.steps * step);
      Eigen::VectorXd seed = Eigen::VectorXd::Zero(qp.g.size());
      ws.box_qp.solve(qp.h, qp.g, Eigen::VectorXd::Zero(qp.g.size()), seed);
      c.mu = initial_weights(&seed, n, res.rest_start, res.rest_goal);
    }
    if (warm) {  // the atlas' weights, or the cheaper of those and the linear route's
      Eigen::VectorXd mu = initial_weights(&warm->weights, n, res.rest_start, res.rest_goal);
      if (!linear_start || shooting_costs(p, mu.data(), nullptr).total < shooting_costs(p, c.mu.data(), nullptr).total)
        c.mu = std::move(mu);
    } else if (!linear_start) {
      c.mu = initial_weights(previous ? &*previous : nullptr, n, res.rest_start, res.rest_goal);
    }
    const bool gn = algorithm() == BasisAlgorithm::GaussNewton;
    if (gn) ws.gauss_newton.resize(n);
    if (std::string failure = gn ? solve_gauss_newton(p, model_.params().ranges, gauss_newton, d, c.mu, ws.gauss_newton)
                                 : solve_basis_weights(shooting_objective, &p, model_.params().ranges, how, d, c.mu);
        !failure.empty())
      return {std::nullopt, failure};
    c.costs = gn ? ws.gauss_newton.costs : shooting_costs(p, c.mu.data(), nullptr);  // p.y at c.mu either way
    if (!std::isfinite(c.costs.total))
      return {std::nullopt, std::string(dynamics_->name()) + " left the range at D = " + std::to_string(d) + " ms"};
    c.predicted_end = p.y.back();
    if (!linear_start && !warm) previous = c.mu;
    return {c, {}};
  };
  // Solving ahead needs candidates that do not depend on the order they are solved in: a warm start of their own.
  CandidatesAhead<ShootingCandidate, decltype(solve_in)> ahead(linear_start || warm ? options_.spare_threads : nullptr,
                                                               solve_in);
  std::string failure;
  const DurationStrategy strategy = options_.duration_strategy.value_or(planner_traits(kind_).duration_strategy);
  DurationSearch search = duration_search_for(strategy, req.durations_ms, step);
  if (warm) {  // the bracket around the warm start's duration
    search.strategy = DurationStrategy::Bracket;
    search.start_ms = warm->duration_ms;
    search.step_ms = options_.warm_step_ms;
    search.refinements = std::min(search.refinements, options_.warm_refinements);
  }
  std::optional<ShootingCandidate> best = search_duration_ahead(
      durations, ahead,
      [&](int, const ShootingCandidate& c) {
        res.sweep.push_back({c.steps * step, c.costs});
      },
      search, failure);
  if (!best) {
    res.status = PlanStatus::SolverFailed;
    res.message = failure.empty() ? "no candidate duration could be solved" : failure;
    return res;
  }
  res.duration_ms = best->steps * step;
  res.costs = best->costs;
  // The physics gets each command held over its step, then the goal's pretension.
  for (int k = 0; k <= best->steps; ++k)
    res.commands.insert(res.commands.end(), static_cast<std::size_t>(step),
                        basis_command(best->phi, best->mu.data(), k));
  res.commands.insert(res.commands.end(), static_cast<std::size_t>(req.execution.hold_ms), res.rest_goal);
  res.basis_weights = best->mu;
  res.predicted_end = best->predicted_end.head<3>();
  res.predicted_at = static_cast<std::size_t>((best->steps + w.window) * step);
  res.plan_time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace eyeplant
