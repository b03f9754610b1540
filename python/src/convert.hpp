// What crosses between Python and core: JSON as Python objects (through Python's json module, exactly), arrays
// handed to numpy without a copy (the array owns the moved vector), and the arguments users write by hand.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <vector>

#include "eyeplant/linearize/tracking_feedback.hpp"
#include "eyeplant/planners/planner.hpp"
#include "eyeplant/plant/plant_params.hpp"
#include "eyeplant/sim/simulation.hpp"

namespace eyeplant::py {

namespace pyb = pybind11;

pyb::object to_python(const nlohmann::json& j);
nlohmann::json to_json(const pyb::handle& o);

// A numpy array of `shape` over `data`, which it takes over (no copy).
pyb::array_t<double> to_numpy(std::vector<double>&& data, std::vector<pyb::ssize_t> shape);
// Rows of fixed-size vectors as an (N, n) array.
template <int n>
pyb::array_t<double> rows_to_numpy(const std::vector<Eigen::Matrix<double, n, 1>>& rows) {
  std::vector<double> flat;
  flat.reserve(rows.size() * n);
  for (const auto& r : rows) flat.insert(flat.end(), r.data(), r.data() + n);
  return to_numpy(std::move(flat), {static_cast<pyb::ssize_t>(rows.size()), n});
}

// An (N, 6) array of motor angles; a sentence naming `what` otherwise.
std::vector<Vec6> commands_from(const pyb::handle& a, const char* what = "commands");
// The same, each row within the plant's command range (plant_ranges.hpp): a command outside it is bad input, refused
// with the range's sentence before anything is run, as the command-line tool and the server refuse it.
std::vector<Vec6> commands_in_range(const pyb::handle& a, const RangeParams& ranges, const char* what = "commands");
// A rotation vector within the plant's range (a start orientation).
Vec3 rvec_in_range(const pyb::handle& a, const RangeParams& ranges, const char* what);
Vec3 vec3_from(const pyb::handle& a, const char* what);
// A plan answered with feedback_gains=True (its dict) as the points a closed loop plays: its gains at its trajectory's
// samples. Throws std::invalid_argument for anything else.
std::vector<TrackingPoint> tracking_points_from(const pyb::handle& plan);
// The seeds' plant (None), a dict of fields over it, or a JSON file's path; checked as --config is.
PlantParams plant_from(const pyb::handle& config);
// The trajectory as a dict of arrays: t_ms (N), r and omega (N, 3), tension (N, 6), slack (N), with status and message.
pyb::dict trajectory_to_python(const Trajectory& t);
// goal and start in degrees (azimuth, elevation), within the plant's goal range; weights by the cost table's names.
PlanRequest plan_request(const pyb::handle& goal_deg, const pyb::handle& from_deg, const pyb::handle& weights,
                         const pyb::handle& beta, const pyb::handle& window, const pyb::handle& durations, int hold_ms,
                         const std::string& goal, const RangeParams& ranges);

}  // namespace eyeplant::py
