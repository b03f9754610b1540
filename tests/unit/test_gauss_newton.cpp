// The Gauss-Newton inner solver of the shooting planner (issue 33): the dynamics' forward sensitivities dy_t/dmu
// against central differences of the rollout (the physics, with and without the head, and the surrogate), and the
// normal equations' gradient J'r against the adjoint's (BPTT's) gradient, two independent computations, for a 3D goal,
// a 2D goal and a plant with motor noise (every residual kind of the cost table).
#include <gtest/gtest.h>

#include "eyeplant/common/rotation.hpp"
#include "eyeplant/planners/basis.hpp"
#include "eyeplant/planners/narx/narx_dynamics.hpp"
#include "eyeplant/planners/noise_sensitivity.hpp"
#include "eyeplant/planners/physics/physics_dynamics.hpp"
#include "eyeplant/planners/shooting/gauss_newton.hpp"
#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/pretension/pretension.hpp"
#include "plant_helpers.hpp"
#include "surrogate_helpers.hpp"

using namespace eyeplant;

namespace {
// One candidate of k steps (and the planner's window) on a dynamics, to the goal, at weights that move the eye.
struct SensitivityCandidate {
  CostWeights w;
  std::unique_ptr<RolloutData> data;
  ShootingProblem p;
  Eigen::VectorXd mu;
  SensitivityCandidate(const PlantModel& model, const ShootingDynamics& dynamics, PlannerKind kind, int k,
                       const Vec3& goal)
      : w(default_weights(kind, model.params().motor_noise.on())), data(dynamics.create_data(k + 40)) {
    const PretensionSolver pre(model);
    p.dynamics = &dynamics;
    p.data = data.get();
    p.w = &w;
    p.set_duration(k, basis_size(k * dynamics.step_ms()));
    p.setup.x_goal = stacked(goal, Vec3::Zero());
    p.setup.u_start = pre.solve(Vec3::Zero()).u;
    p.setup.u_goal = pre.solve(goal).u;
    const Eigen::Index n = p.phi.rows();
    mu.resize(kCables * n);
    for (int c = 0; c < kCables; ++c)  // from the start's pretension to the goal's, with a pulse
      for (Eigen::Index i = 0; i < n; ++i) {
        const double s = static_cast<double>(i) / static_cast<double>(n - 1);
        mu(c * n + i) = (1 - s) * p.setup.u_start(c) + s * p.setup.u_goal(c) + 0.6 * std::sin(3.0 * s + c);
      }
    mu = mu.cwiseMax(0.0);
  }
};

// dy_t/dmu against central differences of the rollout, every second weight, at every t from `first` (the states
// before it asked for none: the physics reaches first's by reverse accumulation, then runs forwards).
void expect_forward_sensitivities(SensitivityCandidate& cd, double tol, std::size_t first = 0) {
  ShootingProblem& p = cd.p;
  p.set_commands(cd.mu.data());
  p.dynamics->forward(*p.data, p.start, p.u, p.y, true);
  p.dynamics->sensitivities(*p.data, p.phi, static_cast<int>(first), p.sy);
  std::vector<Vec6> yp(p.y.size()), ym(p.y.size());
  double largest = 0.0;
  for (std::size_t t = first; t < p.sy.size(); ++t) largest = std::max(largest, p.sy[t].cwiseAbs().maxCoeff());
  ASSERT_GT(largest, 0.0);
  for (Eigen::Index i = 0; i < cd.mu.size(); i += 2) {
    const double h = 1e-6;
    Eigen::VectorXd a = cd.mu, b = cd.mu;
    a(i) += h;
    b(i) -= h;
    p.set_commands(a.data());
    p.dynamics->forward(*p.data, p.start, p.u, yp, false);
    p.set_commands(b.data());
    p.dynamics->forward(*p.data, p.start, p.u, ym, false);
    for (std::size_t t = first; t < p.y.size(); ++t) {
      const Vec6 fd = (yp[t] - ym[t]) / (2 * h);
      EXPECT_LT((p.sy[t].col(i) - fd).norm(), tol * (fd.norm() + 1e-3 * largest)) << "weight " << i << ", t " << t;
    }
  }
}

// The normal equations' g = 2 sum w J'r against the adjoint's dJ/dmu, and their cost against the plain evaluation's.
void expect_normal_equations_gradient(SensitivityCandidate& cd, double tol) {
  ShootingProblem& p = cd.p;
  Eigen::VectorXd adjoint(cd.mu.size());
  const Costs plain = shooting_costs(p, cd.mu.data(), adjoint.data());
  NormalEquations ne;
  ne.resize(p.phi.rows());
  const Costs normal = shooting_normal_equations(p, cd.mu.data(), ne);
  EXPECT_NEAR(normal.total, plain.total, 1e-12 * plain.total);
  EXPECT_GT(adjoint.norm(), 0.0);
  EXPECT_LT((ne.g - adjoint).norm(), tol * adjoint.norm());
  // H = 2 sum w J'J is symmetric and positive semidefinite
  EXPECT_LT((ne.h - ne.h.transpose()).norm(), 1e-12 * ne.h.norm());
  EXPECT_GT(ne.h.selfadjointView<Eigen::Lower>().eigenvalues().minCoeff(), -1e-9 * ne.h.norm());
}

PlantModel plant_with_head() {
  PlantParams p = default_plant_params();
  p.head.enabled = true;
  return PlantModel(p);
}
}  // namespace

