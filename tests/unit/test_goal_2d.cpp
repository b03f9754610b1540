// 2D goals (the line of sight alone) and the fixation cost (000 section VIII): the accuracy on the line of sight
// ignores a turn about it, the fixation cost's gradient is exact, and the planners choose the end torsion.
#include <gtest/gtest.h>

#include "eyeplant/analysis/population.hpp"
#include "eyeplant/common/rotation.hpp"
#include "eyeplant/execution/saccade.hpp"
#include "eyeplant/planners/basis.hpp"
#include "eyeplant/planners/cost_evaluation.hpp"
#include "eyeplant/planners/fixation.hpp"
#include "eyeplant/planners/goal_torsion.hpp"
#include "eyeplant/planners/linear/linear_planner.hpp"
#include "eyeplant/planners/narx/narx_dynamics.hpp"
#include "eyeplant/planners/shooting/shooting_problem.hpp"
#include "plant_helpers.hpp"
#include "surrogate_helpers.hpp"

using namespace eyeplant;

namespace {

// central differences of |u*(r)|^2 of eq. 28
Vec3 fixation_by_differences(const PretensionSolver& solver, const Vec3& r) {
  Vec3 g;
  const double h = 1e-5;
  for (int i = 0; i < 3; ++i) {
    const Vec3 e = h * Vec3::Unit(i);
    g(i) = (solver.solve(r + e).u.squaredNorm() - solver.solve(r - e).u.squaredNorm()) / (2.0 * h);
  }
  return g;
}

void expect_fixation_gradient(const PretensionSolver& solver, const Vec3& r) {
  const Fixation f = fixation_cost(solver, solver.solve(r));
  const Vec3 fd = fixation_by_differences(solver, r);
  EXPECT_NEAR(f.value, solver.solve(r).u.squaredNorm(), 1e-12);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(f.gradient_rvec(i), fd(i), 1e-5 * (1.0 + fd.norm())) << "component " << i << " at " << r.transpose();
}
}  // namespace

TEST(GazeLine, JacobianMatchesDifferences) {
  for (const Vec3& r : {Vec3(0.0, 0.0, 0.0), Vec3(0.05, 0.12, -0.2), Vec3(-0.1, -0.25, 0.15)}) {
    const Mat3 j = gaze_line_jacobian(r);
    EXPECT_NEAR(gaze_line(r).norm(), 1.0, 1e-14);
    EXPECT_NEAR((gaze_line(r) - quat_from_rvec(r).toRotationMatrix().col(0)).norm(), 0.0, 1e-14);
    for (int i = 0; i < 3; ++i) {
      const Vec3 e = 1e-6 * Vec3::Unit(i);
      EXPECT_NEAR((j.col(i) - (gaze_line(r + e) - gaze_line(r - e)) / 2e-6).norm(), 0.0, 1e-8);
    }
    // a turn about the line of sight leaves it where it is
    EXPECT_NEAR((gaze_line(turned_about_gaze(r, 0.2)) - gaze_line(r)).norm(), 0.0, 1e-14);
    EXPECT_GT((turned_about_gaze(r, 0.2) - r).norm(), 0.05);
  }
}

TEST(GazeGoal, LocalCoordinatesJacobianMatchesDifferences) {
  const GazeGoal g{Vec3::UnitX(), true, quat_from_rvec(Vec3(0.02, 0.1, -0.05)), 1.0};
  const Vec3 eta(0.03, -0.2, 0.15);
  Mat3 j;
  g.of(eta, &j);
  for (int i = 0; i < 3; ++i) {
    const Vec3 e = 1e-6 * Vec3::Unit(i);
    EXPECT_NEAR((j.col(i) - (g.of(eta + e) - g.of(eta - e)) / 2e-6).norm(), 0.0, 1e-8);
  }
}

