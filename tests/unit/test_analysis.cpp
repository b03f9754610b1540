// The analyses of 001 section 2.3 on synthetic trajectories with known answers.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "eyeplant/analysis/cross_coupling.hpp"
#include "eyeplant/analysis/direction.hpp"
#include "eyeplant/analysis/main_sequence.hpp"
#include "eyeplant/analysis/population.hpp"
#include "eyeplant/analysis/regression.hpp"
#include "eyeplant/analysis/velocity_filter.hpp"
#include "eyeplant/common/rotation.hpp"
#include "eyeplant/io/analysis_json.hpp"

using namespace eyeplant;

namespace {
// A straight minimum-jerk saccade of duration d_ms from (az0, el0) to (az1, el1) deg, zero torsion.
std::vector<Sample> synthetic(double az0, double el0, double az1, double el1, double d_ms) {
  std::vector<Sample> x;
  const double dh = az1 - az0, dv = el1 - el0;
  for (int t = -20; t <= static_cast<int>(d_ms) + 40; ++t) {
    const double s = std::clamp(t / d_ms, 0.0, 1.0);
    const double p = s * s * s * (10 - 15 * s + 6 * s * s);  // minimum jerk
    const double h = az0 + p * dh, v = el0 + p * dv;
    Sample smp;
    smp.t_ms = static_cast<double>(t);
    smp.r = rvec_from_az_el_deg(h, v);
    x.push_back(smp);
  }
  for (std::size_t k = 1; k + 1 < x.size(); ++k) {
    const Vec3 rdot = (x[k + 1].r - x[k - 1].r) / 2e-3;
    x[k].omega = omega_from_rdot(x[k].r, rdot);
  }
  return x;
}
}  // namespace

TEST(Regression, RecoversALine) {
  std::vector<double> x, y;
  for (int i = 0; i < 20; ++i) x.push_back(i), y.push_back(3.0 - 0.5 * i);
  const LineFit f = fit_line(x, y);
  EXPECT_NEAR(f.a, 3.0, 1e-12);
  EXPECT_NEAR(f.b, -0.5, 1e-12);
  EXPECT_NEAR(f.r2, 1.0, 1e-12);
  EXPECT_NEAR(correlation(x, y), -1.0, 1e-12);
}

TEST(Curvature, StraightIsZeroAndSemicirclesAreHalfInEveryDirection) {
  for (int k = 0; k < 8; ++k) {
    const double phi = k * kPi / 4, c = std::cos(phi), s = std::sin(phi);
    std::vector<double> h, v, hl, vl, hr, vr;
    for (int i = 0; i <= 200; ++i) {
      const double a = kPi * i / 200.0;  // a semicircle of radius 1 on the chord from 0 to 2 along phi
      const double along = 1.0 - std::cos(a), side = std::sin(a);
      h.push_back(along * c), v.push_back(along * s);
      hl.push_back(along * c - side * s), vl.push_back(along * s + side * c);  // bulging left of the motion
      hr.push_back(along * c + side * s), vr.push_back(along * s - side * c);  // bulging right
    }
    EXPECT_NEAR(curvature(h, v), 0.0, 1e-12) << k;
    EXPECT_NEAR(curvature(hl, vl), -0.5, 1e-4) << k;
    EXPECT_NEAR(curvature(hr, vr), 0.5, 1e-4) << k;
  }
  // 001: a rightward semicircle with its arc in the first quadrant (bulging upward) gives C = -0.5
  std::vector<double> h, v;
  for (int i = 0; i <= 100; ++i) h.push_back(1.0 - std::cos(kPi * i / 100.0)), v.push_back(std::sin(kPi * i / 100.0));
  EXPECT_NEAR(curvature(h, v), -0.5, 1e-4);
}

