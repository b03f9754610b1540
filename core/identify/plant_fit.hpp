// Identification of the plant from its own motion: the physical parameters of the model fitted by least squares over
// simulated trajectories (Levenberg-Marquardt, Eigen's unsupported module, on the residuals' exact forward
// sensitivities of trajectory_residuals.hpp) to the orientations a robot measured under the commands it was sent.
//
// Motion alone cannot fix the stiffness k, the inertia I and the damping D together: scaling all three by one factor
// leaves I w' + D w = tau(k) (002 eqs. S1-S2 with the tensions of eq. S5 linear in k) and so every motion unchanged.
// The inertia's scale is therefore held: I_x at the nominal plant's value or the build's (an option), with I_y and I_z
// fitted (or held too), and k and D fitted: what is identified is the ratios k / I and D / I.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "eyeplant/identify/trajectory_residuals.hpp"

namespace eyeplant {

struct IdentifyOptions {
  std::optional<Vec3> inertia;  // kg m^2: the build's (I_x held, I_y and I_z the start); none: the nominal plant's
  int max_latency_periods = 10;
  // Each cable's head insertion too (3 coordinates each), where the data identify it apart from the rest: a move
  // along the cable is its rest length's, so it is held and named unless the orientations the cable takes tell them
  // apart. Off: they are the configuration's, and not listed.
  bool insertions = false;
  // Each cable's eye insertion too (on the globe, eye frame; with the head insertions): likewise fitted where the data
  // identify it, held and named where not.
  bool eye_insertions = false;
  MotorRange range;       // a command at its bounds is a saturated motor
  double min_ms = 500.0;  // the least data accepted
  double held_out = 0.2;  // the end of each run, not fitted, on which the fit is checked (split_held_out)
  // A parameter is held at nominal, not fitted, when a change of its unit (1 % of k, D, r_sp, I; 0.1 mm of l0) moves
  // the orientation by less than this RMS (half-radians; 1e-7 is 1.1e-5 deg), or when its column of the scaled
  // Jacobian is the others' combination but for a fraction below 1 / sqrt(max_variance_inflation).
  double min_sensitivity = 1e-7;
  double max_variance_inflation = 1e8;
  // simulations of the whole data per fit: a Jacobian counts one (sensitivities) or 2 per parameter (differences)
  int max_evaluations = 400;
  std::array<bool, kFitParameters> hold{};  // held at nominal by the caller's choice
  // The Jacobian of the fit, the collinearity analysis and the standard errors: the exact sensitivities, or central
  // differences of the simulation (a step of 1e-3 fit units; what the fit used before, kept to compare with).
  enum class Jacobian { Sensitivities, CentralDifferences };
  Jacobian jacobian = Jacobian::Sensitivities;
  // Called after the fit at each latency tried (periods, the residual RMS it left in deg): the fit's progress.
  std::function<void(int, double)> on_latency;
};

struct FittedParameter {
  std::string name;
  double nominal = 0.0, fitted = 0.0;
  double standard_error = 0.0;  // SI units, from sigma^2 (J^T J)^-1 at the optimum; 0 when held
  bool identified = false;      // false: held at nominal (held_because says why)
  std::string held_because;
};

struct PlantIdentification {
  PlantParams nominal;  // the plant the fit started from
  PlantParams plant;    // the nominal plant with the fitted parameters and the inertia held
  // kFitParameters, kFirstEyeInsertion with insertions, kAllFitParameters with eye insertions, in that order
  std::vector<FittedParameter> parameters;
  std::vector<int> fitted;           // the indices of the identified ones
  Eigen::MatrixXd correlation;       // among `fitted`, in that order
  Vec3 inertia_held = Vec3::Zero();  // the inertia the fit started from: its x is held
  Vec3 stiffness_to_inertia_nominal = Vec3::Zero(), stiffness_to_inertia = Vec3::Zero();  // k / I per axis, N/(kg m^2)
  Vec3 damping_to_inertia_nominal = Vec3::Zero(), damping_to_inertia = Vec3::Zero();      // D / I per axis, 1/s
  // Whole periods from a command sent to the motors holding it: the plant is fitted at each of 0..max_latency and
  // the latency whose fit leaves the least residual taken (latency_rms_deg: the fitted residual RMS at each).
  int latency_periods = 0, nominal_latency_periods = 0;  // the latter: the nominal plant's best, as it is checked
  std::vector<double> latency_rms_deg;
  // orientation residual RMS (2 |r_sim - r_meas|), deg: the nominal plant's at its best latency, and the identified's
  double rms_nominal_deg = 0.0, rms_deg = 0.0;
  // the same on the held-out part (NaN without one), each plant at its latency; `nominal` the plant checked (the
  // configuration's, with the inertia held when one was given)
  double held_out_rms_nominal_deg = 0.0, held_out_rms_deg = 0.0;
  double held_out_ms = 0.0;
  int evaluations = 0, iterations = 0;
  bool converged = false;
  std::string message;  // the optimizer's stop, in a sentence
  double seconds = 0.0;
};

// The fit. Throws std::invalid_argument with identification_data_violation's sentence for data that cannot identify a
// plant.
PlantIdentification identify_plant(const PlantParams& nominal, const IdentificationData& data,
                                   const IdentifyOptions& options = {});

}  // namespace eyeplant
