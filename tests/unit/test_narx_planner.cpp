// The nonlinear route: exact gradients through the surrogate, and plans that work on the physics.
#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

#include "eyeplant/common/rotation.hpp"
#include "eyeplant/common/spare_threads.hpp"
#include "eyeplant/execution/execution.hpp"
#include "eyeplant/execution/saccade.hpp"
#include "eyeplant/planners/basis.hpp"
#include "eyeplant/planners/duration_search.hpp"
#include "eyeplant/planners/narx/narx_planner.hpp"
#include "eyeplant/pretension/pretension.hpp"
#include "plant_helpers.hpp"
#include "surrogate_helpers.hpp"

using namespace eyeplant;

TEST(NarxObjective, GradientIsExact) {
  const NarxModel& net = test::small_surrogate(test::default_model());
  const CostWeights w = default_weights(PlannerKind::Narx);
  const PretensionSolver pre(test::default_model());
  const Vec3 goal = rvec_from_az_el_deg(12.0, -6.0);
  const NarxDynamics narx(test::default_model(), net);
  const std::unique_ptr<RolloutData> data = narx.create_data(60);
  ShootingProblem p;
  p.dynamics = &narx;
  p.data = data.get();
  p.w = &w;
  p.set_duration(30, basis_size(90));
  p.setup.x_goal = stacked(goal, Vec3::Zero());
  p.setup.u_start = pre.solve(Vec3::Zero()).u;
  p.setup.u_goal = pre.solve(goal).u;
  const int n = static_cast<int>(kCables * p.phi.rows());
  Eigen::VectorXd mu(n), grad(n);
  for (int i = 0; i < n; ++i) mu(i) = 1.5 + 0.05 * (i % 7);
  shooting_costs(p, mu.data(), grad.data());
  for (int i = 0; i < n; i += 5) {
    const double h = 1e-6;
    Eigen::VectorXd a = mu, b = mu;
    a(i) += h;
    b(i) -= h;
    const double fd =
        (shooting_costs(p, a.data(), nullptr).total - shooting_costs(p, b.data(), nullptr).total) / (2 * h);
    EXPECT_NEAR(grad(i), fd, 1e-6 * (1.0 + std::abs(fd))) << "weight " << i;
  }
}

TEST(NarxPlanner, PlansASaccadeThatWorksOnThePhysics) {
  const NarxPlanner planner(test::default_model(), test::small_surrogate(test::default_model()));
  PlanRequest req;
  req.goal = rvec_from_az_el_deg(15.0, 0.0);
  const Saccade s = plan_and_execute(planner, test::default_model(), req);
  ASSERT_TRUE(s.ok()) << s.message;
  const Plan& r = s.plan;
  const SaccadeMetrics& m = s.execution.metrics;
  EXPECT_LT(m.final_error_deg, 2.0);
  EXPECT_FALSE(m.slack);
  EXPECT_GT(m.peak_velocity_deg_s, 100.0);
  EXPECT_GT(azimuth_deg(s.execution.trajectory.samples.back().r), 13.0);
  EXPECT_EQ(r.duration_ms % 3, 0);
  // a bracket of the minimum, fewer candidates than the seeds' 10, then the refinements on the 3 ms grid
  EXPECT_GE(r.sweep.size(), 3u);
  EXPECT_LT(r.sweep.size(), 10u);
  for (const DurationCost& d : r.sweep) EXPECT_GE(d.costs.total, r.costs.total);
  const auto shorter = std::count_if(r.sweep.begin(), r.sweep.end(),
                                     [&](const DurationCost& d) { return d.duration_ms < r.duration_ms; });
  EXPECT_GT(shorter, 0);
  EXPECT_LT(shorter, static_cast<long>(r.sweep.size()) - 1);  // tried on both sides
  // held over each 3 ms surrogate step, non-negative, ending on the goal's pretension
  ASSERT_EQ(r.commands.size(), static_cast<std::size_t>(r.duration_ms + 3 + req.execution.hold_ms));
  for (std::size_t t = 0; t < r.commands.size(); ++t) {
    EXPECT_GE(r.commands[t].minCoeff(), 0.0);
    if (t % 3 != 0 && t < static_cast<std::size_t>(r.duration_ms + 3)) {
      EXPECT_EQ(r.commands[t], r.commands[t - 1]);
    }
  }
  EXPECT_EQ(r.commands.back(), r.rest_goal);
  EXPECT_LT(s.prediction_error_deg, 3.0);
}

