#include "surrogate/rollout.hpp"

namespace eyeplant {

NarxRollout::NarxRollout(int hidden, int batch, int max_steps) : hidden_(hidden), batch_(batch), max_steps_(max_steps) {
  states_.assign(max_steps + 3, Eigen::MatrixXd::Zero(6, batch));
  gx_.assign(max_steps + 3, Eigen::MatrixXd::Zero(6, batch));
  u_.assign(max_steps, Eigen::MatrixXd::Zero(6, batch));
  gu_.assign(max_steps, Eigen::MatrixXd::Zero(6, batch));
  z_.assign(max_steps, Eigen::MatrixXd::Zero(kNarxInputs, batch));
  h_.assign(max_steps, Eigen::MatrixXd::Zero(hidden, batch));
  dy_.resize(6, batch);
  da_.resize(hidden, batch);
  dz_.resize(kNarxInputs, batch);
  zn_.resize(kNarxInputs, batch);
}

void NarxRollout::forward(const NarxModel& m, int steps) {
  // The input normalization folded into the first layer and the output scale into the second, once per rollout:
  // h = tanh(w1 ((z - mean) / scale) + b1) = tanh(w1n z + b1n), x_{t+1} = x_t + w2n h + b2n.
  w1n_ = m.w1 * m.in_scale.cwiseInverse().asDiagonal();
  b1n_ = m.b1;
  b1n_.noalias() -= w1n_ * m.in_mean;
  w2n_ = m.out_scale.asDiagonal() * m.w2;
  b2n_ = m.out_scale.cwiseProduct(m.b2);
  for (int t = 0; t < steps; ++t) {
    Eigen::MatrixXd& z = z_[t];
    // z_t = [x_t, x_{t-1}, x_{t-2}, u_t] (002 eq. S11 with n_x = 3 lags of the state)
    z.middleRows(0, 6) = state(t);
    z.middleRows(6, 6) = state(t - 1);
    z.middleRows(12, 6) = state(t - 2);
    z.middleRows(18, 6) = u_[t];
    Eigen::MatrixXd& h = h_[t];
    h.noalias() = w1n_ * z;
    h.colwise() += b1n_;
    h = fast_tanh(h.array()).matrix();  // on a plain matrix, so that exp vectorizes
    Eigen::MatrixXd& next = states_[t + 3];
    next = state(t);
    next.noalias() += w2n_ * h;
    next.colwise() += b2n_;
  }
}

void NarxRollout::zero_state_gradients(int steps) {
  for (int t = -2; t <= steps; ++t) gx_[t + 2].setZero();
}

void NarxRollout::backward(const NarxModel& m, int steps, Eigen::VectorXd* weight_grad) {
  const Eigen::Index n1 = m.w1.size(), nb1 = m.b1.size(), n2 = m.w2.size();
  const Eigen::Matrix<double, kNarxInputs, 1> inv_scale = m.in_scale.cwiseInverse();
  for (int t = steps - 1; t >= 0; --t) {
    // gx(t + 1) is complete here: steps t + 1, t + 2, t + 3 (where x_{t+1} is an input) are done.
    const Eigen::MatrixXd& g = gx_[t + 3];
    da_.noalias() = w2n_.transpose() * g;
    da_ = (da_.array() * (1.0 - h_[t].array().square())).matrix();
    dz_.noalias() = w1n_.transpose() * da_;
    gx_[t + 2] += g + dz_.middleRows(0, 6);  // residual path and lag 0
    gx_[t + 1] += dz_.middleRows(6, 6);
    gx_[t] += dz_.middleRows(12, 6);
    gu_[t] = dz_.middleRows(18, 6);
    if (weight_grad) {  // onto the model's own weights, with the normalized input and the scaled output
      dy_ = (g.array().colwise() * m.out_scale.array()).matrix();
      zn_ = ((z_[t].colwise() - m.in_mean).array().colwise() * inv_scale.array()).matrix();
      Eigen::VectorXd& wg = *weight_grad;
      Eigen::Map<Eigen::MatrixXd>(wg.data(), m.w1.rows(), m.w1.cols()).noalias() += da_ * zn_.transpose();
      wg.segment(n1, nb1) += da_.rowwise().sum();
      Eigen::Map<Eigen::MatrixXd>(wg.data() + n1 + nb1, m.w2.rows(), m.w2.cols()).noalias() += dy_ * h_[t].transpose();
      wg.segment(n1 + nb1 + n2, 6) += dy_.rowwise().sum();
    }
  }
}

}  // namespace eyeplant
