// The nonlinear planners' speed (issues 4 and 19): p50 / p95 per full plan (all durations) on one core over the
// 24-target set, beside the seeds' own recipe (forward-difference gradients, SLSQP, 15 iterations,
// 10 durations), the narx planner before 019 (the sweep) and the linear and physics planners in the same run; the
// profile of one evaluation of a 99 ms candidate on the surrogate and on the physics (the rollout alone, and with its
// gradient, against the flops of the layers) and of the rest of a candidate (warm start, optimizer); and the default
// surrogate's training time and accuracy (with --full, also the seeds' 2e6 ms data set). --surrogate FILE plans on
// that model instead of training one, so that two builds compare on one surrogate. Prints figures; not a
// pass/fail test.
// Then the plan atlases (issue 33): build time and size, and narx and physics with and without their atlas on the 24
// targets and the 199 zero-initial goals (p50, p95, against the recipe on the same set, accuracy, the atlas' plans
// against the cold);
// then the same with the Gauss-Newton inner solver (issue 33; a linearization's cost in the profile);
// --warm sets the warm path's options (ShootingOptions::warm_*), --gauss-newton the linearizations per candidate (cold,
// from the atlas),
// --atlas-only skips all but the recipe and the atlases; --physics-only REPEAT plans only the physics by its own solver
// (the 24 targets REPEAT times, cold and from an atlas of --atlas's grid), for profiles.
//   build/bin/eyeplant_bench_narx_planner [--full] [--surrogate FILE] [--atlas START_NODES,GOAL_NODES]
//       [--warm EVALUATIONS,REFINEMENTS,STEP_MS,LINEAR_TOO] [--gauss-newton COLD,WARM] [--atlas-only]
//       [--physics-only REPEAT]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <exception>
#include <filesystem>
#include <vector>

#include "eyeplant/common/rotation.hpp"
#include "eyeplant/common/spare_threads.hpp"
#include "eyeplant/common/version.hpp"
#include "eyeplant/execution/saccade.hpp"
#include "eyeplant/paradigms/paradigms.hpp"
#include "eyeplant/paradigms/targets.hpp"
#include "eyeplant/planners/atlas/atlas_file.hpp"
#include "eyeplant/planners/basis.hpp"
#include "eyeplant/planners/basis_solve.hpp"
#include "eyeplant/planners/linear/linear_planner.hpp"
#include "eyeplant/planners/linear/linear_qp.hpp"
#include "eyeplant/planners/narx/narx_planner.hpp"
#include "eyeplant/planners/physics/physics_planner.hpp"
#include "eyeplant/planners/shooting/gauss_newton.hpp"
#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/qp/box_qp.hpp"
#include "eyeplant/surrogate/default_surrogate.hpp"
#include "eyeplant/surrogate/narx_file.hpp"

using namespace eyeplant;

namespace {
double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5)];
}

struct Run {
  std::vector<double> ms, cpu_ms, error, duration, cost;  // cpu_ms: the plan's thread CPU time, less hurt by load
  int settled = 0, warm = 0;
};

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

Run run(const PlantModel& model, const Planner& planner, const std::vector<Target>& targets = targets_24()) {
  Run r;
  for (const Target& t : targets) {
    PlanRequest req;
    req.goal = t.goal;
    const double cpu0 = thread_cpu_ms();
    Plan plan = planner.plan(req);
    r.cpu_ms.push_back(thread_cpu_ms() - cpu0);
    Execution execution = execute_plan(model, req, plan);
    const Saccade p = join(std::move(plan), std::move(execution));
    r.ms.push_back(p.plan.plan_time_ms);
    r.error.push_back(p.execution.metrics.final_error_deg);
    r.settled += p.execution.metrics.settles;
    r.warm += p.plan.warm_started;
    r.duration.push_back(p.plan.duration_ms);
    r.cost.push_back(p.plan.costs.total);
  }
  return r;
}

Run run(const PlantModel& model, const NarxModel& net, const ShootingOptions& o, const EquilibriumMap& map) {
  return run(model, NarxPlanner(model, net, o, &map));
}

