// Motor noise (sim/motor_noise.hpp) and the planners that know it: the generator's statistics and hold, the
// expected-accuracy term's variance against a Monte Carlo of the linearized plant, its gradient against central
// differences, the continuous duration search and its bracket on known costs, and runs that are the same for a seed
// whatever the number of threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "eyeplant/experiments/experiment.hpp"
#include "eyeplant/experiments/experiment_report.hpp"
#include "eyeplant/experiments/motor_noise.hpp"
#include "eyeplant/experiments/sweep_results.hpp"
#include "eyeplant/io/experiment_json.hpp"
#include "eyeplant/io/summary_file.hpp"
#include "eyeplant/linearize/linearization.hpp"
#include "eyeplant/planners/cost_evaluation.hpp"
#include "eyeplant/planners/duration_search.hpp"
#include "eyeplant/planners/linear/linear_planner.hpp"
#include "eyeplant/planners/noise_sensitivity.hpp"
#include "eyeplant/pretension/pretension.hpp"
#include "eyeplant/sim/motor_noise.hpp"

using namespace eyeplant;

namespace {
// The report step of a result alone (no comparison), as run_experiment's callers write it.
void report(const std::filesystem::path& dir, const std::string& name, ExperimentData data) {
  ExperimentResult r;
  r.experiment = name;
  r.data = std::move(data);
  write_experiment_report(dir, r);
}
}  // namespace

namespace {
MotorNoiseParams noise(double sigma, double additive, int hold_ms, NoiseScales scales = NoiseScales::ChangeFromRest) {
  MotorNoiseParams n;
  n.multiplicative_sd = sigma;
  n.additive_sd = additive;
  n.hold_ms = hold_ms;
  n.scales = scales;
  return n;
}

double sd(const std::vector<double>& v) {
  double m = 0.0, s = 0.0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}
}  // namespace

TEST(MotorNoise, DrawsHaveTheirSdAreHeldAndAreReproducible) {
  const Vec6 rest = Vec6::Constant(2.0), u = Vec6::Constant(3.5);  // 1.5 rad from rest
  MotorNoise n(noise(0.1, 0.02, 3), rest, 1.0, 7);
  std::vector<double> d, mean_of;
  Vec6 held = Vec6::Zero();
  for (int t = 0; t < 30000; ++t) {
    const Vec6 x = n.next(u) - u;
    if (t % 3 == 0) {
      held = x;
      for (int m = 0; m < 6; ++m) d.push_back(x(m));
    } else {
      ASSERT_EQ(x, held) << "a draw is held over 3 samples (t = " << t << ")";
    }
  }
  double mean = 0.0;
  for (double x : d) mean += x;
  mean /= static_cast<double>(d.size());
  const double want = std::hypot(0.1 * 1.5, 0.02);
  EXPECT_NEAR(mean, 0.0, 4.0 * want / std::sqrt(static_cast<double>(d.size())));
  EXPECT_NEAR(sd(d), want, 0.02 * want);
  // the seed decides the draw; off, nothing changes; at rest, only the additive part remains
  EXPECT_EQ(noisy_commands(std::vector<Vec6>(10, u), rest, noise(0.1, 0.0, 1), 1.0, 3),
            noisy_commands(std::vector<Vec6>(10, u), rest, noise(0.1, 0.0, 1), 1.0, 3));
  EXPECT_NE(noisy_commands(std::vector<Vec6>(10, u), rest, noise(0.1, 0.0, 1), 1.0, 3),
            noisy_commands(std::vector<Vec6>(10, u), rest, noise(0.1, 0.0, 1), 1.0, 4));
  EXPECT_EQ(noisy_commands(std::vector<Vec6>(10, u), rest, MotorNoiseParams{}, 1.0, 3), std::vector<Vec6>(10, u));
  EXPECT_EQ(noisy_commands(std::vector<Vec6>(5, rest), rest, noise(0.3, 0.0, 1), 1.0, 3), std::vector<Vec6>(5, rest));
  // absolute: the SD scales with the whole angle
  MotorNoise a(noise(0.1, 0.0, 1, NoiseScales::Absolute), rest, 1.0, 9);
  std::vector<double> e;
  for (int t = 0; t < 20000; ++t) e.push_back((a.next(u) - u)(0));
  EXPECT_NEAR(sd(e), 0.35, 0.02 * 0.35);
}

