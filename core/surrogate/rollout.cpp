#include "eyeplant/surrogate/rollout.hpp"

namespace eyeplant {

NarxRollout::NarxRollout(int hidden, int batch, int max_steps) : hidden_(hidden), batch_(batch), max_steps_(max_steps) {
  states_.assign(max_steps + 3, Eigen::MatrixXd::Zero(6, batch));
  gx_.assign(max_steps + 3, Eigen::MatrixXd::Zero(6, batch));
  u_.assign(max_steps, Eigen::MatrixXd::Zero(6, batch));
  gu_.assign(max_steps, Eigen::MatrixXd::Zero(6, batch));
  zn_.assign(max_steps, Eigen::MatrixXd::Zero(kNarxInputs, batch));
  h_.assign(max_steps, Eigen::MatrixXd::Zero(hidden, batch));
  dy_.resize(6, batch);
  da_.resize(hidden, batch);
  dz_.resize(kNarxInputs, batch);
}

void NarxRollout::forward(const NarxModel& m, int steps) {
  for (int t = 0; t < steps; ++t) {
    Eigen::MatrixXd& zn = zn_[t];
    // z_t = [x_t, x_{t-1}, x_{t-2}, u_t], normalized (002 eq. S11 with n_x = 3 lags of the state)
    zn.middleRows(0, 6) = state(t);
    zn.middleRows(6, 6) = state(t - 1);
    zn.middleRows(12, 6) = state(t - 2);
    zn.middleRows(18, 6) = u_[t];
    zn = ((zn.colwise() - m.in_mean).array().colwise() / m.in_scale.array()).matrix();
    Eigen::MatrixXd& h = h_[t];
    h.noalias() = m.w1 * zn;
    h.colwise() += m.b1;
    h = fast_tanh(h.array()).matrix();  // on a plain matrix, so that exp vectorizes
    Eigen::MatrixXd& next = states_[t + 3];
    next.noalias() = m.w2 * h;
    next = ((next.colwise() + m.b2).array().colwise() * m.out_scale.array()).matrix() + state(t);
  }
}

void NarxRollout::zero_state_gradients(int steps) {
  for (int t = -2; t <= steps; ++t) gx_[t + 2].setZero();
}

void NarxRollout::backward(const NarxModel& m, int steps, Eigen::VectorXd* weight_grad) {
  const Eigen::Index n1 = m.w1.size(), nb1 = m.b1.size(), n2 = m.w2.size();
  for (int t = steps - 1; t >= 0; --t) {
    // gx(t + 1) is complete here: steps t + 1, t + 2, t + 3 (where x_{t+1} is an input) are done.
    const Eigen::MatrixXd& g = gx_[t + 3];
    dy_ = (g.array().colwise() * m.out_scale.array()).matrix();
    da_.noalias() = m.w2.transpose() * dy_;
    da_ = (da_.array() * (1.0 - h_[t].array().square())).matrix();
    dz_.noalias() = m.w1.transpose() * da_;
    dz_ = (dz_.array().colwise() / m.in_scale.array()).matrix();
    gx_[t + 2] += g + dz_.middleRows(0, 6);  // residual path and lag 0
    gx_[t + 1] += dz_.middleRows(6, 6);
    gx_[t] += dz_.middleRows(12, 6);
    gu_[t] = dz_.middleRows(18, 6);
    if (weight_grad) {
      Eigen::VectorXd& wg = *weight_grad;
      Eigen::Map<Eigen::MatrixXd>(wg.data(), m.w1.rows(), m.w1.cols()).noalias() += da_ * zn_[t].transpose();
      wg.segment(n1, nb1) += da_.rowwise().sum();
      Eigen::Map<Eigen::MatrixXd>(wg.data() + n1 + nb1, m.w2.rows(), m.w2.cols()).noalias() += dy_ * h_[t].transpose();
      wg.segment(n1 + nb1 + n2, 6) += dy_.rowwise().sum();
    }
  }
}

}  // namespace eyeplant
