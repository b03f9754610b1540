// The bound-constrained QP solver reaches the optimum: KKT conditions, and agreement with enumeration.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "eyeplant/qp/box_qp.hpp"

using namespace eyeplant;

namespace {
Eigen::MatrixXd random_spd(int n, std::mt19937& rng, double cond_spread = 3.0) {
  std::normal_distribution<double> g;
  Eigen::MatrixXd a(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) a(i, j) = g(rng);
  Eigen::MatrixXd h = a * a.transpose() / n;
  for (int i = 0; i < n; ++i) h(i, i) += std::pow(10.0, -cond_spread * (i % 3) / 2.0);
  return h;
}

double objective(const Eigen::MatrixXd& h, const Eigen::VectorXd& c, const Eigen::VectorXd& x) {
  return 0.5 * x.dot(h * x) + c.dot(x);
}
}  // namespace

TEST(BoxQp, SatisfiesKktOnRandomProblems) {
  std::mt19937 rng(9);
  std::normal_distribution<double> g;
  BoxQp qp;
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 5 + trial * 2;
    const Eigen::MatrixXd h = random_spd(n, rng);
    Eigen::VectorXd c(n), lb(n);
    for (int i = 0; i < n; ++i) c(i) = 3.0 * g(rng), lb(i) = (i % 4 == 0) ? -1.0 : 0.0;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    const BoxQpResult r = qp.solve(h, c, lb, x);
    ASSERT_TRUE(r.converged) << "n " << n;
    EXPECT_LT(r.kkt_residual, 1e-9) << "n " << n;
    EXPECT_LT(kkt_residual(h, c, lb, x), 1e-9);
    int at_bound = 0;
    for (int i = 0; i < n; ++i) at_bound += x(i) <= lb(i);
    EXPECT_GT(at_bound, 0);  // the problems do hit bounds
    EXPECT_LT(at_bound, n);
  }
}

TEST(BoxQp, MatchesEnumerationOfActiveSets) {
  // For a small problem, the optimum is the best of the 2^n face minimizers that are feasible.
  std::mt19937 rng(4);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 6;
    const Eigen::MatrixXd h = random_spd(n, rng);
    Eigen::VectorXd c(n);
    for (int i = 0; i < n; ++i) c(i) = 2.0 * g(rng);
    const Eigen::VectorXd lb = Eigen::VectorXd::Zero(n);
    double best = INFINITY;
    for (int mask = 0; mask < (1 << n); ++mask) {
      std::vector<int> f;
      for (int i = 0; i < n; ++i)
        if (mask & (1 << i)) f.push_back(i);
      Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
      if (!f.empty()) {
        Eigen::MatrixXd hf(f.size(), f.size());
        Eigen::VectorXd cf(f.size());
        for (std::size_t a = 0; a < f.size(); ++a) {
          cf(a) = c(f[a]);
          for (std::size_t b = 0; b < f.size(); ++b) hf(a, b) = h(f[a], f[b]);
        }
        const Eigen::VectorXd xf = hf.llt().solve(-cf);
        for (std::size_t a = 0; a < f.size(); ++a) x(f[a]) = xf(a);
      }
      if (x.minCoeff() >= -1e-12) best = std::min(best, objective(h, c, x));
    }
    BoxQp qp(n);
    Eigen::VectorXd x = Eigen::VectorXd::Constant(n, 1.0);
    qp.solve(h, c, lb, x);
    EXPECT_NEAR(objective(h, c, x), best, 1e-10 * (1.0 + std::abs(best)));
  }
}

TEST(BoxQp, UnconstrainedOptimumIsReturnedWhenFeasible) {
  std::mt19937 rng(1);
  const Eigen::MatrixXd h = random_spd(8, rng);
  const Eigen::VectorXd target = Eigen::VectorXd::LinSpaced(8, 1.0, 2.0);
  const Eigen::VectorXd c = -h * target;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(8);
  BoxQp qp;
  EXPECT_TRUE(qp.solve(h, c, Eigen::VectorXd::Zero(8), x).converged);
  EXPECT_LT((x - target).norm(), 1e-10);
}