// The expected accuracy's variance part is what the noise adds to E|x_G - x_t|^2 on the linearized plant.
TEST(MotorNoise, ExpectedAccuracyAddsTheVarianceOfAMonteCarloOfTheLinearizedPlant) {
  PlantParams p = default_plant_params();
  p.motor_noise = noise(0.08, 0.01, 3);
  const PlantModel model(p);
  const PretensionSolver pre(model);
  const Vec3 goal = rvec_from_az_el_deg(15.0, -5.0);
  const Vec6 u_start = pre.solve(Vec3::Zero()).u, u_goal = pre.solve(goal).u;
  const double step = 3.0;
  const NoisePropagation prop = noise_propagation(model, goal, u_goal, u_start, step, Mat6::Identity());
  const int k = 25, window = 5;
  CostSetup s;
  s.k = k;
  s.window = window;
  s.step_ms = step;
  s.state_scale = 1.0;
  s.x_goal = Vec6::Zero();
  s.u_start = u_start;
  s.u_goal = u_goal;
  s.noise = noise_sensitivity(prop, k, window);
  std::vector<Vec6> u(k + 1);
  for (int t = 0; t <= k; ++t)
    u[t] = u_start + (u_goal - u_start) * (t / static_cast<double>(k)) + Vec6::Constant(0.3 * std::sin(0.4 * t));
  std::vector<Vec6> x(k + window + 1, Vec6::Zero());  // the mean trajectory at the goal itself: the mean part is zero
  CostWeights w;
  w[CostTerm::ExpectedAccuracy] = 1.0;
  const double predicted = evaluate_costs(w, s, x, u)[CostTerm::ExpectedAccuracy];
  // Monte Carlo: the linear model driven by the noise's command deviations, the goal's hold after K
  std::vector<Vec6> all(k + window);
  for (int t = 0; t < k + window; ++t) all[t] = t <= k ? u[t] : u_goal;
  double sum = 0.0;
  const int draws = 4000;
  for (int i = 0; i < draws; ++i) {
    const std::vector<Vec6> delivered = noisy_commands(all, u_start, p.motor_noise, step, derived_seed(11, i));
    Vec6 dx = Vec6::Zero();
    for (int t = 0; t < k + window; ++t) {
      dx = prop.ad * dx + prop.bd * (delivered[t] - all[t]);
      if (t + 1 > k) sum += dx.squaredNorm();
    }
  }
  const double mc = sum / draws;
  EXPECT_NEAR(predicted, mc, 0.06 * mc) << "predicted " << predicted << ", Monte Carlo " << mc;
}

TEST(MotorNoise, ExpectedAccuracyGradientMatchesCentralDifferences) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> v(-1.0, 1.0);
  auto n = std::make_shared<NoiseSensitivity>();
  n->sigma = 0.1;
  n->additive = 0.02;
  n->hold_steps = 2;
  n->k = 8;
  n->window = 3;
  for (int i = 0; i < 6; ++i) n->reference(i) = 2.0 + v(rng);
  n->s.resize(static_cast<std::size_t>(n->window * (n->k + n->window)));
  for (Mat6& m : n->s)
    for (int i = 0; i < 36; ++i) m.data()[i] = v(rng);
  CostSetup s;
  s.k = 8;
  s.window = 3;
  s.state_scale = 1.7;
  s.noise = n;
  for (int i = 0; i < 6; ++i) s.x_goal(i) = v(rng), s.u_goal(i) = 2.0 + v(rng), s.u_start(i) = 2.0 + v(rng);
  std::vector<Vec6> x(12), u(9);
  for (Vec6& a : x)
    for (int i = 0; i < 6; ++i) a(i) = v(rng);
  for (Vec6& a : u)
    for (int i = 0; i < 6; ++i) a(i) = 2.0 + v(rng);
  CostWeights w;
  w[CostTerm::ExpectedAccuracy] = 0.9;
  std::vector<Vec6> dx(x.size(), Vec6::Zero()), du(u.size(), Vec6::Zero());
  CostGradient g{dx, du};
  evaluate_costs(w, s, x, u, &g);
  const double h = 1e-6;
  for (std::size_t k = 0; k < u.size(); ++k)
    for (int i = 0; i < 6; ++i) {
      auto a = u, b = u;
      a[k](i) += h;
      b[k](i) -= h;
      const double fd = (evaluate_costs(w, s, x, a).total - evaluate_costs(w, s, x, b).total) / (2 * h);
      EXPECT_NEAR(du[k](i), fd, 1e-6 * (1.0 + std::abs(fd))) << "u_" << k << "(" << i << ")";
    }
  for (std::size_t k = 0; k < x.size(); ++k)
    for (int i = 0; i < 6; ++i) {
      auto a = x, b = x;
      a[k](i) += h;
      b[k](i) -= h;
      EXPECT_NEAR(dx[k](i), (evaluate_costs(w, s, a, u).total - evaluate_costs(w, s, b, u).total) / (2 * h), 1e-6)
          << "x_" << k;
    }
}