TEST(SaccadeMeasures, MinimumJerkProfileHasKnownDurationAndPeak) {
  const std::vector<Sample> x = synthetic(-5.0, 2.0, 15.0, 2.0, 100.0);
  const SaccadeMeasures m = measure_saccade(x);
  // measured between the 10 % crossings, which leave out 2 x 0.55 % of the minimum-jerk path
  EXPECT_NEAR(m.amplitude_deg, 20.0 * (1.0 - 2 * 0.0055), 0.05);
  EXPECT_NEAR(m.direction_deg, 0.0, 0.5);
  // 10 % of the minimum-jerk peak speed is crossed at s(1 - s) = 0.079: 0.829 D between the crossings
  EXPECT_NEAR(m.duration_ms, 82.9, 2.0);
  EXPECT_NEAR(m.peak_velocity_deg_s, 1.875 * 20.0 / 0.1, 15.0);  // 15/8 R / D
  EXPECT_NEAR(m.time_to_peak_ms, m.duration_ms / 2, 2.0);        // symmetric
  EXPECT_NEAR(m.curvature, 0.0, 1e-3);
  const SaccadeMeasures ob = measure_saccade(synthetic(0, 0, 10, 10, 90.0));
  EXPECT_NEAR(ob.direction_deg, 45.0, 1.0);
  EXPECT_GT(ob.hv_velocity_correlation, 0.99);
}

TEST(ListingPlane, RecoversAKnownTiltAndWidth) {
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0.0, 0.002);
  std::uniform_real_distribution<double> u(-0.25, 0.25);
  std::vector<SaccadeRecord> recs(1);
  for (int i = 0; i < 5000; ++i) {
    Sample x;
    x.r.y() = u(rng);
    x.r.z() = u(rng);
    x.r.x() = -0.116 * x.r.y() + 0.03 * x.r.z() + noise(rng);
    recs[0].samples.push_back(x);
  }
  const ListingFit f = fit_listing_plane(recs);
  EXPECT_NEAR(f.alpha, -0.116, 0.003);
  EXPECT_NEAR(f.beta, 0.03, 0.003);
  EXPECT_NEAR(f.width_deg, 0.002 * 360.0 / kPi, 0.02);
}

TEST(Population, MainSequenceAccuracyAndSynergiesOfASyntheticSet) {
  std::vector<SaccadeRecord> set;
  for (int i = 0; i < 12; ++i) {
    const double amp = 4.0 + 2.5 * i, dir = 0.7 * i;
    SaccadeRecord r;
    r.goal = rvec_from_az_el_deg(amp * std::cos(dir), amp * std::sin(dir));
    r.samples = synthetic(0, 0, amp * std::cos(dir), amp * std::sin(dir), 30.0 + 2.0 * amp);  // D = 30 + 2 R
    const double pulse = 0.05 * amp;
    r.commands = {Vec6::Constant(2.0), Vec6::Constant(2.0)};
    r.commands.back()(LR) += pulse;
    r.commands.back()(MR) -= pulse;
    r.commands.back()(SR) += 0.3 * pulse * std::sin(dir);
    r.commands.back()(IR) -= 0.3 * pulse * std::sin(dir);
    set.push_back(r);
  }
  const SaccadeAnalysis s = analyze_saccades(set);
  EXPECT_NEAR(s.accuracy.azimuth.b, 1.0, 1e-3);
  EXPECT_NEAR(s.accuracy.relative_error, 0.0, 1e-3);
  // threshold durations are 0.829 of the profile's: f = 2 x 0.829
  EXPECT_NEAR(s.main_sequence.duration_ms.b, 2.0 * 0.829, 0.08);
  EXPECT_GT(s.main_sequence.duration_ms.r2, 0.99);
  EXPECT_NEAR(s.synergies.lr_mr, -1.0, 1e-9);
  EXPECT_NEAR(s.synergies.sr_ir, -1.0, 1e-9);
  EXPECT_NEAR(s.listing_plane.fit.width_deg, 0.0, 1e-9);
  EXPECT_NEAR(s.curvature.straight_fraction, 1.0, 1e-12);
  EXPECT_FALSE(compare_with_seeds(s, "zero-initial").empty());
  EXPECT_FALSE(s.initial_position);  // every saccade starts straight ahead
  // summary.json carries the same figures under the seeds' names (e, f of D = e + f R; 001 eq. 7)
  const nlohmann::json j = analysis_json(s);
  EXPECT_EQ(j["main_sequence"]["duration_ms"]["f"].get<double>(), s.main_sequence.duration_ms.b);
  EXPECT_EQ(j["main_sequence"]["vpk_times_d_deg"]["m"].get<double>(), s.main_sequence.vpk_times_d_deg.b);
  EXPECT_EQ(j["synergies"]["LR_MR"].get<double>(), s.synergies.lr_mr);
  EXPECT_EQ(j["listing_plane"]["by_amplitude"].size(), s.listing_plane.by_amplitude.size());
  EXPECT_TRUE(j["initial_position"].is_null());
  EXPECT_EQ(j["saccades"].get<std::size_t>(), set.size());
}

