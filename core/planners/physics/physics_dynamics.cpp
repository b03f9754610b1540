#include "planners/physics/physics_dynamics.hpp"

#include <cmath>
#include <vector>

#include "linearize/rk4_linearization.hpp"
#include "plant/plant_config.hpp"

namespace eyeplant {

namespace {
// The flat states, each substep's stage Jacobians, and the states after the substeps before renormalizing.
struct PhysicsData final : RolloutData {
  std::vector<StateVec> x, pre_norm;  // x_{t+1} = N(pre_norm_t)
  std::vector<Rk4Stage> stages;       // 4 per substep
  int steps = 0;
};

// d y / d x of physics_cost_state (6 x kStateDim)
Eigen::Matrix<double, 6, kStateDim> cost_state_jacobian(const StateVec& x, bool head) {
  Eigen::Matrix<double, 6, kStateDim> h = Eigen::Matrix<double, 6, kStateDim>::Zero();
  const double w = x(0);
  const Vec3 v = x.segment<3>(1), we = x.segment<3>(4);
  h.block<3, 1>(0, 0) = -v / (w * w);  // r = v / w, whichever sign the quaternion has
  h.block<3, 3>(0, 1) = Mat3::Identity() / w;
  const Mat3 r = Quat(x(0), x(1), x(2), x(3)).normalized().toRotationMatrix();
  h.block<3, 4>(3, 0) = -r * skew(we) * local_rotation_of_quaternion(x.data());  // R exp(eta^) w = R w - R w^ eta
  h.block<3, 3>(3, 4) = r;
  if (head) h.block<3, 3>(3, 11) = -Mat3::Identity();
  return h;
}

template <class T>
void grow(std::vector<T>& v, std::size_t n) {
  if (v.size() < n) v.resize(n);
}
}  // namespace

Vec6 physics_cost_state(const StateVec& x) {
  const PlantState s = PlantState::from_vector(x);
  return stacked(s.eye_rvec(), s.eye_omega_head());
}

std::string PhysicsDynamics::identity() const { return "physics of plant " + plant_hash(model_.params()); }

int PhysicsDynamics::step_ms() const {
  return static_cast<int>(std::lround(1e3 * model_.params().integrator.sample_time));
}

std::unique_ptr<RolloutData> PhysicsDynamics::create_data(int max_steps) const {
  auto d = std::make_unique<PhysicsData>();
  d->x.reserve(static_cast<std::size_t>(max_steps) + 1);
  d->pre_norm.reserve(static_cast<std::size_t>(max_steps));
  return d;
}

std::span<const StateVec> PhysicsDynamics::states(const RolloutData& data) {
  const PhysicsData& d = static_cast<const PhysicsData&>(data);
  return {d.x.data(), static_cast<std::size_t>(d.steps + 1)};
}

void PhysicsDynamics::forward(RolloutData& data, const Vec3& start, std::span<const Vec6> u, std::span<Vec6> y,
                              bool keep) const {
  PhysicsData& d = static_cast<PhysicsData&>(data);
  const int steps = static_cast<int>(u.size()), sub = model_.params().integrator.rk4_substeps;
  grow(d.x, static_cast<std::size_t>(steps) + 1);
  grow(d.pre_norm, static_cast<std::size_t>(steps));
  if (keep) grow(d.stages, static_cast<std::size_t>(steps * sub * 4));
  d.steps = steps;
  PlantData pd;
  d.x[0] = PlantState::at_rest(start).to_vector();
  for (int t = 0; t < steps; ++t) {  // the plant's RK4, each stage's Jacobians kept for the adjoint
    const std::span<Rk4Stage> stages =
        keep ? std::span<Rk4Stage>(d.stages).subspan(static_cast<std::size_t>(t * sub * 4),
                                                     static_cast<std::size_t>(sub * 4))
             : std::span<Rk4Stage>();
    d.x[t + 1] = d.x[t];
    rk4_sample(model_, u[t], d.x[t + 1], d.pre_norm[t], stages, pd);
  }
  for (int t = 0; t <= steps; ++t) y[t] = physics_cost_state(d.x[t]);
}

void PhysicsDynamics::backward(RolloutData& data, std::span<const Vec6> dy, std::span<Vec6> du) const {
  PhysicsData& d = static_cast<PhysicsData&>(data);
  const int steps = d.steps, sub = model_.params().integrator.rk4_substeps;
  const double h = model_.params().integrator.sample_time / sub;
  const bool head = model_.has_head();
  // the discrete adjoint, sample by sample from the last
  StateVec lambda = cost_state_jacobian(d.x[steps], head).transpose() * dy[steps];
  for (int t = steps - 1; t >= 0; --t) {
    lambda = normalization_adjoint(d.pre_norm[t], lambda);
    Vec6 gu = Vec6::Zero();
    for (int j = sub - 1; j >= 0; --j) {
      const Rk4Stage* st = &d.stages[static_cast<std::size_t>((t * sub + j) * 4)];
      const StateVec gk4 = (h / 6.0) * lambda, ga4 = st[3].a.transpose() * gk4;
      const StateVec gk3 = (h / 3.0) * lambda + h * ga4, ga3 = st[2].a.transpose() * gk3;
      const StateVec gk2 = (h / 3.0) * lambda + 0.5 * h * ga3, ga2 = st[1].a.transpose() * gk2;
      const StateVec gk1 = (h / 6.0) * lambda + 0.5 * h * ga2, ga1 = st[0].a.transpose() * gk1;
      gu +=
          st[3].b.transpose() * gk4 + st[2].b.transpose() * gk3 + st[1].b.transpose() * gk2 + st[0].b.transpose() * gk1;
      lambda += ga1 + ga2 + ga3 + ga4;
    }
    if (static_cast<std::size_t>(t) < du.size())
      du[t] += gu;  // after K the commands are the goal's pretension, no variable
    if (t > 0) lambda += cost_state_jacobian(d.x[t], head).transpose() * dy[t];
  }
}

}  // namespace eyeplant