TEST(DurationSearch, RefinementFindsTheMinimumOfAUnimodalCostOnTheGrid) {
  EXPECT_NEAR(parabola_vertex(30, 49 + 5, 50, 169 + 5, 70, 1089 + 5), 37.0, 1e-12);  // (x - 37)^2 + 5
  EXPECT_DOUBLE_EQ(parabola_vertex(30, 3600, 50, 1600, 70, 400), 70.0);  // (x - 90)^2: clamped to the points
  EXPECT_NEAR(parabola_vertex(30, 0.5 * 23 * 23, 50, 0.5 * 3 * 3, 70, 0.5 * 17 * 17), 53.0, 1e-12);  // (x - 53)^2 / 2
  EXPECT_DOUBLE_EQ(parabola_vertex(0, 1, 1, 2, 2, 1), 1.0);  // concave: no vertex
  struct C {
    struct {
      double total;
    } costs;
    int d;
  };
  // a unimodal, not quadratic, cost with its minimum at 117 ms on a 3 ms grid
  auto cost = [](int d) { return std::abs(d - 117.0) + 0.001 * (d - 117.0) * (d - 117.0); };
  std::vector<int> tried;
  const auto best = search_duration<C>(
      default_durations_ms(),
      [&](int d) {
        return std::optional<C>(C{{cost(d)}, d});
      },
      [&](int d, const C&) { tried.push_back(d); }, DurationSearch{3, 6});
  ASSERT_TRUE(best);
  EXPECT_LE(std::abs(best->d - 117), 3) << best->d;
  for (int d : tried) EXPECT_EQ(d % 3, 0) << d;
  EXPECT_LE(tried.size(), 10u + 6u);
}

namespace {
struct BracketCandidate {
  struct {
    double total;
  } costs;
};
// The durations the bracket search tries for a cost (nullopt where it has no solution), and the one it keeps.
std::pair<std::vector<int>, int> bracket(const std::function<std::optional<double>(int)>& cost) {
  std::vector<int> tried;
  const auto best = search_duration<BracketCandidate>(
      default_durations_ms(),
      [&](int d) { return cost(d) ? std::optional<BracketCandidate>(BracketCandidate{{*cost(d)}}) : std::nullopt; },
      [&](int d, const BracketCandidate&) { tried.push_back(d); },
      DurationSearch{3, kDurationRefinements, DurationStrategy::Bracket});
  int at = -1;
  for (int d : tried)
    if (best && cost(d) == best->costs.total) at = d;
  return {tried, at};
}
}  // namespace

TEST(DurationSearch, BracketFindsTheMinimumWithFewerCandidatesThanTheSweep) {
  for (int minimum : {45, 66, 117, 171}) {  // below, inside and above the start's two candidates (69 and 90 ms)
    const auto [tried, at] = bracket(
        [&](int d) { return std::optional<double>(std::abs(d - minimum) + 0.001 * (d - minimum) * (d - minimum)); });
    EXPECT_LE(std::abs(at - minimum), 3) << minimum;
    EXPECT_LT(tried.size(), 10u) << minimum;
    for (int d : tried) EXPECT_TRUE(d % 3 == 0 && d >= 30 && d <= 210) << d;
  }
  // a minimum beyond the range ends on its edge
  EXPECT_EQ(bracket([](int d) { return std::optional<double>(-d); }).second, 210);
  EXPECT_EQ(bracket([](int d) { return std::optional<double>(d); }).second, 30);
}

