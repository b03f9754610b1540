#include "eyeplant/linearize/rk4_linearization.hpp"

namespace eyeplant {

void rk4_sample(const PlantModel& model, const Vec6& u, StateVec& x, StateVec& pre_norm, std::span<Rk4Stage> stages,
                PlantData& pd) {
  const int sub = model.params().integrator.rk4_substeps;
  const double h = model.params().integrator.sample_time / sub;
  StateVec k[4], a;
  for (int j = 0; j < sub; ++j) {
    for (int i = 0; i < 4; ++i) {
      a = i == 0 ? x : StateVec(x + kRk4Shift[i] * h * k[i - 1]);
      model.rhs(a, u, Vec3::Zero(), k[i], pd);
      if (!stages.empty()) {
        Rk4Stage& st = stages[static_cast<std::size_t>(4 * j + i)];
        st.at = a;
        rhs_jacobians(model, a, u, st.a, st.b);
      }
    }
    x += (h / 6.0) * (k[0] + 2.0 * k[1] + 2.0 * k[2] + k[3]);
  }
  pre_norm = x;
  x.segment<4>(0).normalize();
  x.segment<4>(7).normalize();
}

StateVec normalization_adjoint(const StateVec& pre, StateVec lambda) {
  normalization_tangent(pre, lambda);  // (I - q_hat q_hat') / |q| is symmetric
  return lambda;
}

}  // namespace eyeplant
