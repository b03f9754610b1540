#include "eyeplant/planners/fixation.hpp"

#include <Eigen/QR>

#include "eyeplant/common/rotation.hpp"
#include "eyeplant/linearize/linearization.hpp"

namespace eyeplant {

namespace {
constexpr double kActive = 1e-7;  // rad: a constraint within this of its bound is active
}  // namespace

Fixation fixation_cost(const PretensionSolver& solver, const Pretension& p) {
  const PlantModel& model = solver.model();
  const PlantParams& pp = model.params();
  const Mat3 rot = quat_from_rvec(p.rvec).toRotationMatrix();
  Mat3 k_eta;
  Eigen::Matrix<double, 3, 6> b_u;
  cable_jacobians(model, rot, p.u, k_eta, b_u);
  PlantData d;
  model.eval_cables(rot, Vec6::Zero(), d);  // the floor's bound, as the solver sets it: lower_m = (floor - a_m) / b_m

  Fixation f;
  f.value = p.u.squaredNorm();
  // stationarity: columns B' (torque balance), -(e_ag + e_ant) (active pairs), -e_m (active bounds)
  Eigen::Matrix<double, 6, 12> a = Eigen::Matrix<double, 6, 12>::Zero();
  a.leftCols<3>() = b_u.transpose();
  int cols = 3;
  for (const auto& [ag, ant] : kAntagonistPairs)
    if (p.u(ag) + p.u(ant) - 2.0 * solver.options().theta < kActive) {
      a(ag, cols) = a(ant, cols) = -1.0;
      ++cols;
      ++f.active_pairs;
    }
  std::array<int, kCables> bound_of{};
  std::array<Vec3, kCables> dlower{};
  const double floor = std::max(pp.ranges.tension_floor, 1e-9);
  for (int m = 0; m < kCables; ++m) {
    const double kl = pp.cable_stiffness / pp.cables[m].rest_length;
    const double lower = (floor - kl * (d.length(m) - pp.cables[m].rest_length)) / (kl * pp.spindle_radius);
    if (p.u(m) - std::max(0.0, lower) >= kActive) continue;
    // at the floor, dlength_m/deta = -(Q_m x phi_m)' in the eye frame (the cable's torque per unit tension), so
    // dlower_m/deta = (Q_m x phi_m)_eye / rho; at u_m = 0 the bound does not move
    const std::size_t i = static_cast<std::size_t>(f.active_floors + f.active_zeros);
    bound_of[i] = cols;
    dlower[i] =
        lower > 0.0 ? Vec3(rot.transpose() * d.insertion[m].cross(d.direction[m]) / pp.spindle_radius) : Vec3::Zero();
    a(m, cols++) = -1.0;
    ++(lower > 0.0 ? f.active_floors : f.active_zeros);
  }
  const Eigen::VectorXd y = Eigen::MatrixXd(a.leftCols(cols)).colPivHouseholderQr().solve(Eigen::VectorXd(-2.0 * p.u));
  f.gradient_eta = k_eta.transpose() * y.head<3>();
  for (int i = 0; i < f.active_floors + f.active_zeros; ++i)
    f.gradient_eta += y(bound_of[static_cast<std::size_t>(i)]) * dlower[static_cast<std::size_t>(i)];
  for (int i = 0; i < 3; ++i)
    f.gradient_rvec(i) = f.gradient_eta.dot(rot.transpose() * omega_from_rdot(p.rvec, Vec3::Unit(i)));
  return f;
}

}  // namespace eyeplant
