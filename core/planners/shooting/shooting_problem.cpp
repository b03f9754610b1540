#include "eyeplant/planners/shooting/shooting_problem.hpp"

#include <algorithm>
#include <cmath>

#include "eyeplant/planners/basis.hpp"
#include "eyeplant/planners/cost_evaluation.hpp"

namespace eyeplant {

void ShootingProblem::set_duration(int k_steps, int basis_functions) {
  setup.k = k_steps;
  setup.window = w->window;
  setup.step_ms = dynamics->step_ms();
  setup.beta = w->beta;
  setup.state_scale = 1.0;  // the state in rad/2 and rad/s, as the seeds'
  phi = gaussian_basis(k_steps, basis_functions);
  const std::size_t steps = static_cast<std::size_t>(k_steps + w->window);
  u.assign(steps, Vec6::Zero());
  y.assign(steps + 1, Vec6::Zero());
  dy.assign(steps + 1, Vec6::Zero());
  du.assign(static_cast<std::size_t>(k_steps + 1), Vec6::Zero());
  sy.assign(steps + 1, StateSensitivity::Zero(6, kCables * basis_functions));
}

void ShootingProblem::set_commands(const double* mu) {
  for (int t = 0; t < static_cast<int>(u.size()); ++t) u[t] = t <= setup.k ? basis_command(phi, mu, t) : setup.u_goal;
}

Vec6 basis_command(const Eigen::MatrixXd& phi, const double* mu, int k) {
  const int n = static_cast<int>(phi.rows());
  Vec6 u;
  for (int c = 0; c < kCables; ++c) u(c) = phi.col(k).dot(Eigen::Map<const Eigen::VectorXd>(mu + c * n, n));
  return u;
}

Costs rollout_costs(ShootingProblem& p, const double* mu, bool keep) {
  p.set_commands(mu);
  p.dynamics->forward(*p.data, p.start, p.u, p.y, keep);
  const std::span<const Vec6> planned(p.u.data(), static_cast<std::size_t>(p.setup.k + 1));  // the cost's u_0..u_K
  return evaluate_costs(*p.w, p.setup, p.y, planned);
}

namespace {
Costs exact_costs(ShootingProblem& p, const double* mu, double* grad) {
  if (!grad) return rollout_costs(p, mu, false);
  const int k = p.setup.k;
  p.set_commands(mu);
  p.dynamics->forward(*p.data, p.start, p.u, p.y, true);
  const std::span<const Vec6> planned(p.u.data(), static_cast<std::size_t>(k + 1));  // the cost's u_0..u_K
  std::fill(p.dy.begin(), p.dy.end(), Vec6::Zero());
  std::fill(p.du.begin(), p.du.end(), Vec6::Zero());
  CostGradient g{p.dy, p.du};
  const Costs c = evaluate_costs(*p.w, p.setup, p.y, planned, &g);
  p.dynamics->backward(*p.data, p.dy, p.du);  // through the dynamics
  weights_gradient(p.phi, p.du, grad);
  return c;
}
}  // namespace

Costs shooting_costs(ShootingProblem& p, const double* mu, double* grad) {
  if (!grad || !p.finite_differences) return exact_costs(p, mu, grad);
  // The seeds' recipe: forward differences, one extra rollout per variable.
  const Costs c0 = exact_costs(p, mu, nullptr);
  const std::size_t n = static_cast<std::size_t>(kCables * p.phi.rows());
  std::vector<double> x(mu, mu + n);
  for (std::size_t i = 0; i < n; ++i) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[i]));
    x[i] += h;
    grad[i] = (exact_costs(p, x.data(), nullptr).total - c0.total) / h;
    x[i] = mu[i];
  }
  return c0;
}

double shooting_objective(unsigned, const double* mu, double* grad, void* data) {
  ShootingProblem& p = *static_cast<ShootingProblem*>(data);
  ++p.evaluations;
  return shooting_costs(p, mu, grad).total;
}

}  // namespace eyeplant
