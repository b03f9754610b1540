#include "plan_cost.hpp"

#include <numeric>

#include "eyeplant/planners/planner_kind.hpp"

namespace eyeplant::server {

namespace {
// Worker ms per ms of candidate duration, from eyeplant_bench_narx_planner's profile (docs/benchmarks.md,
// 2026-12-21): one objective evaluation of a 99 ms candidate costs 0.037 ms on the surrogate and 0.38 ms on the
// physics with its adjoint, ~15 evaluations a candidate; a linear candidate is one QP of ~0.1 ms.
double ms_per_candidate_ms(PlannerKind k) {
  switch (k) {
    case PlannerKind::Linear:
      return 0.1 / 100.0;
    case PlannerKind::Narx:
      return 15.0 * 0.037 / 99.0;
    case PlannerKind::Physics:
      return 15.0 * 0.38 / 99.0;
  }
  return 0.0;
}
constexpr double kDefaultCandidatesMs = 600.0;  // a bracket of ~5 durations near 120 ms (duration_search.hpp)
constexpr double kSweepCandidatesMs = 1200.0;   // the seeds' 30:20:210
constexpr double kTorsionTrials = 6.0;          // a 2D goal's torsion search (goal_torsion.hpp), typically
}  // namespace

double estimated_plan_ms(const wire::PlanCall& call) {
  const std::optional<PlannerKind> kind = planner_kind(call.planner);
  if (!kind) return 0.0;  // refused at once
  const std::vector<int>& d = call.request.durations_ms;
  const double candidates = !d.empty() ? std::accumulate(d.begin(), d.end(), 0.0)
                            : planner_traits(*kind).duration_strategy == DurationStrategy::Sweep ? kSweepCandidatesMs
                                                                                                 : kDefaultCandidatesMs;
  const double torsions = call.request.goal_kind == GoalKind::Gaze ? kTorsionTrials : 1.0;
  return candidates * torsions * ms_per_candidate_ms(*kind);
}

std::string over_budget(double estimated_ms, double budget_ms) {
  return "this plan would take about " + std::to_string(static_cast<long>(estimated_ms)) +
         " ms of a worker, over this server's budget of " + std::to_string(static_cast<long>(budget_ms)) +
         " ms a plan (--max-plan-ms): send fewer or shorter candidate durations";
}

}  // namespace eyeplant::server
