#include "eyeplant/analysis/population.hpp"

#include <gsl/gsl_cdf.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "eyeplant/analysis/regression.hpp"
#include "eyeplant/common/rotation.hpp"

namespace eyeplant {

namespace {
double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

double sd(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return v.size() > 1 ? std::sqrt(s / static_cast<double>(v.size() - 1)) : 0.0;
}
}  // namespace

ListingFit fit_listing_plane(const std::vector<Vec3>& orientations, int independent) {
  Eigen::Matrix2d ata = Eigen::Matrix2d::Zero();
  Eigen::Vector2d atb = Eigen::Vector2d::Zero();
  ListingFit f;
  for (const Vec3& r : orientations) {
    const Eigen::Vector2d a(r.y(), r.z());
    ata += a * a.transpose();
    atb += a * r.x();
  }
  f.n = static_cast<int>(orientations.size());
  if (f.n < 3 || std::abs(ata.determinant()) < 1e-18) return f;
  const Eigen::Vector2d c = ata.ldlt().solve(atb);
  f.alpha = c(0);
  f.beta = c(1);
  std::vector<double> res;
  for (const Vec3& r : orientations) res.push_back(r.x() - f.alpha * r.y() - f.beta * r.z());
  f.width_deg = sd(res) * 360.0 / kPi;
  // cov(alpha, beta) = s^2 (A'A)^-1, s^2 on n - 2 degrees of freedom, inflated by n / independent
  f.independent = independent > 0 ? std::min(independent, f.n) : f.n;
  double sse = 0.0;
  for (double e : res) sse += e * e;
  const Eigen::Matrix2d cov = ata.inverse() * (sse / (f.n - 2)) * (static_cast<double>(f.n) / f.independent);
  f.se_alpha = std::sqrt(cov(0, 0));
  f.se_beta = std::sqrt(cov(1, 1));
  const double t = f.independent > 2 ? gsl_cdf_tdist_Pinv(0.975, f.independent - 2) : 0.0;
  f.ci95_alpha[0] = f.alpha - t * f.se_alpha, f.ci95_alpha[1] = f.alpha + t * f.se_alpha;
  f.ci95_beta[0] = f.beta - t * f.se_beta, f.ci95_beta[1] = f.beta + t * f.se_beta;
  return f;
}

std::array<double, 2> primary_position_deg(double alpha, double beta) {
  const Vec3 r_p(0.0, beta, -alpha);
  return {azimuth_deg(r_p), elevation_deg(r_p)};
}

ListingFit fit_listing_plane(const std::vector<SaccadeRecord>& saccades) {
  std::vector<Vec3> r;
  for (const SaccadeRecord& s : saccades)
    for (const Sample& x : s.samples) r.push_back(x.r);
  return fit_listing_plane(r, static_cast<int>(saccades.size()));
}

namespace {
// eq. 6: final azimuth and elevation against the target's, and the relative error
Accuracy accuracy(const std::vector<SaccadeRecord>& saccades) {
  std::vector<double> th, ta, pv, pt, err_h, err_v, rel;
  for (const SaccadeRecord& s : saccades) {
    const Vec3 end = s.samples.back().r, g = s.goal, st = s.start;
    th.push_back(azimuth_deg(end));
    ta.push_back(azimuth_deg(g));
    pv.push_back(elevation_deg(end));
    pt.push_back(elevation_deg(g));
    err_h.push_back(azimuth_deg(end) - azimuth_deg(g));
    err_v.push_back(elevation_deg(end) - elevation_deg(g));
    const double amp = std::hypot(azimuth_deg(g) - azimuth_deg(st), elevation_deg(g) - elevation_deg(st));
    if (amp > 1.0) rel.push_back(std::hypot(err_h.back(), err_v.back()) / amp);
  }
  return {fit_line(ta, th), fit_line(pt, pv), sd(err_h), sd(err_v), mean(rel)};
}

// eq. 7 on the velocity-threshold durations and the saturation m / f (eq. 8); `fit` the same for the cross-coupling
// models. No saturation where the duration does not grow with the amplitude (null in JSON, NaN in MAT, an empty CSV
// cell), never a 0 that reads as a measured speed.
MainSequenceFit main_sequence(const std::vector<SaccadeMeasures>& m, MainSequence& fit) {
  std::vector<MainSequencePoint> points;
  for (const SaccadeMeasures& x : m) points.push_back({x.amplitude_deg, x.duration_ms, x.peak_velocity_deg_s});
  const MainSequenceFit f = fit_main_sequence(points);
  fit = {f.duration_ms.a * 1e-3, f.duration_ms.b * 1e-3, f.vpk_times_d_deg.a, f.vpk_times_d_deg.b};
  return f;
}

// time to peak velocity against amplitude, and its share of the duration, overall and in 5 deg bins centred on
// 5, 10, .., 30 deg (001 section 4: human time to peak stays near 20-25 ms while the share falls with amplitude)
Skewness skewness(const std::vector<SaccadeMeasures>& m) {
  std::vector<double> r, ttp, share;
  Skewness out;
  for (const SaccadeMeasures& x : m)
    if (x.amplitude_deg > 1.0) {
      r.push_back(x.amplitude_deg);
      ttp.push_back(x.time_to_peak_ms);
      share.push_back(x.time_to_peak_ms / std::max(1.0, x.duration_ms));
    }
  for (int centre = 5; centre <= 30; centre += 5) {
    std::vector<double> t, s;
    for (std::size_t i = 0; i < r.size(); ++i)
      if (std::abs(r[i] - centre) < 2.5) t.push_back(ttp[i]), s.push_back(share[i]);
    out.by_amplitude.push_back({centre, t.size(), mean(t), mean(s)});
  }
  out.time_to_peak_ms = fit_line(r, ttp);
  out.time_to_peak_over_duration = mean(share);
  return out;
}

// eq. 11 over every sample, and the torsion's SD and maximum by amplitude bin (000 Table III)
ListingPlane listing_plane(const std::vector<SaccadeRecord>& saccades, const std::vector<SaccadeMeasures>& m) {
  ListingPlane out;
  const ListingFit& lp = out.fit = fit_listing_plane(saccades);
  const double edges[4] = {0.0, 10.0, 20.0, 35.0};
  for (int b = 0; b < 3; ++b) {
    std::vector<double> dev;
    double worst = 0.0;
    for (std::size_t i = 0; i < saccades.size(); ++i) {
      if (m[i].amplitude_deg < edges[b] || m[i].amplitude_deg >= edges[b + 1]) continue;
      for (const Sample& x : saccades[i].samples) {
        const double e = (x.r.x() - lp.alpha * x.r.y() - lp.beta * x.r.z()) * 360.0 / kPi;
        dev.push_back(e);
        worst = std::max(worst, std::abs(e));
      }
    }
    out.by_amplitude.push_back({edges[b], edges[b + 1], sd(dev), worst, dev.size()});
  }
  out.tilt_xy_deg = std::atan(lp.alpha) * kDegPerRad;
  out.tilt_xz_deg = std::atan(lp.beta) * kDegPerRad;
  out.primary_position_deg = primary_position_deg(lp.alpha, lp.beta);
  return out;
}

// eqs. 9-10: straight |C| < 0.03, curved |C| > 0.15, histogram in 0.05 bins over [-0.5, 0.5]
Curvature curvature_summary(const std::vector<SaccadeMeasures>& m) {
  Curvature out;
  std::array<int, 20>& hist = out.histogram;
  int straight = 0, curved = 0, counted = 0;
  for (const SaccadeMeasures& x : m) {
    if (x.amplitude_deg <= 1.0) continue;
    ++counted;
    straight += std::abs(x.curvature) < 0.03;
    curved += std::abs(x.curvature) > 0.15;
    ++hist[std::clamp(static_cast<int>(std::floor((x.curvature + 0.5) / 0.05)), 0, 19)];
  }
  out.straight_fraction = counted ? static_cast<double>(straight) / counted : 0.0;
  out.curved_fraction = counted ? static_cast<double>(curved) / counted : 0.0;
  return out;
}

// the correlation of horizontal and vertical velocity of oblique saccades (more than 20 deg from both axes)
HvVelocityCorrelation hv_correlation(const std::vector<SaccadeMeasures>& m) {
  std::vector<double> hv;
  for (const SaccadeMeasures& x : m) {
    const double a = std::fmod(std::abs(x.direction_deg), 90.0);
    if (x.amplitude_deg > 1.0 && a > 20.0 && a < 70.0) hv.push_back(x.hv_velocity_correlation);
  }
  return {hv.size(), mean(hv), sd(hv)};
}

// muscle synergies: correlations over saccades of the command change from start to end, per pair
Synergies synergies(const std::vector<SaccadeRecord>& saccades) {
  auto change = [&](int c) {
    std::vector<double> v;
    for (const SaccadeRecord& s : saccades)
      if (!s.commands.empty()) v.push_back(s.commands.back()(c) - s.commands.front()(c));
    return v;
  };
  return {correlation(change(LR), change(MR)), correlation(change(SR), change(IR)), correlation(change(SO), change(IO)),
          correlation(change(SR), change(IO)), correlation(change(SO), change(IR))};
}

int saccades_with_slack(const std::vector<SaccadeRecord>& saccades) {
  return static_cast<int>(std::count_if(saccades.begin(), saccades.end(), [](const SaccadeRecord& s) {
    return std::any_of(s.samples.begin(), s.samples.end(), [](const Sample& x) { return x.slack(); });
  }));
}
}  // namespace

SaccadeAnalysis analyze_saccades(const std::vector<SaccadeRecord>& saccades) {
  std::vector<SaccadeMeasures> m;
  for (const SaccadeRecord& s : saccades) m.push_back(measure_saccade(s.samples));
  MainSequence fit;
  SaccadeAnalysis a;
  a.saccades = saccades.size();
  a.accuracy = accuracy(saccades);
  a.main_sequence = main_sequence(m, fit);
  a.cross_coupling = cross_coupling(m, fit);
  a.initial_position = initial_position_effect(m);
  a.by_direction = direction_dependence(m);
  a.skewness = skewness(m);
  a.listing_plane = listing_plane(saccades, m);
  a.curvature = curvature_summary(m);
  a.hv_velocity_correlation = hv_correlation(m);
  a.synergies = synergies(saccades);
  a.saccades_with_slack = saccades_with_slack(saccades);
  a.corrective_saccades = corrective_saccades(saccades);
  return a;
}

std::vector<SeedComparison> compare_with_seeds(const SaccadeAnalysis& s, const std::string& paradigm) {
  // The seeds report most figures for two paradigms (../shared/design/VALIDATION.md): from primary position
  // (zero-initial; targets-24 starts there too) and chained (continuous; horizontal-continuous is chained too).
  // Each row names the paper, its equation or table, and the paradigm its figure was measured in.
  const bool zero = paradigm == "zero-initial" || paradigm == "targets-24";
  const std::string column = zero ? "zero-initial" : "continuous";
  std::vector<SeedComparison> rows;
  auto row = [&](const std::string& what, double ours, double seeds, const std::string& unit,
                 const std::string& source) {
    rows.push_back({what, ours, seeds, "", unit, source});
  };
  auto worded = [&](const std::string& what, double ours, const std::string& seeds, const std::string& source) {
    rows.push_back({what, ours, std::nullopt, seeds, "", source});
  };
  auto varies = [](const LineFit& fit) { return fit.r2 != 0.0 || fit.b != 0.0; };
  for (const auto& [axis, fit] : {std::pair<const char*, const LineFit&>{"azimuth", s.accuracy.azimuth},
                                  std::pair<const char*, const LineFit&>{"elevation", s.accuracy.elevation}})
    if (varies(fit)) {  // a horizontal paradigm has no elevation to regress
      row(std::string("accuracy slope, ") + axis + " (eq. 6)", fit.b, 1.0, "", "001 eq. 6, continuous");
      row(std::string("accuracy r^2, ") + axis, fit.r2, 0.99, "", "001 eq. 6, continuous (> 0.99)");
    }
  row("relative error", s.accuracy.relative_error, 0.12, "", "000 Table IV, nonlinear planner");
  row("Vpk D slope m (eq. 7)", s.main_sequence.vpk_times_d_deg.b, zero ? 1.448 : 1.583, "", "001 eq. 7, " + column);
  if (s.main_sequence.saturation_deg_s)
    row("saturation m / f (eq. 8)", *s.main_sequence.saturation_deg_s, zero ? 413.0 : 494.0, "deg/s",
        "001 eq. 8, " + column);
  row("Listing's plane width (eq. 11)", s.listing_plane.fit.width_deg, zero ? 0.3 : 0.86, "deg",
      "001 eq. 11, " + column);
  row("Listing's plane tilt, xy", s.listing_plane.tilt_xy_deg, -6.6, "deg", "001 eq. 11 (a = -0.116), continuous");
  if (!zero)  // 001 reports the straight fraction of the chained saccades only
    row("straight saccades (|C| < 0.03)", s.curvature.straight_fraction, 0.48, "", "001 eq. 10, continuous");
  row("curved saccades (|C| > 0.15)", s.curvature.curved_fraction, zero ? 0.0 : 0.07, "", "001 eq. 10, " + column);
  if (s.hv_velocity_correlation.oblique_saccades > 0)
    row("H-V velocity correlation, oblique", s.hv_velocity_correlation.mean, 0.82, "",
        "001, oblique saccades (N = 108), continuous");
  // 000 Table III, nonlinear column: SD of the deviation from Listing's plane by amplitude bin
  const double lp_sd[2][3] = {{0.12, 0.24, 0.18}, {0.32, 0.58, 0.67}};
  const char* bin_names[3] = {"< 10 deg", "10-20 deg", "20-35 deg"};
  for (std::size_t b = 0; b < 3 && b < s.listing_plane.by_amplitude.size(); ++b)
    row(std::string("LP deviation SD, ") + bin_names[b] + " (000 Table III)", s.listing_plane.by_amplitude[b].sd_deg,
        lp_sd[zero ? 0 : 1][b], "deg", "000 Table III, nonlinear planner, " + column);
  row("synergy LR / MR", s.synergies.lr_mr, -1.0, "", "001, reciprocal pulse-steps (near -1)");
  row("synergy SR / IR", s.synergies.sr_ir, -1.0, "", "001, reciprocal pulse-steps (near -1)");
  // eq. 12: the common-source model's RMS error over the independent model's for the component peak velocities
  // of oblique saccades; the seeds' data follow the common source (no figure given): below 1 agrees
  for (const auto& [c, x] :
       {std::pair<const char*, const ComponentCoupling&>{"horizontal", s.cross_coupling.horizontal},
        std::pair<const char*, const ComponentCoupling&>{"vertical", s.cross_coupling.vertical}})
    if (x.n > 0)
      worded(std::string("RMS common source / independent, ") + c + " (eq. 12)",
             x.rms_common_source_deg_s / std::max(1e-9, x.rms_independent_deg_s), "< 1",
             "001 eq. 12 (no figure given)");
  if (s.by_direction.vertical_over_horizontal_peak_velocity)
    worded("peak velocity vertical / horizontal, same amplitude (Fig. 11)",
           *s.by_direction.vertical_over_horizontal_peak_velocity, "> 1", "001 Fig. 11");
  if (const auto& ip = s.initial_position) {  // eq. 16, horizontal saccades of >= 6 deg
    row("initial position g_Hon (eq. 16)", ip->g_Hon, 0.39, "", "001 eq. 16, horizontal-continuous");
    row("r^2 amplitude only (eq. 16)", ip->r2_amplitude, 0.59, "", "001 eq. 16, horizontal-continuous");
    row("r^2 amplitude and position (eq. 16)", ip->r2_amplitude_and_position, 0.74, "",
        "001 eq. 16, horizontal-continuous");
  }
  return rows;
}

}  // namespace eyeplant
