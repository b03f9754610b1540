// The head on the neck (003 eqs. 3.11-3.23): the eye's torques react on the head, and the head carries the eye.
#include <gtest/gtest.h>

#include "eyeplant/integrate/cvode.hpp"
#include "eyeplant/sim/simulation.hpp"
#include "plant_helpers.hpp"

using namespace eyeplant;
using eyeplant::test::rest_orientation;

namespace {
PlantParams head_params() {
  PlantParams p = default_plant_params();
  p.head.enabled = true;
  p.integrator.kind = IntegratorKind::Cvode;
  p.integrator.cvode_rtol = 1e-11;
  p.integrator.cvode_atol = 1e-13;
  return p;
}

std::vector<Vec6> rightward_step() {
  std::vector<Vec6> u(300, Vec6::Constant(2.0));
  for (std::size_t k = 10; k < u.size(); ++k) {
    u[k](LR) = k < 50 ? 3.0 : 2.5;
    u[k](MR) = k < 50 ? 0.5 : 1.5;
  }
  return u;
}
}  // namespace

TEST(Head, FreeHeadAndEyeConserveTotalAngularMomentum) {
  // With the neck spring and damping removed and no head torque, cable and eye-damping torques are
  // internal: what the eye gains the head loses (Newton's third law, 003 eq. 3.11).
  PlantParams p = head_params();
  p.head.neck_stiffness = Vec3::Zero();
  p.head.neck_damping = Vec3::Zero();
  const PlantModel model(p);
  CvodeIntegrator cvode(model);
  PlantState s;
  double peak_eye = 0.0;
  for (const Vec6& u : rightward_step()) {
    cvode.advance(s, u, Vec3::Zero());
    const Vec3 l = model.angular_momentum(s);
    const double eye_momentum = (p.inertia.cwiseProduct(s.eye_omega_body)).norm();
    peak_eye = std::max(peak_eye, eye_momentum);
    ASSERT_LT(l.norm(), 1e-8 * std::max(peak_eye, 1e-6));
  }
  EXPECT_GT(peak_eye, 1e-3);                         // the eye made a real movement
  EXPECT_GT(rotation_angle(s.head_in_world), 1e-6);  // and the head turned the other way
}

TEST(Head, HeadReactsToTheEyeButBarely) {
  const PlantModel model(head_params());
  CvodeIntegrator cvode(model);
  const Trajectory traj = simulate(cvode, PlantState::at_rest(Vec3::Zero()), rightward_step());
  ASSERT_TRUE(traj.ok()) << traj.message;
  double eye_peak = 0.0, head_peak = 0.0, eye_turn = 0.0;
  std::size_t k_peak = 0;
  for (std::size_t k = 0; k < traj.samples.size(); ++k) {
    const double w = traj.samples[k].omega.norm();
    if (w > eye_peak) eye_peak = w, k_peak = k;
    head_peak = std::max(head_peak, 2.0 * std::atan(traj.samples[k].head_r.norm()) * kDegPerRad);
    eye_turn = std::max(eye_turn, 2.0 * std::atan(traj.samples[k].r.norm()) * kDegPerRad);
  }
  // 003 Fig. 6.6: the head barely moves. A free head would turn by at most the eye's turn times the
  // inertia ratio (momentum exchange); the neck spring and damping only hold it back further.
  const PlantParams& p = model.params();
  EXPECT_GT(head_peak, 1e-6);
  EXPECT_LT(head_peak, eye_turn * p.inertia.maxCoeff() / p.head.inertia.minCoeff());
  // The eye turns rightward (azimuth up), the head leftward (head r_z > 0) while the eye accelerates.
  EXPECT_GT(azimuth_deg(traj.samples.back().r), 5.0);
  EXPECT_GT(traj.samples[k_peak].head_r.z(), 0.0);
}

TEST(Head, HeadTorqueTurnsTheHeadAndCarriesTheEye) {
  const PlantModel model(head_params());
  const Vec6 u = Vec6::Constant(2.0);
  const Vec3 rest = rest_orientation(model, u);
  CvodeIntegrator cvode(model);
  const std::vector<Vec6> hold(600, u);
  const std::vector<Vec3> tau(600, Vec3(0.0, 0.0, 2.0));  // 2 N m leftward about z
  const Trajectory traj = simulate(cvode, PlantState::at_rest(rest), hold, tau);
  ASSERT_TRUE(traj.ok()) << traj.message;
  const Sample& end = traj.samples.back();
  const double head_deg = 2.0 * std::atan(end.head_r.z()) * kDegPerRad;
  EXPECT_GT(head_deg, 1.0);  // the head turned left
  // the eye stays near its rest in the head: it is carried along, not left behind
  EXPECT_LT(2.0 * std::atan((end.r - rest).norm()) * kDegPerRad, 0.1 * head_deg);
}