TEST(GoalAccuracy2D, InvariantToTorsionAboutTheGoalLineOfSight) {
  CostSetup s;
  s.k = 4;
  s.window = 3;
  const Vec3 goal = rvec_from_az_el_deg(18.0, -9.0);
  s.x_goal = stacked(goal, Vec3::Zero());
  std::vector<Vec6> x(8, Vec6::Zero()), u(5, Vec6::Zero());
  CostWeights w;
  w[CostTerm::Accuracy] = 1.0;
  for (double tau_deg : {-15.0, -4.0, 0.0, 2.5, 12.0}) {
    for (Vec6& xt : x) xt = stacked(turned_about_gaze(goal, tau_deg / kDegPerRad), Vec3::Zero());
    s.gaze.reset();
    const double full = evaluate_costs(w, s, x, u)[CostTerm::Accuracy];
    s.gaze = GazeGoal{gaze_line(goal), false, Quat::Identity(), 0.5};
    const double gaze = evaluate_costs(w, s, x, u)[CostTerm::Accuracy];
    EXPECT_NEAR(gaze, 0.0, 1e-24) << tau_deg;
    if (tau_deg != 0.0) {
      EXPECT_GT(full, 1e-4) << tau_deg;  // the 3D accuracy sees the torsion
    }
  }
  // a miss of the line of sight costs as the 3D accuracy does, to first order (units: r moves by half the angle)
  for (Vec6& xt : x) xt = stacked(rvec_from_az_el_deg(18.4, -9.0), Vec3::Zero());
  const double gaze = evaluate_costs(w, s, x, u)[CostTerm::Accuracy];
  s.gaze.reset();
  EXPECT_NEAR(gaze / evaluate_costs(w, s, x, u)[CostTerm::Accuracy], 1.0, 0.1);
}

TEST(Fixation, GradientMatchesDifferencesOfEq28) {
  const PretensionSolver solver(test::default_model());
  for (const Vec3& r : {Vec3(0.0, 0.0, 0.0), Vec3(0.0, 0.13, -0.13), Vec3(0.03, -0.1, 0.17), Vec3(-0.04, 0.2, 0.05)}) {
    expect_fixation_gradient(solver, r);
    EXPECT_EQ(fixation_cost(solver, solver.solve(r)).active_pairs, 3);  // the seeds' theta pins every pair
  }
}

TEST(Fixation, GradientHoldsWhenThePairsAreFreeOrAFloorBinds) {
  // theta = 0 leaves the pair sums free: the least norm decides (eq. 28's objective, not its constraints)
  const PretensionSolver free_pairs(test::default_model(), PretensionOptions{0.0});
  const Vec3 r(0.01, 0.1, -0.12);
  EXPECT_EQ(fixation_cost(free_pairs, free_pairs.solve(r)).active_pairs, 0);
  EXPECT_GE(fixation_cost(free_pairs, free_pairs.solve(r)).active_zeros, 1);
  expect_fixation_gradient(free_pairs, r);
  // a tension floor of 3 N binds a cable
  PlantParams p = default_plant_params();
  p.ranges.tension_floor = 3.0;
  const PlantModel floored(p);
  const PretensionSolver solver(floored);
  const Fixation f = fixation_cost(solver, solver.solve(r));
  EXPECT_GE(f.active_floors, 1);
  expect_fixation_gradient(solver, r);
}

TEST(Fixation, TorsionOfLeastFixationIsAStationaryPoint) {
  const LinearPlanner planner(test::default_model());
  const Vec3 goal = rvec_from_az_el_deg(15.0, 15.0);
  const std::optional<double> tau = fixation_torsion(planner.pretension(), nullptr, goal);
  ASSERT_TRUE(tau);
  auto f = [&](double t) { return planner.pretension().solve(turned_about_gaze(goal, t)).u.squaredNorm(); };
  const double h = 0.3 / kDegPerRad;
  EXPECT_LT(f(*tau), f(*tau + h));
  EXPECT_LT(f(*tau), f(*tau - h));
  EXPECT_LT(f(*tau), f(0.0));
}

