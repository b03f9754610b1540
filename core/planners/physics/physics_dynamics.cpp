#include "eyeplant/planners/physics/physics_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "eyeplant/linearize/rk4_linearization.hpp"
#include "eyeplant/planners/basis.hpp"
#include "eyeplant/plant/plant_config.hpp"

namespace eyeplant {

namespace {
using FlatSensitivity = Eigen::Matrix<double, kStateDim, Eigen::Dynamic>;

// The flat states, each substep's stage Jacobians, the states after the substeps before renormalizing, and the
// forward sensitivities' dx_t/dmu (two, for t and t + 1; as many columns as the longest basis needs).
struct PhysicsData final : RolloutData {
  std::vector<StateVec> x, pre_norm;  // x_{t+1} = N(pre_norm_t)
  std::vector<Rk4Stage> stages;       // 4 per substep
  FlatSensitivity s, next;
  int steps = 0;
};

// One sample's linearization before the renormalization, T = [Phi Psi] = d pre_norm_t / d(x_t, u_t): RK4's stages
// composed from T = [I 0] as identification's sensitivities compose them (identify/trajectory_residuals.cpp),
// dk_i = A_i (T + shift_i h dk_{i-1}) + [0 B_i], T += h sum_i weight_i dk_i. N: the state entries that move.
template <int N>
using SampleLinearization = Eigen::Matrix<double, N, N + kCables>;

template <int N>
void sample_linearization(std::span<const Rk4Stage> stages, double h, SampleLinearization<N>& t) {
  SampleLinearization<N> dk[4], at;
  t.setZero();
  t.template leftCols<N>().setIdentity();
  for (std::size_t j = 0; j < stages.size(); j += 4) {
    for (int i = 0; i < 4; ++i) {
      const Rk4Stage& st = stages[j + static_cast<std::size_t>(i)];
      at = i == 0 ? t : SampleLinearization<N>(t + (kRk4Shift[i] * h) * dk[i - 1]);
      dk[i].noalias() = st.a.template topLeftCorner<N, N>() * at;
      dk[i].template rightCols<kCables>() += st.b.template topRows<N>();
    }
    t += h * (kRk4Weight[0] * dk[0] + kRk4Weight[1] * dk[1] + kRk4Weight[2] * dk[2] + kRk4Weight[3] * dk[3]);
  }
}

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
  const Eigen::Index columns = kCables * basis_size(max_steps * step_ms());
  d->s.setZero(kStateDim, columns);
  d->next.setZero(kStateDim, columns);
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

namespace {
template <int N>
void sample_linearization_at(const PhysicsData& d, int k, int sub, double h, SampleLinearization<N>& t) {
  sample_linearization<N>(std::span<const Rk4Stage>(d.stages).subspan(static_cast<std::size_t>(k * sub * 4),
                                                                      static_cast<std::size_t>(sub * 4)),
                          h, t);
}

// S_f = dx_f/dmu by reverse accumulation, the states before f being unread: the forward recursion below unrolled,
// S_f = sum_{k<f} P_k Psi_k du_k/dmu with P_k = M_{k+1} dN_k, M_k = P_k Phi_k from M_f = I; an N x N product per
// sample where the forward recursion carries N x 6n (dN is symmetric, so M' is what is carried: dN M').
template <int N>
void reverse_sensitivity(const PhysicsData& d, const Eigen::MatrixXd& phi, int f, int sub, double h,
                         FlatSensitivity& s) {
  const Eigen::Index n = phi.rows();
  Eigen::Matrix<double, kStateDim, N> mt = Eigen::Matrix<double, kStateDim, N>::Zero(), pt;
  mt.template topRows<N>().setIdentity();
  SampleLinearization<N> t;
  for (int k = f - 1; k >= 0; --k) {
    sample_linearization_at<N>(d, k, sub, h, t);
    pt = mt;
    normalization_tangent(d.pre_norm[static_cast<std::size_t>(k)], pt);  // (M_{k+1} dN_k)'
    if (k < phi.cols()) {
      const Eigen::Matrix<double, N, kCables> g =
          pt.template topRows<N>().transpose() * t.template rightCols<kCables>();
      for (int c = 0; c < kCables; ++c)
        s.template topRows<N>().middleCols(c * n, n).noalias() += g.col(c) * phi.col(k).transpose();
    }
    mt.template topRows<N>().noalias() = t.template leftCols<N>().transpose() * pt.template topRows<N>();
  }
}

// S_{t+1} = dN (Phi S_t + Psi du_t/dmu) over the rollout (the identification's S_{k+1} = Phi_k S_k + Psi_k) from
// t = first (S_first by reverse accumulation), and dy_t/dmu = dy/dx S_t; du_t(c)/dmu(c n + i) = phi(i, t), so Psi's
// column c spreads over channel c's weights.
template <int N>
void forward_sensitivities(PhysicsData& d, const PlantModel& model, const Eigen::MatrixXd& phi, int first,
                           std::span<StateSensitivity> sy) {
  const Eigen::Index n = phi.rows(), m = kCables * n;
  const int sub = model.params().integrator.rk4_substeps;
  const double h = model.params().integrator.sample_time / sub;
  if (m > d.s.cols()) throw std::logic_error("a basis longer than the physics' sensitivity workspace");
  first = std::clamp(first, 0, d.steps);
  FlatSensitivity *s = &d.s, *next = &d.next;  // S_t and S_{t+1}, swapped after each sample
  s->leftCols(m).setZero();
  next->bottomRows(kStateDim - N).setZero();
  reverse_sensitivity<N>(d, phi, first, sub, h, *s);
  if (first == 0)
    sy[0].setZero();
  else
    sy[static_cast<std::size_t>(first)].noalias() =
        cost_state_jacobian(d.x[static_cast<std::size_t>(first)], N == kStateDim).leftCols<N>() *
        s->topRows<N>().leftCols(m);
  SampleLinearization<N> t;
  for (int k = first; k < d.steps; ++k) {
    sample_linearization_at<N>(d, k, sub, h, t);
    auto top = next->topRows<N>().leftCols(m);
    top.noalias() = t.template leftCols<N>() * s->topRows<N>().leftCols(m);
    if (k < phi.cols())
      for (int c = 0; c < kCables; ++c) top.middleCols(c * n, n).noalias() += t.col(N + c) * phi.col(k).transpose();
    auto full = next->leftCols(m);
    normalization_tangent(d.pre_norm[static_cast<std::size_t>(k)], full);
    std::swap(s, next);
    sy[static_cast<std::size_t>(k + 1)].noalias() =
        cost_state_jacobian(d.x[k + 1], N == kStateDim).leftCols<N>() * s->topRows<N>().leftCols(m);
  }
}
}  // namespace

void PhysicsDynamics::sensitivities(RolloutData& data, const Eigen::MatrixXd& phi, int first,
                                    std::span<StateSensitivity> sy) const {
  PhysicsData& d = static_cast<PhysicsData&>(data);
  if (model_.has_head())
    forward_sensitivities<kStateDim>(d, model_, phi, first, sy);
  else
    forward_sensitivities<kEyeDim>(d, model_, phi, first, sy);
}

}  // namespace eyeplant
