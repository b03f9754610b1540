// Convex quadratic programs with lower bounds only: min 1/2 x'Hx + c'x  s.t.  x >= lb, H symmetric
// positive definite. A primal active-set method: exact (finite) on such problems, with its workspace
// sized once so that the iterations do not allocate.
#pragma once

#include <Eigen/Core>

namespace eyeplant {

struct BoxQpResult {
  int iterations = 0;
  bool converged = false;
  double kkt_residual = 0.0;  // see kkt_residual()
};

class BoxQp {
 public:
  explicit BoxQp(Eigen::Index max_size = 0) { reserve(max_size); }
  void reserve(Eigen::Index n);
  // Returns the minimizer in x (x needs the right size; its content is not used as a start).
  BoxQpResult solve(const Eigen::MatrixXd& h, const Eigen::VectorXd& c, const Eigen::VectorXd& lb, Eigen::VectorXd& x,
                    int max_iterations = 500);

 private:
  Eigen::MatrixXd hff_;
  Eigen::VectorXd g_, rhs_, step_;
  Eigen::VectorXi free_;
  Eigen::Matrix<bool, Eigen::Dynamic, 1> active_;
};

// Largest violation of the KKT conditions at x: bounds (lb - x)+, stationarity |g_i| on free variables,
// dual feasibility (-g_i)+ on variables at their bound, where g = Hx + c; scaled by 1 + |c|_inf.
double kkt_residual(const Eigen::MatrixXd& h, const Eigen::VectorXd& c, const Eigen::VectorXd& lb,
                    const Eigen::VectorXd& x);

}  // namespace eyeplant
