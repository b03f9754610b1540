#include "eyeplant/planners/linear/linear_qp.hpp"

#include <algorithm>
#include <cmath>

#include "eyeplant/common/rotation.hpp"
#include "eyeplant/linearize/linearization.hpp"
#include "eyeplant/planners/basis.hpp"
#include "eyeplant/planners/cost_evaluation.hpp"

namespace eyeplant {

namespace {
using Mat6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

// The residuals of the cost table as a QP in mu: xi_t = G_t mu + k_t (000 eq. 23 condensed, 003 eq. 5.3) and
// u_t(c) = phi_t' mu_c. Command residuals are added as they come (one N x N block shared by the six channels);
// state residuals wait for one forward sweep of the linear model in finish().
class QpSink final : public ResidualSink {
 public:
  QpSink(const LinearSaccade& s, const CostSetup& setup, LinearQp& qp)
      : s_(s), setup_(setup), qp_(qp), nb_(qp.phi.rows()), shared_(Eigen::MatrixXd::Zero(nb_, nb_)) {
    if (!setup.gaze) return;
    // a 2D goal's line of sight, linearized at the goal's rest (the QP stays exact on the linear model)
    Mat3 j;
    setup.gaze->of(setup.x_goal.head<3>(), &j);
    gaze_projection_.topLeftCorner<3, 3>() = setup.gaze->unit * j;
  }
  void begin(const CostTermSpec& term, double weight) {
    weight_ = weight;
    duration_term_ = term.term == CostTerm::Duration;
  }

  // a term of D alone (the duration) is added by the outer loop, the rest (the noise's constant variance) here
  void constant(double v) override {
    if (!duration_term_) qp_.constant += weight_ * v;
  }
  void state(int t, const Vec6& target) override { states_.push_back({t, false, false, target, weight_}); }
  void state_change(int t) override { states_.push_back({t, true, false, Vec6::Zero(), weight_}); }
  void gaze(int t) override { states_.push_back({t, false, true, setup_.x_goal, weight_}); }
  void command(int t, const Vec6& target) override { add_command(qp_.phi.col(t), target); }
  void command_change(int t) override {
    if (t == 0)
      add_command(qp_.phi.col(0), s_.u_start);
    else
      add_command(qp_.phi.col(t) - qp_.phi.col(t - 1), Vec6::Zero());
  }
  // weight |J mu_c + r0|^2 with J = sum_i m_i phi_{j0+i}' (6 x N) and r0 = offset - sum_i m_i ref
  void channel_commands(int c, int j0, std::span<const Vec6> m, double ref, const Vec6& offset) override {
    if (weight_ == 0.0) return;
    jc_.setZero(6, nb_);
    Vec6 r0 = offset;
    for (std::size_t i = 0; i < m.size(); ++i) {
      jc_.noalias() += m[i] * qp_.phi.col(j0 + static_cast<Eigen::Index>(i)).transpose();
      r0 -= m[i] * ref;
    }
    qp_.h.block(c * nb_, c * nb_, nb_, nb_).noalias() += 2.0 * weight_ * jc_.transpose() * jc_;
    qp_.g.segment(c * nb_, nb_).noalias() += 2.0 * weight_ * jc_.transpose() * r0;
    qp_.constant += weight_ * r0.squaredNorm();
  }