namespace {
// Components moving each on its own minimum-jerk profile of its own duration (independent control).
std::vector<Sample> independent_components(double dh, double dv, double dh_ms, double dv_ms) {
  std::vector<Sample> x;
  auto mj = [](double s) {
    s = std::clamp(s, 0.0, 1.0);
    return s * s * s * (10 - 15 * s + 6 * s * s);
  };
  const double d = std::max(dh_ms, dv_ms);
  for (int t = -20; t <= static_cast<int>(d) + 40; ++t) {
    Sample smp;
    smp.t_ms = t;
    smp.r = rvec_from_az_el_deg(dh * mj(t / dh_ms), dv * mj(t / dv_ms));
    x.push_back(smp);
  }
  for (std::size_t k = 1; k + 1 < x.size(); ++k) x[k].omega = omega_from_rdot(x[k].r, (x[k + 1].r - x[k - 1].r) / 2e-3);
  return x;
}
}  // namespace

TEST(CrossCoupling, CommonSourceAndIndependentSetsAreToldApart) {
  // minimum jerk: Vpk = 1.875 R / D; with D = 30 + 2 R ms the main sequence is k = 0, m = 1.875, e = 30 ms, f = 2 ms
  const MainSequence ms{0.030, 0.002, 0.0, 1.875};
  std::vector<SaccadeMeasures> common, independent;
  for (int i = 0; i < 16; ++i)
    for (double amp : {8.0, 15.0, 25.0}) {
      const double phi = (11.25 + 22.5 * i) * kPi / 180.0, dh = amp * std::cos(phi), dv = amp * std::sin(phi);
      common.push_back(measure_saccade(synthetic(0, 0, dh, dv, 30.0 + 2.0 * amp)));
      independent.push_back(
          measure_saccade(independent_components(dh, dv, 30.0 + 2.0 * std::abs(dh), 30.0 + 2.0 * std::abs(dv))));
    }
  const CrossCoupling c = cross_coupling(common, ms), n = cross_coupling(independent, ms);
  for (const auto& [comp, cc, nc] :
       {std::tuple{"horizontal", c.horizontal, n.horizontal}, std::tuple{"vertical", c.vertical, n.vertical}}) {
    EXPECT_GT(cc.n, 30) << comp;
    EXPECT_EQ(cc.best, "common source") << comp;
    EXPECT_LT(cc.rms_common_source_deg_s, 0.1 * cc.rms_independent_deg_s) << comp;
    EXPECT_GT(cc.r_common_source, 0.999) << comp;
    EXPECT_EQ(nc.best, "independent") << comp;
    EXPECT_LT(nc.rms_independent_deg_s, 0.1 * nc.rms_common_source_deg_s) << comp;
  }
}

TEST(Regression, ZScoreFitMatchesLeastSquaresOnStandardizedData) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  std::vector<double> x1, x2, y;
  for (int i = 0; i < 200; ++i) {
    x1.push_back(5 + 2 * g(rng));
    x2.push_back(0.5 * x1.back() + g(rng));
    y.push_back(1 + 3 * x1.back() - 2 * x2.back() + g(rng));
  }
  auto z = [](std::vector<double> v) {
    Eigen::Map<Eigen::VectorXd> m(v.data(), static_cast<Eigen::Index>(v.size()));
    const double mu = m.mean(), sd = std::sqrt((m.array() - mu).square().sum() / static_cast<double>(m.size() - 1));
    m = (m.array() - mu) / sd;
    return Eigen::VectorXd(m);
  };
  Eigen::MatrixXd a(200, 2);
  a.col(0) = z(x1), a.col(1) = z(x2);
  const Eigen::VectorXd yz = z(y), gls = a.colPivHouseholderQr().solve(yz);
  const double r2 = 1.0 - (yz - a * gls).squaredNorm() / yz.squaredNorm();
  const ZScoreFit f = fit_z_scores(x1, x2, y);
  EXPECT_NEAR(f.g1, gls(0), 1e-10);
  EXPECT_NEAR(f.g2, gls(1), 1e-10);
  EXPECT_NEAR(f.r2, r2, 1e-10);
  EXPECT_EQ(f.n, 200);
}

