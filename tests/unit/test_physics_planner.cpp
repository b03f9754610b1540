// Planning on the physics (019): the rhs Jacobians against differences, the discrete adjoint against central
// differences of the whole objective (smooth, and through slack), and plans that work.
#include <gtest/gtest.h>

#include "eyeplant/common/rotation.hpp"
#include "eyeplant/execution/saccade.hpp"
#include "eyeplant/linearize/rhs_jacobian.hpp"
#include "eyeplant/planners/basis.hpp"
#include "eyeplant/planners/physics/physics_planner.hpp"
#include "eyeplant/pretension/pretension.hpp"
#include "plant_helpers.hpp"

using namespace eyeplant;

namespace {
void expect_rhs_jacobians(const PlantModel& model, const StateVec& x, const Vec6& u) {
  RhsJacobianX a;
  RhsJacobianU b;
  rhs_jacobians(model, x, u, a, b);
  PlantData d;
  StateVec fp, fm;
  const int n = model.state_dim();
  for (int i = 0; i < n; ++i) {
    StateVec xp = x, xm = x;
    xp(i) += 1e-6;
    xm(i) -= 1e-6;
    model.rhs(xp, u, Vec3::Zero(), fp, d);
    model.rhs(xm, u, Vec3::Zero(), fm, d);
    const StateVec fd = (fp - fm) / 2e-6;
    EXPECT_LT((a.col(i).head(n) - fd.head(n)).norm(), 1e-5 * (1.0 + fd.norm())) << "state " << i;
  }
  for (int m = 0; m < kCables; ++m) {
    Vec6 up = u, um = u;
    up(m) += 1e-6;
    um(m) -= 1e-6;
    model.rhs(x, up, Vec3::Zero(), fp, d);
    model.rhs(x, um, Vec3::Zero(), fm, d);
    const StateVec fd = (fp - fm) / 2e-6;
    EXPECT_LT((b.col(m).head(n) - fd.head(n)).norm(), 1e-5 * (1.0 + fd.norm())) << "motor " << m;
  }
}

StateVec moving_state(const Vec3& r, const Vec3& w) {
  PlantState s = PlantState::at_rest(r);
  s.eye_omega_body = w;
  StateVec x = s.to_vector();
  x.segment<4>(0) *= 1.0003;  // an RK4 stage's quaternion is off unit length
  return x;
}

struct Problem {
  CostWeights w = default_weights(PlannerKind::Physics);
  PretensionSolver pre;
  PhysicsDynamics physics;
  std::unique_ptr<RolloutData> data;
  ShootingProblem p;
  explicit Problem(const PlantModel& model, const Vec3& goal)
      : pre(model), physics(model), data(physics.create_data(60)) {
    p.dynamics = &physics;
    p.data = data.get();
    p.w = &w;
    p.set_duration(40, basis_size(40));
    p.setup.x_goal = stacked(goal, Vec3::Zero());
    p.setup.u_start = pre.solve(Vec3::Zero()).u;
    p.setup.u_goal = pre.solve(goal).u;
  }
};

// dJ/dmu by the adjoint against central differences of J, every third weight
void expect_adjoint_gradient(ShootingProblem& p, const Eigen::VectorXd& mu, double tol) {
  Eigen::VectorXd grad(mu.size());
  shooting_costs(p, mu.data(), grad.data());
  for (Eigen::Index i = 0; i < mu.size(); i += 3) {
    const double h = 1e-6;
    Eigen::VectorXd a = mu, b = mu;
    a(i) += h;
    b(i) -= h;
    const double fd =
        (shooting_costs(p, a.data(), nullptr).total - shooting_costs(p, b.data(), nullptr).total) / (2 * h);
    EXPECT_NEAR(grad(i), fd, tol * (std::abs(fd) + 1e-3 * grad.cwiseAbs().maxCoeff())) << "weight " << i;
  }
}
}  // namespace

TEST(RhsJacobian, MatchesDifferencesForEveryPlant) {
  const Vec3 r(0.03, -0.12, 0.2), w(1.5, -4.0, 7.0);
  expect_rhs_jacobians(test::default_model(), moving_state(r, w), Vec6(2.2, 1.4, 2.6, 2.9, 1.8, 2.1));
  PlantParams wrapped = default_plant_params();
  wrapped.cable_wrapping = true;
  wrapped.pulleys.enabled = true;
  wrapped.pulleys.fraction = 0.5;
  wrapped.pulleys.position = default_pulley_positions(wrapped);
  expect_rhs_jacobians(PlantModel(wrapped), moving_state(r, w), Vec6(2.2, 1.4, 2.6, 2.9, 1.8, 2.1));
  PlantParams head = default_plant_params();
  head.head.enabled = true;
  StateVec x = moving_state(r, w);
  x.segment<4>(7) = Eigen::Vector4d(0.99, 0.05, -0.1, 0.02);
  x.segment<3>(11) = Vec3(0.4, -0.2, 0.3);
  expect_rhs_jacobians(PlantModel(head), x, Vec6(2.2, 1.4, 2.6, 2.9, 1.8, 2.1));
}