TEST(DurationSearch, BracketWalksPastUnsolvedDurationsAndSweepsWhenItFindsNone) {
  // nothing shorter than 120 ms is solved: the walk goes up from the start and finds the minimum at 150
  const auto [tried, at] =
      bracket([](int d) { return d < 120 ? std::nullopt : std::optional<double>(std::abs(d - 150.0)); });
  EXPECT_LE(std::abs(at - 150), 3);
  // only 189 ms (190 on the 3 ms grid) is solved: the bracket finds nothing around its start, and the seeds' sweep
  // finds it (with no refinement beside durations that have no solution)
  const auto [swept, found] = bracket([](int d) { return d == 189 ? std::optional<double>(1.0) : std::nullopt; });
  EXPECT_EQ(found, 189);
  EXPECT_EQ(swept, std::vector<int>{189});
  EXPECT_EQ(bracket([](int) { return std::optional<double>(); }).second, -1);
}

TEST(MotorNoise, NoisyRunsAreTheSameForASeedOnAnyNumberOfThreads) {
  PlantParams p = default_plant_params();
  p.motor_noise = noise(0.1, 0.0, 3);
  const PlantModel model(p);
  const LinearPlanner planner(model);
  EXPECT_EQ(planner.plan(PlanRequest{}).weights[CostTerm::ExpectedAccuracy],
            default_weights(PlannerKind::Linear)[CostTerm::Accuracy]);
  Paradigm par = make_paradigm("zero-initial", 3);
  par.goals.resize(6);
  PlanRequest base;
  base.durations_ms = {70, 110};
  base.execution.noise_seed = 21;
  auto run = [&](int threads, unsigned seed) {
    const std::string dir =
        ::testing::TempDir() + "/eyeplant_noise_" + std::to_string(threads) + "_" + std::to_string(seed);
    std::filesystem::remove_all(dir);
    LocalSaccades s(planner, model, threads);
    PlanRequest b = base;
    b.execution.noise_seed = seed;
    return run_paradigm(s, par, dir, {}, b);
  };
  const auto one = run(1, 21), two = run(2, 21), other = run(1, 22);
  ASSERT_EQ(one.size(), 6u);
  ASSERT_EQ(two.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(one[i].samples.back().r, two[i].samples.back().r) << i;
    EXPECT_NE(one[i].samples.back().r, other[i].samples.back().r) << i;  // another seed, another draw
    EXPECT_NE(one[i].samples.back().r, one[(i + 1) % 6].samples.back().r);
  }
}

