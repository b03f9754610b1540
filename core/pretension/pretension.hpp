// Pretension (000 eq. 28, 003 section 5.2 "solver-based approach"): the minimum-norm absolute motor
// angles that hold the eye at rest at a given orientation, every cable above the tension floor and each
// antagonist pair (MR-LR, IR-SR, IO-SO) summing to at least 2 theta.
#pragma once

#include <stdexcept>

#include "eyeplant/plant/plant_model.hpp"

namespace eyeplant {

struct PretensionOptions {
  double theta = 2.0;          // rad: the pair-sum bound u_ag + u_ant >= 2 theta (000: ~2 rad)
  double torque_tol = 1e-9;    // N m: largest residual elastic torque accepted after the solve
  int max_evaluations = 2000;  // NLopt SLSQP evaluations
};

struct Pretension {
  Vec3 rvec = Vec3::Zero();  // the orientation held (half-radians)
  Vec6 u = Vec6::Zero();     // motor angles (rad), order IR MR SR LR IO SO
  Vec6 tension = Vec6::Zero();
  Vec3 residual_torque = Vec3::Zero();  // elastic torque left at rest (N m), head frame
  int evaluations = 0;
};

// The orientation cannot be held within the constraints; the message says which one failed.
class PretensionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::array<std::array<int, 2>, 3> kAntagonistPairs = {{{MR, LR}, {IR, SR}, {IO, SO}}};

class PretensionSolver {
 public:
  explicit PretensionSolver(const PlantModel& model, PretensionOptions options = {});
  const PretensionOptions& options() const { return options_; }
  const PlantModel& model() const { return model_; }

  // Solves at rotation vector r (any torsion). `warm` seeds the solve (e.g. from the equilibrium map).
  // Checks torque, tension floor and pair sums itself after NLopt returns; throws PretensionError.
  Pretension solve(const Vec3& r, const Vec6* warm = nullptr) const;

 private:
  const PlantModel& model_;
  PretensionOptions options_;
};

}  // namespace eyeplant
