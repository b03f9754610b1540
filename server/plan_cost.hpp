// What a request will cost a worker, estimated before it starts, for the queue's cost-aware turns (job_queue.hpp):
// a plan's cost grows with its candidate durations (each a rollout of D samples, ~15 evaluations of the objective),
// with the torsions a 2D goal tries, and with its planner's cost per evaluated millisecond of rollout. A plan
// estimated above the server's `heavy_plan_ms` is heavy: such plans hold at most workers - 1 workers at once.
#pragma once

#include <string>

#include "eyeplant/wire/service/convert.hpp"

namespace eyeplant::server {

// The estimated worker time of a plan (ms on the 2-core machine of docs/benchmarks.md; a step: 0).
double estimated_plan_ms(const wire::PlanCall& call);
// The sentence of a plan refused because its estimate is over the server's budget (--max-plan-ms).
std::string over_budget(double estimated_ms, double budget_ms);

}  // namespace eyeplant::server
