#include "eyeplant/surrogate/narx_stepper.hpp"

namespace eyeplant {

NarxStepper::NarxStepper(const Vec6& x, double t_ms) : x0_(x), x1_(x), x2_(x), t_ms_(t_ms) {}

const Vec6& NarxStepper::step(const NarxModel& model, const Vec6& u) {
  const Vec6 next = model.predict(x0_, x1_, x2_, u);
  x2_ = x1_;
  x1_ = x0_;
  x0_ = next;
  t_ms_ += model.step_ms;
  return x0_;
}

}  // namespace eyeplant