TEST(InitialPosition, RecoversAContralateralSpeedUpAndNoneWhenAbsent) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> amp(6.0, 20.0), start(-15.0, 15.0);
  std::normal_distribution<double> noise(0.0, 8.0);
  for (double gain : {4.0, 0.0}) {
    std::vector<SaccadeMeasures> m;
    for (int i = 0; i < 120; ++i) {
      const double a = amp(rng), h0 = start(rng), dh = i % 2 ? a : -a;
      const double contra = dh > 0 ? -h0 : h0;  // > 0: starting on the side away from the movement
      const double vpk = 150.0 + 10.0 * a + gain * contra + noise(rng);
      m.push_back(measure_saccade(synthetic(h0, 0.0, h0 + dh, 0.0, 1.875 * a / vpk * 1e3)));
    }
    const std::optional<InitialPositionEffect> j = initial_position_effect(m);
    ASSERT_TRUE(j);
    EXPECT_GE(j->n, 115);  // measured amplitudes sit just inside the threshold window
    if (gain > 0) {
      EXPECT_GT(j->g_Hon, 0.3);
      EXPECT_GT(j->r2_amplitude_and_position, j->r2_amplitude + 0.1);
      EXPECT_GT(j->F_position, 20.0);
    } else {
      EXPECT_LT(std::abs(j->g_Hon), 0.1);
      EXPECT_NEAR(j->g_R1, j->g_R2, 0.05);
    }
  }
  // starts that differ only by measurement noise: no regression on noise
  std::vector<SaccadeMeasures> m;
  for (int i = 0; i < 60; ++i) {
    const double a = amp(rng), h0 = 1e-3 * noise(rng);
    m.push_back(measure_saccade(synthetic(h0, 0.0, h0 + (i % 2 ? a : -a), 0.0, 1.875 * a / (150.0 + 10.0 * a) * 1e3)));
  }
  EXPECT_FALSE(initial_position_effect(m));
}

TEST(Direction, VerticalSaccadesFasterThanHorizontalAreSeenPerAmplitudeBin) {
  for (double vertical_speedup : {1.0, 1.3}) {
    std::vector<SaccadeMeasures> m;
    for (int i = 0; i < 8; ++i)
      for (double amp : {8.0, 15.0, 25.0}) {
        const double phi = 45.0 * i * kPi / 180.0,
                     d = (30.0 + 2.0 * amp) / (std::abs(std::sin(phi)) > 0.9 ? vertical_speedup : 1.0);
        m.push_back(measure_saccade(synthetic(0, 0, amp * std::cos(phi), amp * std::sin(phi), d)));
      }
    const DirectionDependence j = direction_dependence(m);
    ASSERT_TRUE(j.vertical_over_horizontal_peak_velocity);
    EXPECT_NEAR(*j.vertical_over_horizontal_peak_velocity, vertical_speedup, 0.02) << vertical_speedup;
    const DirectionBin& bin = j.bins[1];  // 10-20 deg: the 15 deg saccades, one per sector
    for (const DirectionSector& sector : bin.sectors) EXPECT_EQ(sector.n, 1) << sector.direction_deg;
    EXPECT_EQ(bin.sectors[2].direction_deg, 90.0);
    EXPECT_EQ(bin.sectors[6].direction_deg, -90.0);
  }
}

// The textbook case x = 1..5, y = 2 4 5 4 5 by hand: b = 0.6, a = 2.2, SSE = 2.4, s^2 = 0.8, Sxx = 10, so
// se(b) = sqrt(0.08), se(a) = sqrt(0.8 (1/5 + 9/10)); t(0.975, 3) = 3.18245 (every t table).
TEST(Regression, StandardErrorsAndIntervalsOfAKnownCase) {
  const LineFit f = fit_line({1, 2, 3, 4, 5}, {2, 4, 5, 4, 5});
  EXPECT_NEAR(f.b, 0.6, 1e-12);
  EXPECT_NEAR(f.a, 2.2, 1e-12);
  EXPECT_NEAR(f.se_b, std::sqrt(0.08), 1e-12);
  EXPECT_NEAR(f.se_a, std::sqrt(0.88), 1e-12);
  EXPECT_NEAR(f.ci95_b[0], 0.6 - 3.18245 * std::sqrt(0.08), 1e-5);
  EXPECT_NEAR(f.ci95_b[1], 0.6 + 3.18245 * std::sqrt(0.08), 1e-5);
  EXPECT_NEAR(f.ci95_a[1], 2.2 + 3.18245 * std::sqrt(0.88), 1e-5);
  const LineFit exact = fit_line({1, 2, 3}, {1, 3, 5});  // on the line: no spread
  EXPECT_NEAR(exact.se_b, 0.0, 1e-12);
  EXPECT_NEAR(exact.ci95_b[0], 2.0, 1e-12);
}

