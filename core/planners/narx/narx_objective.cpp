#include "planners/narx/narx_objective.hpp"

#include <cmath>
#include <vector>

namespace eyeplant {

Vec6 narx_command(const NarxSaccadeProblem& p, const double* mu, int k) {
  const int n = static_cast<int>(p.phi.rows());
  Vec6 u;
  for (int c = 0; c < kCables; ++c) u(c) = p.phi.col(k).dot(Eigen::Map<const Eigen::VectorXd>(mu + c * n, n));
  return u;
}

Costs narx_saccade_costs(NarxSaccadeProblem& p, const double* mu, double* grad) {
  const CostWeights& w = *p.w;
  const int k = p.k_steps, steps = k + w.window, n = static_cast<int>(p.phi.rows());
  NarxRollout& r = *p.rollout;
  for (int lag = 0; lag < kNarxLags; ++lag) r.history(lag).col(0) = p.x_start;  // resting history repeated
  Costs c;
  Vec6 prev = p.u_start;
  for (int t = 0; t < steps; ++t) {
    const Vec6 u = t <= k ? narx_command(p, mu, t) : p.u_goal;
    r.command(t).col(0) = u;
    if (t <= k) c.energy += (u - prev).squaredNorm();  // 002 eq. S9, from u_{-1} = u_start
    prev = u;
  }
  r.forward(*p.net, steps);
  for (int t = 1; t <= w.window; ++t) c.accuracy += (p.x_goal - r.state(k + t).col(0)).squaredNorm();  // eq. S8
  c.last_input = (narx_command(p, mu, k) - p.u_goal).squaredNorm();  // 003 eq. 5.13
  c.duration = duration_cost(p.net->step_ms * k, w.beta);      // eq. S7
  c.total = w.duration * c.duration + w.accuracy * c.accuracy + w.energy * c.energy + w.last_input * c.last_input;
  if (!grad) return c;

  r.zero_state_gradients(steps);
  for (int t = 1; t <= w.window; ++t) r.state_gradient(k + t).col(0) = 2.0 * w.accuracy * (r.state(k + t).col(0) - p.x_goal);
  r.backward(*p.net, steps, nullptr);
  // dJ/du_k: through the surrogate, plus the energy and last-input terms.
  for (int t = 0; t <= k; ++t) {
    Vec6 g = r.command_gradient(t).col(0);
    const Vec6 u = r.command(t).col(0);
    const Vec6 before = t == 0 ? p.u_start : Vec6(r.command(t - 1).col(0));
    g += 2.0 * w.energy * (u - before);
    if (t < k) g -= 2.0 * w.energy * (Vec6(r.command(t + 1).col(0)) - u);
    if (t == k) g += 2.0 * w.last_input * (u - p.u_goal);
    p.grad_u.segment(6 * t, 6) = g;
  }
  for (int ch = 0; ch < kCables; ++ch)
    for (int i = 0; i < n; ++i) {
      double s = 0.0;
      for (int t = 0; t <= k; ++t) s += p.grad_u(6 * t + ch) * p.phi(i, t);
      grad[ch * n + i] = s;
    }
  return c;
}

double narx_saccade_objective(unsigned n, const double* mu, double* grad, void* data) {
  NarxSaccadeProblem& p = *static_cast<NarxSaccadeProblem*>(data);
  ++p.evaluations;
  if (!grad || !p.finite_differences) return narx_saccade_costs(p, mu, grad).total;
  // The seeds' recipe: forward differences, one extra rollout per variable.
  std::vector<double> x(mu, mu + n);
  const double f0 = narx_saccade_costs(p, mu, nullptr).total;
  for (unsigned i = 0; i < n; ++i) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[i]));
    x[i] += h;
    grad[i] = (narx_saccade_costs(p, x.data(), nullptr).total - f0) / h;
    x[i] = mu[i];
  }
  return f0;
}

}  // namespace eyeplant
