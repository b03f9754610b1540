// Normalized Gaussian basis of the commands (000 eqs. 24-26): u_t = sum_i mu_i phi_i(t), t = 0..D.
// N = ceil(D / 14 ms) + 1 functions (the seeds' c = 1/1.4, read as 1 per 14 ms, plus one centred at D),
// centres evenly spaced over [0, D], common width h equal to the spacing. The functions are positive and
// sum to one at every t, so u >= 0 holds whenever every weight mu >= 0.
#pragma once

#include <Eigen/Core>
#include <span>

#include "eyeplant/common/types.hpp"

namespace eyeplant {

int basis_size(int duration_ms);

// N x (D + 1): row i is phi_i(t) for t = 0..D (eq. 25).
Eigen::MatrixXd gaussian_basis(int duration_ms, int n);

// Weights for a basis of n functions from those of another basis over the same saccade (mu: kCables x m,
// channel-major): each function's weight interpolated linearly at its relative position in the saccade, the place its
// centre i / (n - 1) keeps whatever the duration and n.
Eigen::VectorXd resampled_weights(const Eigen::VectorXd& mu, int n);

// The commands' gradient dJ/du_t (t = 0..K, the columns of phi) onto the weights: grad[c N + i] = sum_t dJ/du_t(c)
// phi_i(t).
void weights_gradient(const Eigen::MatrixXd& phi, std::span<const Vec6> du, double* grad);

}  // namespace eyeplant
