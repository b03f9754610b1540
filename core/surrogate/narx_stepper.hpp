// The surrogate stepped one 3 ms step at a time on its own predictions (002 eq. S11 in free run), as a step
// session does: the history x_k, x_{k-1}, x_{k-2} kept between calls. A stepper belongs to one caller; the
// model is shared.
#pragma once

#include "eyeplant/surrogate/narx.hpp"

namespace eyeplant {

class NarxStepper {
 public:
  // At rest at the state x (the history repeated), at time t_ms.
  explicit NarxStepper(const Vec6& x, double t_ms = 0.0);
  // x_{k+1} under the command u held over the step; the history moves on.
  const Vec6& step(const NarxModel& model, const Vec6& u);
  const Vec6& state() const { return x0_; }
  double t_ms() const { return t_ms_; }

 private:
  Vec6 x0_, x1_, x2_;
  double t_ms_;
};

}  // namespace eyeplant