TEST(ForwardSensitivities, ThePhysicsMatchDifferencesOfItsRollout) {
  const PhysicsDynamics physics(test::default_model());
  SensitivityCandidate cd(test::default_model(), physics, PlannerKind::Physics, 40, rvec_from_az_el_deg(14.0, -8.0));
  expect_forward_sensitivities(cd, 1e-5);
}

TEST(ForwardSensitivities, ThePhysicsWithTheHeadMatchDifferencesOfItsRollout) {
  const PlantModel model = plant_with_head();
  const PhysicsDynamics physics(model);
  SensitivityCandidate cd(model, physics, PlannerKind::Physics, 25, rvec_from_az_el_deg(-10.0, 6.0));
  expect_forward_sensitivities(cd, 1e-5);
}

TEST(ForwardSensitivities, ThePhysicsFromTheWindowOnMatchDifferencesOfItsRollout) {
  const PhysicsDynamics physics(test::default_model());
  SensitivityCandidate cd(test::default_model(), physics, PlannerKind::Physics, 40, rvec_from_az_el_deg(14.0, -8.0));
  expect_forward_sensitivities(cd, 1e-5, 41);  // the accuracy's window, t = K + 1..K + W
  expect_forward_sensitivities(cd, 1e-5, 20);  // and from within the commands
}

TEST(ForwardSensitivities, ThePhysicsWithTheHeadFromTheWindowOnMatchDifferencesOfItsRollout) {
  const PlantModel model = plant_with_head();
  const PhysicsDynamics physics(model);
  SensitivityCandidate cd(model, physics, PlannerKind::Physics, 25, rvec_from_az_el_deg(-10.0, 6.0));
  expect_forward_sensitivities(cd, 1e-5, 26);
}

TEST(ForwardSensitivities, TheSurrogatesMatchDifferencesOfItsRollout) {
  const NarxDynamics narx(test::default_model(), test::small_surrogate(test::default_model()));
  SensitivityCandidate cd(test::default_model(), narx, PlannerKind::Narx, 30, rvec_from_az_el_deg(12.0, -6.0));
  expect_forward_sensitivities(cd, 1e-6);
}

TEST(GaussNewton, ItsGradientIsTheAdjointsOnThePhysics) {
  const PhysicsDynamics physics(test::default_model());
  SensitivityCandidate cd(test::default_model(), physics, PlannerKind::Physics, 40, rvec_from_az_el_deg(14.0, -8.0));
  expect_normal_equations_gradient(cd, 1e-9);
}

TEST(GaussNewton, ItsGradientIsBackpropagationsOnTheSurrogate) {
  const NarxDynamics narx(test::default_model(), test::small_surrogate(test::default_model()));
  SensitivityCandidate cd(test::default_model(), narx, PlannerKind::Narx, 30, rvec_from_az_el_deg(12.0, -6.0));
  expect_normal_equations_gradient(cd, 1e-9);
}

TEST(GaussNewton, ItsGradientIsTheAdjointsForA2DGoal) {
  const PhysicsDynamics physics(test::default_model());
  const Vec3 goal = rvec_from_az_el_deg(-15.0, 10.0);
  SensitivityCandidate cd(test::default_model(), physics, PlannerKind::Physics, 40, goal);
  cd.w = default_weights(PlannerKind::Physics, false, GoalKind::Gaze);
  cd.p.setup.gaze = GazeGoal{gaze_line(goal), false, Quat::Identity(), 0.5};
  expect_normal_equations_gradient(cd, 1e-9);
}

TEST(GaussNewton, ItsGradientIsTheAdjointsUnderMotorNoise) {
  PlantParams params = default_plant_params();
  params.motor_noise.multiplicative_sd = 0.08;
  params.motor_noise.additive_sd = 0.01;
  params.motor_noise.hold_ms = 3;
  const PlantModel model(params);
  const PhysicsDynamics physics(model);
  const Vec3 goal = rvec_from_az_el_deg(15.0, -5.0);
  SensitivityCandidate cd(model, physics, PlannerKind::Physics, 40, goal);
  ASSERT_GT(cd.w[CostTerm::ExpectedAccuracy], 0.0);
  const NoisePropagation prop =
      noise_propagation(model, goal, cd.p.setup.u_goal, cd.p.setup.u_start, 1.0, rvec_units_at(goal));
  cd.p.setup.noise = noise_sensitivity(prop, cd.p.setup.k, cd.w.window);
  expect_normal_equations_gradient(cd, 1e-9);
}