// Listing's plane: a plane known exactly, with the noise of 40 independent orientations; the interval holds the
// true tilt, and counting 10 independent observations widens it.
TEST(Regression, ListingPlaneIntervalsHoldTheTruePlane) {
  std::vector<Vec3> r;
  for (int i = 0; i < 40; ++i) {
    const double y = 0.01 * (i % 7 - 3), z = 0.013 * (i % 5 - 2), noise = 1e-4 * ((i * 37) % 11 - 5);
    r.push_back(Vec3(-0.116 * y + 0.02 * z + noise, y, z));
  }
  const ListingFit all = fit_listing_plane(r), few = fit_listing_plane(r, 10);
  EXPECT_LT(all.ci95_alpha[0], -0.116);
  EXPECT_GT(all.ci95_alpha[1], -0.116);
  EXPECT_GT(all.se_alpha, 0.0);
  EXPECT_NEAR(few.se_alpha / all.se_alpha, 2.0, 1e-9);  // sqrt(40 / 10)
  EXPECT_GT(few.ci95_beta[1] - few.ci95_beta[0], all.ci95_beta[1] - all.ci95_beta[0]);
}

// Savitzky-Golay (core/analysis/velocity_filter): a polynomial of the filter's order comes back exactly, value and
// derivative, at the ends too; on a noisy sine the derivative is the cosine within a small fraction of its
// amplitude, where differencing the noisy samples is not.
TEST(VelocityFilter, PolynomialsComeBackExactlyAndNoisySinesDifferentiate) {
  const VelocityFilter f{11, 3};
  std::vector<double> cubic, slope;
  for (int k = 0; k < 40; ++k) {
    const double t = k;
    cubic.push_back(0.5 - 0.2 * t + 0.03 * t * t - 0.001 * t * t * t);
    slope.push_back(-0.2 + 0.06 * t - 0.003 * t * t);
  }
  const auto smooth = savitzky_golay(cubic, f), d = savitzky_golay(cubic, f, 1);
  for (std::size_t k = 0; k < cubic.size(); ++k) {
    EXPECT_NEAR(smooth[k], cubic[k], 1e-9) << k;
    EXPECT_NEAR(d[k], slope[k], 1e-9) << k;
  }
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<double> y;
  const double w = 2.0 * kPi / 200.0;  // one period in 200 samples
  for (int k = 0; k < 400; ++k) y.push_back(std::sin(w * k) + noise(rng));
  const VelocityFilter g{21, 3};
  const auto dy = savitzky_golay(y, g, 1);
  double worst_filtered = 0.0, worst_differenced = 0.0;
  for (int k = 20; k < 380; ++k) {
    worst_filtered = std::max(worst_filtered, std::abs(dy[k] - w * std::cos(w * k)));
    worst_differenced = std::max(worst_differenced, std::abs(y[k] - y[k - 1] - w * std::cos(w * k)));
  }
  EXPECT_LT(worst_filtered, 0.25 * w);
  EXPECT_GT(worst_differenced, 0.5 * w);
  EXPECT_FALSE(velocity_filter_violation({10, 3}).empty());  // even
  EXPECT_FALSE(velocity_filter_violation({5, 5}).empty());   // order not below the window
  EXPECT_TRUE(velocity_filter_violation({0, 3}).empty());    // off
}