TEST(PhysicsObjective, AdjointGradientMatchesDifferencesOfTheObjective) {
  Problem pr(test::default_model(), rvec_from_az_el_deg(14.0, -8.0));
  const Eigen::Index n = kCables * pr.p.phi.rows();
  Eigen::VectorXd mu(n);
  for (Eigen::Index i = 0; i < n; ++i) mu(i) = 1.6 + 0.07 * static_cast<double>(i % 5);
  expect_adjoint_gradient(pr.p, mu, 1e-6);
}

TEST(PhysicsObjective, AdjointGradientHoldsThroughSlack) {
  Problem pr(test::default_model(), rvec_from_az_el_deg(20.0, 0.0));
  const Eigen::Index nb = pr.p.phi.rows(), n = kCables * nb;
  Eigen::VectorXd mu = Eigen::VectorXd::Constant(n, 2.0);
  mu.segment(LR * nb, nb).setConstant(5.0);  // LR pulls hard
  mu.segment(MR * nb, nb).setConstant(0.0);  // MR goes slack
  Eigen::VectorXd grad(n);
  shooting_costs(pr.p, mu.data(), grad.data());
  int slack = 0;
  PlantData d;
  for (const StateVec& x : PhysicsDynamics::states(*pr.data)) {
    test::default_model().eval_cables(PlantState::from_vector(x).eye_in_head.toRotationMatrix(), mu.segment<6>(0), d);
    slack += d.slack_mask != 0;
  }
  EXPECT_GT(slack, 0);  // the plan does go slack
  expect_adjoint_gradient(pr.p, mu, 1e-6);
}

TEST(PhysicsPlanner, PlansASaccadeThePhysicsRunsAsPredicted) {
  const PhysicsPlanner planner(test::default_model());
  PlanRequest req;
  req.goal = rvec_from_az_el_deg(15.0, 5.0);
  const Saccade s = plan_and_execute(planner, test::default_model(), req);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_LT(s.execution.metrics.final_error_deg, 0.25);
  EXPECT_TRUE(s.execution.metrics.settles);
  EXPECT_LT(s.prediction_error_deg, 1e-6);  // the plan's model is the plant
  EXPECT_EQ(s.plan.weights[CostTerm::Accuracy], default_weights(PlannerKind::Physics)[CostTerm::Accuracy]);
  // with a spare core solving durations ahead: the same plan, duration for duration
  SpareThreads spare(2, 1);
  ShootingOptions two;
  two.spare_threads = &spare;
  const SpareThreads::Busy busy = spare.busy();
  const Plan b = PhysicsPlanner(test::default_model(), two).plan(req);
  EXPECT_EQ(b.commands, s.plan.commands);
  ASSERT_EQ(b.sweep.size(), s.plan.sweep.size());
  for (std::size_t i = 0; i < b.sweep.size(); ++i) EXPECT_EQ(b.sweep[i].costs.total, s.plan.sweep[i].costs.total);
  EXPECT_GE(spare.lent(), 1);
}

// The planner keeps its workspaces for the next plan (planners/shooting/shooting_planner.hpp): a workspace that held a
// 2D goal's plan (its gaze residuals) and a longer candidate plans a 3D goal exactly as a fresh planner does.
TEST(ShootingPlanner, AReusedWorkspacePlansAsAFreshOne) {
  const PhysicsPlanner used(test::default_model());
  PlanRequest two_d;
  two_d.goal = rvec_from_az_el_deg(0.0, 14.0);
  two_d.goal_kind = GoalKind::Gaze;
  ASSERT_TRUE(used.plan(two_d).ok());
  PlanRequest three_d;
  three_d.goal = rvec_from_az_el_deg(6.0, -4.0);
  const Plan a = used.plan(three_d), b = PhysicsPlanner(test::default_model()).plan(three_d);
  ASSERT_TRUE(a.ok()) << a.message;
  EXPECT_EQ(a.duration_ms, b.duration_ms);
  EXPECT_EQ(a.costs.total, b.costs.total);
  EXPECT_EQ(a.commands, b.commands);
}
