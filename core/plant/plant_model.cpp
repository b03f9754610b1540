#include "eyeplant/plant/plant_model.hpp"

#include <algorithm>

#include "eyeplant/plant/cable_path.hpp"
#include "eyeplant/plant/plant_validation.hpp"
#include "eyeplant/plant/pulley.hpp"

namespace eyeplant {

namespace {
// q (x) (0, w): quaternion kinematics q' = 1/2 q (x) (0, w), w in the body frame.
inline void quat_rate(const double* q, const Vec3& w, double* qdot) {
  qdot[0] = -0.5 * (q[1] * w.x() + q[2] * w.y() + q[3] * w.z());
  qdot[1] = 0.5 * (q[0] * w.x() + q[2] * w.z() - q[3] * w.y());
  qdot[2] = 0.5 * (q[0] * w.y() + q[3] * w.x() - q[1] * w.z());
  qdot[3] = 0.5 * (q[0] * w.z() + q[1] * w.y() - q[2] * w.x());
}

// Rotation matrix of a quaternion that an integrator stage may have left slightly off unit length.
inline Mat3 rotation(const double* q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double s = 2.0 / (w * w + x * x + y * y + z * z);
  Mat3 r;
  r << 1 - s * (y * y + z * z), s * (x * y - w * z), s * (x * z + w * y), s * (x * y + w * z), 1 - s * (x * x + z * z),
      s * (y * z - w * x), s * (x * z - w * y), s * (y * z + w * x), 1 - s * (x * x + y * y);
  return r;
}
}  // namespace

PlantModel::PlantModel(const PlantParams& params) : params_(params) {
  validate_plant_params(params_);
  for (int m = 0; m < kCables; ++m) stiffness_per_length_[m] = params_.cable_stiffness / params_.cables[m].rest_length;
  inv_inertia_ = params_.inertia.cwiseInverse();
  inv_head_inertia_ = params_.head.inertia.cwiseInverse();
}

CableEval PlantModel::eval_cable(int m, const Mat3& r_he, double u_m, const Vec3& eye_insertion,
                                 const Vec3& head_insertion) const {
  // 003 eq. 3.1; straight (002 eq. S4) or wrapped around the globe (plant/cable_path.hpp), to the head point or
  // to the rectus's pulley (plant/pulley.hpp) and on from there
  const bool pulley = params_.pulleys.enabled && m < kRecti;
  const Vec3 end = pulley ? pulley_point(r_he, params_.pulleys.position[m], params_.pulleys.fraction) : head_insertion;
  const CablePath path = cable_path(r_he * eye_insertion, end, params_.cable_wrapping);
  const double beyond = pulley ? (head_insertion - end).norm() : 0.0;  // pulley -> head point
  CableEval c;
  c.leaves = path.leaves;
  c.direction = path.direction;
  // 002 eq. S4 with absolute motor angles: the pretension r_sp u_0 of eq. S5 is part of u.
  c.length = path.length + beyond + params_.spindle_radius * u_m;
  c.tension = stiffness_per_length_[m] * (c.length - params_.cables[m].rest_length);  // 002 eq. S5
  if (c.tension < 0.0) {  // a cable cannot push: it goes slack
    c.tension = 0.0;
    c.slack = true;
  }
  return c;
}

void PlantModel::eval_cables(const Mat3& r_he, const Vec6& u, PlantData& d) const {
  d.elastic_torque.setZero();
  d.slack_mask = 0;
  for (int m = 0; m < kCables; ++m) {
    const CableParams& p = params_.cables[m];
    const CableEval c = eval_cable(m, r_he, u(m), p.eye_insertion, p.head_insertion);
    d.insertion[m] = c.leaves;
    d.direction[m] = c.direction;
    d.length(m) = c.length;
    d.tension(m) = c.tension;
    if (c.slack) d.slack_mask = static_cast<std::uint8_t>(d.slack_mask | (1u << m));
    d.elastic_torque +=
        c.leaves.cross(c.tension * c.direction);  // 002 eq. S3 (at T where a cable wraps; towards a pulley)
  }
}

void PlantModel::rhs(const StateVec& x, const Vec6& u, const Vec3& tau_head, StateVec& xdot, PlantData& d) const {
  const Mat3 r_he = rotation(x.data());
  const Vec3 w_e = x.segment<3>(4);
  const bool head = has_head();
  const Vec3 w_h = head ? Vec3(x.segment<3>(11)) : Vec3::Zero();
  const Vec3 w_rel = head ? Vec3(w_e - r_he.transpose() * w_h) : w_e;  // eye relative to head, eye frame

  eval_cables(r_he, u, d);
  // 002 eq. S2 / 003 eqs. 3.8-3.9: elastic torque brought into the eye frame, damping on the relative velocity.
  d.eye_torque_body = r_he.transpose() * d.elastic_torque - params_.damping.cwiseProduct(w_rel);
  // 002 eq. S1 / 003 eq. 3.22: I dw/dt = tau - w x I w, in the eye (body) frame.
  const Vec3 iw = params_.inertia.cwiseProduct(w_e);
  xdot.segment<3>(4) = inv_inertia_.cwiseProduct(d.eye_torque_body - w_e.cross(iw));
  quat_rate(x.data(), w_rel, xdot.data());  // 003 eq. 3.20, relative to the head

  if (!head) {
    xdot.tail<7>().setZero();
    d.head_torque.setZero();
    return;
  }
  const double* qh = x.data() + 7;
  const Quat q_wh = Quat(qh[0], qh[1], qh[2], qh[3]).normalized();  // log map needs a unit quaternion
  // 003 eqs. 3.11-3.14: reaction of the eye, neck damping, neck spring on log(R_wh), external torque.
  d.head_torque = -(r_he * d.eye_torque_body) - params_.head.neck_damping.cwiseProduct(w_h) -
                  params_.head.neck_stiffness.cwiseProduct(log_map(q_wh)) + tau_head;
  const Vec3 ihw = params_.head.inertia.cwiseProduct(w_h);
  xdot.segment<3>(11) = inv_head_inertia_.cwiseProduct(d.head_torque - w_h.cross(ihw));  // 003 eq. 3.23
  quat_rate(qh, w_h, xdot.data() + 7);                                                   // 003 eq. 3.21
}

double PlantModel::energy(const PlantState& s, const Vec6& u, PlantData& d) const {
  eval_cables(s.eye_in_head.toRotationMatrix(), u, d);
  double e = 0.5 * s.eye_omega_body.dot(params_.inertia.cwiseProduct(s.eye_omega_body));
  for (int m = 0; m < kCables; ++m) {
    const double stretch = std::max(0.0, d.length(m) - params_.cables[m].rest_length);
    e += 0.5 * stiffness_per_length_[m] * stretch * stretch;
  }
  if (has_head()) {
    const Vec3 rho = log_map(s.head_in_world);
    e += 0.5 * s.head_omega_body.dot(params_.head.inertia.cwiseProduct(s.head_omega_body));
    e += 0.5 * rho.dot(params_.head.neck_stiffness.cwiseProduct(rho));
  }
  return e;
}

Vec3 PlantModel::angular_momentum(const PlantState& s) const {
  const Quat q_we = s.head_in_world * s.eye_in_head;
  Vec3 l = q_we * params_.inertia.cwiseProduct(s.eye_omega_body);
  if (has_head()) l += s.head_in_world * params_.head.inertia.cwiseProduct(s.head_omega_body);
  return l;
}

}  // namespace eyeplant
