// Batched rollout of the NARX over several steps, each column an independent sequence, and its exact
// gradients by backpropagation through time: the one-step fit is a rollout of one step from true
// histories, the free-run fit and the planner roll out many steps on the network's own predictions.
// The workspace is sized once; forward and backward do not allocate.
#pragma once

#include <vector>

#include "eyeplant/surrogate/narx.hpp"

namespace eyeplant {

class NarxRollout {
 public:
  NarxRollout(int hidden, int batch, int max_steps);

  int batch() const { return batch_; }
  int max_steps() const { return max_steps_; }
  // The starting history: lag 0 is x_0, lag 1 is x_{-1}, lag 2 is x_{-2} (6 x batch each).
  Eigen::MatrixXd& history(int lag) { return states_[2 - lag]; }
  // u_t, t = 0..steps-1 (6 x batch): the command held over step t.
  Eigen::MatrixXd& command(int t) { return u_[t]; }

  void forward(const NarxModel& m, int steps);
  // x_t, t = -2..steps (after forward).
  const Eigen::MatrixXd& state(int t) const { return states_[t + 2]; }
  // The hidden layer's activations of step t, tanh(w1 z_t + b1) (hidden x batch, after forward).
  const Eigen::MatrixXd& hidden(int t) const { return h_[t]; }

  // dL/dx_t for t = 1..steps, to be filled by the caller (zeroed by zero_state_gradients()).
  Eigen::MatrixXd& state_gradient(int t) { return gx_[t + 2]; }
  void zero_state_gradients(int steps);
  // Propagates the state gradients back through the steps; adds dL/dweights to weight_grad when given
  // (layout of NarxModel::weights()) and leaves dL/du_t in command_gradient(t).
  void backward(const NarxModel& m, int steps, Eigen::VectorXd* weight_grad);
  const Eigen::MatrixXd& command_gradient(int t) const { return gu_[t]; }

 private:
  int hidden_, batch_, max_steps_;
  std::vector<Eigen::MatrixXd> states_, gx_;      // t + 2 indexed, 6 x batch
  std::vector<Eigen::MatrixXd> u_, gu_, zn_, h_;  // per step
  Eigen::MatrixXd dy_, da_, dz_;
};

}  // namespace eyeplant
