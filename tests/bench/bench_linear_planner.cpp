// Plan time of the linear planner over the 24-target set, one core: p50 and p95 per saccade (issue 3).
// Prints the figures; not a pass/fail test. Run: build/bin/eyeplant_bench_linear_planner
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "eyeplant/execution/saccade.hpp"
#include "eyeplant/paradigms/targets.hpp"
#include "eyeplant/planners/linear/linear_planner.hpp"

using namespace eyeplant;

namespace {
double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5)];
}
}  // namespace

int main() {
  const PlantModel model(default_plant_params());
  const PretensionSolver pretension(model);
  const EquilibriumMap map = EquilibriumMap::build(pretension, 13);
  const LinearPlanner planner(model, {}, &map);
  const auto targets = targets_24();
  std::vector<double> plan_ms, errors;
  int slack = 0, unsettled = 0;
  for (int round = 0; round < 3; ++round)
    for (const Target& t : targets) {
      PlanRequest req;
      req.goal = t.goal;
      const Saccade r = plan_and_execute(planner, model, req);
      if (!r.ok()) {
        std::printf("%s: %s\n", t.name.c_str(), r.message.c_str());
        continue;
      }
      plan_ms.push_back(r.plan.plan_time_ms);
      if (round == 0) {
        errors.push_back(r.execution.metrics.final_error_deg);
        slack += r.execution.metrics.slack;
        unsettled += !r.execution.metrics.settles;
      }
    }
  std::printf("linear planner, 24-target set x 3, durations 30:20:210 (10 QPs per plan), one core\n");
  std::printf("  plan time per saccade: p50 %.2f ms, p95 %.2f ms, max %.2f ms (n = %zu)\n", percentile(plan_ms, 0.5),
              percentile(plan_ms, 0.95), percentile(plan_ms, 1.0), plan_ms.size());
  std::printf("  physics: final error p50 %.3f deg, max %.3f deg; slack in %d of 24; not settled %d of 24\n",
              percentile(errors, 0.5), percentile(errors, 1.0), slack, unsettled);
  return 0;
}
