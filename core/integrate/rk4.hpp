// The fast path: classical fixed-step Runge-Kutta 4, rk4_substeps steps per sample.
#pragma once

#include "eyeplant/integrate/integrator.hpp"

namespace eyeplant {

class Rk4Integrator final : public Integrator {
 public:
  explicit Rk4Integrator(const PlantModel& model) : model_(model) {}
  void advance(PlantState& s, const Vec6& u, const Vec3& tau_head) override;
  const PlantModel& model() const override { return model_; }
  long rhs_evaluations() const override { return evaluations_; }

 private:
  const PlantModel& model_;
  PlantData data_;
  StateVec k1_, k2_, k3_, k4_, tmp_;
  long evaluations_ = 0;
};

}  // namespace eyeplant