// Mean ms of f over enough calls to last ~0.3 s.
template <class F>
double mean_ms(F&& f) {
  int n = 0;
  const auto t0 = std::chrono::steady_clock::now();
  double elapsed = 0.0;
  while (elapsed < 300.0) {
    f();
    ++n;
    elapsed = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }
  return elapsed / n;
}

// One evaluation of a 99 ms candidate toward (15, 10) deg: the rollout, and the rollout with its gradient.
void profile(const PlantModel& model, const NarxModel& net, const PretensionSolver& pre, const EquilibriumMap& map) {
  const Vec3 goal = rvec_from_az_el_deg(15.0, 10.0);
  const Vec6 u0 = pre.solve(Vec3::Zero()).u, ug = pre.solve(goal).u;
  const CostWeights wn = default_weights(PlannerKind::Narx), wp = default_weights(PlannerKind::Physics);
  const NarxDynamics narx(model, net);
  const PhysicsDynamics physics(model);
  const std::unique_ptr<RolloutData> nd = narx.create_data(60), pd = physics.create_data(200);
  ShootingProblem n;
  n.dynamics = &narx;
  n.data = nd.get();
  n.w = &wn;
  n.set_duration(33, basis_size(99));
  n.setup.x_goal = stacked(goal, Vec3::Zero());
  n.setup.u_start = u0;
  n.setup.u_goal = ug;
  ShootingProblem p;
  p.dynamics = &physics;
  p.data = pd.get();
  p.w = &wp;
  p.set_duration(99, basis_size(99));
  p.setup.x_goal = n.setup.x_goal;
  p.setup.u_start = u0;
  p.setup.u_goal = ug;
  Eigen::VectorXd mun = Eigen::VectorXd::Constant(kCables * n.phi.rows(), 2.0), gn(mun.size());
  Eigen::VectorXd mup = Eigen::VectorXd::Constant(kCables * p.phi.rows(), 2.0), gp(mup.size());
  const double nr = mean_ms([&] { shooting_costs(n, mun.data(), nullptr); }),
               ng = mean_ms([&] { shooting_costs(n, mun.data(), gn.data()); });
  const double pr = mean_ms([&] { shooting_costs(p, mup.data(), nullptr); }),
               pg = mean_ms([&] { shooting_costs(p, mup.data(), gp.data()); });
  // one Gauss-Newton linearization: the rollout with its forward sensitivities and the normal equations
  NormalEquations nen, nep;
  nen.resize(n.phi.rows());
  nep.resize(p.phi.rows());
  const double nl = mean_ms([&] { shooting_normal_equations(n, mun.data(), nen); }),
               pl = mean_ms([&] { shooting_normal_equations(p, mup.data(), nep); });
  // the rest of one candidate: its warm start (the linear route's QP, solved) and the optimizer around 15 evaluations
  const LinearSaccade lin = linearized_saccade(model, Vec3::Zero(), goal, u0, ug);
  const CostWeights wl = default_weights(PlannerKind::Linear);
  BoxQp box;
  const double qp = mean_ms([&] {
    const LinearQp q = assemble_linear_qp(lin, wl, 99);
    Eigen::VectorXd mu = Eigen::VectorXd::Zero(q.g.size());
    box.solve(q.h, q.g, Eigen::VectorXd::Zero(q.g.size()), mu);
  });
  // the fixed costs of a plan, before any candidate: the pretensions at its ends (warm-started from the map) and the
  // linearization at its start (the cold path's warm start)
  const double pretension = mean_ms([&] { map.solve(pre, goal); });
  const double linearization = mean_ms([&] { linearized_saccade(model, Vec3::Zero(), goal, u0, ug); });
  const BasisSolve how{NLOPT_LD_LBFGS, 15, 1e-6};
  const double solve = mean_ms([&] {
    Eigen::VectorXd mu = Eigen::VectorXd::Constant(mun.size(), 2.0);
    n.evaluations = 0;
    solve_basis_weights(shooting_objective, &n, model.params().ranges, how, 99, mu);
  });
  // the floor: multiply-adds of the two layers per step (hidden x 24 and 6 x hidden), twice over for the gradient
  const int steps = static_cast<int>(n.u.size()), h = net.hidden;
  const double flops = 2.0 * steps * (h * kNarxInputs + 6 * h);
  const int np = static_cast<int>(p.u.size());
  std::printf("one evaluation of a 99 ms candidate and its window, one core:\n");
  std::printf(
      "  surrogate: %d steps of 3 ms, rollout %.4f ms (%.2f Mflop of layers: %.1f Gflop/s), with BPTT gradient %.4f "
      "ms\n",
      steps, nr, flops * 1e-6, flops / (nr * 1e6), ng);
  std::printf(
      "  one candidate: linear warm start (QP assembled and solved) %.4f ms; L-BFGS %d evaluations %.4f ms, of which "
      "the optimizer %.4f ms\n",
      qp, n.evaluations, solve, solve - n.evaluations * ng);
  std::printf(
      "  per plan, once: a pretension solve (from the map) %.4f ms, twice; the linearization at the start %.4f ms\n",
      pretension, linearization);
  std::printf(
      "  physics:   %d RK4 steps of 1 ms (%d rhs), rollout %.4f ms, with the discrete adjoint %.4f ms (%.1fx the "
      "rollout)\n",
      np, 4 * np * model.params().integrator.rk4_substeps, pr, pg, pg / pr);
  std::printf(
      "  a Gauss-Newton linearization (rollout, forward sensitivities of %zu weights, normal equations): surrogate "
      "%.4f ms, physics %.4f ms\n",
      static_cast<std::size_t>(mup.size()), nl, pl);
}

