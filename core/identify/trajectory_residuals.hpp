// What identification minimizes, and its exact derivatives: the orientation residuals of a plant simulated along a
// recording's runs, and their forward sensitivities to the fit parameters (fit_parameters.hpp).
//
// The simulation is the plant's RK4 at its sample time (linearize/rk4_linearization.hpp: rk4_substeps steps per
// period, whatever integrator the configuration names; docs/identify.md says why), and the sensitivities are those of
// that discretization exactly: S_{k+1} = Phi_k S_k + Psi_k through each RK4 stage, with Phi from the rhs Jacobians
// the physics planner's adjoint uses and Psi from d f / d p (rhs_parameter_jacobian), then the quaternion's
// renormalization.
#pragma once

#include <Eigen/Core>
#include <span>

#include "eyeplant/identify/fit_parameters.hpp"
#include "eyeplant/identify/identification_data.hpp"
#include "eyeplant/plant/plant_model.hpp"

namespace eyeplant {

// d f / d p of the plant's right-hand side, one column per parameter, SI units.
inline constexpr int kMaxSensitivities = kAllFitParameters;
using ParameterJacobian =
    Eigen::Matrix<double, kStateDim, Eigen::Dynamic, Eigen::ColMajor, kStateDim, kMaxSensitivities>;

// d f / d p at x under u (no head torque) for the parameters ps (at most kMaxSensitivities): through the eye's
// torque R' tau - D w_rel (002 eqs. S2-S5) into I w' = tau_e - w x I w (eq. S1) and the head's reaction (003 eqs.
// 3.14, 3.23). Analytic for k, D, r_sp, I and l0 on any plant, and for the head and eye insertions of straight cables;
// an insertion of a wrapped cable or a rectus with its pulley by central differences of that cable's torque
// (PlantModel::eval_cable). A slack cable contributes nothing (the kink's one-sided derivative on the slack side).
void rhs_parameter_jacobian(const PlantModel& model, const StateVec& x, const Vec6& u, std::span<const int> ps,
                            ParameterJacobian& f, PlantData& pd);

// The residuals of a plant on the data: per period (i >= 1) of every run, r_sim - r_meas (half-radians), the
// simulation starting from the run's measured first state with the motors holding the commands `latency` periods
// late. A run that leaves the range (a runaway, a state no longer finite) fills its remaining residuals with 1.
void trajectory_residuals(const PlantParams& plant, const IdentificationData& data, int latency, Eigen::VectorXd& out);

// The same residuals and their Jacobian d out / d p for the parameters ps (SI units, a column each; rows of the
// residuals after a run left the range are zero). Throws std::invalid_argument for more than kMaxSensitivities.
void trajectory_sensitivities(const PlantParams& plant, const IdentificationData& data, int latency,
                              std::span<const int> ps, Eigen::VectorXd& out, Eigen::MatrixXd& jac);

}  // namespace eyeplant