// Orientations that obey Listing's law about a primary position away from the reference (each reached from the primary
// position by a rotation about an axis perpendicular to its line of sight) fit a plane whose primary position is that
// one.
TEST(ListingPlane, PrimaryPositionIsTheOneTheOrientationsObey) {
  const Quat q_p = quat_from_rvec(rvec_from_az_el_deg(12.0, -7.0));
  const Vec3 p = q_p.toRotationMatrix().col(0);
  const Vec3 a1 = p.cross(Vec3::UnitZ()).normalized(), a2 = p.cross(a1);
  std::vector<Vec3> r;
  for (int i = 0; i < 24; ++i) {
    const double phi = 0.26 * i, amp = (5.0 + i) / kDegPerRad;
    const Vec3 axis = std::cos(phi) * a1 + std::sin(phi) * a2;
    r.push_back(rvec_from_quat(Quat(Eigen::AngleAxisd(amp, axis)) * q_p));
  }
  const ListingFit fit = fit_listing_plane(r);
  EXPECT_LT(fit.width_deg, 1e-6);  // exactly a plane in rotation vectors
  const std::array<double, 2> pp = primary_position_deg(fit.alpha, fit.beta);
  EXPECT_NEAR(pp[0], 12.0, 1e-6);
  EXPECT_NEAR(pp[1], -7.0, 1e-6);
}

// 001 eq. 7 written once: saccades on an exact main sequence give it back, those of 1 deg or less are left out, and a
// duration that does not grow with the amplitude has no saturation (eq. 8), not a zero.
TEST(MainSequence, FitRecoversTheLinesAndHasNoSaturationWithoutAGrowingDuration) {
  const double e = 21.0, f = 2.2, k = 0.3, m = 1.45;  // D = e + f R ms, Vpk D = k + m R deg
  std::vector<MainSequencePoint> p;
  for (double r = 2.0; r <= 30.0; r += 4.0) {
    const double d = e + f * r;
    p.push_back({r, d, (k + m * r) / (d * 1e-3)});
  }
  p.push_back({0.5, 90.0, 5.0});  // a microsaccade off the line: left out
  const MainSequenceFit fit = fit_main_sequence(p);
  EXPECT_NEAR(fit.duration_ms.a, e, 1e-9);
  EXPECT_NEAR(fit.duration_ms.b, f, 1e-9);
  EXPECT_NEAR(fit.vpk_times_d_deg.a, k, 1e-9);
  EXPECT_NEAR(fit.vpk_times_d_deg.b, m, 1e-9);
  EXPECT_EQ(fit.duration_ms.n, 8);
  ASSERT_TRUE(fit.saturation_deg_s);
  EXPECT_NEAR(*fit.saturation_deg_s, m / (f * 1e-3), 1e-6);
  for (MainSequencePoint& x : p) x.duration_ms = 60.0;  // the same duration at every amplitude
  EXPECT_FALSE(fit_main_sequence(p).saturation_deg_s);
}

// Saccades whose duration does not grow with amplitude have no saturation (m / f, eq. 8): the summary says none
// (null; NaN in MAT, an empty cell in CSV) and the comparison leaves the row out, instead of a 0 deg/s that reads as
// measured.
TEST(Population, NoSaturationWhereTheDurationDoesNotGrow) {
  std::vector<SaccadeRecord> set;
  for (int i = 0; i < 8; ++i) {
    const double amp = 5.0 + 3.0 * i;
    SaccadeRecord r;
    r.goal = rvec_from_az_el_deg(amp, 0.0);
    r.samples = synthetic(0, 0, amp, 0.0, 120.0 - 1.0 * amp);  // shorter as they grow: f < 0
    r.commands = {Vec6::Constant(2.0), Vec6::Constant(2.0)};
    set.push_back(r);
  }
  const SaccadeAnalysis s = analyze_saccades(set);
  ASSERT_LT(s.main_sequence.duration_ms.b, 0.0);
  EXPECT_FALSE(s.main_sequence.saturation_deg_s);
  EXPECT_TRUE(analysis_json(s)["main_sequence"]["saturation_deg_s"].is_null());  // null, never a 0 read as a speed
  for (const SeedComparison& row : compare_with_seeds(s, "zero-initial"))
    EXPECT_EQ(row.property.find("saturation"), std::string::npos);
  // a numeric row has its gap, a worded one its words and no gap
  for (const auto& row : comparison_json(compare_with_seeds(s, "zero-initial")))
    EXPECT_EQ(row.contains("gap"), row["seeds"].is_number()) << row.dump();
}
