#include "eyeplant/experiments/preferred_torsion.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "eyeplant/analysis/population.hpp"
#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/planners/goal_torsion.hpp"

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

PreferredTorsionResult preferred_torsion(const PretensionSolver& pre, const std::filesystem::path& dir,
                                         const PreferredTorsionOptions& o) {
  std::filesystem::create_directories(dir);
  std::ostringstream csv;
  csv << "azimuth_deg,elevation_deg,r_y,r_z,preferred_r_x,effort_at_preferred,effort_at_zero_torsion,line_of_sight_"
         "torsion_deg\n";
  PreferredTorsionResult out;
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
      out.grid.push_back({az, el, gaze.y(), gaze.z(), rx, at_pref, at_zero, tau * kDegPerRad});
      csv << az << "," << el << "," << gaze.y() << "," << gaze.z() << "," << rx << "," << at_pref << "," << at_zero
          << "," << tau * kDegPerRad << "\n";
    }
  }
  write_file_atomically(dir / "preferred_torsion.csv", csv.view());
  // plane: r_x searched at fixed (r_y, r_z), which moves the line of sight at second order; line_of_sight_plane: the
  // torsion about a fixed line of sight, what a 2D goal's fixation cost chooses (planners/goal_torsion.hpp)
  out.plane = fit_listing_plane(preferred);
  out.line_of_sight_plane = fit_listing_plane(at_line_of_sight);
  return out;
}

std::vector<SeedComparison> compare_preferred_torsion_with_seeds(const PreferredTorsionResult& j) {
  const double tilt = std::atan(j.plane.alpha) * kDegPerRad,
               tilt_los = std::atan(j.line_of_sight_plane.alpha) * kDegPerRad;
  auto row = [](const std::string& what, double ours, double seeds, const std::string& unit) {
    return SeedComparison{what, ours, seeds, "", unit, ""};
  };
  return {row("preferred torsion on r_y, a of eq. 11 (seeds: their saccade plane)", j.plane.alpha, -0.116, ""),
          row("tilt of that plane in the xy projection", tilt, -6.6, "deg"),
          row("the same at a fixed line of sight: tilt, xy", tilt_los, -6.6, "deg"),
          row("its width (eq. 11; the seeds' zero-initial saccades)", j.line_of_sight_plane.width_deg, 0.3, "deg")};
}

}  // namespace eyeplant
