// The plant's state (003 eq. 3.18, in quaternions): the eye's orientation in the head, the eye's
// absolute angular velocity in the eye frame, and the head's orientation and angular velocity.
#pragma once

#include "eyeplant/common/rotation.hpp"
#include "eyeplant/common/types.hpp"

namespace eyeplant {

// Flat layout used by the integrators: [q_he (w,x,y,z), w_e (3), q_wh (w,x,y,z), w_h (3)].
// Without the head only the first kEyeDim entries move.
inline constexpr int kEyeDim = 7;
inline constexpr int kStateDim = 14;
using StateVec = Eigen::Matrix<double, kStateDim, 1>;

struct PlantState {
  Quat eye_in_head = Quat::Identity();    // q_he
  Vec3 eye_omega_body = Vec3::Zero();     // absolute angular velocity of the eye, eye frame (rad/s)
  Quat head_in_world = Quat::Identity();  // q_wh
  Vec3 head_omega_body = Vec3::Zero();    // angular velocity of the head, head frame (rad/s)

  // At rest at the rotation vector r (half-radians), head at primary position.
  static PlantState at_rest(const Vec3& r);

  // Eye in head, as the seeds expose it (001 eq. 2): rotation vector and head-frame angular velocity
  // of the eye relative to the head.
  Vec3 eye_rvec() const { return rvec_from_quat(eye_in_head); }
  Vec3 eye_omega_head() const;
  Vec3 head_rvec() const { return rvec_from_quat(head_in_world); }

  StateVec to_vector() const;
  static PlantState from_vector(const StateVec& x);
  void normalize();
};

}  // namespace eyeplant