  void finish() {
    for (int ch = 0; ch < kCables; ++ch) qp_.h.block(ch * nb_, ch * nb_, nb_, nb_) += shared_;
    if (states_.empty()) return;
    std::sort(states_.begin(), states_.end(), [](const StateResidual& a, const StateResidual& b) { return a.t < b.t; });
    const Eigen::Index n = qp_.g.size();
    rows_.resize(static_cast<Eigen::Index>(6 * states_.size()), n);
    offsets_.resize(rows_.rows());
    const int d = setup_.k;
    const double s2 = setup_.state_scale * setup_.state_scale;
    // G_t before the first residual at once (below), then stepped: xi_t from xi_{t-1} and u_{t-1}
    const int t0 = std::max(0, states_.front().t - 1);
    Mat6X gt = responses(t0), g_prev(6, n);
    Vec6 kt = Vec6::Zero(), k_prev;
    auto next = states_.begin();
    for (int t = 1; next != states_.end(); ++t) {
      k_prev = kt;
      kt = s_.ad * k_prev;
      kt += t - 1 <= d ? Vec6(-s_.bd * s_.u_start) : Vec6(s_.bd * (s_.u_goal - s_.u_start));
      if (t <= t0) continue;
      g_prev = gt;
      gt = s_.ad * g_prev;
      if (t - 1 <= d)
        for (int ch = 0; ch < kCables; ++ch)
          for (Eigen::Index i = 0; i < nb_; ++i) gt.col(ch * nb_ + i).noalias() += s_.bd.col(ch) * qp_.phi(i, t - 1);
      for (; next != states_.end() && next->t == t; ++next) {
        if (next->change)
          add_residual(gt - g_prev, kt - k_prev, s2 * next->weight);
        else if (next->gaze)
          add_residual(gaze_projection_ * gt, gaze_projection_ * (kt - next->target), s2 * next->weight);
        else
          add_residual(gt, kt - next->target, s2 * next->weight);
      }
    }
    // every state residual at once: H += 2 R'R and g += 2 R'r over the stacked rows (one product, not one per row
    // block)
    const auto rows = static_cast<Eigen::Index>(6 * stacked_);
    qp_.h.selfadjointView<Eigen::Lower>().rankUpdate(rows_.topRows(rows).transpose(), 2.0);
    qp_.h.triangularView<Eigen::StrictlyUpper>() = qp_.h.transpose().eval();
    qp_.g.noalias() += 2.0 * rows_.topRows(rows).transpose() * offsets_.head(rows);
  }

 private:
  struct StateResidual {
    int t;
    bool change, gaze;
    Vec6 target;
    double weight;
  };
  // G_t of xi_t = G_t mu + k_t: column c N + i is sum over s < t, s <= D of Ad^(t-1-s) Bd(:, c) phi_i(s), each
  // channel's block one product of the impulse responses with the basis (instead of t steps of Ad times all columns)
  Mat6X responses(int t) const {
    const Eigen::Index n = qp_.g.size();
    Mat6X g = Mat6X::Zero(6, n);
    const int inputs = std::min(t, setup_.k + 1);  // the samples s = 0 .. inputs - 1 that drive it
    if (inputs <= 0) return g;
    Mat6 p = s_.bd;  // Ad^(t - inputs) Bd, the response of the last of them
    for (int j = 0; j < t - inputs; ++j) p = s_.ad * p;
    Eigen::MatrixXd pc(6,
                       static_cast<Eigen::Index>(kCables) * inputs);  // channel c's responses in columns c inputs + s
    for (int s = inputs - 1; s >= 0; --s) {
      for (int ch = 0; ch < kCables; ++ch) pc.col(ch * inputs + s) = p.col(ch);
      p = s_.ad * p;
    }
    for (int ch = 0; ch < kCables; ++ch)
      g.middleCols(ch * nb_, nb_).noalias() = pc.middleCols(ch * inputs, inputs) * qp_.phi.leftCols(inputs).transpose();
    return g;
  }
  // weight |v' mu_c - target_c|^2 on every channel c
  void add_command(const Eigen::VectorXd& v, const Vec6& target) {
    if (weight_ == 0.0) return;
    shared_.noalias() += 2.0 * weight_ * v * v.transpose();
    for (int ch = 0; ch < kCables; ++ch) qp_.g.segment(ch * nb_, nb_) -= 2.0 * weight_ * target(ch) * v;
    qp_.constant += weight_ * target.squaredNorm();
  }
  // weight |gm mu + r|^2, stacked as the rows sqrt(weight) [gm r] and added in finish()
  void add_residual(const Mat6X& gm, const Vec6& r, double weight) {
    if (weight == 0.0) return;
    const double w = std::sqrt(weight);
    rows_.middleRows(6 * stacked_, 6) = w * gm;
    offsets_.segment<6>(6 * stacked_) = w * r;
    ++stacked_;
    qp_.constant += weight * r.squaredNorm();
  }

