#include "convert.hpp"

#include <pybind11/stl.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "eyeplant/common/rotation.hpp"
#include "eyeplant/planners/cost_table.hpp"
#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/plant/plant_ranges.hpp"

namespace eyeplant::py {

pyb::object to_python(const nlohmann::json& j) { return pyb::module_::import("json").attr("loads")(j.dump()); }

nlohmann::json to_json(const pyb::handle& o) {
  const std::string text = pyb::str(pyb::module_::import("json").attr("dumps")(o));
  return nlohmann::json::parse(text);
}

pyb::array_t<double> to_numpy(std::vector<double>&& data, std::vector<pyb::ssize_t> shape) {
  auto* owned = new std::vector<double>(std::move(data));
  pyb::capsule free_when_done(owned, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  std::vector<pyb::ssize_t> strides(shape.size(), static_cast<pyb::ssize_t>(sizeof(double)));
  for (std::size_t i = shape.size(); i-- > 1;) strides[i - 1] = strides[i] * shape[i];
  return pyb::array_t<double>(shape, strides, owned->data(), free_when_done);
}

std::vector<Vec6> commands_from(const pyb::handle& a, const char* what) {
  const auto arr = pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast>::ensure(a);
  if (!arr || arr.ndim() != 2 || arr.shape(1) != 6)
    throw std::invalid_argument(std::string(what) +
                                " must be an (N, 6) array of motor angles (rad, order IR MR SR LR IO SO)");
  std::vector<Vec6> u(static_cast<std::size_t>(arr.shape(0)));
  const double* p = arr.data();
  for (std::size_t k = 0; k < u.size(); ++k, p += 6) {
    u[k] = Eigen::Map<const Vec6>(p);
    if (!u[k].allFinite())
      throw std::invalid_argument(std::string(what) + " row " + std::to_string(k) +
                                  " holds a number that is not finite");
  }
  return u;
}

std::vector<Vec6> commands_in_range(const pyb::handle& a, const RangeParams& ranges, const char* what) {
  std::vector<Vec6> u = commands_from(a, what);
  for (std::size_t k = 0; k < u.size(); ++k)
    if (const std::string why = command_range_violation(ranges, u[k]); !why.empty())
      throw std::invalid_argument(std::string(what) + " row " + std::to_string(k) + ": " + why);
  return u;
}

std::vector<TrackingPoint> tracking_points_from(const pyb::handle& plan) {
  using Array = pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast>;
  const char* what = "feedback must be a plan answered with feedback_gains=True";
  if (!pyb::isinstance<pyb::dict>(plan)) throw std::invalid_argument(what);
  const pyb::dict d = plan.cast<pyb::dict>();
  if (!d.contains("feedback_gains") || !d.contains("trajectory") || !pyb::isinstance<pyb::dict>(d["trajectory"]))
    throw std::invalid_argument(what);
  const pyb::dict t = d["trajectory"].cast<pyb::dict>();
  const auto k = Array::ensure(d["feedback_gains"]);
  const auto r = t.contains("r") ? Array::ensure(t["r"]) : Array(),
             w = t.contains("omega") ? Array::ensure(t["omega"]) : Array();
  if (!k || !r || !w || k.ndim() != 2 || k.shape(1) != 36 || r.ndim() != 2 || r.shape(1) != 3 || w.ndim() != 2 ||
      w.shape(1) != 3 || r.shape(0) < k.shape(0) || w.shape(0) < k.shape(0))
    throw std::invalid_argument(std::string(what) + ": (N, 36) gains at N trajectory samples");
  std::vector<TrackingPoint> out(static_cast<std::size_t>(k.shape(0)));
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = {{Eigen::Map<const Vec3>(r.data() + 3 * i), Eigen::Map<const Vec3>(w.data() + 3 * i)},
              Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(k.data() + 36 * i)};
  return out;
}

Vec3 rvec_in_range(const pyb::handle& a, const RangeParams& ranges, const char* what) {
  const Vec3 r = vec3_from(a, what);
  if (const std::string why = orientation_range_violation(ranges, r, what); !why.empty())
    throw std::invalid_argument(why);
  return r;
}

Vec3 vec3_from(const pyb::handle& a, const char* what) {
  const auto arr = pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast>::ensure(a);
  if (!arr || arr.size() != 3) throw std::invalid_argument(std::string(what) + " must be three numbers");
  const Vec3 v(arr.data()[0], arr.data()[1], arr.data()[2]);
  if (!v.allFinite()) throw std::invalid_argument(std::string(what) + " must be three finite numbers");
  return v;
}

PlantParams plant_from(const pyb::handle& config) {
  if (config.is_none()) return default_plant_params();
  if (pyb::isinstance<pyb::str>(config)) return load_plant_config(config.cast<std::string>());
  if (pyb::isinstance<pyb::dict>(config)) return plant_params_from_json(to_json(config));
  throw std::invalid_argument(
      "plant must be None (the seeds' plant), a dict of configuration fields or a JSON file's path");
}

pyb::dict trajectory_to_python(const Trajectory& t) {
  const std::size_t n = t.samples.size();
  std::vector<double> time(n), r(3 * n), w(3 * n), tension(6 * n), slack(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Sample& s = t.samples[k];
    time[k] = s.t_ms;
    for (int i = 0; i < 3; ++i) r[3 * k + i] = s.r(i), w[3 * k + i] = s.omega(i);
    for (int i = 0; i < 6; ++i) tension[6 * k + i] = s.tension(i);
    slack[k] = s.slack() ? 1.0 : 0.0;
  }
  const auto rows = static_cast<pyb::ssize_t>(n);
  pyb::dict d;
  d["t_ms"] = to_numpy(std::move(time), {rows});
  d["r"] = to_numpy(std::move(r), {rows, 3});
  d["omega"] = to_numpy(std::move(w), {rows, 3});
  d["tension"] = to_numpy(std::move(tension), {rows, 6});
  d["slack"] = to_numpy(std::move(slack), {rows}).attr("astype")("bool");
  d["ok"] = t.ok();
  d["message"] = t.message;
  d["slack_samples"] = t.slack_samples;
  return d;
}

namespace {
std::string type_name(const pyb::handle& o) { return pyb::str(pyb::type::of(o).attr("__name__")); }

// A Python number (int, float, numpy scalar) as a double; anything else a sentence naming `what` and the type given,
// not pybind's "Unable to cast Python instance".
double number_from(const pyb::handle& o, const std::string& what) {
  if (pyb::isinstance<pyb::bool_>(o) || pyb::isinstance<pyb::str>(o) || !pyb::hasattr(o, "__float__"))
    throw std::invalid_argument(what + " must be a number (got " + type_name(o) + " " + std::string(pyb::repr(o)) +
                                ")");
  return o.attr("__float__")().cast<double>();
}

int whole_from(const pyb::handle& o, const std::string& what) {
  const double v = number_from(o, what);
  if (!(std::abs(v) < 1e9) || v != std::floor(v))
    throw std::invalid_argument(what + " must be a whole number (got " + std::string(pyb::repr(o)) + ")");
  return static_cast<int>(v);
}

std::pair<double, double> az_el(const pyb::handle& a, const char* what, const RangeParams& ranges) {
  const auto arr = pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast>::ensure(a);
  if (!arr || arr.size() != 2 || !std::isfinite(arr.data()[0]) || !std::isfinite(arr.data()[1]))
    throw std::invalid_argument(std::string(what) + " must be (azimuth, elevation) in degrees, two finite numbers");
  if (const std::string why = goal_angle_violation(ranges, arr.data()[0], arr.data()[1]); !why.empty())
    throw std::invalid_argument(std::string(what) + ": " + why);
  return {arr.data()[0], arr.data()[1]};
}
}  // namespace

PlanRequest plan_request(const pyb::handle& goal_deg, const pyb::handle& from_deg, const pyb::handle& weights,
                         const pyb::handle& beta, const pyb::handle& window, const pyb::handle& durations, int hold_ms,
                         const std::string& goal, const RangeParams& ranges) {
  PlanRequest req;
  const std::optional<GoalKind> kind = goal_kind_named(goal);
  if (!kind)
    throw std::invalid_argument(
        "goal must be '3d' (the orientation, zero torsion) or '2d' (the line of sight alone; got '" + goal + "')");
  req.goal_kind = *kind;
  const auto [az, el] = az_el(goal_deg, "goal_deg", ranges);
  const auto [az0, el0] = az_el(from_deg, "from_deg", ranges);
  req.goal = rvec_from_az_el_deg(az, el);
  req.start = rvec_from_az_el_deg(az0, el0);
  if (!weights.is_none()) {
    if (!pyb::isinstance<pyb::dict>(weights))
      throw std::invalid_argument("weights must be a dict of cost terms to numbers, e.g. {'energy': 0.1} (got " +
                                  type_name(weights) + ")");
    for (const auto& [k, v] : weights.cast<pyb::dict>()) {
      const std::string name = pyb::str(k);
      const std::optional<CostTerm> term = cost_term_named(name);
      if (!term)
        throw std::invalid_argument("unknown cost term '" + name + "' (the terms are " + cost_term_names() + ")");
      const double w = number_from(v, "the weight of '" + name + "'");
      if (!std::isfinite(w) || w < 0.0)
        throw std::invalid_argument("the weight of '" + name + "' must be a non-negative number");
      req.weights.lambda[static_cast<int>(*term)] = w;
    }
  }
  if (!beta.is_none()) req.weights.beta = number_from(beta, "beta");
  if (!window.is_none()) req.weights.window = whole_from(window, "window");
  if (!durations.is_none()) {
    const std::string what = "durations (whole milliseconds, e.g. [50, 70, 90])";
    if (pyb::isinstance<pyb::str>(durations) || !pyb::isinstance<pyb::iterable>(durations))
      throw std::invalid_argument(what + " must be a list of numbers (got " + type_name(durations) + ")");
    for (const pyb::handle d : durations) req.durations_ms.push_back(whole_from(d, "each of " + what));
  }
  req.execution.hold_ms = hold_ms;
  return req;
}

}  // namespace eyeplant::py