// The plan atlases (issue 33): each nonlinear planner's built on the grid on one core, timed, written, and the planner
// with and without it over the 24 targets and the zero-initial set (199 goals from primary, none on the atlas' nodes),
// each against the seeds' recipe's p50 on the same set (`recipe_24`, and planned here on zero-initial).
// Then the Gauss-Newton inner solver (ShootingOptions::algorithm) on the same planner, with and without that atlas.
void atlases(const PlantModel& model, const NarxModel& net, const EquilibriumMap& map, const AtlasGrid& grid,
             const ShootingOptions& options, const ShootingOptions& seeds, double recipe_24) {
  const std::vector<Target> t24 = targets_24(), zi = make_paradigm("zero-initial").goals;
  const Run recipe_zi = run(model, NarxPlanner(model, net, seeds, &map), zi);
  std::printf("seeds' recipe on zero-initial 199: p50 %.2f ms, p95 %.2f ms (24 targets: p50 %.2f ms)\n",
              percentile(recipe_zi.ms, 0.5), percentile(recipe_zi.ms, 0.95), recipe_24);
  std::printf("plan atlases, %d^2 starts x %d^2 goals over +-%.2f rad/2, built on one core:\n", grid.start_nodes,
              grid.goal_nodes, model.params().ranges.goal_range);
  auto one = [&](ShootingPlanner& planner, ShootingPlanner& gauss_newton) {
    PlanAtlas atlas = PlanAtlas::build(planner, grid, 1);
    const std::filesystem::path file =
        std::filesystem::temp_directory_path() / ("eyeplant-bench-atlas-" + planner.name() + ".json");
    save_atlas(file, atlas);
    std::printf("  %-7s built in %.1f s: %d of %zu plans solved, file %.2f MB\n", planner.name().c_str(),
                atlas.build_seconds(), atlas.solved(), atlas.nodes().size(),
                static_cast<double>(std::filesystem::file_size(file)) / 1e6);
    std::filesystem::remove(file);
    for (const auto& [set, targets] :
         {std::pair<const char*, const std::vector<Target>*>{"24 targets", &t24}, {"zero-initial 199", &zi}}) {
      const double recipe_p50 = targets == &t24 ? recipe_24 : percentile(recipe_zi.ms, 0.5);
      planner.use_warm_starts(nullptr);
      const Run cold = run(model, planner, *targets);
      planner.use_warm_starts(&atlas);
      const Run warm = run(model, planner, *targets);
      gauss_newton.use_warm_starts(nullptr);
      const Run gn_cold = run(model, gauss_newton, *targets);
      gauss_newton.use_warm_starts(&atlas);
      const Run gn_warm = run(model, gauss_newton, *targets);
      for (const auto& [label, r] : {std::pair<const char*, const Run*>{"cold", &cold},
                                     {"atlas", &warm},
                                     {"GN cold", &gn_cold},
                                     {"GN atlas", &gn_warm}})
        std::printf(
            "    %-16s %-8s p50 %6.2f ms  p95 %6.2f ms (%4.0fx the recipe; CPU p50 %6.2f ms) | final error p50 %.3f, "
            "max %.3f deg; settled %3d of %zu; %d warm\n",
            set, label, percentile(r->ms, 0.5), percentile(r->ms, 0.95), recipe_p50 / percentile(r->ms, 0.5),
            percentile(r->cpu_ms, 0.5), percentile(r->error, 0.5), percentile(r->error, 1.0), r->settled, r->ms.size(),
            r->warm);
      for (const auto& [label, r] :
           {std::pair<const char*, const Run*>{"atlas", &warm}, {"GN cold", &gn_cold}, {"GN atlas", &gn_warm}}) {
        std::vector<double> dd, dj;
        for (std::size_t i = 0; i < cold.duration.size(); ++i) {
          dd.push_back(std::abs(r->duration[i] - cold.duration[i]));
          dj.push_back((r->cost[i] - cold.cost[i]) / cold.cost[i]);
        }
        std::printf(
            "    %-16s %-8s against cold L-BFGS: |D| difference p50 %.0f, max %.0f ms; J relative difference p50 "
            "%+.4f, range %+.4f .. %+.4f\n",
            set, label, percentile(dd, 0.5), percentile(dd, 1.0), percentile(dj, 0.5), percentile(dj, 0.0),
            percentile(dj, 1.0));
      }
    }
    planner.use_warm_starts(nullptr);
    gauss_newton.use_warm_starts(nullptr);
  };
  std::printf(
      "  from the atlas: %d evaluations per candidate, %d refinements, bracket step %d ms, linear start too %d\n",
      options.warm_evaluations, options.warm_refinements, options.warm_step_ms, options.warm_linear_too);
  ShootingOptions gn = options, lbfgs = options;
  gn.algorithm = BasisAlgorithm::GaussNewton;
  lbfgs.algorithm = BasisAlgorithm::Lbfgs;  // the rows "cold" and "atlas" (the physics's own is Gauss-Newton)
  std::printf("  Gauss-Newton: at most %d linearizations per candidate cold, %d from the atlas, ftol_rel %g\n",
              gn.gauss_newton_iterations, gn.warm_gauss_newton_iterations, gn.ftol_rel);
  NarxPlanner narx(model, net, lbfgs, &map), narx_gn(model, net, gn, &map);
  one(narx, narx_gn);
  PhysicsPlanner physics(model, lbfgs, &map), physics_gn(model, gn, &map);
  one(physics, physics_gn);
}

