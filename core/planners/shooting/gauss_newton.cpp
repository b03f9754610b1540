#include "eyeplant/planners/shooting/gauss_newton.hpp"

#include <algorithm>
#include <cmath>

#include "eyeplant/planners/cost_evaluation.hpp"

namespace eyeplant {

namespace {
// Marquardt's damping from a warm start: nearly a Gauss-Newton step; times kDampingUp after a step the cost refuses,
// divided by kDampingDown after one it takes, and the solve ends when the damping passes kMaxDamping (no step along
// the damped directions lowers the cost: the optimum to rounding).
constexpr double kInitialDamping = 1e-3, kDampingUp = 10.0, kDampingDown = 3.0, kMaxDamping = 1e8;

// Squared residuals along a trajectory and, for a term of nonzero weight w, w d|r|^2 and w J'J with J = dr/dmu: the
// states' through sy, the commands' through the basis (du_t(c)/dmu(c n + i) = phi(i, t)).
class NormalEquationsSink final : public ResidualSink {
 public:
  NormalEquationsSink(const CostSetup& s, std::span<const Vec6> x, std::span<const Vec6> u,
                      std::span<const StateSensitivity> sy, const Eigen::MatrixXd& phi, NormalEquations& out)
      : s_(s), x_(x), u_(u), sy_(sy), phi_(phi), n_(phi.rows()), out_(out) {}
  void begin(double weight) {
    weight_ = weight;
    value_ = 0.0;
  }
  double value() const { return value_; }

  void constant(double v) override { value_ += v; }
  void state(int t, const Vec6& target) override {
    const Vec6 r = s_.state_scale * (x_[t] - target);
    value_ += r.squaredNorm();
    if (weight_ == 0.0) return;
    out_.j = s_.state_scale * sy_[static_cast<std::size_t>(t)];
    add_state_block(r);
  }
  void state_change(int t) override {
    const Vec6 r = s_.state_scale * (x_[t] - x_[t - 1]);
    value_ += r.squaredNorm();
    if (weight_ == 0.0) return;
    out_.j = s_.state_scale * (sy_[static_cast<std::size_t>(t)] - sy_[static_cast<std::size_t>(t - 1)]);
    add_state_block(r);
  }
  void gaze(int t) override {
    const GazeGoal& gz = *s_.gaze;
    Mat3 jac;
    const Vec3 line = gz.of(x_[t].head<3>(), &jac);
    const Vec6 r = s_.state_scale * stacked(gz.unit * (line - gz.line), x_[t].tail<3>());
    value_ += r.squaredNorm();
    if (weight_ == 0.0) return;
    const StateSensitivity& st = sy_[static_cast<std::size_t>(t)];
    out_.j.topRows<3>().noalias() = (s_.state_scale * gz.unit) * jac * st.topRows<3>();
    out_.j.bottomRows<3>() = s_.state_scale * st.bottomRows<3>();
    add_state_block(r);
  }
  void command(int t, const Vec6& target) override {
    const Vec6 r = u_[t] - target;
    value_ += r.squaredNorm();
    if (weight_ == 0.0) return;
    out_.dphi = phi_.col(t);
    add_command_block(r);
  }
  void command_change(int t) override {
    const Vec6 r = u_[t] - (t == 0 ? s_.u_start : u_[t - 1]);
    value_ += r.squaredNorm();
    if (weight_ == 0.0) return;
    out_.dphi = phi_.col(t);
    if (t > 0) out_.dphi -= phi_.col(t - 1);
    add_command_block(r);
  }
  void channel_commands(int c, int j0, std::span<const Vec6> m, double ref, const Vec6& offset) override {
    Vec6 r = offset;
    for (std::size_t i = 0; i < m.size(); ++i) r += m[i] * (u_[j0 + static_cast<int>(i)](c) - ref);
    value_ += r.squaredNorm();
    if (weight_ == 0.0) return;
    auto j = out_.j.leftCols(n_);  // dr/dmu over motor c's weights
    j.setZero();
    for (std::size_t i = 0; i < m.size(); ++i) j.noalias() += m[i] * phi_.col(j0 + static_cast<int>(i)).transpose();
    out_.h.block(c * n_, c * n_, n_, n_).selfadjointView<Eigen::Lower>().rankUpdate(j.transpose(), 2.0 * weight_);
    out_.g.segment(c * n_, n_).noalias() += (2.0 * weight_) * (j.transpose() * r);
  }

