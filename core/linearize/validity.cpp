#include "eyeplant/linearize/validity.hpp"

#include <algorithm>
#include <random>
#include <vector>

namespace eyeplant {

LinearValidity linear_validity(const PlantModel& model, const Equilibrium& eq, int directions, double tolerance,
                               double max_deg, unsigned seed) {
  const LinearPlant lp = linearize(model, eq);
  const int nx = static_cast<int>(lp.A.rows());
  const int nv = static_cast<int>(lp.B.cols());
  const int w = model.has_head() ? 6 : 3;  // row of the eye's angular acceleration in xi
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  const Eigen::VectorXd no_input = Eigen::VectorXd::Zero(nv);
  std::vector<double> largest;
  const double step_deg = 0.05;
  for (int k = 0; k < directions; ++k) {
    const Vec3 n = Vec3(g(rng), g(rng), g(rng)).normalized();
    double ok_deg = 0.0;
    for (double delta = step_deg; delta <= max_deg + 1e-9; delta += step_deg) {
      Eigen::VectorXd xi = Eigen::VectorXd::Zero(nx);
      xi.head<3>() = (delta / kDegPerRad) * n;
      const Vec3 nonlinear = local_dynamics(model, eq, xi, no_input).segment<3>(w);
      const Vec3 linear = (lp.A * xi).segment<3>(w);
      if ((linear - nonlinear).norm() > tolerance * nonlinear.norm()) break;
      ok_deg = delta;
    }
    largest.push_back(ok_deg);
  }
  std::sort(largest.begin(), largest.end());
  LinearValidity v;
  v.directions = directions;
  v.min_deg = largest.front();
  v.p10_deg = largest[largest.size() / 10];
  v.median_deg = largest[largest.size() / 2];
  return v;
}

}  // namespace eyeplant