  const LinearSaccade& s_;
  const CostSetup& setup_;
  LinearQp& qp_;
  Eigen::Index nb_;
  Eigen::MatrixXd shared_;
  Mat6X jc_;
  Mat6 gaze_projection_ = Mat6::Identity();
  std::vector<StateResidual> states_;
  Eigen::MatrixXd rows_;  // the state residuals' rows, stacked (sized in finish())
  Eigen::VectorXd offsets_;
  Eigen::Index stacked_ = 0;
  double weight_ = 0.0;
  bool duration_term_ = false;
};
}  // namespace

LinearSaccade linearized_saccade(const PlantModel& model, const Vec3& start, const Vec3& goal, const Vec6& u_start,
                                 const Vec6& u_goal) {
  Equilibrium eq;
  eq.eye_in_head = quat_from_rvec(start);
  eq.u = u_start;
  PlantParams eye_only = model.params();
  eye_only.head.enabled = false;
  const PlantModel eye_model(eye_only);
  const LinearPlant lp = discretize(linearize(eye_model, eq), model.params().integrator.sample_time);
  LinearSaccade s{lp.A, lp.B, u_start, u_goal, Vec6::Zero(), std::nullopt, std::nullopt};
  s.xi_goal.head<3>() = log_map(eq.eye_in_head.conjugate() * quat_from_rvec(goal));
  if (model.params().motor_noise.on())
    s.noise = noise_propagation(model, goal, u_goal, u_start, 1e3 * model.params().integrator.sample_time,
                                start_local_units(start, goal));
  return s;
}

CostSetup linear_cost_setup(const LinearSaccade& s, const CostWeights& w, int duration_ms) {
  CostSetup c;
  c.k = duration_ms;
  c.window = w.window;
  c.step_ms = 1.0;
  c.beta = w.beta;
  c.state_scale = kLinearStateScale;
  c.x_goal = s.xi_goal;
  c.u_start = s.u_start;
  c.u_goal = s.u_goal;
  c.gaze = s.gaze;
  if (s.noise && w[CostTerm::ExpectedAccuracy] > 0.0)
    c.noise = noise_sensitivity(*s.noise, duration_ms, w.window);  // only that term reads it
  return c;
}

std::vector<Vec6> basis_commands(const Eigen::MatrixXd& phi, const Eigen::VectorXd& mu) {
  const Eigen::Index n = phi.rows();
  std::vector<Vec6> u(phi.cols());
  for (Eigen::Index t = 0; t < phi.cols(); ++t)
    for (int ch = 0; ch < kCables; ++ch) u[t](ch) = phi.col(t).dot(mu.segment(ch * n, n));
  return u;
}

Costs evaluate_linear(const LinearSaccade& s, const std::vector<Vec6>& u, const CostWeights& w, int d, Vec6* xi_end) {
  std::vector<Vec6> xi(static_cast<std::size_t>(d + w.window + 1), Vec6::Zero());
  for (int t = 0; t < d + w.window; ++t)  // xi_{t+1} = Ad xi_t + Bd (u_t - u_start), u_t = u_goal after D
    xi[t + 1] = s.ad * xi[t] + s.bd * ((t <= d ? u[t] : s.u_goal) - s.u_start);
  if (xi_end) *xi_end = xi.back();
  return evaluate_costs(w, linear_cost_setup(s, w, d), xi,
                        std::span<const Vec6>(u).first(static_cast<std::size_t>(d + 1)));
}

LinearQp assemble_linear_qp(const LinearSaccade& s, const CostWeights& w, int d) {
  LinearQp qp;
  qp.duration_ms = d;
  const int nb = basis_size(d);
  qp.phi = gaussian_basis(d, nb);
  qp.h = Eigen::MatrixXd::Zero(kCables * nb, kCables * nb);
  qp.g = Eigen::VectorXd::Zero(kCables * nb);
  const CostSetup setup = linear_cost_setup(s, w, d);
  QpSink sink(s, setup, qp);
  for (const CostTermSpec& term : cost_terms()) {
    sink.begin(term, w[term.term]);
    term.residuals(setup, sink);
  }
  sink.finish();
  return qp;
}

}  // namespace eyeplant
