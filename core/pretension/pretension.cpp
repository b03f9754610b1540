#include "eyeplant/pretension/pretension.hpp"

#include <nlopt.h>

#include <cmath>
#include <sstream>

#include "eyeplant/common/rotation.hpp"
#include "eyeplant/plant/plant_ranges.hpp"

namespace eyeplant {

namespace {
// At a fixed orientation and with every cable taut (tension above a positive floor), the tension of
// 002 eq. S5 is affine in u, T_m = a_m + b_m u_m, and the elastic torque sum_m c_m T_m is linear:
// eq. 28 is then a convex QP, solved here with NLopt's SLSQP.
struct Problem {
  Vec6 a, b;
  Eigen::Matrix<double, 3, 6> c;  // Q_m x phi_m, head frame
  double theta;
  double torque_scale;  // brings the torque constraint to order one
};

double objective(unsigned, const double* u, double* grad, void*) {
  double f = 0.0;
  for (int m = 0; m < kCables; ++m) {
    f += u[m] * u[m];
    if (grad) grad[m] = 2.0 * u[m];
  }
  return f;
}

void torque_balance(unsigned, double* result, unsigned, const double* u, double* grad, void* data) {
  const Problem& p = *static_cast<const Problem*>(data);
  for (int i = 0; i < 3; ++i) {
    result[i] = 0.0;
    for (int m = 0; m < kCables; ++m) {
      result[i] += p.torque_scale * p.c(i, m) * (p.a(m) + p.b(m) * u[m]);
      if (grad) grad[i * kCables + m] = p.torque_scale * p.c(i, m) * p.b(m);
    }
  }
}

void pair_sums(unsigned, double* result, unsigned, const double* u, double* grad, void* data) {
  const Problem& p = *static_cast<const Problem*>(data);
  for (int k = 0; k < 3; ++k) {
    const auto [ag, ant] = kAntagonistPairs[k];
    result[k] = 2.0 * p.theta - u[ag] - u[ant];  // <= 0
    if (grad) {
      for (int m = 0; m < kCables; ++m) grad[k * kCables + m] = 0.0;
      grad[k * kCables + ag] = -1.0;
      grad[k * kCables + ant] = -1.0;
    }
  }
}

std::string describe(const Vec3& r) {
  std::ostringstream s;
  s << "r = [" << r.x() << ", " << r.y() << ", " << r.z() << "] (azimuth " << azimuth_deg(r) << " deg, elevation "
    << elevation_deg(r) << " deg)";
  return s.str();
}
}  // namespace

PretensionSolver::PretensionSolver(const PlantModel& model, PretensionOptions options)
    : model_(model), options_(options) {
  if (!(options_.theta >= 0.0))
    throw std::invalid_argument("pretension: theta must be a non-negative number of radians");
}

Pretension PretensionSolver::solve(const Vec3& r, const Vec6* warm) const {
  const PlantParams& pp = model_.params();
  if (const std::string why = orientation_range_violation(pp.ranges, r, "pretension: the orientation"); !why.empty())
    throw PretensionError(why);
  const double floor = pp.ranges.tension_floor;
  PlantData d;
  const Mat3 rot = quat_from_rvec(r).toRotationMatrix();
  model_.eval_cables(rot, Vec6::Zero(), d);
  Problem prob;
  prob.theta = options_.theta;
  prob.torque_scale = 1.0 / (pp.cable_stiffness * pp.spindle_radius * pp.eye_radius / pp.cables[0].rest_length);
  double lower[kCables];
  for (int m = 0; m < kCables; ++m) {
    const double l0 = pp.cables[m].rest_length;
    const double straight = d.length(m);  // at u = 0 the length is the straight distance
    prob.a(m) = pp.cable_stiffness / l0 * (straight - l0);
    prob.b(m) = pp.cable_stiffness / l0 * pp.spindle_radius;
    prob.c.col(m) = d.insertion[m].cross(d.direction[m]);
    // tension floor as a bound (keeps every cable taut, so the affine model above is exact); u >= 0
    lower[m] = std::max(0.0, (std::max(floor, 1e-9) - prob.a(m)) / prob.b(m));
  }

  nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, kCables);
  nlopt_set_min_objective(opt, objective, nullptr);
  const double eq_tol[3] = {1e-12, 1e-12, 1e-12}, in_tol[3] = {1e-12, 1e-12, 1e-12};
  nlopt_add_equality_mconstraint(opt, 3, torque_balance, &prob, eq_tol);
  nlopt_add_inequality_mconstraint(opt, 3, pair_sums, &prob, in_tol);
  nlopt_set_lower_bounds(opt, lower);
  nlopt_set_xtol_rel(opt, 1e-12);
  nlopt_set_ftol_abs(opt, 1e-14);
  nlopt_set_maxeval(opt, options_.max_evaluations);
  double u[kCables];
  for (int m = 0; m < kCables; ++m) u[m] = std::max(lower[m], warm ? (*warm)(m) : options_.theta);
  double f = 0.0;
  const nlopt_result status = nlopt_optimize(opt, u, &f);
  const int evaluations = nlopt_get_numevals(opt);
  nlopt_destroy(opt);
  // NLOPT_ROUNDOFF_LIMITED and NLOPT_MAXEVAL_REACHED keep the last iterate: it is checked like any other.
  if (status < 0 && status != NLOPT_ROUNDOFF_LIMITED)
    throw PretensionError("pretension at " + describe(r) + ": NLopt failed (" + nlopt_result_to_string(status) + ")");

  Pretension out;
  out.rvec = r;
  out.u = Eigen::Map<const Vec6>(u);
  out.evaluations = evaluations;
  model_.eval_cables(rot, out.u, d);  // checked on the plant itself, not on the solver's model
  out.tension = d.tension;
  out.residual_torque = d.elastic_torque;
  std::ostringstream why;
  if (out.residual_torque.norm() > options_.torque_tol)
    why << "the elastic torque cannot be balanced (residual " << out.residual_torque.norm() << " N m)";
  else if (out.tension.minCoeff() < floor * (1.0 - 1e-9) - 1e-12)
    why << "a cable falls below the tension floor of " << floor << " N (" << out.tension.minCoeff() << " N)";
  else
    for (const auto& [ag, ant] : kAntagonistPairs)
      if (out.u(ag) + out.u(ant) < 2.0 * options_.theta - 1e-9)
        why << "the " << kCableNames[ag] << "-" << kCableNames[ant] << " pair sums to " << out.u(ag) + out.u(ant)
            << " rad, below 2 theta = " << 2.0 * options_.theta << " rad";
  if (!why.str().empty())
    throw PretensionError("the orientation " + describe(r) + " cannot be held at rest: " + why.str());
  return out;
}

}  // namespace eyeplant
