// The linearized plant (000 eqs. 9-16, 003 ch. 4): analytic Jacobians against central differences of
// the nonlinear right-hand side in the same local coordinates, and the exact zero-order hold.
#include <gtest/gtest.h>

#include "eyeplant/common/rotation.hpp"
#include "eyeplant/integrate/rk4.hpp"
#include "eyeplant/linearize/linearization.hpp"
#include "eyeplant/pretension/pretension.hpp"

using namespace eyeplant;

namespace {
Equilibrium equilibrium_at(const PlantModel& model, const Vec3& r, const Vec3& head_r = Vec3::Zero()) {
  const PretensionSolver solver(model);
  Equilibrium eq;
  eq.eye_in_head = quat_from_rvec(r);
  eq.head_in_world = quat_from_rvec(head_r);
  eq.u = solver.solve(r).u;
  return eq;
}

// Central differences of local_dynamics, column by column.
LinearPlant finite_differences(const PlantModel& model, const Equilibrium& eq, int nx, int nv) {
  LinearPlant fd{Eigen::MatrixXd(nx, nx), Eigen::MatrixXd(nx, nv)};
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(nx), v0 = Eigen::VectorXd::Zero(nv);
  for (int j = 0; j < nx; ++j) {
    const double h = 1e-6;
    Eigen::VectorXd xp = x0, xm = x0;
    xp(j) += h;
    xm(j) -= h;
    fd.A.col(j) = (local_dynamics(model, eq, xp, v0) - local_dynamics(model, eq, xm, v0)) / (2 * h);
  }
  for (int j = 0; j < nv; ++j) {
    const double h = 1e-6;
    Eigen::VectorXd vp = v0, vm = v0;
    vp(j) += h;
    vm(j) -= h;
    fd.B.col(j) = (local_dynamics(model, eq, x0, vp) - local_dynamics(model, eq, x0, vm)) / (2 * h);
  }
  return fd;
}

double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).norm() / b.norm(); }
}  // namespace

TEST(Linearization, EyeJacobiansMatchFiniteDifferences) {
  const PlantModel model(default_plant_params());
  for (const Vec3& r : {Vec3::Zero().eval(), rvec_from_az_el_deg(30.0, 0.0), rvec_from_az_el_deg(-20.0, 15.0)}) {
    const Equilibrium eq = equilibrium_at(model, r);
    const LinearPlant a = linearize(model, eq), fd = finite_differences(model, eq, 6, 6);
    EXPECT_LT(relative(a.A, fd.A), 1e-6) << r.transpose();
    EXPECT_LT(relative(a.B, fd.B), 1e-6) << r.transpose();
    // the rest is a true equilibrium: the local dynamics vanish at xi = 0
    EXPECT_LT(local_dynamics(model, eq, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6)).norm(), 1e-9);
  }
}

TEST(Linearization, EyeHeadJacobiansMatchFiniteDifferences) {
  PlantParams p = default_plant_params();
  p.head.enabled = true;
  const PlantModel model(p);
  for (const Vec3& head : {Vec3::Zero().eval(), Vec3(0.05, -0.1, 0.2)}) {
    const Equilibrium eq = equilibrium_at(model, rvec_from_az_el_deg(15.0, 10.0), head);
    const LinearPlant a = linearize(model, eq), fd = finite_differences(model, eq, 12, 9);
    EXPECT_LT(relative(a.A, fd.A), 1e-6) << head.transpose();
    EXPECT_LT(relative(a.B, fd.B), 1e-6) << head.transpose();
    EXPECT_LT(local_dynamics(model, eq, Eigen::VectorXd::Zero(12), Eigen::VectorXd::Zero(9)).norm(), 1e-9);
  }
}

TEST(Linearization, ZeroOrderHoldMatchesTheLinearFlow) {
  // Ad, Bd against RK4 on the continuous linear system with a constant input over one sample.
  const PlantModel model(default_plant_params());
  const LinearPlant c = linearize(model, equilibrium_at(model, Vec3::Zero()));
  const double dt = 1e-3;
  const LinearPlant d = discretize(c, dt);
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(6, -0.1, 0.2), v = Eigen::VectorXd::LinSpaced(6, 0.3, -0.2);
  const Eigen::VectorXd expected = d.A * x + d.B * v;
  const int n = 1000;
  const double h = dt / n;
  for (int i = 0; i < n; ++i) {
    auto f = [&](const Eigen::VectorXd& y) -> Eigen::VectorXd { return c.A * y + c.B * v; };
    const Eigen::VectorXd k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2), k4 = f(x + h * k3);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  EXPECT_LT((x - expected).norm(), 1e-12 * expected.norm() + 1e-14);
}

TEST(Linearization, PredictsSmallPerturbationsOfThePlant) {
  // A small initial deflection: the discrete linear model and the nonlinear plant agree over 100 ms.
  const PlantModel model(default_plant_params());
  const Vec3 r = rvec_from_az_el_deg(10.0, 5.0);
  const Equilibrium eq = equilibrium_at(model, r);
  const LinearPlant d = discretize(linearize(model, eq), 1e-3);
  const Vec3 eta0(0.001, -0.004, 0.003);
  PlantState s;
  s.eye_in_head = eq.eye_in_head * exp_map(eta0);
  Eigen::VectorXd xi = Eigen::VectorXd::Zero(6);
  xi.head<3>() = eta0;
  Rk4Integrator rk4(model);
  double worst = 0.0;
  for (int k = 0; k < 100; ++k) {
    rk4.advance(s, eq.u, Vec3::Zero());
    xi = d.A * xi;
    const Vec3 eta = log_map(eq.eye_in_head.conjugate() * s.eye_in_head);
    worst = std::max(worst, (eta - xi.head<3>()).norm());
  }
  EXPECT_LT(worst, 0.02 * eta0.norm());
}
