#include "eyeplant/qp/box_qp.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

namespace eyeplant {

void BoxQp::reserve(Eigen::Index n) {
  if (hff_.rows() >= n) return;
  hff_.resize(n, n);
  g_.resize(n);
  rhs_.resize(n);
  step_.resize(n);
  free_.resize(n);
  active_.resize(n);
}

BoxQpResult BoxQp::solve(const Eigen::MatrixXd& h, const Eigen::VectorXd& c, const Eigen::VectorXd& lb,
                         Eigen::VectorXd& x, int max_iterations) {
  const Eigen::Index n = c.size();
  reserve(n);
  const double scale = 1.0 + c.cwiseAbs().maxCoeff();
  const double tol = 1e-10 * scale;
  // Start from the unconstrained minimizer clipped to the bounds: its clipped set is usually close to
  // the optimal active set, which saves most of the one-bound-at-a-time iterations.
  {
    auto hff = hff_.topLeftCorner(n, n);
    hff.template triangularView<Eigen::Lower>() = h.template triangularView<Eigen::Lower>();
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(hff);
    if (llt.info() == Eigen::Success) {
      auto p = rhs_.head(n);
      p = -c;
      llt.solveInPlace(p);
      x = p;
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    x(i) = std::max(x(i), lb(i));
    active_(i) = x(i) <= lb(i);
  }
  BoxQpResult res;
  for (res.iterations = 0; res.iterations < max_iterations; ++res.iterations) {
    auto g = g_.head(n);
    g.noalias() = h * x;
    g += c;
    Eigen::Index k = 0;
    for (Eigen::Index i = 0; i < n; ++i)
      if (!active_(i)) free_(k++) = static_cast<int>(i);
    // Newton step on the free variables: H_FF p_F = -g_F.
    if (k > 0) {
      auto hff = hff_.topLeftCorner(k, k);
      for (Eigen::Index a = 0; a < k; ++a) {
        for (Eigen::Index b = 0; b <= a; ++b) hff(a, b) = h(free_(a), free_(b));
        rhs_(a) = -g(free_(a));
      }
      Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(hff);  // in place: no allocation
      if (llt.info() != Eigen::Success) break;           // H is not positive definite on this face
      auto p = rhs_.head(k);
      llt.solveInPlace(p);
      // Longest feasible fraction of the step, and the bound that blocks it.
      double alpha = 1.0;
      Eigen::Index blocking = -1;
      for (Eigen::Index a = 0; a < k; ++a) {
        const Eigen::Index i = free_(a);
        if (p(a) < 0.0) {
          const double t = (lb(i) - x(i)) / p(a);
          if (t < alpha) alpha = t, blocking = i;
        }
      }
      for (Eigen::Index a = 0; a < k; ++a) x(free_(a)) += alpha * p(a);
      if (blocking >= 0) {
        x(blocking) = lb(blocking);
        active_(blocking) = true;
        continue;
      }
    }
    // A full step lands on the minimizer of the current face: release the bound with the most negative
    // multiplier, or stop.
    g.noalias() = h * x;
    g += c;
    Eigen::Index release = -1;
    double most_negative = -tol;
    for (Eigen::Index i = 0; i < n; ++i)
      if (active_(i) && g(i) < most_negative) most_negative = g(i), release = i;
    if (release < 0) {
      res.converged = true;
      break;
    }
    active_(release) = false;
  }
  res.kkt_residual = kkt_residual(h, c, lb, x);
  return res;
}

double kkt_residual(const Eigen::MatrixXd& h, const Eigen::VectorXd& c, const Eigen::VectorXd& lb,
                    const Eigen::VectorXd& x) {
  const Eigen::VectorXd g = h * x + c;
  double worst = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    worst = std::max(worst, lb(i) - x(i));
    const bool at_bound = x(i) <= lb(i) + 1e-12 * (1.0 + std::abs(lb(i)));
    worst = std::max(worst, at_bound ? -g(i) : std::abs(g(i)));
  }
  return worst / (1.0 + c.cwiseAbs().maxCoeff());
}

}  // namespace eyeplant