// Candidates solved ahead on a spare core: the same plan, duration for duration, as on one core; and a core is lent
// only while one is idle.
TEST(NarxPlanner, DurationsSolvedAheadOnASpareCoreGiveTheSamePlan) {
  SpareThreads spare(2, 1);
  ShootingOptions two;
  two.spare_threads = &spare;
  const NarxPlanner one_core(test::default_model(), test::small_surrogate(test::default_model())),
      two_cores(test::default_model(), test::small_surrogate(test::default_model()), two);
  for (const auto& [az, el] :
       {std::pair{15.0, 10.0}, std::pair{-4.0, 2.0}, std::pair{-25.0, -20.0}, std::pair{8.0, 0.0}}) {
    PlanRequest req;
    req.goal = rvec_from_az_el_deg(az, el);
    if (az == 8.0) req.durations_ms = {51, 90, 129};  // a named list: its next duration is solved ahead
    const Plan a = one_core.plan(req);
    const SpareThreads::Busy busy = spare.busy();  // this thread plans: one core of two is left to lend
    const Plan b = two_cores.plan(req);
    ASSERT_TRUE(a.ok() && b.ok()) << a.message << b.message;
    EXPECT_EQ(a.duration_ms, b.duration_ms) << az << ", " << el;
    EXPECT_EQ(a.commands, b.commands) << az << ", " << el;
    ASSERT_EQ(a.sweep.size(), b.sweep.size());
    for (std::size_t i = 0; i < a.sweep.size(); ++i) {
      EXPECT_EQ(a.sweep[i].duration_ms, b.sweep[i].duration_ms);
      EXPECT_EQ(a.sweep[i].costs.total, b.sweep[i].costs.total);
    }
  }
  // at least the first plan's second candidate: the helper is idle then; later ones may find it still finishing the
  // last plan's guess (at nice 10, slow on a loaded machine) and are solved here
  EXPECT_GE(spare.lent(), 1);
  // both cores busy: nothing is lent
  const int lent = spare.lent();
  const SpareThreads::Busy me = spare.busy();
  std::thread other([&] {
    const SpareThreads::Busy busy = spare.busy();
    EXPECT_FALSE(spare.try_run([] {}));
  });
  other.join();
  EXPECT_EQ(spare.lent(), lent);
  // a core idle but the owner's work waiting (the server's queue not empty): nothing is lent either
  spare.lend_only_while([] { return false; });
  PlanRequest req;
  req.goal = rvec_from_az_el_deg(10.0, 5.0);
  EXPECT_TRUE(two_cores.plan(req).ok());
  EXPECT_EQ(spare.lent(), lent);
}

// The Gauss-Newton inner solver (ShootingOptions::algorithm) plans on the surrogate to the optimum L-BFGS plans to: the
// same duration within 10 ms (J(D) is flat near its minimum), a cost never 2 % above L-BFGS's (15 evaluations do not
// quite converge, so Gauss-Newton may end lower), the surrogate's predicted end as near the goal.
TEST(NarxPlanner, GaussNewtonPlansToTheOptimumLbfgsPlansTo) {
  ShootingOptions options;
  options.algorithm = BasisAlgorithm::GaussNewton;
  const NarxPlanner lbfgs(test::default_model(), test::small_surrogate(test::default_model())),
      gauss_newton(test::default_model(), test::small_surrogate(test::default_model()), options);
  for (const auto& [az, el] : {std::pair{15.0, 10.0}, std::pair{-4.0, 2.0}, std::pair{-25.0, -20.0}}) {
    PlanRequest req;
    req.goal = rvec_from_az_el_deg(az, el);
    const Plan a = lbfgs.plan(req), b = gauss_newton.plan(req);
    ASSERT_TRUE(a.ok() && b.ok()) << a.message << b.message;
    SCOPED_TRACE(std::to_string(az) + ", " + std::to_string(el) + " deg: D " + std::to_string(b.duration_ms) + " / " +
                 std::to_string(a.duration_ms) + " ms, J " + std::to_string(b.costs.total) + " / " +
                 std::to_string(a.costs.total));
    EXPECT_NEAR(b.duration_ms, a.duration_ms, 10);
    EXPECT_LT(b.costs.total, 1.02 * a.costs.total);
    EXPECT_LT(rotation_between_deg(b.predicted_end, req.goal), rotation_between_deg(a.predicted_end, req.goal) + 0.05);
  }
}

TEST(NarxPlanner, RefusesASurrogateOfAnotherPlant) {
  PlantParams other = default_plant_params();
  other.damping(0) = 0.05;
  const PlantModel other_model(other);
  EXPECT_THROW(NarxPlanner(other_model, test::small_surrogate(test::default_model())), std::invalid_argument);
}