// Physics by its own solver alone (for profiles: `perf record -g` on it): the 24 targets `repeat` times cold and from
// an atlas of the grid, p50 and worst final error of each.
void physics_only(const PlantModel& model, const EquilibriumMap& map, const AtlasGrid& grid,
                  const ShootingOptions& options, int repeat) {
  PhysicsPlanner physics(model, options, &map);
  const PlanAtlas atlas = PlanAtlas::build(physics, grid, 1);
  std::printf("physics atlas %d^2 x %d^2 built in %.1f s\n", grid.start_nodes, grid.goal_nodes, atlas.build_seconds());
  for (const PlanAtlas* a : {static_cast<const PlanAtlas*>(nullptr), &atlas}) {
    physics.use_warm_starts(a);
    Run all;
    for (int i = 0; i < repeat; ++i) {
      const Run r = run(model, physics);
      all.ms.insert(all.ms.end(), r.ms.begin(), r.ms.end());
      all.error.insert(all.error.end(), r.error.begin(), r.error.end());
    }
    std::printf("  physics %-5s p50 %.3f ms  p95 %.3f ms | final error max %.4f deg\n", a ? "atlas" : "cold",
                percentile(all.ms, 0.5), percentile(all.ms, 0.95), percentile(all.error, 1.0));
  }
  physics.use_warm_starts(nullptr);
}

