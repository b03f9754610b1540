// Identification of the plant (core/identify) on the emulated robot: for robots drawn from seeds (every parameter
// perturbed by up to 5 %, every rest length by up to 1 mm, 3 periods late, sensor noise 0.0005 half-radians on r and
// 0.05 rad/s on w), recorded under the default excitation design, prints the excitation's length, the fit's time,
// the latency found, the held-out orientation RMS with the nominal and the identified plant, and the largest errors
// of the ratios k / I, D / I, of r_sp and of the rest lengths. Run: build/bin/eyeplant_bench_identify [robots]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "eyeplant/identify/plant_fit.hpp"
#include "eyeplant/plant/plant_perturbation.hpp"
#include "identify_helpers.hpp"

using namespace eyeplant;

namespace {
// seconds per call of f, the least of a few
template <class F>
double seconds(F&& f) {
  double best = 1e30;
  for (int i = 0; i < 3; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

void jacobian_cost(const PlantParams& nominal, const IdentificationData& data) {
  Eigen::VectorXd res;
  Eigen::MatrixXd jac;
  const double sim = seconds([&] { trajectory_residuals(nominal, data, 3, res); });
  std::printf("one simulation of the %.1f s: %.1f ms\n", static_cast<double>(data.periods()) * data.sample_time,
              1e3 * sim);
  for (const int n : {kFitParameters, kFirstEyeInsertion, kAllFitParameters}) {
    std::vector<int> ps(static_cast<std::size_t>(n));
    for (int p = 0; p < n; ++p) ps[static_cast<std::size_t>(p)] = p;
    const double sens = seconds([&] { trajectory_sensitivities(nominal, data, 3, ps, res, jac); });
    std::printf(
        "Jacobian of %2d parameters: sensitivities %.1f ms (%.1f simulations), central differences %d simulations\n", n,
        1e3 * sens, sens / sim, 2 * n);
  }
}
}  // namespace

int main(int argc, char** argv) {
  const int robots = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const PlantParams nominal = default_plant_params();
  const ExcitationDesign design;
  std::printf("%5s %8s %7s %8s %6s %7s %15s %15s %9s %9s %8s %9s %9s\n", "robot", "excite_s", "fit_s", "fit_cd_s",
              "cd/ex", "latency", "heldout_nom_deg", "heldout_id_deg", "k/I_err%", "D/I_err%", "rsp_err%", "l0_err_mm",
              "apart_se");
  for (int seed = 1; seed <= robots; ++seed) {
    PlantPerturbation pert;
    pert.seed = static_cast<std::uint64_t>(seed), pert.relative = 0.05, pert.rest_length_cables = kCables;
    const PlantParams robot = perturbed_plant(nominal, pert);
    const IdentificationData data = excited(nominal, robot, design, 3, 5e-4, 0.05);
    const PlantIdentification id = identify_plant(nominal, data);
    IdentifyOptions cd;
    cd.jacobian = IdentifyOptions::Jacobian::CentralDifferences;
    const PlantIdentification by_cd = identify_plant(nominal, data, cd);
    double apart = 0.0;  // the two fits' largest difference, in standard errors
    for (int p : id.fitted) {
      const FittedParameter& a = id.parameters[static_cast<std::size_t>(p)];
      apart =
          std::max(apart, std::abs(a.fitted - by_cd.parameters[static_cast<std::size_t>(p)].fitted) / a.standard_error);
    }
    double k_err = 0.0, d_err = 0.0, l_err = 0.0;
    for (int a = 0; a < 3; ++a) {
      k_err = std::max(k_err, std::abs(id.stiffness_to_inertia(a) * robot.inertia(a) / robot.cable_stiffness - 1.0));
      d_err = std::max(d_err, std::abs(id.damping_to_inertia(a) * robot.inertia(a) / robot.damping(a) - 1.0));
    }
    for (int m = 0; m < kCables; ++m)
      l_err = std::max(l_err, std::abs(id.plant.cables[static_cast<std::size_t>(m)].rest_length -
                                       robot.cables[static_cast<std::size_t>(m)].rest_length));
    std::printf("%5d %8.2f %7.2f %8.2f %6.1f %7d %15.4f %15.4f %9.3f %9.3f %8.3f %9.3f %9.2g%s%s\n", seed,
                static_cast<double>(data.periods()) * data.sample_time, id.seconds, by_cd.seconds,
                by_cd.seconds / id.seconds, id.latency_periods, id.held_out_rms_nominal_deg, id.held_out_rms_deg,
                100.0 * k_err, 100.0 * d_err, 100.0 * std::abs(id.plant.spindle_radius / robot.spindle_radius - 1.0),
                1e3 * l_err, apart, id.converged ? "" : "  (did not converge)",
                by_cd.converged ? "" : "  (differences: did not converge)");
  }
  PlantPerturbation pert;
  pert.seed = 1, pert.relative = 0.05, pert.rest_length_cables = kCables;
  jacobian_cost(nominal, excited(nominal, perturbed_plant(nominal, pert), design, 3, 5e-4, 0.05));
}
