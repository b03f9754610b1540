#include "eyeplant/planners/cost_evaluation.hpp"

#include <Eigen/LU>

#include "eyeplant/common/rotation.hpp"
#include "eyeplant/linearize/linearization.hpp"

namespace eyeplant {

// r: gaze_line(r); eta: R(base) exp(eta^) e_x, whose derivative is -R(base) exp(eta^) e_x^ J_r(eta).
Vec3 GazeGoal::of(const Vec3& o, Mat3* jacobian) const {
  if (!local) {
    if (jacobian) *jacobian = gaze_line_jacobian(o);
    return gaze_line(o);
  }
  const Mat3 r = (base * exp_map(o)).toRotationMatrix();
  if (jacobian) *jacobian = -r * skew(Vec3::UnitX()) * inverse_right_jacobian(o).inverse();
  return r.col(0);
}

namespace {
// Squared residuals along a trajectory; with a gradient, adds weight * d|r|^2 / d(x, u).
class EvaluationSink final : public ResidualSink {
 public:
  EvaluationSink(const CostSetup& s, std::span<const Vec6> x, std::span<const Vec6> u, CostGradient* g)
      : s_(s), x_(x), u_(u), g_(g) {}
  void begin(double weight) {
    weight_ = weight;
    value_ = 0.0;
  }
  double value() const { return value_; }

  void constant(double v) override { value_ += v; }
  void state(int t, const Vec6& target) override {
    const Vec6 r = s_.state_scale * (x_[t] - target);
    value_ += r.squaredNorm();
    if (grad()) g_->dx[t] += (2.0 * weight_ * s_.state_scale) * r;
  }
  void state_change(int t) override {
    const Vec6 r = s_.state_scale * (x_[t] - x_[t - 1]);
    value_ += r.squaredNorm();
    if (!grad()) return;
    g_->dx[t] += (2.0 * weight_ * s_.state_scale) * r;
    g_->dx[t - 1] -= (2.0 * weight_ * s_.state_scale) * r;
  }
  void gaze(int t) override {
    const GazeGoal& gz = *s_.gaze;
    Mat3 j;
    const Vec3 line = gz.of(x_[t].head<3>(), grad() ? &j : nullptr);
    const Vec6 r = s_.state_scale * stacked(gz.unit * (line - gz.line), x_[t].tail<3>());
    value_ += r.squaredNorm();
    if (!grad()) return;
    g_->dx[t].head<3>() += (2.0 * weight_ * s_.state_scale * gz.unit) * (j.transpose() * r.head<3>());
    g_->dx[t].tail<3>() += (2.0 * weight_ * s_.state_scale) * r.tail<3>();
  }
  void command(int t, const Vec6& target) override {
    const Vec6 r = u_[t] - target;
    value_ += r.squaredNorm();
    if (grad()) g_->du[t] += (2.0 * weight_) * r;
  }
  void command_change(int t) override {
    const Vec6 r = u_[t] - (t == 0 ? s_.u_start : u_[t - 1]);
    value_ += r.squaredNorm();
    if (!grad()) return;
    g_->du[t] += (2.0 * weight_) * r;
    if (t > 0) g_->du[t - 1] -= (2.0 * weight_) * r;
  }
  void channel_commands(int c, int j0, std::span<const Vec6> m, double ref, const Vec6& offset) override {
    Vec6 r = offset;
    for (std::size_t i = 0; i < m.size(); ++i) r += m[i] * (u_[j0 + static_cast<int>(i)](c) - ref);
    value_ += r.squaredNorm();
    if (!grad()) return;
    for (std::size_t i = 0; i < m.size(); ++i) g_->du[j0 + static_cast<int>(i)](c) += 2.0 * weight_ * m[i].dot(r);
  }

 private:
  bool grad() const { return g_ && weight_ != 0.0; }
  const CostSetup& s_;
  std::span<const Vec6> x_, u_;
  CostGradient* g_;
  double weight_ = 0.0, value_ = 0.0;
};
}  // namespace

Costs evaluate_costs(const CostWeights& w, const CostSetup& setup, std::span<const Vec6> x, std::span<const Vec6> u,
                     CostGradient* gradient) {
  EvaluationSink sink(setup, x, u, gradient);
  Costs c;
  for (const CostTermSpec& term : cost_terms()) {
    sink.begin(w[term.term]);
    term.residuals(setup, sink);
    c[term.term] = sink.value();
    c.total += w[term.term] * sink.value();
  }
  return c;
}

}  // namespace eyeplant