void print_training(const char* label, const TrainedSurrogate& t) {
  std::printf(
      "  %s: data %.1f s + training %.1f s; free-run R^2 r_y %.4f, r_z %.4f; RMSE r_y %.4f rad/2; worst %s %.2f deg\n",
      label, t.generation_seconds, t.report.seconds, t.evaluation.free_run[1].r2, t.evaluation.free_run[2].r2,
      t.evaluation.free_run[1].rmse, t.evaluation.worst_region.c_str(), t.evaluation.worst_region_rmse_deg);
}
}  // namespace

int main(int argc, char** argv) {
  bool full = false;
  const char* surrogate = nullptr;
  AtlasGrid atlas_grid;
  ShootingOptions warm;  // the warm path's options of both planners (--warm EVALUATIONS,REFINEMENTS,STEP_MS,LINEAR_TOO)
  bool atlas_only = false;
  int physics_repeat = 0;
  int linear_too = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--full") == 0) {
      full = true;
    } else if (std::strcmp(argv[i], "--warm") == 0 && i + 1 < argc &&
               std::sscanf(argv[i + 1], "%d,%d,%d,%d", &warm.warm_evaluations, &warm.warm_refinements,
                           &warm.warm_step_ms, &linear_too) == 4) {
      warm.warm_linear_too = linear_too != 0;
      ++i;
    } else if (std::strcmp(argv[i], "--gauss-newton") == 0 && i + 1 < argc &&
               std::sscanf(argv[i + 1], "%d,%d", &warm.gauss_newton_iterations, &warm.warm_gauss_newton_iterations) ==
                   2) {
      ++i;
    } else if (std::strcmp(argv[i], "--physics-only") == 0 && i + 1 < argc &&
               std::sscanf(argv[i + 1], "%d", &physics_repeat) == 1) {
      ++i;
    } else if (std::strcmp(argv[i], "--atlas-only") == 0) {
      atlas_only = true;
    } else if (std::strcmp(argv[i], "--atlas") == 0 && i + 1 < argc &&
               std::sscanf(argv[i + 1], "%d,%d", &atlas_grid.start_nodes, &atlas_grid.goal_nodes) == 2) {
      ++i;
    } else if (std::strcmp(argv[i], "--surrogate") == 0 && i + 1 < argc) {
      surrogate = argv[++i];
    } else {
      std::fprintf(stderr,
                   "usage: %s [--full] [--surrogate FILE] [--atlas START_NODES,GOAL_NODES] [--warm "
                   "EVALUATIONS,REFINEMENTS,STEP_MS,LINEAR_TOO,FTOL] "
                   "[--gauss-newton COLD,WARM] [--atlas-only] [--physics-only REPEAT]\n",
                   argv[0]);
      return 2;
    }
  }
  const PlantModel model(default_plant_params());
  if (physics_repeat > 0) {
    const PretensionSolver pretension(model);
    physics_only(model, EquilibriumMap::build(pretension), atlas_grid, warm, physics_repeat);
    return 0;
  }
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "eyeplant-bench";
  std::printf("eyeplant %s built for %s (README \"The instruction set\")\n", kVersion, kIsa);
  NarxModel net;
  if (surrogate) {
    try {
      net = load_narx(surrogate, plant_hash(model.params()));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 1;
    }
    std::printf("surrogate: %s\n", surrogate);
  } else {
    std::printf("surrogate training on %u threads:\n", 2u);
    const TrainedSurrogate def = train_surrogate(model, SurrogateRecipe::default_recipe(), dir / "default.json");
    print_training("default recipe (4.2e5 ms)", def);
    net = def.model;
  }
  if (full) {
    SurrogateRecipe r = SurrogateRecipe::default_recipe();
    r.data.samples_ms = 2.0e6;
    print_training("seeds' data size (2e6 ms)", train_surrogate(model, r, dir / "full.json"));
  }
  const PretensionSolver pretension(model);
  const EquilibriumMap map = EquilibriumMap::build(pretension);
  ShootingOptions seeds;
  seeds.algorithm = BasisAlgorithm::Slsqp;
  seeds.finite_differences = true;
  seeds.max_evaluations = 15;
  seeds.linear_warm_start = false;  // the seeds started from the pretensions, not from the linear route
  seeds.duration_strategy = DurationStrategy::Sweep;
  if (atlas_only) {  // the seeds' recipe for the ratios, and the atlases
    atlases(model, net, map, atlas_grid, warm, seeds, percentile(run(model, net, seeds, map).ms, 0.5));
    return 0;
  }
  ShootingOptions swept;  // this planner before 019: the seeds' 10 durations, then 2 refinements
  swept.duration_strategy = DurationStrategy::Sweep;
  ShootingOptions slsqp;
  slsqp.algorithm = BasisAlgorithm::Slsqp;
  ShootingOptions no_warm;  // the previous duration's weights as the start, 60 evaluations
  no_warm.linear_warm_start = false;
  no_warm.max_evaluations = 60;
  const Run ours = run(model, net, {}, map), before = run(model, net, swept, map), cold = run(model, net, no_warm, map),
            exact_slsqp = run(model, net, slsqp, map), recipe = run(model, net, seeds, map);
  ShootingOptions physics_lbfgs;
  physics_lbfgs.algorithm = BasisAlgorithm::Lbfgs;
  const Run linear = run(model, LinearPlanner(model, {}, &map)), physics = run(model, PhysicsPlanner(model, {}, &map)),
            physics_by_lbfgs = run(model, PhysicsPlanner(model, physics_lbfgs, &map));
  // the same on two threads: a second core lent to solve the duration the search asks for next
  SpareThreads spare(2, 1);
  const SpareThreads::Busy busy = spare.busy();
  ShootingOptions lent;
  lent.spare_threads = &spare;
  ShootingOptions physics_lent;
  physics_lent.spare_threads = &spare;
  const Run ours2 = run(model, net, lent, map), physics2 = run(model, PhysicsPlanner(model, physics_lent, &map));
  std::printf(
      "planners, 24-target set, one core, per full plan (every duration tried), and p50 against the seeds' recipe:\n");
  auto line = [&](const char* name, const Run& r) {
    std::printf(
        "  %-50s p50 %7.2f ms  p95 %7.2f ms | final error p50 %.2f deg, max %.2f deg; settled %2d of 24; %.0fx\n", name,
        percentile(r.ms, 0.5), percentile(r.ms, 0.95), percentile(r.error, 0.5), percentile(r.error, 1.0), r.settled,
        percentile(recipe.ms, 0.5) / percentile(r.ms, 0.5));
  };
  line("narx: L-BFGS, exact gradients, linear start, bracket", ours);
  line("narx, the same on 2 threads (durations ahead)", ours2);
  line("narx before 019: the same, sweep 30:20:210 + 2", before);
  line("narx: L-BFGS, no linear start, 60 ev, bracket", cold);
  line("narx: SLSQP, exact gradients, bracket", exact_slsqp);
  line("seeds' recipe: SLSQP, finite differences, sweep", recipe);
  line("linear (QP on the linearized plant, sweep + 2)", linear);
  line("physics (its own: Gauss-Newton, RK4's sensitivities)", physics);
  line("physics on 2 threads (durations ahead)", physics2);
  line("physics: L-BFGS, discrete adjoint of RK4, bracket", physics_by_lbfgs);
  std::printf(
      "  narx p50 against itself before 019: %.2fx faster on one thread, %.2fx on two; physics against narx: %.1fx "
      "slower\n",
      percentile(before.ms, 0.5) / percentile(ours.ms, 0.5), percentile(before.ms, 0.5) / percentile(ours2.ms, 0.5),
      percentile(physics.ms, 0.5) / percentile(ours.ms, 0.5));
  profile(model, net, pretension, map);
  atlases(model, net, map, atlas_grid, warm, seeds, percentile(recipe.ms, 0.5));
  return 0;
}
