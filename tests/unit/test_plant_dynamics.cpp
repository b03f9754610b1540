// Newton-Euler dynamics of the eye (002 eqs. S1-S2): invariants that any correct implementation keeps.
#include <gtest/gtest.h>

#include <random>

#include "eyeplant/integrate/cvode.hpp"
#include "eyeplant/integrate/rk4.hpp"
#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/plant/plant_ranges.hpp"
#include "eyeplant/sim/simulation.hpp"
#include "plant_helpers.hpp"

using namespace eyeplant;
using eyeplant::test::rest_orientation;

namespace {
PlantParams cvode_params(double rtol = 1e-10) {
  PlantParams p = default_plant_params();
  p.integrator.kind = IntegratorKind::Cvode;
  p.integrator.cvode_rtol = rtol;
  p.integrator.cvode_atol = 1e-12;
  return p;
}
}  // namespace

TEST(PlantDynamics, EnergyNeverGrowsUnderConstantCommands) {
  const PlantModel model(default_plant_params());
  Rk4Integrator rk4(model);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> level(0.5, 3.0), spin(-10.0, 10.0);
  PlantData d;
  for (int trial = 0; trial < 5; ++trial) {
    Vec6 u;
    for (int m = 0; m < kCables; ++m) u(m) = level(rng);
    PlantState s = PlantState::at_rest(Vec3(0.02, -0.1, 0.15));
    s.eye_omega_body = Vec3(spin(rng), spin(rng), spin(rng));
    double e = model.energy(s, u, d);
    for (int k = 0; k < 400; ++k) {
      rk4.advance(s, u, Vec3::Zero());
      const double e_next = model.energy(s, u, d);
      ASSERT_LE(e_next, e + 1e-12 * e) << "trial " << trial << " sample " << k;
      e = e_next;
    }
  }
}

TEST(PlantDynamics, TorqueFreeBodyKeepsItsAngularMomentum) {
  // Every cable slack and no damping: Euler's equations alone, whose body-frame gyroscopic term
  // must keep the angular momentum fixed in space and the kinetic energy constant.
  PlantParams p = cvode_params(1e-12);
  p.damping = Vec3::Zero();
  p.ranges.runaway_angle_deg = 179.0;
  const PlantModel model(p);
  CvodeIntegrator cvode(model);
  PlantState s;
  s.eye_omega_body = Vec3(1.0, 0.5, -0.8);  // rad/s about no principal axis
  const Vec6 slack = Vec6::Constant(-20.0);
  const Vec3 l0 = model.angular_momentum(s);
  PlantData d;
  const double e0 = model.energy(s, slack, d);
  for (int k = 0; k < 500; ++k) {
    cvode.advance(s, slack, Vec3::Zero());
    ASSERT_LT((model.angular_momentum(s) - l0).norm(), 1e-9 * l0.norm());
  }
  EXPECT_NEAR(model.energy(s, slack, d), e0, 1e-9 * e0);
  // the body did turn: the test is not trivially at rest
  EXPECT_GT(rotation_angle(s.eye_in_head), 0.1);
}

TEST(PlantDynamics, TautEquilibriumStaysPut) {
  const PlantModel model(cvode_params());
  const Vec6 u = Vec6::Constant(2.0);
  const Vec3 r = rest_orientation(model, u);
  PlantData d;
  model.eval_cables(quat_from_rvec(r).toRotationMatrix(), u, d);
  for (int m = 0; m < kCables; ++m) ASSERT_GT(d.tension(m), model.params().ranges.tension_floor) << kCableNames[m];
  CvodeIntegrator cvode(model);
  const std::vector<Vec6> hold(1000, u);
  const Trajectory traj = simulate(cvode, PlantState::at_rest(r), hold);
  ASSERT_TRUE(traj.ok()) << traj.message;
  for (const Sample& s : traj.samples) {
    ASSERT_LT((s.r - r).norm(), 1e-10);
    ASSERT_LT(s.omega.norm(), 1e-8);
  }
  EXPECT_EQ(traj.slack_samples, 0);
}

TEST(PlantDynamics, QuaternionStaysUnit) {
  const PlantModel model(default_plant_params());
  // The kinematics q' = q (x) (0, w) / 2 is orthogonal to q, so the norm is kept analytically ...
  PlantState s = PlantState::at_rest(Vec3(0.1, -0.2, 0.05));
  s.eye_omega_body = Vec3(3.0, -2.0, 7.0);
  StateVec xdot;
  PlantData d;
  const StateVec x = s.to_vector();
  model.rhs(x, Vec6::Constant(2.0), Vec3::Zero(), xdot, d);
  EXPECT_NEAR(x.head<4>().dot(xdot.head<4>()), 0.0, 1e-14);
  // ... and each sample ends on a unit quaternion under pseudo-random commands.
  Rk4Integrator rk4(model);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> level(0.0, 3.0);
  for (int k = 0; k < 2000; ++k) {
    Vec6 u;
    for (int m = 0; m < kCables; ++m) u(m) = level(rng);
    rk4.advance(s, u, Vec3::Zero());
    ASSERT_NEAR(s.eye_in_head.norm(), 1.0, 1e-15);
    ASSERT_TRUE(state_in_range(model.params().ranges, s));
  }
}

