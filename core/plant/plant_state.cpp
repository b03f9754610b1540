#include "eyeplant/plant/plant_state.hpp"

namespace eyeplant {

PlantState PlantState::at_rest(const Vec3& r) {
  PlantState s;
  s.eye_in_head = quat_from_rvec(r);
  return s;
}

Vec3 PlantState::eye_omega_head() const {
  const Mat3 r_he = eye_in_head.toRotationMatrix();
  // relative angular velocity in the eye frame, then rotated into the head frame
  return r_he * (eye_omega_body - r_he.transpose() * head_omega_body);
}

StateVec PlantState::to_vector() const {
  StateVec x;
  x << eye_in_head.w(), eye_in_head.vec(), eye_omega_body, head_in_world.w(), head_in_world.vec(), head_omega_body;
  return x;
}

PlantState PlantState::from_vector(const StateVec& x) {
  PlantState s;
  s.eye_in_head = Quat(x(0), x(1), x(2), x(3));
  s.eye_omega_body = x.segment<3>(4);
  s.head_in_world = Quat(x(7), x(8), x(9), x(10));
  s.head_omega_body = x.segment<3>(11);
  return s;
}

void PlantState::normalize() {
  eye_in_head.normalize();
  head_in_world.normalize();
}

}  // namespace eyeplant