TEST(NarxObjective, GradientIsExactForA2DGoal) {
  const NarxModel& net = test::small_surrogate(test::default_model());
  const CostWeights w = default_weights(PlannerKind::Narx, false, GoalKind::Gaze);
  const PretensionSolver pre(test::default_model());
  const Vec3 goal = turned_about_gaze(rvec_from_az_el_deg(12.0, -6.0), 0.05);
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
  p.setup.gaze = GazeGoal{gaze_line(goal), false, Quat::Identity(), 0.5};
  const int n = static_cast<int>(kCables * p.phi.rows());
  Eigen::VectorXd mu(n), grad(n);
  for (int i = 0; i < n; ++i) mu(i) = 1.5 + 0.05 * (i % 7);
  const Costs c = shooting_costs(p, mu.data(), grad.data());
  EXPECT_NEAR(c[CostTerm::Fixation], p.setup.u_goal.squaredNorm(), 1e-12);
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

TEST(LinearPlanner, A2DGoalEndsOnItsLineOfSightAtATorsionNoNeighbourBeats) {
  const LinearPlanner planner(test::default_model());
  PlanRequest req;
  req.goal = rvec_from_az_el_deg(16.0, 12.0);
  req.goal_kind = GoalKind::Gaze;
  const Saccade s = plan_and_execute(planner, test::default_model(), req);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_LT(s.execution.metrics.final_error_deg, 0.3);
  EXPECT_GT(s.plan.weights[CostTerm::Fixation], 0.0);
  EXPECT_GE(s.plan.torsion_sweep.size(), 3u);
  // the plan ends where it says, turned about the goal's line of sight only
  EXPECT_NEAR((gaze_line(s.plan.goal) - gaze_line(req.goal)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(rotation_between_deg(s.execution.trajectory.samples.back().r, s.plan.goal), 0.0, 0.3);
  // no torsion half a degree either side plans cheaper (each planned independently at that torsion)
  const Quat turn = quat_from_rvec(s.plan.goal) * quat_from_rvec(req.goal).conjugate();
  const double chosen = 2.0 * std::atan2(turn.vec().dot(gaze_line(req.goal)), turn.w());
  for (double d : {-0.5, 0.5}) {
    PlanRequest at = req;
    at.goal = turned_about_gaze(req.goal, chosen + d / kDegPerRad);
    const Plan p = planner.plan_at(at);
    ASSERT_TRUE(p.ok()) << p.message;
    EXPECT_GE(p.costs.total, s.plan.costs.total - 1e-9) << d;
  }
}

// With the fixation cost weighing most (lambda_F = 10; at the default 1 the plan's own costs pull the torsion off by
// up to 3 deg and the plane is 1.5 deg wide: docs/experiments.md), the ends follow the torsion cheapest to hold, and
// those lie in a plane: Listing's law from the cost.
TEST(LinearPlanner, A2DGoalParadigmLiesInAThinListingPlane) {
  const LinearPlanner planner(test::default_model());
  std::vector<Vec3> ends;
  double largest = 0.0;
  for (double az : {-15.0, 0.0, 15.0})
    for (double el : {-15.0, 0.0, 15.0}) {
      if (az == 0.0 && el == 0.0) continue;
      PlanRequest req;
      req.goal = rvec_from_az_el_deg(az, el);
      req.goal_kind = GoalKind::Gaze;
      req.weights.lambda[static_cast<int>(CostTerm::Fixation)] = 10.0;
      const Saccade s = plan_and_execute(planner, test::default_model(), req);
      ASSERT_TRUE(s.ok()) << s.message;
      ends.push_back(s.execution.trajectory.samples.back().r);
      const Quat turn = quat_from_rvec(s.plan.goal) * quat_from_rvec(req.goal).conjugate();
      const double chosen = 2.0 * std::atan2(turn.vec().dot(gaze_line(req.goal)), turn.w());
      // within a degree of the torsion cheapest to hold (the plan's own costs pull it by up to 0.6 deg)
      EXPECT_NEAR(chosen * kDegPerRad, fixation_torsion(planner.pretension(), nullptr, req.goal).value() * kDegPerRad,
                  1.0)
          << az << ", " << el;
      largest = std::max(largest, std::abs(chosen) * kDegPerRad);
    }
  const ListingFit fit = fit_listing_plane(ends);
  EXPECT_LT(fit.width_deg, 1.0);
  EXPECT_GT(largest, 3.0);     // the torsion is the costs' choice, not zero
  EXPECT_LT(fit.alpha, -0.2);  // r_x falls with r_y (rises with elevation), as the static preferred torsion does
}

// A line of sight at the corner of the goal range is within it, but turned about itself to the torsions the search
// tries it leaves the range: the refusal names the goal the request sent, not a turned one (issue 35).
TEST(LinearPlanner, A2DGoalAtTheCornerIsRefusedNamingTheGoalItWasSent) {
  const LinearPlanner planner(test::default_model());
  PlanRequest req;
  req.goal = rvec_from_az_el_deg(33.3, -33.3);
  req.goal_kind = GoalKind::Gaze;
  ASSERT_EQ(validate_request(test::default_model(), req), "");  // the goal as sent is in range
  const Plan p = planner.plan(req);
  EXPECT_EQ(p.status, PlanStatus::InvalidRequest);
  EXPECT_NE(p.message.find("the 2D goal (azimuth 33.3 deg, elevation -33.3 deg)"), std::string::npos) << p.message;
}
