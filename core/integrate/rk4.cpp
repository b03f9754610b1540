#include "eyeplant/integrate/rk4.hpp"

namespace eyeplant {

void Rk4Integrator::advance(PlantState& s, const Vec6& u, const Vec3& tau_head) {
  const int n = model_.params().integrator.rk4_substeps;
  const double h = model_.params().integrator.sample_time / n;
  StateVec x = s.to_vector();
  for (int i = 0; i < n; ++i) {
    model_.rhs(x, u, tau_head, k1_, data_);
    tmp_ = x + 0.5 * h * k1_;
    model_.rhs(tmp_, u, tau_head, k2_, data_);
    tmp_ = x + 0.5 * h * k2_;
    model_.rhs(tmp_, u, tau_head, k3_, data_);
    tmp_ = x + h * k3_;
    model_.rhs(tmp_, u, tau_head, k4_, data_);
    x += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
  }
  evaluations_ += 4L * n;
  s = PlantState::from_vector(x);
  s.normalize();
}

}  // namespace eyeplant
