// The linear route: the condensed QP is assembled right, solved to its optimum, and its plan works on the physics.
#include <gtest/gtest.h>

#include <random>

#include "eyeplant/common/rotation.hpp"
#include "eyeplant/execution/saccade.hpp"
#include "eyeplant/integrate/rk4.hpp"
#include "eyeplant/linearize/linearization.hpp"
#include "eyeplant/planners/basis.hpp"
#include "eyeplant/planners/duration_search.hpp"
#include "eyeplant/planners/linear/linear_planner.hpp"
#include "eyeplant/planners/linear/linear_qp.hpp"
#include "eyeplant/qp/box_qp.hpp"
#include "plant_helpers.hpp"

using namespace eyeplant;

namespace {

LinearSaccade saccade(const Vec3& from, const Vec3& to) {
  const PretensionSolver solver(test::default_model());
  return linearized_saccade(test::default_model(), from, to, solver.solve(from).u, solver.solve(to).u);
}
}  // namespace

TEST(GaussianBasis, IsPositiveAndSumsToOne) {  // 000 eq. 25
  for (int d : {30, 110, 210}) {
    const Eigen::MatrixXd phi = gaussian_basis(d, basis_size(d));
    EXPECT_EQ(phi.cols(), d + 1);
    EXPECT_GT(phi.minCoeff(), 0.0);
    EXPECT_LT((phi.colwise().sum().array() - 1.0).abs().maxCoeff(), 1e-12);
  }
  EXPECT_EQ(basis_size(140), 11);
}

TEST(LinearQp, ObjectiveEqualsTheCostsOfTheLinearModel) {
  const LinearSaccade s = saccade(Vec3::Zero(), rvec_from_az_el_deg(15.0, 5.0));
  const CostWeights w = default_weights(PlannerKind::Linear);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> level(0.5, 3.0);
  for (int d : {30, 90, 170}) {
    const LinearQp qp = assemble_linear_qp(s, w, d);
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::VectorXd mu(qp.g.size());
      for (Eigen::Index i = 0; i < mu.size(); ++i) mu(i) = level(rng);
      const double objective = 0.5 * mu.dot(qp.h * mu) + qp.g.dot(mu) + qp.constant;
      const Costs c = evaluate_linear(s, basis_commands(qp.phi, mu), w, d);
      EXPECT_NEAR(objective, c.total - w[CostTerm::Duration] * c[CostTerm::Duration], 1e-9 * (1.0 + c.total))
          << "D " << d;
    }
  }
}

TEST(LinearQp, SolverReachesTheOptimum) {
  const LinearSaccade s = saccade(rvec_from_az_el_deg(-10.0, 5.0), rvec_from_az_el_deg(20.0, -15.0));
  const CostWeights w = default_weights(PlannerKind::Linear);
  BoxQp solver;
  for (int d : {30, 110, 210}) {
    const LinearQp qp = assemble_linear_qp(s, w, d);
    Eigen::VectorXd mu = Eigen::VectorXd::Constant(qp.g.size(), 2.0);
    const BoxQpResult r = solver.solve(qp.h, qp.g, Eigen::VectorXd::Zero(mu.size()), mu);
    EXPECT_TRUE(r.converged);
    EXPECT_LT(kkt_residual(qp.h, qp.g, Eigen::VectorXd::Zero(mu.size()), mu), 1e-9) << "D " << d;
    EXPECT_GE(mu.minCoeff(), 0.0);
  }
}

TEST(LinearPlanner, PlansAHorizontalSaccadeThatWorksOnThePhysics) {
  const LinearPlanner planner(test::default_model());
  PlanRequest req;
  req.goal = rvec_from_az_el_deg(22.0, 0.0);
  const Saccade s = plan_and_execute(planner, test::default_model(), req);
  ASSERT_TRUE(s.ok()) << s.message;
  const Plan& r = s.plan;
  const SaccadeMetrics& m = s.execution.metrics;
  EXPECT_LT(m.final_error_deg, 0.5);
  EXPECT_FALSE(m.slack);
  EXPECT_TRUE(m.settles) << m.drift_deg;
  EXPECT_GT(m.peak_velocity_deg_s, 100.0);
  EXPECT_GE(r.duration_ms, 30);
  EXPECT_LE(r.duration_ms, 210);
  // the chosen duration is the least total cost of the sweep (the outer loop)
  for (const DurationCost& d : r.sweep) EXPECT_GE(d.costs.total, r.costs.total - 1e-12);
  ASSERT_GE(r.sweep.size(), 10u);  // the seeds' 10, then the refinements around the best (planners/duration_search.hpp)
  ASSERT_LE(r.sweep.size(), 10u + kDurationRefinements);
  // commands: non-negative, D + 1 basis samples then the goal's pretension held
  ASSERT_EQ(r.commands.size(), static_cast<std::size_t>(r.duration_ms + 1 + req.execution.hold_ms));
  for (const Vec6& u : r.commands) EXPECT_GE(u.minCoeff(), 0.0);
  EXPECT_EQ(r.commands.back(), r.rest_goal);
  // a rightward saccade: LR pulls, MR relaxes (000 Fig. 14)
  const int mid = r.duration_ms / 4;
  EXPECT_GT(r.commands[mid](LR), r.rest_start(LR));
  EXPECT_LT(r.commands[mid](MR), r.rest_start(MR));
}

TEST(LinearPlanner, ReportedTrajectoryIsWhatTheCommandsDo) {
  const LinearPlanner planner(test::default_model());
  PlanRequest req;
  req.start = rvec_from_az_el_deg(-10.0, 5.0);
  req.goal = rvec_from_az_el_deg(10.0, 10.0);
  req.durations_ms = {70, 110, 150};
  const Saccade r = plan_and_execute(planner, test::default_model(), req);
  ASSERT_TRUE(r.ok()) << r.message;
  Rk4Integrator rk4(test::default_model());
  const Trajectory replay = simulate(rk4, PlantState::at_rest(req.start), r.plan.commands);
  ASSERT_EQ(replay.samples.size(), r.execution.trajectory.samples.size());
  EXPECT_EQ(replay.samples.back().r, r.execution.trajectory.samples.back().r);
  EXPECT_LT(r.execution.metrics.final_error_deg, 0.5);
  EXPECT_LT(r.prediction_error_deg, 2.0);  // the linear model's own end point against the physics
}

TEST(LinearPlanner, BadRequestsAreRefusedWithAReason) {
  const LinearPlanner planner(test::default_model());
  PlanRequest req;
  req.goal = Vec3(0.0, NAN, 0.1);
  Plan r = planner.plan(req);
  EXPECT_EQ(r.status, PlanStatus::InvalidRequest);
  EXPECT_NE(r.message.find("not finite"), std::string::npos);
  req.goal = Vec3(0.0, 0.0, 0.45);
  r = planner.plan(req);
  EXPECT_EQ(r.status, PlanStatus::InvalidRequest);
  EXPECT_NE(r.message.find("goal range"), std::string::npos);
  req.goal = Vec3(0.0, 0.0, 0.1);
  req.durations_ms = {5};
  EXPECT_EQ(planner.plan(req).status, PlanStatus::InvalidRequest);
}
