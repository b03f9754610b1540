#include "planners/cost_evaluation.hpp"

namespace eyeplant {

namespace {
// Squared residuals along a trajectory; with a gradient, adds weight * d|r|^2 / d(x, u).
class EvaluationSink final : public ResidualSink {
 public:
  EvaluationSink(const CostSetup& s, std::span<const Vec6> x, std::span<const Vec6> u, CostGradient* g) : s_(s), x_(x), u_(u), g_(g) {}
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

Costs evaluate_costs(const CostWeights& w, const CostSetup& setup, std::span<const Vec6> x, std::span<const Vec6> u, CostGradient* gradient) {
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
