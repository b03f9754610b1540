#include "experiments/preferred_torsion.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "analysis/population.hpp"
#include "common/atomic_file.hpp"
#include "planners/goal_torsion.hpp"
#include "report/experiment_figures.hpp"

namespace eyeplant {

namespace {
// ||u||^2 of the pretension at r; infinite where r cannot be held. `warm` carries the last solution on.
double effort(const PretensionSolver& pre, const Vec3& r, Vec6& warm) {
  try {
    const Pretension p = pre.solve(r, &warm);
    warm = p.u;
    return p.u.squaredNorm();
  } catch (const PretensionError&) {
    return std::numeric_limits<double>::infinity();
  }
}

// Golden-section search for the r_x of least effort at gaze (r_y, r_z).
double least_effort_torsion(const PretensionSolver& pre, double ry, double rz, const PreferredTorsionOptions& o,
                            Vec6& warm) {
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double lo = -o.torsion_span, hi = o.torsion_span;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = effort(pre, Vec3(x1, ry, rz), warm), f2 = effort(pre, Vec3(x2, ry, rz), warm);
  while (hi - lo > o.tolerance) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = effort(pre, Vec3(x1, ry, rz), warm);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = effort(pre, Vec3(x2, ry, rz), warm);
    }
  }
  return 0.5 * (lo + hi);
}
}  // namespace

nlohmann::json preferred_torsion(const PretensionSolver& pre, const std::filesystem::path& dir,
                                 const PreferredTorsionOptions& o) {
  std::filesystem::create_directories(dir);
  std::ostringstream csv;
  csv << "azimuth_deg,elevation_deg,r_y,r_z,preferred_r_x,effort_at_preferred,effort_at_zero_torsion,line_of_sight_"
         "torsion_deg\n";
  nlohmann::json grid = nlohmann::json::array();
  std::vector<Vec3> preferred, at_line_of_sight;
  Vec6 warm = pre.solve(Vec3::Zero()).u;
  const int n = static_cast<int>(std::lround(o.range_deg / o.step_deg));
  for (int i = -n; i <= n; ++i) {
    for (int k = -n; k <= n; ++k) {
      const double az = k * o.step_deg, el = i * o.step_deg;
      const Vec3 gaze = rvec_from_az_el_deg(az, el);
      const double rx = least_effort_torsion(pre, gaze.y(), gaze.z(), o, warm);
      const double at_pref = effort(pre, Vec3(rx, gaze.y(), gaze.z()), warm), at_zero = effort(pre, gaze, warm);
      if (!std::isfinite(at_pref)) continue;  // this gaze cannot be held at any torsion searched
      preferred.emplace_back(rx, gaze.y(), gaze.z());
      // the same at a fixed line of sight: the turn about it that is cheapest to hold (the fixation cost's optimum)
      const double tau = fixation_torsion(pre, nullptr, gaze).value_or(NAN);
      if (std::isfinite(tau)) at_line_of_sight.push_back(turned_about_gaze(gaze, tau));
      grid.push_back({{"azimuth_deg", az},
                      {"elevation_deg", el},
                      {"r_y", gaze.y()},
                      {"r_z", gaze.z()},
                      {"preferred_r_x", rx},
                      {"effort_at_preferred", at_pref},
                      {"effort_at_zero_torsion", at_zero},
                      {"line_of_sight_torsion_deg", tau * kDegPerRad}});
      csv << az << "," << el << "," << gaze.y() << "," << gaze.z() << "," << rx << "," << at_pref << "," << at_zero
          << "," << tau * kDegPerRad << "\n";
    }
  }
  write_file_atomically(dir / "preferred_torsion.csv", csv.view());
  auto fit = [](const std::vector<Vec3>& r) {
    const ListingFit plane = fit_listing_plane(r);
    return nlohmann::json{{"alpha", plane.alpha},
                          {"beta", plane.beta},
                          {"tilt_xy_deg", std::atan(plane.alpha) * kDegPerRad},
                          {"tilt_xz_deg", std::atan(plane.beta) * kDegPerRad},
                          {"width_deg", plane.width_deg},
                          {"primary_position_deg", primary_position_deg(plane.alpha, plane.beta)},
                          {"n", plane.n}};
  };
  // plane: r_x searched at fixed (r_y, r_z), which moves the line of sight at second order; line_of_sight_plane: the
  // torsion about a fixed line of sight, what a 2D goal's fixation cost chooses (planners/goal_torsion.hpp)
  nlohmann::json j = {{"grid", grid}, {"plane", fit(preferred)}, {"line_of_sight_plane", fit(at_line_of_sight)}};
  plot_preferred_torsion(dir / "figures", j);
  return j;
}

nlohmann::json compare_preferred_torsion_with_seeds(const nlohmann::json& j) {
  const double a = j["plane"]["alpha"], tilt = j["plane"]["tilt_xy_deg"];
  const double tilt_los = j["line_of_sight_plane"]["tilt_xy_deg"], width_los = j["line_of_sight_plane"]["width_deg"];
  return nlohmann::json::array({{{"property", "preferred torsion on r_y, a of eq. 11 (seeds: their saccade plane)"},
                                 {"ours", a},
                                 {"seeds", -0.116},
                                 {"gap", a + 0.116},
                                 {"unit", ""}},
                                {{"property", "tilt of that plane in the xy projection"},
                                 {"ours", tilt},
                                 {"seeds", -6.6},
                                 {"gap", tilt + 6.6},
                                 {"unit", "deg"}},
                                {{"property", "the same at a fixed line of sight: tilt, xy"},
                                 {"ours", tilt_los},
                                 {"seeds", -6.6},
                                 {"gap", tilt_los + 6.6},
                                 {"unit", "deg"}},
                                {{"property", "its width (eq. 11; the seeds' zero-initial saccades)"},
                                 {"ours", width_los},
                                 {"seeds", 0.3},
                                 {"gap", width_los - 0.3},
                                 {"unit", "deg"}}});
}

}  // namespace eyeplant
