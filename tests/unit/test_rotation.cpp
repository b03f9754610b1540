// Rotation-vector algebra of 001 eqs. 3, 5, 6 and 19, checked against quaternions and finite differences.
#include <gtest/gtest.h>

#include <random>

#include "eyeplant/common/rotation.hpp"

using namespace eyeplant;

namespace {
Vec3 random_rvec(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> d(-scale, scale);
  return Vec3(d(rng), d(rng), d(rng));
}
}  // namespace

TEST(Rotation, QuaternionRoundTrip) {
  std::mt19937 rng(1);
  for (int i = 0; i < 100; ++i) {
    const Vec3 r = random_rvec(rng, 0.8);
    EXPECT_LT((rvec_from_quat(quat_from_rvec(r)) - r).norm(), 1e-14);
    EXPECT_NEAR(quat_from_rvec(r).norm(), 1.0, 1e-15);
    // tan(rho/2) n: the rotation angle of r is 2 atan |r|
    EXPECT_NEAR(rotation_angle(quat_from_rvec(r)), 2.0 * std::atan(r.norm()), 1e-14);
  }
}

TEST(Rotation, CompositionMatchesQuaternionProduct) {
  std::mt19937 rng(2);
  for (int i = 0; i < 100; ++i) {
    const Vec3 a = random_rvec(rng, 0.5), b = random_rvec(rng, 0.5);
    const Vec3 expected = rvec_from_quat(quat_from_rvec(a) * quat_from_rvec(b));
    EXPECT_LT((rvec_compose(a, b) - expected).norm(), 1e-13);
  }
}

TEST(Rotation, RotationBetweenBringsStartToGoal) {  // 001 eq. 5: q_ROT o r_on = r_G
  std::mt19937 rng(3);
  for (int i = 0; i < 100; ++i) {
    const Vec3 on = random_rvec(rng, 0.3), goal = random_rvec(rng, 0.3);
    EXPECT_LT((rvec_compose(rvec_rotation_between(on, goal), on) - goal).norm(), 1e-13);
  }
}

TEST(Rotation, AngularVelocityAndCoordinateVelocityAreInverse) {  // 001 eqs. 3 and 19
  std::mt19937 rng(4);
  for (int i = 0; i < 100; ++i) {
    const Vec3 r = random_rvec(rng, 0.5), w = random_rvec(rng, 5.0);
    EXPECT_LT((omega_from_rdot(r, rdot_from_omega(r, w)) - w).norm(), 1e-12);
  }
}

TEST(Rotation, EquationThreeMatchesQuaternionDerivative) {
  // Along r(t) = r0 + t v, the head-frame angular velocity is the vector part of 2 q' q^-1.
  std::mt19937 rng(5);
  for (int i = 0; i < 20; ++i) {
    const Vec3 r0 = random_rvec(rng, 0.4), v = random_rvec(rng, 1.0);
    const double h = 1e-6;
    const Quat qp = quat_from_rvec(r0 + h * v), qm = quat_from_rvec(r0 - h * v), q = quat_from_rvec(r0);
    const Eigen::Vector4d dq = (qp.coeffs() - qm.coeffs()) / (2 * h);
    const Quat qdot(dq(3), dq(0), dq(1), dq(2));
    const Vec3 w = 2.0 * (qdot * q.conjugate()).vec();
    EXPECT_LT((omega_from_rdot(r0, v) - w).norm(), 1e-8);
  }
}

TEST(Rotation, AzimuthElevationConventions) {  // 001 eq. 6: rightward and upward positive
  const Vec3 right = rvec_from_az_el_deg(20.0, 0.0);
  EXPECT_LT(right.z(), 0.0);  // a rightward look is a negative rotation about z (z up)
  EXPECT_NEAR(azimuth_deg(right), 20.0, 1e-12);
  const Vec3 up = rvec_from_az_el_deg(0.0, 15.0);
  EXPECT_LT(up.y(), 0.0);  // positive rotation about y looks down
  EXPECT_NEAR(elevation_deg(up), 15.0, 1e-12);
  // The line of sight (x axis) after the rotation points where azimuth and elevation say.
  const Vec3 gaze = quat_from_rvec(right) * Vec3::UnitX();
  EXPECT_LT(gaze.y(), 0.0);  // y is leftward
  const Vec3 gaze_up = quat_from_rvec(up) * Vec3::UnitX();
  EXPECT_GT(gaze_up.z(), 0.0);
}

TEST(Rotation, LogMapOfSmallAndLargeRotations) {
  const Vec3 axis = Vec3(1, 2, -2).normalized();
  for (double angle : {1e-9, 0.3, 2.5}) {
    const Quat q(Eigen::AngleAxisd(angle, axis));
    EXPECT_LT((log_map(q) - angle * axis).norm(), 1e-12);
    EXPECT_LT((log_map(Quat(-q.coeffs())) - angle * axis).norm(), 1e-12);
  }
}
