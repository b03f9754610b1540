// Cables that wrap around the globe (PHYSICS.md; plant/cable_path.hpp): the geometry of the path, the torque as
// the gradient of the cables' elastic energy, the linearization, and the range it opens to a larger spindle.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <random>

#include "eyeplant/common/rotation.hpp"
#include "eyeplant/integrate/rk4.hpp"
#include "eyeplant/linearize/linearization.hpp"
#include "eyeplant/plant/cable_path.hpp"
#include "eyeplant/pretension/pretension.hpp"
#include "eyeplant/sim/simulation.hpp"

using namespace eyeplant;

namespace {
PlantParams wrapping_params(double spindle = 0.010) {
  PlantParams p = default_plant_params();
  p.cable_wrapping = true;
  p.spindle_radius = spindle;
  return p;
}

Mat3 rot(const Vec3& r) { return quat_from_rvec(r).toRotationMatrix(); }
}  // namespace

TEST(CableWrapping, PathIsTangentOnTheGlobeAndNeverShorterThanStraight) {
  const PlantParams p = default_plant_params();
  int wrapped = 0;
  for (double az = -35; az <= 35; az += 5)
    for (double el = -30; el <= 30; el += 10)
      for (int m = 0; m < kCables; ++m) {
        const Vec3 q = rot(rvec_from_az_el_deg(az, el)) * p.cables[m].eye_insertion, pt = p.cables[m].head_insertion;
        const CablePath s = cable_path(q, pt, false), w = cable_path(q, pt, true);
        EXPECT_FALSE(s.wrapped);
        EXPECT_GE(w.length, s.length - 1e-15);
        if (!w.wrapped) {
          EXPECT_EQ(w.length, s.length);
          continue;
        }
        ++wrapped;
        EXPECT_NEAR(w.leaves.norm(), q.norm(), 1e-12);                    // on the globe
        EXPECT_NEAR(w.direction.dot(w.leaves), 0.0, 1e-12);               // leaving it tangentially
        EXPECT_NEAR(q.cross(pt).normalized().dot(w.leaves), 0.0, 1e-12);  // on the great circle through Q and P
        EXPECT_NEAR(w.direction.norm(), 1.0, 1e-12);
      }
  EXPECT_GT(wrapped, 10);
  // the LR cable at primary position: PHYSICS.md says the straight one passes about 11 mm inside the globe
  const CableParams& lr = p.cables[LR];
  EXPECT_TRUE(cable_path(lr.eye_insertion, lr.head_insertion, true).wrapped);
}

TEST(CableWrapping, LengthIsContinuousAndSmoothWhereTheWrapBegins) {
  const PlantParams p = default_plant_params();
  const CableParams& mr = p.cables[MR];  // wraps at primary position and unwraps a few degrees into one side
  double prev = 0.0, prev_slope = 0.0, worst_kink = 0.0;
  bool saw_both = false, was = false;
  const double step = 1e-4;  // rad about the vertical axis
  for (int k = 0; k <= 16000; ++k) {
    const double angle = -0.8 + k * step;
    const CablePath w = cable_path(Eigen::AngleAxisd(angle, Vec3::UnitZ()) * mr.eye_insertion, mr.head_insertion, true);
    if (k > 0) {
      const double slope = (w.length - prev) / step;
      EXPECT_LT(std::abs(w.length - prev), 1.01 * mr.eye_insertion.norm() * step)
          << angle;  // no jump: |dL/dangle| <= |Q|
      if (k > 1) worst_kink = std::max(worst_kink, std::abs(slope - prev_slope));
      prev_slope = slope;
    }
    if (k > 0 && w.wrapped != was) saw_both = true;
    was = w.wrapped;
    prev = w.length;
  }
  EXPECT_TRUE(saw_both);            // the sweep crosses the onset of the wrap
  EXPECT_LT(worst_kink, 1e-4 * 5);  // and the slope has no kink there (C1)
}

TEST(CableWrapping, TorqueIsMinusTheGradientOfTheElasticEnergy) {
  const PlantModel model(wrapping_params());
  PlantData d;
  const Vec6 u = Vec6::Constant(2.0);
  for (const Vec3& r : {Vec3::Zero().eval(), rvec_from_az_el_deg(25.0, 0.0), rvec_from_az_el_deg(-30.0, 10.0),
                        rvec_from_az_el_deg(10.0, -20.0)}) {
    const Mat3 r0 = rot(r);
    auto energy = [&](const Mat3& rr) {
      model.eval_cables(rr, u, d);
      double e = 0.0;
      for (int m = 0; m < kCables; ++m)
        e += 0.5 * d.tension(m) * d.tension(m) * model.params().cables[m].rest_length / model.params().cable_stiffness;
      return e;
    };
    model.eval_cables(r0, u, d);
    const Vec3 torque_body = r0.transpose() * d.elastic_torque;
    Vec3 grad;
    const double h = 1e-6;
    for (int i = 0; i < 3; ++i) {
      const Mat3 plus = Eigen::AngleAxisd(h, Vec3::Unit(i)).toRotationMatrix();
      grad(i) = (energy(r0 * plus) - energy(r0 * plus.transpose())) / (2 * h);
    }
    EXPECT_LT((torque_body + grad).norm(), 1e-6 * std::max(1.0, torque_body.norm())) << r.transpose();
  }
}