// The motor-noise experiment's Monte Carlo against the planner's own prediction of the end-point spread (the issue's
// 20 %), with the files it names; and without noise, no Monte Carlo.
TEST(MotorNoise, ExperimentsMonteCarloAgreesWithThePredictedSpread) {
  PlantParams p = default_plant_params();
  p.motor_noise = noise(0.1, 0.0, 3);
  const PlantModel model(p);
  const LinearPlanner planner(model);
  LocalSaccades s(planner, model, 2);
  PlanRequest base;
  base.durations_ms = {50, 90, 130};
  MotorNoiseOptions o;
  o.executions = 150;
  o.amplitudes_deg = {10, 20};
  const std::filesystem::path dir = ::testing::TempDir() + "/eyeplant_noise_experiment";
  std::filesystem::remove_all(dir);
  const MotorNoiseResult result = motor_noise_experiment(s, p, dir, base, 5, o);
  report(dir, "motor-noise", result);
  const nlohmann::json r = result_json(result);
  ASSERT_EQ(r["saccades"].size(), 4u);  // H10 H20 V10 V20
  for (const auto& sac : r["saccades"]) {
    const auto& mc = sac["monte_carlo"];
    ASSERT_EQ(mc["runs"].get<int>(), 150) << sac["name"];
    const double ratio = mc["end_sd_deg"].get<double>() / mc["predicted_end_sd_deg"].get<double>();
    EXPECT_GT(ratio, 0.8) << sac["name"];
    EXPECT_LT(ratio, 1.2) << sac["name"];
    EXPECT_GT(mc["duration_sd_ms"].get<double>() + mc["peak_velocity_sd_deg_s"].get<double>(), 0.0)
        << "noise scatters the main sequence";
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "motor_noise.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "figures" / "motor_noise_profiles.gp"));
  const nlohmann::json h = headlines_json(motor_noise_headlines(result));
  EXPECT_NEAR(h["time_to_peak_ms_H20"].get<double>(), r["saccades"][1]["aware"]["time_to_peak_ms"].get<double>(), 0.0);

  PlantParams quiet = default_plant_params();
  const PlantModel quiet_model(quiet);
  const LinearPlanner quiet_planner(quiet_model);
  LocalSaccades qs(quiet_planner, quiet_model, 1);
  std::filesystem::remove_all(dir);
  const nlohmann::json q = result_json(motor_noise_experiment(qs, quiet, dir, base, 5, o));
  EXPECT_EQ(q["executions"].get<int>(), 0);
  for (const auto& sac : q["saccades"]) EXPECT_TRUE(sac["monte_carlo"].empty());
}

// The report step's summary.json read back as a sweep tabulates it: the headlines and comparison rows the run returned,
// a figure that could not be measured (no Monte Carlo without noise) written null and read back NaN.
TEST(MotorNoise, ItsSummaryReadsBackAsTheHeadlinesAndComparisonItReturned) {
  const PlantParams p = default_plant_params();
  const PlantModel model(p);
  const LinearPlanner planner(model);
  LocalSaccades s(planner, model, 1);
  PlanRequest base;
  base.durations_ms = {50, 90, 130};
  MotorNoiseOptions o;
  o.amplitudes_deg = {10, 20};
  const std::filesystem::path dir = ::testing::TempDir() + "/eyeplant_noise_summary";
  std::filesystem::remove_all(dir);
  const MotorNoiseResult m = motor_noise_experiment(s, p, dir, base, 5, o);
  ExperimentResult r;
  r.experiment = "motor-noise";
  r.comparison = compare_motor_noise(m);
  r.headlines = motor_noise_headlines(m);
  r.data = m;
  write_experiment_report(dir, r, {false, std::nullopt});
  const SummaryFile back = read_summary_file(dir / "summary.json");
  EXPECT_FALSE(back.planned);
  ASSERT_TRUE(back.headlines.has_value());
  auto by_name = [](Headlines h) {
    std::sort(h.begin(), h.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    return h;
  };
  const Headlines written = by_name(r.headlines), read = by_name(*back.headlines);
  ASSERT_EQ(read.size(), written.size());
  int unmeasured = 0;
  for (std::size_t i = 0; i < read.size(); ++i) {
    EXPECT_EQ(read[i].first, written[i].first);
    if (std::isnan(written[i].second)) {
      ++unmeasured;
      EXPECT_TRUE(std::isnan(read[i].second)) << read[i].first;
    } else {
      EXPECT_EQ(read[i].second, written[i].second) << read[i].first;
    }
  }
  EXPECT_EQ(unmeasured, 3) << "end_sd_deg of H10, H20, V20: no Monte Carlo without noise";
  ASSERT_EQ(back.comparison.size(), r.comparison.size());
  for (std::size_t i = 0; i < back.comparison.size(); ++i) {
    EXPECT_EQ(back.comparison[i].property, r.comparison[i].property);
    EXPECT_EQ(back.comparison[i].ours, r.comparison[i].ours);
    EXPECT_EQ(back.comparison[i].seeds_worded, r.comparison[i].seeds_worded);
    EXPECT_FALSE(back.comparison[i].seeds.has_value());
    EXPECT_EQ(back.comparison[i].unit, r.comparison[i].unit);
  }
  EXPECT_EQ(by_name(cell_headlines(dir)).size(), written.size()) << "a sweep's row of this cell";
}
