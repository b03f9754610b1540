// How many simulated seconds one core advances per wall second (issue 2 goal: fast path >= 2000x).
#include <benchmark/benchmark.h>

#include <random>

#include "eyeplant/integrate/integrator.hpp"
#include "eyeplant/sim/simulation.hpp"

using namespace eyeplant;

namespace {
std::vector<Vec6> pseudo_random_commands(int n) {
  std::vector<Vec6> u(n);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> level(0.0, 3.0);
  std::uniform_int_distribution<int> hold(30, 300);
  for (int m = 0; m < kCables; ++m)
    for (int t = 0; t < n;) {
      const double l = level(rng);
      for (int h = hold(rng); h > 0 && t < n; --h, ++t) u[t](m) = l;
    }
  return u;
}

void simulate_one_second(benchmark::State& state, IntegratorKind kind, bool head) {
  PlantParams p = default_plant_params();
  p.integrator.kind = kind;
  p.head.enabled = head;
  const PlantModel model(p);
  auto integrator = make_integrator(model);
  const std::vector<Vec6> u = pseudo_random_commands(1000);
  long samples = 0;
  for (auto _ : state) {
    PlantState s;
    for (const Vec6& uk : u) integrator->advance(s, uk, Vec3::Zero());
    benchmark::DoNotOptimize(s);
    samples += static_cast<long>(u.size());
  }
  const double simulated_s = static_cast<double>(samples) * p.integrator.sample_time;
  state.counters["x_realtime"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
  state.counters["rhs_per_sample"] = static_cast<double>(integrator->rhs_evaluations()) / static_cast<double>(samples);
}
}  // namespace

BENCHMARK_CAPTURE(simulate_one_second, rk4_eye, IntegratorKind::Rk4, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simulate_one_second, cvode_eye, IntegratorKind::Cvode, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simulate_one_second, rk4_eye_head, IntegratorKind::Rk4, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(simulate_one_second, cvode_eye_head, IntegratorKind::Cvode, true)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
