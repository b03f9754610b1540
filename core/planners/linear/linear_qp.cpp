#include "planners/linear/linear_qp.hpp"

#include "common/rotation.hpp"
#include "linearize/linearization.hpp"
#include "planners/basis.hpp"

namespace eyeplant {

namespace {
using Mat6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
}

LinearSaccade linearized_saccade(const PlantModel& model, const Vec3& start, const Vec3& goal, const Vec6& u_start, const Vec6& u_goal) {
  Equilibrium eq;
  eq.eye_in_head = quat_from_rvec(start);
  eq.u = u_start;
  PlantParams eye_only = model.params();
  eye_only.head.enabled = false;
  const PlantModel eye_model(eye_only);
  const LinearPlant lp = discretize(linearize(eye_model, eq), model.params().integrator.sample_time);
  LinearSaccade s{lp.A, lp.B, u_start, u_goal, Vec6::Zero()};
  s.xi_goal.head<3>() = log_map(eq.eye_in_head.conjugate() * quat_from_rvec(goal));
  return s;
}

std::vector<Vec6> basis_commands(const Eigen::MatrixXd& phi, const Eigen::VectorXd& mu) {
  const Eigen::Index n = phi.rows();
  std::vector<Vec6> u(phi.cols());
  for (Eigen::Index t = 0; t < phi.cols(); ++t)
    for (int ch = 0; ch < kCables; ++ch) u[t](ch) = phi.col(t).dot(mu.segment(ch * n, n));
  return u;
}

Costs evaluate_linear(const LinearSaccade& s, const std::vector<Vec6>& u, const CostWeights& w, int d, Vec6* xi_end) {
  Costs c;
  Vec6 xi = Vec6::Zero(), xi_d = Vec6::Zero(), prev = s.u_start;
  for (int t = 0; t < d + w.window; ++t) {
    const Vec6 ut = t <= d ? u[t] : s.u_goal;
    if (t <= d) c.energy += (ut - prev).squaredNorm();  // 000 eq. 22, from u_{-1} = u_start
    prev = ut;
    xi = s.ad * xi + s.bd * (ut - s.u_start);           // xi_{t+1}
    if (t + 1 == d) xi_d = xi;
    if (t + 1 == d + 1) c.equilibrium = (w.accuracy_scale * (xi - xi_d)).squaredNorm();  // 003 eq. 5.12
    if (t + 1 > d) c.accuracy += (w.accuracy_scale * (s.xi_goal - xi)).squaredNorm();   // 000 eq. 21
  }
  c.last_input = (u[d] - s.u_goal).squaredNorm();  // 003 eq. 5.13
  c.duration = duration_cost(d, w.beta);           // 000 eq. 20
  c.total = w.duration * c.duration + w.accuracy * c.accuracy + w.energy * c.energy + w.equilibrium * c.equilibrium +
            w.last_input * c.last_input;
  if (xi_end) *xi_end = xi;
  return c;
}

LinearQp assemble_linear_qp(const LinearSaccade& s, const CostWeights& w, int d) {
  LinearQp qp;
  qp.duration_ms = d;
  const int nb = basis_size(d);
  qp.phi = gaussian_basis(d, nb);
  const Eigen::Index n = kCables * nb;
  qp.h = Eigen::MatrixXd::Zero(n, n);
  qp.g = Eigen::VectorXd::Zero(n);
  const double s2 = w.accuracy_scale * w.accuracy_scale;
  auto add_residual = [&](const Mat6X& gm, const Vec6& r, double weight) {  // weight |gm mu + r|^2
    qp.h.noalias() += 2.0 * weight * gm.transpose() * gm;
    qp.g.noalias() += 2.0 * weight * gm.transpose() * r;
    qp.constant += weight * r.squaredNorm();
  };
  // xi_t = G_t mu + k_t (000 eq. 23 condensed, 003 eq. 5.3), from xi_0 = 0.
  Mat6X gt = Mat6X::Zero(6, n), g_prev(6, n);
  Vec6 kt = Vec6::Zero(), k_prev;
  for (int t = 0; t < d + w.window; ++t) {
    g_prev = gt;
    k_prev = kt;
    gt = s.ad * g_prev;
    kt = s.ad * k_prev;
    if (t <= d) {
      for (int ch = 0; ch < kCables; ++ch)
        for (int i = 0; i < nb; ++i) gt.col(ch * nb + i).noalias() += s.bd.col(ch) * qp.phi(i, t);
      kt -= s.bd * s.u_start;
    } else {
      kt += s.bd * (s.u_goal - s.u_start);
    }
    if (t + 1 == d + 1) add_residual(gt - g_prev, kt - k_prev, s2 * w.equilibrium);  // 003 eq. 5.12
    if (t + 1 > d) add_residual(gt, kt - s.xi_goal, s2 * w.accuracy);                // 000 eq. 21
  }
  // 000 eq. 22 (from u_{-1} = u_start) and 003 eq. 5.13, channel by channel on the basis.
  const Eigen::VectorXd first = qp.phi.col(0), last = qp.phi.col(d);
  Eigen::MatrixXd energy = first * first.transpose();
  for (int t = 1; t <= d; ++t) {
    const Eigen::VectorXd diff = qp.phi.col(t) - qp.phi.col(t - 1);
    energy.noalias() += diff * diff.transpose();
  }
  for (int ch = 0; ch < kCables; ++ch) {
    auto hc = qp.h.block(ch * nb, ch * nb, nb, nb);
    auto gc = qp.g.segment(ch * nb, nb);
    hc.noalias() += 2.0 * w.energy * energy + 2.0 * w.last_input * last * last.transpose();
    gc.noalias() -= 2.0 * (w.energy * s.u_start(ch) * first + w.last_input * s.u_goal(ch) * last);
    qp.constant += w.energy * s.u_start(ch) * s.u_start(ch) + w.last_input * s.u_goal(ch) * s.u_goal(ch);
  }
  return qp;
}

}  // namespace eyeplant
