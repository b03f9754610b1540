#include "eyeplant/planners/linear/linear_planner.hpp"

#include <chrono>

#include "eyeplant/common/rotation.hpp"
#include "eyeplant/planners/basis.hpp"
#include "eyeplant/planners/duration_search.hpp"
#include "eyeplant/planners/linear/linear_qp.hpp"
#include "eyeplant/planners/plan_steps.hpp"
#include "eyeplant/qp/box_qp.hpp"

namespace eyeplant {

namespace {
struct LinearCandidate {
  LinearQp qp;
  Eigen::VectorXd mu;
  Costs costs;
  Vec6 predicted_end;  // the linear model's local state at D + W
  double kkt = 0.0;
};

LinearCandidate solve_duration(const LinearSaccade& s, const CostWeights& w, int d, BoxQp& solver) {
  LinearCandidate c;
  c.qp = assemble_linear_qp(s, w, d);
  const Eigen::Index nb = c.qp.phi.rows();
  // u >= 0 through mu >= 0 (the basis is positive)
  c.mu = Eigen::VectorXd::Zero(kCables * nb);
  c.kkt = solver.solve(c.qp.h, c.qp.g, Eigen::VectorXd::Zero(c.mu.size()), c.mu).kkt_residual;
  c.costs = evaluate_linear(s, basis_commands(c.qp.phi, c.mu), w, d, &c.predicted_end);
  return c;
}
}  // namespace

LinearPlanner::LinearPlanner(const PlantModel& model, LinearPlannerOptions options, const EquilibriumMap* map)
    : model_(model), options_(options), pretension_(model, options.pretension), map_(map) {}

Plan LinearPlanner::plan_at(const PlanRequest& req) const {
  const auto t0 = std::chrono::steady_clock::now();
  Plan res;
  if (!prepare_saccade(model_, pretension_, map_, kind(), req, res)) return res;
  const CostWeights& w = res.weights;
  LinearSaccade sac = linearized_saccade(model_, req.start, req.goal, res.rest_start, res.rest_goal);
  if (req.goal_kind == GoalKind::Gaze) sac.gaze = GazeGoal{gaze_line(req.goal), true, quat_from_rvec(req.start), 1.0};

  BoxQp qp(kCables * basis_size(1000));
  // the seeds' sweep, refined to the ms (docs/model.md "Continuous durations"), or exactly the durations asked for
  std::optional<LinearCandidate> best = search_duration<LinearCandidate>(
      candidate_durations_ms(req.durations_ms),
      [&](int d) { return std::optional<LinearCandidate>(solve_duration(sac, w, d, qp)); },
      [&](int d, const LinearCandidate& c) {
        res.sweep.push_back({d, c.costs});
      },
      duration_search_for(planner_traits(kind()).duration_strategy, req.durations_ms, 1));
  if (!best || best->kkt > 1e-6) {
    res.status = PlanStatus::SolverFailed;
    res.message = "the QP did not reach its optimum (KKT residual " + std::to_string(best ? best->kkt : -1.0) + ")";
    return res;
  }
  res.duration_ms = best->qp.duration_ms;
  res.costs = best->costs;
  res.commands = basis_commands(best->qp.phi, best->mu);
  res.commands.insert(res.commands.end(), req.execution.hold_ms, res.rest_goal);
  res.predicted_end = rvec_from_quat(quat_from_rvec(req.start) * exp_map(best->predicted_end.head<3>()));
  res.predicted_at = static_cast<std::size_t>(best->qp.duration_ms + w.window);
  res.plan_time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace eyeplant