 private:
  // r's Jacobian in out_.j (6 x 6n)
  void add_state_block(const Vec6& r) {
    out_.h.selfadjointView<Eigen::Lower>().rankUpdate(out_.j.transpose(), 2.0 * weight_);
    out_.g.noalias() += (2.0 * weight_) * (out_.j.transpose() * r);
  }
  // r = u_t - ..., its Jacobian out_.dphi' in each motor's weights: the same J'J in every motor's block, summed once
  // (out_.commands) and added to each at the end
  void add_command_block(const Vec6& r) {
    out_.commands.selfadjointView<Eigen::Lower>().rankUpdate(out_.dphi, 2.0 * weight_);
    for (int c = 0; c < kCables; ++c) out_.g.segment(c * n_, n_) += (2.0 * weight_ * r(c)) * out_.dphi;
  }
  const CostSetup& s_;
  std::span<const Vec6> x_, u_;
  std::span<const StateSensitivity> sy_;
  const Eigen::MatrixXd& phi_;
  Eigen::Index n_;
  NormalEquations& out_;
  double weight_ = 0.0, value_ = 0.0;
};

// The first state the terms of nonzero weight read (the accuracy's window, after D): their Jacobian needs dy_t/dmu
// from there on, and the dynamics' sensitivities skip the rest (ShootingDynamics::sensitivities).
class FirstStateSink final : public ResidualSink {
 public:
  explicit FirstStateSink(int last) : first(last) {}
  void constant(double) override {}
  void state(int t, const Vec6&) override { first = std::min(first, t); }
  void state_change(int t) override { first = std::min(first, t - 1); }
  void gaze(int t) override { first = std::min(first, t); }
  void command(int, const Vec6&) override {}
  void command_change(int) override {}
  void channel_commands(int, int, std::span<const Vec6>, double, const Vec6&) override {}
  int first;
};

int first_state_read(const CostWeights& w, const CostSetup& setup) {
  FirstStateSink sink(setup.k + setup.window);
  for (const CostTermSpec& term : cost_terms())
    if (w[term.term] != 0.0) term.residuals(setup, sink);
  return sink.first;
}
}  // namespace

void NormalEquations::resize(Eigen::Index n_basis) {
  const Eigen::Index m = kCables * n_basis;
  h.resize(m, m);
  g.resize(m);
  j.resize(6, m);
  dphi.resize(n_basis);
  commands.resize(n_basis, n_basis);
}

Costs evaluate_normal_equations(const CostWeights& w, const CostSetup& setup, std::span<const Vec6> y,
                                std::span<const Vec6> u, std::span<const StateSensitivity> sy,
                                const Eigen::MatrixXd& phi, NormalEquations& out) {
  out.h.setZero();
  out.g.setZero();
  out.commands.setZero();
  NormalEquationsSink sink(setup, y, u, sy, phi, out);
  Costs c;
  for (const CostTermSpec& term : cost_terms()) {
    sink.begin(w[term.term]);
    term.residuals(setup, sink);
    c[term.term] = sink.value();
    c.total += w[term.term] * sink.value();
  }
  const Eigen::Index n = phi.rows();
  for (int m = 0; m < kCables; ++m) out.h.block(m * n, m * n, n, n).triangularView<Eigen::Lower>() += out.commands;
  for (Eigen::Index col = 1; col < out.h.cols(); ++col)  // the upper triangle from the lower
    for (Eigen::Index row = 0; row < col; ++row) out.h(row, col) = out.h(col, row);
  return c;
}

namespace {
// The normal equations at the commands and the kept rollout the problem holds.
Costs rolled_normal_equations(ShootingProblem& p, NormalEquations& out) {
  p.dynamics->sensitivities(*p.data, p.phi, first_state_read(*p.w, p.setup), p.sy);
  const std::span<const Vec6> planned(p.u.data(), static_cast<std::size_t>(p.setup.k + 1));
  return evaluate_normal_equations(*p.w, p.setup, p.y, planned, p.sy, p.phi, out);
}
}  // namespace

Costs shooting_normal_equations(ShootingProblem& p, const double* mu, NormalEquations& out) {
  p.set_commands(mu);
  p.dynamics->forward(*p.data, p.start, p.u, p.y, true);
  ++p.evaluations;
  return rolled_normal_equations(p, out);
}

void GaussNewtonWorkspace::resize(Eigen::Index n_basis) {
  const Eigen::Index m = kCables * n_basis;
  ne.resize(n_basis);
  damped.resize(m, m);
  step.resize(m);
  lower.resize(m);
  trial.resize(m);
  qp.reserve(m);
}

std::string solve_gauss_newton(ShootingProblem& p, const RangeParams& ranges, const GaussNewtonSolve& how,
                               int duration_ms, Eigen::VectorXd& mu, GaussNewtonWorkspace& ws) {
  const std::string at = " at D = " + std::to_string(duration_ms) + " ms";
  const double upper = ranges.motor_max + ranges.command_margin;
  mu = mu.cwiseMax(0.0).cwiseMin(upper);
  ws.costs = shooting_normal_equations(p, mu.data(), ws.ne);
  if (!std::isfinite(ws.costs.total)) return "the cost is not finite at the start" + at;
  bool rolled_at_mu = true;  // p.y is mu's rollout (not a refused trial's)
  double lambda = kInitialDamping;
  for (int linearizations = 1; lambda <= kMaxDamping;) {
    // min 1/2 d'(H + lambda diag H)d + g'd, mu + d >= 0, then mu + d projected onto mu <= upper
    const double floor = 1e-12 * std::max(1.0, ws.ne.h.diagonal().maxCoeff());
    ws.damped = ws.ne.h;
    ws.damped.diagonal() += lambda * ws.ne.h.diagonal().cwiseMax(floor);
    ws.lower = -mu;
    ws.qp.solve(ws.damped, ws.ne.g, ws.lower, ws.step);
    ws.trial = (mu + ws.step).cwiseMax(0.0).cwiseMin(upper);
    ++p.evaluations;
    // a trial that another linearization may follow keeps its rollout, which that linearization then starts from
    const bool more = linearizations < how.max_iterations;
    const Costs trial = rollout_costs(p, ws.trial.data(), more);
    const double f = ws.costs.total;
    if (!(trial.total < f)) {
      lambda *= kDampingUp;
      rolled_at_mu = false;
      continue;
    }
    const bool converged = f - trial.total <= how.ftol_rel * std::abs(f);
    mu = ws.trial;
    ws.costs = trial;
    rolled_at_mu = true;
    if (converged || linearizations >= how.max_iterations) break;  // at least one linearization
    lambda = std::max(lambda / kDampingDown, 1e-9);
    rolled_normal_equations(p, ws.ne);  // at mu, the trial's kept rollout
    ++linearizations;
  }
  if (!mu.allFinite() || mu.minCoeff() < 0.0 || mu.maxCoeff() > upper) return "the optimizer left the bounds" + at;
  if (!rolled_at_mu) ws.costs = shooting_costs(p, mu.data(), nullptr);  // the end's rollout, for the caller
  return {};
}

}  // namespace eyeplant
