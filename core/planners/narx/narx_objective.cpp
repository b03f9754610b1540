#include "planners/narx/narx_objective.hpp"

#include <cmath>

#include "planners/basis.hpp"
#include "planners/cost_evaluation.hpp"

namespace eyeplant {

void NarxSaccadeProblem::set_duration(int k_steps, int basis_functions) {
  setup.k = k_steps;
  setup.window = w->window;
  setup.step_ms = net->step_ms;
  setup.beta = w->beta;
  setup.state_scale = 1.0;  // the surrogate's own state: rad/2 and rad/s, as the seeds
  phi = gaussian_basis(k_steps, basis_functions);
  const std::size_t steps = static_cast<std::size_t>(k_steps + w->window);
  x.assign(steps + 1, Vec6::Zero());
  dx.assign(steps + 1, Vec6::Zero());
  u.assign(static_cast<std::size_t>(k_steps + 1), Vec6::Zero());
  du.assign(u.size(), Vec6::Zero());
}

Vec6 narx_command(const NarxSaccadeProblem& p, const double* mu, int k) {
  const int n = static_cast<int>(p.phi.rows());
  Vec6 u;
  for (int c = 0; c < kCables; ++c) u(c) = p.phi.col(k).dot(Eigen::Map<const Eigen::VectorXd>(mu + c * n, n));
  return u;
}

Costs narx_saccade_costs(NarxSaccadeProblem& p, const double* mu, double* grad) {
  const int k = p.setup.k, steps = k + p.setup.window;
  NarxRollout& r = *p.rollout;
  for (int lag = 0; lag < kNarxLags; ++lag) r.history(lag).col(0) = p.x_start;  // resting history repeated
  for (int t = 0; t < steps; ++t) {
    const Vec6 u = t <= k ? narx_command(p, mu, t) : p.setup.u_goal;
    r.command(t).col(0) = u;
    if (t <= k) p.u[t] = u;
  }
  r.forward(*p.net, steps);
  for (int t = 0; t <= steps; ++t) p.x[t] = r.state(t).col(0);
  if (!grad) return evaluate_costs(*p.w, p.setup, p.x, p.u);

  for (Vec6& g : p.dx) g.setZero();
  for (Vec6& g : p.du) g.setZero();
  CostGradient g{p.dx, p.du};
  const Costs c = evaluate_costs(*p.w, p.setup, p.x, p.u, &g);
  r.zero_state_gradients(steps);
  for (int t = 1; t <= steps; ++t) r.state_gradient(t).col(0) = p.dx[t];
  r.backward(*p.net, steps, nullptr);
  for (int t = 0; t <= k; ++t) p.du[t] += r.command_gradient(t).col(0);  // through the surrogate
  weights_gradient(p.phi, p.du, grad);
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