TEST(PlantDynamics, StepResponseIsOverdamped) {
  // From the rest of u = 2, a step on the horizontal pair moves the azimuth monotonically to its new rest.
  const PlantModel model(cvode_params(1e-9));
  const Vec6 u0 = Vec6::Constant(2.0);
  Vec6 u1 = u0;
  u1(LR) += 0.5;
  u1(MR) -= 0.5;
  const Vec3 r0 = rest_orientation(model, u0), r1 = rest_orientation(model, u1, r0);
  const double az0 = azimuth_deg(r0), az1 = azimuth_deg(r1);
  ASSERT_GT(az1 - az0, 5.0);  // a rightward step of several degrees
  CvodeIntegrator cvode(model);
  const Trajectory traj = simulate(cvode, PlantState::at_rest(r0), std::vector<Vec6>(1500, u1));
  ASSERT_TRUE(traj.ok()) << traj.message;
  double last = az0;
  for (const Sample& s : traj.samples) {
    const double az = azimuth_deg(s.r);
    ASSERT_GE(az, last - 1e-9) << "t = " << s.t_ms;
    ASSERT_LE(az, az1 + 1e-6 * std::abs(az1 - az0)) << "overshoot at t = " << s.t_ms;
    last = az;
  }
  EXPECT_NEAR(last, az1, 0.01 * (az1 - az0));  // settled within 1.5 s
}

TEST(PlantDynamics, ExtremeCommandsInRangeDoNotRunAway) {
  // The default spindle radius keeps every extreme command of the horizontal pair bounded (README).
  const PlantModel model(default_plant_params());
  for (double lr : {0.0, 3.0}) {
    for (double mr : {0.0, 3.0}) {
      Vec6 u = Vec6::Constant(2.0);
      u(LR) = lr;
      u(MR) = mr;
      Rk4Integrator rk4(model);
      const Trajectory traj = simulate(rk4, PlantState::at_rest(Vec3::Zero()), std::vector<Vec6>(5000, u));
      EXPECT_TRUE(traj.ok()) << "LR " << lr << " MR " << mr << ": " << traj.message;
      EXPECT_LT(traj.samples.back().omega.norm(), 1e-3);
    }
  }
}

TEST(PlantDynamics, RunawayIsDetectedAndStopsTheRun) {
  // PHYSICS.md: with r_sp = 15 mm a strong medial command pulls the eye past the LR cable's reversal.
  PlantParams p = default_plant_params();
  p.spindle_radius = 0.015;
  const PlantModel model(p);
  Vec6 u = Vec6::Constant(2.0);
  u(LR) = 0.0;
  u(MR) = 3.0;
  Rk4Integrator rk4(model);
  const Trajectory traj = simulate(rk4, PlantState::at_rest(Vec3::Zero()), std::vector<Vec6>(3000, u));
  EXPECT_EQ(traj.status, RunStatus::Runaway);
  EXPECT_LT(traj.samples.size(), 3001u);
  EXPECT_NE(traj.message.find("runaway"), std::string::npos);
  // the last sample shows where the eye went; the final state is the last one still in range
  EXPECT_GT(rotation_from_primary_deg(traj.samples.back().r), p.ranges.runaway_angle_deg);
  EXPECT_LE(rotation_angle(traj.final_state.eye_in_head) * kDegPerRad, p.ranges.runaway_angle_deg);
}

TEST(PlantDynamics, AbsurdCommandsEndTheRunWithASentenceAndNeverANumberThatIsNotFinite) {
  // 020: commands of 1e9 rad used to drive the state to 7.6e18 rad/s and then NaN with a success status
  const PlantModel& model = test::default_model();
  Rk4Integrator rk4(model);
  std::vector<Vec6> u(20, Vec6::Constant(2.0));
  u[5](SO) = 1e9;
  const Trajectory t = simulate(rk4, PlantState::at_rest(Vec3(0.0, -0.0139, 0.1732)), u);
  EXPECT_EQ(t.status, RunStatus::CommandOutOfRange);
  EXPECT_EQ(t.samples.size(), 6u);  // the samples before the refused command are kept
  EXPECT_NE(t.message.find("u_SO = 1e+09 rad lies outside the accepted -8 .. 11 rad"), std::string::npos) << t.message;
  // a state that is not finite ends the run too, and no sample holds a number that is not finite
  PlantState broken = PlantState::at_rest(Vec3::Zero());
  broken.eye_omega_body.x() = INFINITY;
  const Trajectory w = simulate(rk4, broken, u);
  EXPECT_EQ(w.status, RunStatus::Runaway);
  EXPECT_TRUE(w.samples.empty());
  EXPECT_NE(w.message.find("no longer finite"), std::string::npos) << w.message;
}
