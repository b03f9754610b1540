// The eye plant of 002 eqs. S1-S5 (eye only) and 003 eqs. 3.1-3.23 (eye on a head on a neck).
// PlantModel is immutable and shared by every thread; PlantData holds the temporaries of one evaluation.
#pragma once

#include <cstdint>

#include "eyeplant/plant/plant_params.hpp"
#include "eyeplant/plant/plant_state.hpp"

namespace eyeplant {

// Everything one evaluation of the cables and torques leaves behind (head-frame vectors).
struct PlantData {
  std::array<Vec3, kCables> insertion;  // Q_m(r), head frame (003 eq. 3.1)
  std::array<Vec3, kCables> direction;  // unit vector from Q_m towards P_m (phi_m of 002 eq. S5)
  Vec6 length = Vec6::Zero();           // l_m of 002 eq. S4 (m)
  Vec6 tension = Vec6::Zero();          // N, never negative
  std::uint8_t slack_mask = 0;          // bit m set: cable m would push, its tension is clamped to zero
  Vec3 elastic_torque = Vec3::Zero();   // sum_m Q_m x f_m, head frame (002 eqs. S2-S3)
  Vec3 eye_torque_body = Vec3::Zero();  // elastic + damping torque on the eye, eye frame (003 eq. 3.9)
  Vec3 head_torque = Vec3::Zero();      // total torque on the head, head frame (003 eq. 3.14)
};

// One cable's share of eval_cables: where it leaves the globe, its direction from there, its length and tension.
struct CableEval {
  Vec3 leaves = Vec3::Zero(), direction = Vec3::Zero();  // head frame
  double length = 0.0, tension = 0.0;                    // m, N (never negative)
  bool slack = false;                                    // it would push: its tension is clamped to zero
};

class PlantModel {
 public:
  // Throws std::invalid_argument with a sentence naming the field when params are meaningless.
  explicit PlantModel(const PlantParams& params);

  const PlantParams& params() const { return params_; }
  bool has_head() const { return params_.head.enabled; }
  // Number of state entries the integrators advance (kEyeDim without the head, kStateDim with it).
  int state_dim() const { return has_head() ? kStateDim : kEyeDim; }

  // 002 eqs. S3-S5 at the eye orientation r_he (rotation matrix of the eye in the head) and motor
  // angles u (absolute, rad). Fills insertion, direction, length, tension, slack_mask, elastic_torque.
  void eval_cables(const Mat3& r_he, const Vec6& u, PlantData& data) const;
  // Cable m of eval_cables under its motor angle u_m, with the insertions given (eval_cables gives the params'; the
  // identification's sensitivities moved ones); its stiffness and rest length are the params'.
  CableEval eval_cable(int m, const Mat3& r_he, double u_m, const Vec3& eye_insertion,
                       const Vec3& head_insertion) const;

  // Time derivative of the flat state (002 eq. S1, 003 eqs. 3.20-3.23) under motor angles u and
  // the external head torque tau_head (003 eq. 3.15, N m, head frame; ignored without the head).
  void rhs(const StateVec& x, const Vec6& u, const Vec3& tau_head, StateVec& xdot, PlantData& data) const;

  // Kinetic energy of eye (and head) plus the elastic energy stored in the cables (and the neck), J.
  double energy(const PlantState& s, const Vec6& u, PlantData& data) const;
  // Total angular momentum of eye and head about the common centre, world frame (kg m^2 / s).
  Vec3 angular_momentum(const PlantState& s) const;

 private:
  PlantParams params_;
  std::array<double, kCables> stiffness_per_length_;  // k / l0_m (N / m)
  Vec3 inv_inertia_;
  Vec3 inv_head_inertia_;
};

}  // namespace eyeplant