TEST(CableWrapping, LinearizationMatchesTheWrappedPlant) {
  const PlantModel model(wrapping_params());
  const PretensionSolver solver(model);
  for (const Vec3& r : {Vec3::Zero().eval(), rvec_from_az_el_deg(-25.0, 5.0)}) {
    Equilibrium eq;
    eq.eye_in_head = quat_from_rvec(r);
    eq.head_in_world = Quat::Identity();
    eq.u = solver.solve(r).u;
    const LinearPlant a = linearize(model, eq);
    // the Jacobians against central differences of the nonlinear local dynamics, which see the wrapped cables
    Eigen::MatrixXd fa(6, 6), fb(6, 6);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(6);
    for (int j = 0; j < 6; ++j) {
      Eigen::VectorXd e = zero;
      e(j) = 1e-6;
      fa.col(j) = (local_dynamics(model, eq, e, zero) - local_dynamics(model, eq, -e, zero)) / 2e-6;
      fb.col(j) = (local_dynamics(model, eq, zero, e) - local_dynamics(model, eq, zero, -e)) / 2e-6;
    }
    EXPECT_LT((a.A - fa).norm() / fa.norm(), 1e-5) << r.transpose();
    EXPECT_LT((a.B - fb).norm() / fb.norm(), 1e-5) << r.transpose();
    EXPECT_LT(local_dynamics(model, eq, zero, zero).norm(), 1e-9);  // the wrapped plant's pretension is a rest
  }
}

TEST(CableWrapping, LargerSpindleNoLongerRunsAway) {
  // PHYSICS.md: 20 s of levels uniform in [0, 3] rad held 30-300 ms; with r_sp = 15 mm straight cables run away
  // nasally, wrapped ones stay within about +-33 deg
  for (bool wrap : {false, true}) {
    PlantParams p = wrapping_params(0.015);
    p.cable_wrapping = wrap;
    const PlantModel model(p);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> level(0.0, 3.0);
    std::uniform_int_distribution<int> hold(30, 300);
    std::vector<Vec6> u;
    while (u.size() < 20000) {
      Vec6 c;
      for (int m = 0; m < kCables; ++m) c(m) = level(rng);
      u.insert(u.end(), static_cast<std::size_t>(hold(rng)), c);
    }
    Rk4Integrator rk4(model);
    const Trajectory t = simulate(rk4, PlantState::at_rest(Vec3::Zero()), u);
    if (!wrap) {
      EXPECT_FALSE(t.ok()) << "straight cables at r_sp = 15 mm were expected to run away";
      continue;
    }
    ASSERT_TRUE(t.ok()) << t.message;
    double worst = 0.0, worst_el = 0.0;
    for (const Sample& x : t.samples)
      worst = std::max(worst, std::abs(azimuth_deg(x.r))), worst_el = std::max(worst_el, std::abs(elevation_deg(x.r)));
    std::printf("wrapped cables, r_sp = 15 mm, 20 s of random levels: |azimuth| <= %.1f deg, |elevation| <= %.1f deg\n",
                worst, worst_el);
    EXPECT_LT(worst, 45.0);
  }
}

// The 3D view's polyline of a cable: from the insertion to the head point, on the globe along the wrap, as long as the
// plant's path with its arc drawn as equal chords.
TEST(CableWrapping, DrawnPathFollowsThePlantsPath) {
  const PlantParams p = default_plant_params();
  int wrapped = 0;
  for (double az : {-30.0, 0.0, 25.0})
    for (int m = 0; m < kCables; ++m) {
      const Vec3 q = rot(rvec_from_az_el_deg(az, 5.0)) * p.cables[m].eye_insertion, pt = p.cables[m].head_insertion;
      for (bool wrap : {false, true}) {
        const CablePath path = cable_path(q, pt, wrap);
        const std::vector<Vec3> drawn = cable_points(q, pt, wrap, 16);
        ASSERT_EQ(drawn.size(), path.wrapped ? 18u : 2u);
        EXPECT_EQ(drawn.front(), q);
        EXPECT_EQ(drawn.back(), pt);
        double length = 0.0;
        for (std::size_t i = 0; i + 1 < drawn.size(); ++i) length += (drawn[i + 1] - drawn[i]).norm();
        if (!path.wrapped) {
          EXPECT_NEAR(length, path.length, 1e-15);
          continue;
        }
        ++wrapped;
        EXPECT_NEAR((drawn[16] - path.leaves).norm(), 0.0, 1e-12);  // the arc ends where the cable leaves the globe
        for (std::size_t i = 1; i <= 16; ++i) EXPECT_NEAR(drawn[i].norm(), q.norm(), 1e-12);
        // 16 equal chords of the arc from Q to T, then the straight part: the plant's length with the arc as chords
        const double a = q.norm(), angle = std::acos(std::clamp(q.dot(path.leaves) / (a * a), -1.0, 1.0));
        EXPECT_NEAR(length, path.length - a * angle + 16 * 2 * a * std::sin(angle / 32), 1e-12);
      }
    }
  EXPECT_GT(wrapped, 3);
}
