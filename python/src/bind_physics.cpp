// The plant and its physics: configuration, simulate, pretension, linearize (000 eqs. 9-16), and the analyses
// on arrays (001 eqs. 6-11).
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "convert.hpp"
#include "eyeplant/analysis/population.hpp"
#include "eyeplant/analysis/regression.hpp"
#include "eyeplant/analysis/saccade_measures.hpp"
#include "eyeplant/linearize/linearization.hpp"
#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/pretension/pretension.hpp"
#include "eyeplant/sim/motor_noise.hpp"

namespace eyeplant::py {

namespace {
pyb::array_t<double> matrix_to_numpy(const Eigen::MatrixXd& m) {
  std::vector<double> flat(static_cast<std::size_t>(m.size()));
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(flat.data(), m.rows(), m.cols()) =
      m;
  return to_numpy(std::move(flat), {m.rows(), m.cols()});
}

std::vector<Sample> samples_from(const pyb::handle& r, const pyb::handle& omega) {
  const auto rr = pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast>::ensure(r);
  const auto ww = pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast>::ensure(omega);
  if (!rr || !ww || rr.ndim() != 2 || rr.shape(1) != 3 || ww.ndim() != 2 || ww.shape(1) != 3 ||
      rr.shape(0) != ww.shape(0))
    throw std::invalid_argument("r and omega must be (N, 3) arrays of the same N, one row per 1 ms sample");
  std::vector<Sample> s(static_cast<std::size_t>(rr.shape(0)));
  for (std::size_t k = 0; k < s.size(); ++k) {
    s[k].t_ms = static_cast<double>(k);
    s[k].r = Eigen::Map<const Vec3>(rr.data() + 3 * k);
    s[k].omega = Eigen::Map<const Vec3>(ww.data() + 3 * k);
  }
  return s;
}
}  // namespace

void bind_physics(pyb::module_& m) {
  pyb::class_<PlantParams>(m, "Plant",
                           "A plant configuration: the seeds' (no argument), a dict of fields over it, or a JSON file")
      .def(pyb::init([](const pyb::object& config) { return plant_from(config); }), pyb::arg("config") = pyb::none())
      .def(
          "to_dict", [](const PlantParams& p) { return to_python(plant_params_to_json(p)); }, "the whole configuration")
      .def(
          "json", [](const PlantParams& p, int indent) { return plant_params_to_json(p).dump(indent); },
          pyb::arg("indent") = 2, "as `eyeplant config --print` writes it")
      .def_property_readonly(
          "hash", [](const PlantParams& p) { return plant_hash(p); }, "the plant hash that keys its caches")
      .def("__repr__", [](const PlantParams& p) { return "<eyeplant.Plant " + plant_hash(p) + ">"; });

  m.def(
      "simulate",
      [](const pyb::handle& commands, const pyb::object& plant, const pyb::handle& initial_rvec, std::uint64_t seed) {
        const PlantParams params = plant_from(plant);
        const std::vector<Vec6> u = commands_in_range(commands, params.ranges);
        const Vec3 r0 = rvec_in_range(initial_rvec, params.ranges, "initial_rvec");
        Trajectory t;
        {
          pyb::gil_scoped_release free;
          const PlantModel model(params);
          auto integrator = make_integrator(model);
          const std::vector<Vec6> delivered =
              u.empty() ? u
                        : noisy_commands(u, u.front(), params.motor_noise, 1e3 * params.integrator.sample_time, seed);
          t = simulate(*integrator, PlantState::at_rest(r0), delivered);
        }
        return trajectory_to_python(t);
      },
      pyb::arg("commands"), pyb::arg("plant") = pyb::none(), pyb::arg("initial_rvec") = std::vector<double>{0, 0, 0},
      pyb::arg("seed") = 1,
      "Drive the plant from rest at initial_rvec (half-radians) with one (6,) row of motor angles per sample (1 ms);\n"
      "returns t_ms, r, omega, tension, slack as arrays, ok and message (a run that leaves the range stops there).");

  m.def(
      "pretension",
      [](const pyb::handle& rvec, const pyb::object& plant, double theta) {
        const PlantModel model(plant_from(plant));
        const Vec3 r = vec3_from(rvec, "rvec");
        PretensionOptions o;
        o.theta = theta;
        Pretension p;
        {
          pyb::gil_scoped_release free;
          p = PretensionSolver(model, o).solve(r);
        }
        pyb::dict d;
        d["rvec"] = rows_to_numpy<3>({p.rvec}).attr("reshape")(3);
        d["u"] = rows_to_numpy<6>({p.u}).attr("reshape")(6);
        d["tension"] = rows_to_numpy<6>({p.tension}).attr("reshape")(6);
        d["residual_torque"] = rows_to_numpy<3>({p.residual_torque}).attr("reshape")(3);
        return d;
      },
      pyb::arg("rvec") = std::vector<double>{0, 0, 0}, pyb::arg("plant") = pyb::none(), pyb::arg("theta") = 2.0,
      "The resting motor angles that hold the eye at rvec (000 eq. 28), their tensions and the torque left.");

  m.def(
      "linearize",
      [](const pyb::handle& rvec, const pyb::object& plant, double theta) {
        const PlantModel model(plant_from(plant));
        PretensionOptions o;
        o.theta = theta;
        const Pretension p = PretensionSolver(model, o).solve(vec3_from(rvec, "rvec"));
        Equilibrium eq;
        eq.eye_in_head = quat_from_rvec(p.rvec);
        eq.u = p.u;
        const LinearPlant lin = linearize(model, eq);
        return pyb::make_tuple(matrix_to_numpy(lin.A), matrix_to_numpy(lin.B));
      },
      pyb::arg("rvec") = std::vector<double>{0, 0, 0}, pyb::arg("plant") = pyb::none(), pyb::arg("theta") = 2.0,
      "The continuous-time linear plant (A, B) at the pretension equilibrium of rvec (000 eqs. 9-16):\n"
      "d xi/dt = A xi + B du, xi = [eta (3), delta omega (3)].");

  m.def(
      "measure_saccade",
      [](const pyb::handle& r, const pyb::handle& omega, double threshold) {
        const SaccadeMeasures x = measure_saccade(samples_from(r, omega), threshold);
        pyb::dict d;
        d["onset"] = x.onset, d["offset"] = x.offset, d["duration_ms"] = x.duration_ms,
        d["peak_velocity_deg_s"] = x.peak_velocity_deg_s;
        d["time_to_peak_ms"] = x.time_to_peak_ms, d["amplitude_deg"] = x.amplitude_deg,
        d["direction_deg"] = x.direction_deg;
        d["curvature"] = x.curvature, d["hv_velocity_correlation"] = x.hv_velocity_correlation;
        d["dh_deg"] = x.dh_deg, d["dv_deg"] = x.dv_deg;
        return d;
      },
      pyb::arg("r"), pyb::arg("omega"), pyb::arg("threshold") = 0.1,
      "Onset, offset (speed crossing threshold x peak), duration, peak velocity, amplitude, direction and curvature "
      "(001 eq. 10)\n"
      "of one saccade's 1 ms samples.");

  m.def(
      "fit_line",
      [](const std::vector<double>& x, const std::vector<double>& y) {
        const LineFit f = fit_line(x, y);
        pyb::dict d;
        d["a"] = f.a, d["b"] = f.b, d["r2"] = f.r2, d["n"] = f.n, d["se_a"] = f.se_a, d["se_b"] = f.se_b;
        d["ci95_a"] = pyb::make_tuple(f.ci95_a[0], f.ci95_a[1]);
        d["ci95_b"] = pyb::make_tuple(f.ci95_b[0], f.ci95_b[1]);
        return d;
      },
      pyb::arg("x"), pyb::arg("y"),
      "y = a + b x by least squares, with standard errors and 95 % intervals (as in summary.json).");

  m.def(
      "fit_listing_plane",
      [](const pyb::handle& r, int independent) {
        std::vector<Vec3> rows;
        const auto rr = pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast>::ensure(r);
        if (!rr || rr.ndim() != 2 || rr.shape(1) != 3)
          throw std::invalid_argument("r must be an (N, 3) array of rotation vectors");
        for (pyb::ssize_t k = 0; k < rr.shape(0); ++k) rows.emplace_back(Eigen::Map<const Vec3>(rr.data() + 3 * k));
        const ListingFit f = fit_listing_plane(rows, independent);
        pyb::dict d;
        d["alpha"] = f.alpha, d["beta"] = f.beta, d["width_deg"] = f.width_deg, d["se_alpha"] = f.se_alpha,
        d["se_beta"] = f.se_beta;
        d["ci95_alpha"] = pyb::make_tuple(f.ci95_alpha[0], f.ci95_alpha[1]);
        d["ci95_beta"] = pyb::make_tuple(f.ci95_beta[0], f.ci95_beta[1]);
        d["n"] = f.n;
        return d;
      },
      pyb::arg("r"), pyb::arg("independent") = 0,
      "Listing's plane r_x = alpha r_y + beta r_z through the origin (001 eq. 11); `independent` observations for the\n"
      "intervals (0: every row; the samples of one saccade are not independent, so pass the number of saccades).");
}

}  // namespace eyeplant::py
