#include "eyeplant/experiments/motor_noise.hpp"

#include <array>
#include <cmath>
#include <sstream>

#include "eyeplant/analysis/main_sequence.hpp"
#include "eyeplant/analysis/saccade_measures.hpp"
#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/integrate/integrator.hpp"
#include "eyeplant/planners/noise_sensitivity.hpp"
#include "eyeplant/sim/motor_noise.hpp"

namespace eyeplant {

namespace {
struct Goal {
  std::string name;
  bool horizontal;
  int amplitude_deg;
  Vec3 goal;
};

std::vector<Goal> goals(const MotorNoiseOptions& o) {
  std::vector<Goal> g;
  for (bool h : {true, false})
    for (int a : o.amplitudes_deg) {
      std::string name(1, h ? 'H' : 'V');
      name += std::to_string(a);
      g.push_back({name, h, a, h ? rvec_from_az_el_deg(a, 0.0) : rvec_from_az_el_deg(0.0, a)});
    }
  return g;
}

// Plans every goal through the service; the result in the goals' order.
std::vector<Saccade> plan_all(SaccadeService& saccades, const std::vector<Goal>& g, const PlanRequest& base,
                              std::uint64_t seed, const ExperimentProgress& progress) {
  std::vector<PlanRequest> requests;
  for (std::size_t i = 0; i < g.size(); ++i) {
    PlanRequest r = base;
    r.goal = g[i].goal;
    r.execution.noise_seed = derived_seed(seed, i);
    requests.push_back(r);
  }
  std::vector<Saccade> out(g.size());
  saccades.run(requests, [&](std::size_t i, Saccade s, const std::string& server) {
    if (progress) progress(i, g[i].name, &s, server);
    out[i] = std::move(s);
  });
  return out;
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? NAN : s / static_cast<double>(v.size());
}

double sd(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return v.size() > 1 ? std::sqrt(s / static_cast<double>(v.size() - 1)) : NAN;
}

// The plan's profile on the noise-free physics: what it means to do.
Trajectory noise_free_run(const PlantModel& quiet, const Saccade& s) {
  auto integrator = make_integrator(quiet);
  return simulate(*integrator, PlantState::at_rest(Vec3::Zero()), s.plan.commands);
}

SpeedProfile profile(const Goal& g, const Trajectory& t) {
  SpeedProfile p;
  p.name = g.name;
  p.horizontal = g.horizontal;
  p.goal_amplitude_deg = g.amplitude_deg;
  p.ok = t.ok();
  if (!p.ok) {
    p.message = t.message;
    return p;
  }
  const SaccadeMeasures m = measure_saccade(t.samples);
  for (int k = m.onset - 5; k <= m.offset + 10; ++k)
    if (k >= 0 && k < static_cast<int>(t.samples.size()))
      p.speed.emplace_back(k - m.onset, t.samples[k].omega.norm() * kDegPerRad);
  p.amplitude_deg = m.amplitude_deg;
  p.duration_ms = m.duration_ms;
  p.time_to_peak_ms = m.time_to_peak_ms;
  p.time_to_peak_share = m.time_to_peak_ms / std::max(1.0, m.duration_ms);
  p.peak_velocity_deg_s = m.peak_velocity_deg_s;
  return p;
}

// `executions` noisy runs of the plan: the orientation at the end of the window (D + W) against the mean, and each
// run's measures.
MonteCarloSpread monte_carlo(const PlantModel& noisy, const Saccade& s, const Goal& g, int executions,
                             std::uint64_t seed) {
  const std::size_t at = std::min(s.plan.predicted_at, s.plan.commands.size());
  std::vector<Vec3> ends;
  std::vector<double> errors, durations, peaks;
  auto integrator = make_integrator(noisy);
  const double dt = 1e3 * noisy.params().integrator.sample_time;
  for (int i = 0; i < executions; ++i) {
    const std::vector<Vec6> u = noisy_commands(s.plan.commands, s.plan.rest_start, noisy.params().motor_noise, dt,
                                               derived_seed(seed, 1000 + i));
    const Trajectory t = simulate(*integrator, PlantState::at_rest(Vec3::Zero()), u);
    if (!t.ok() || t.samples.size() <= at) continue;
    ends.push_back(t.samples[at].r);
    errors.push_back(gaze_angle_deg(t.samples.back().r, g.goal));
    const SaccadeMeasures m = measure_saccade(t.samples);
    durations.push_back(m.duration_ms);
    peaks.push_back(m.peak_velocity_deg_s);
  }
  Vec3 mean_end = Vec3::Zero();
  for (const Vec3& e : ends) mean_end += e;
  mean_end /= static_cast<double>(std::max<std::size_t>(1, ends.size()));
  double ss = 0.0;
  for (const Vec3& e : ends) ss += std::pow(rotation_between_deg(e, mean_end), 2);
  // the planner's prediction of the same spread: the covariance of the goal-local orientation at D + W
  const NoisePropagation prop =
      noise_propagation(noisy, g.goal, s.plan.rest_goal, s.plan.rest_start, dt, Mat6::Identity());
  const Mat6 cov = predicted_covariance(prop, s.plan.commands, static_cast<int>(at));
  MonteCarloSpread out;
  out.runs = ends.size();
  out.end_sd_deg = ends.size() > 1 ? std::sqrt(ss / static_cast<double>(ends.size() - 1)) : NAN;
  out.predicted_end_sd_deg = std::sqrt(cov.block<3, 3>(0, 0).trace()) * kDegPerRad;
  out.final_error_mean_deg = mean(errors);
  out.duration_sd_ms = sd(durations);
  out.peak_velocity_sd_deg_s = sd(peaks);
  out.duration_mean_ms = mean(durations);
  out.peak_velocity_mean_deg_s = mean(peaks);
  return out;
}

// How much a command sample moves the orientation at the end of the window, by its lag before that end: the norm
// of the orientation rows of the linearized plant's A^(lag-1) B at the goal (what weighs the noise of each sample
// in the expected accuracy; docs/motor-noise.md).
std::vector<std::pair<double, double>> sensitivity_by_lag(const PlantModel& model, const Saccade& s, const Goal& g,
                                                          double dt_ms, int lags) {
  const NoisePropagation p =
      noise_propagation(model, g.goal, s.plan.rest_goal, s.plan.rest_start, dt_ms, Mat6::Identity());
  std::vector<std::pair<double, double>> out;
  Mat6 power = Mat6::Identity();
  for (int lag = 1; lag <= lags; ++lag) {
    out.emplace_back(lag * dt_ms, (power * p.bd).topRows<3>().norm() * kDegPerRad);
    power = p.ad * power;
  }
  return out;
}

// Vpk D = k + m R and D = e + f R over the profiles that ran (001 eq. 7, analysis/main_sequence.hpp).
MainSequenceFit main_sequence(const std::vector<MotorNoiseResult::Saccade>& saccades, bool aware) {
  std::vector<MainSequencePoint> points;
  for (const MotorNoiseResult::Saccade& s : saccades) {
    const SpeedProfile& p = aware ? s.aware : s.unaware;
    if (p.ok) points.push_back({p.amplitude_deg, p.duration_ms, p.peak_velocity_deg_s});
  }
  return fit_main_sequence(points);
}

// A profile's columns of motor_noise.csv (NaN for a run that stopped).
std::array<double, 5> profile_columns(const SpeedProfile& p) {
  if (!p.ok) return {NAN, NAN, NAN, NAN, NAN};
  return {p.amplitude_deg, p.duration_ms, p.time_to_peak_ms, p.time_to_peak_share, p.peak_velocity_deg_s};
}

// DIR/motor_noise.csv: a row per saccade, its noise-aware profile, the unaware one's time to peak, the Monte Carlo.
void write_motor_noise_csv(const std::filesystem::path& file, const MotorNoiseResult& r) {
  std::ostringstream csv;
  csv << "name,planned_duration_ms,amplitude_deg,duration_ms,time_to_peak_ms,time_to_peak_share,peak_velocity_deg_s,"
         "unaware_time_to_peak_ms,unaware_time_to_peak_share,runs,end_sd_deg,predicted_end_sd_deg,final_error_mean_"
         "deg,duration_sd_ms,peak_velocity_sd_deg_s\n";
  for (const MotorNoiseResult::Saccade& s : r.saccades) {
    csv << s.name << "," << s.planned_duration_ms;
    for (double v : profile_columns(s.aware)) csv << "," << v;
    const std::array<double, 5> un = profile_columns(s.unaware);
    csv << "," << un[2] << "," << un[3];
    const std::optional<MonteCarloSpread>& mc = s.monte_carlo;
    const std::array<double, 6> spread =
        mc ? std::array<double, 6>{static_cast<double>(mc->runs), mc->end_sd_deg,     mc->predicted_end_sd_deg,
                                   mc->final_error_mean_deg,      mc->duration_sd_ms, mc->peak_velocity_sd_deg_s}
           : std::array<double, 6>{NAN, NAN, NAN, NAN, NAN, NAN};
    for (double v : spread) csv << "," << v;
    csv << "\n";
  }
  write_file_atomically(file, csv.view());
}
}  // namespace

MotorNoiseResult motor_noise_experiment(SaccadeService& saccades, const PlantParams& plant,
                                        const std::filesystem::path& dir, const PlanRequest& base, std::uint64_t seed,
                                        const MotorNoiseOptions& o, const ExperimentProgress& progress) {
  std::filesystem::create_directories(dir);
  const std::vector<Goal> g = goals(o);
  const std::vector<Saccade> aware = plan_all(saccades, g, base, seed, progress);
  for (std::size_t i = 0; i < g.size(); ++i)
    if (!aware[i].plan.ok()) throw std::runtime_error("the plan of " + g[i].name + " failed: " + aware[i].message);
  const bool noisy = plant.motor_noise.on();
  // the same goals planned without the noise's variance: the expected accuracy's weight back on the mean's accuracy
  std::vector<Saccade> unaware = aware;
  if (noisy) {
    PlanRequest u = base;
    const CostWeights& w = aware.front().plan.weights;
    u.weights.lambda[static_cast<int>(CostTerm::Accuracy)] = w[CostTerm::Accuracy] + w[CostTerm::ExpectedAccuracy];
    u.weights.lambda[static_cast<int>(CostTerm::ExpectedAccuracy)] = 0.0;
    unaware = plan_all(saccades, g, u, seed, progress);
  }
  PlantParams quiet_params = plant;
  quiet_params.motor_noise = MotorNoiseParams{};
  const PlantModel quiet(quiet_params), noisy_model(plant);
  MotorNoiseResult r;
  if (noisy) r.noise = plant.motor_noise;
  r.executions = noisy ? o.executions : 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    MotorNoiseResult::Saccade s;
    s.name = g[i].name;
    s.planned_duration_ms = aware[i].plan.duration_ms;
    s.aware = profile(g[i], noise_free_run(quiet, aware[i]));
    s.unaware = profile(g[i], noise_free_run(quiet, unaware[i]));
    if (noisy) s.monte_carlo = monte_carlo(noisy_model, aware[i], g[i], o.executions, derived_seed(seed, i));
    r.saccades.push_back(std::move(s));
  }
  write_motor_noise_csv(dir / "motor_noise.csv", r);
  std::size_t mid = 0;  // the horizontal saccade nearest 15 deg: the one whose sensitivity is reported
  for (std::size_t i = 0; i < g.size(); ++i)
    if (g[i].horizontal && std::abs(g[i].amplitude_deg - 15) < std::abs(g[mid].amplitude_deg - 15)) mid = i;
  r.aware_main_sequence = main_sequence(r.saccades, true);
  r.unaware_main_sequence = main_sequence(r.saccades, false);
  r.sensitivity_by_lag = sensitivity_by_lag(quiet, aware[mid], g[mid], 1e3 * plant.integrator.sample_time, 60);
  r.sensitivity_of = g[mid].name;
  return r;
}

Headlines motor_noise_headlines(const MotorNoiseResult& r) {
  Headlines h;
  std::vector<double> shares;
  for (const MotorNoiseResult::Saccade& s : r.saccades) {
    const SpeedProfile& a = s.aware;
    if (a.ok && a.horizontal && a.goal_amplitude_deg >= 10) shares.push_back(a.time_to_peak_share);
    const std::string& n = s.name;
    if (n != "H10" && n != "H20" && n != "H30" && n != "V20") continue;
    const std::array<double, 5> m = profile_columns(a);
    h.emplace_back("time_to_peak_ms_" + n, m[2]);
    h.emplace_back("time_to_peak_share_" + n, m[3]);
    h.emplace_back("duration_ms_" + n, m[1]);
    h.emplace_back("peak_velocity_deg_s_" + n, m[4]);
    h.emplace_back("end_sd_deg_" + n, s.monte_carlo ? s.monte_carlo->end_sd_deg : NAN);
  }
  h.emplace_back("time_to_peak_share_mean_H10_H30", mean(shares));
  h.emplace_back("vpk_d_m", r.aware_main_sequence.vpk_times_d_deg.b);
  h.emplace_back("duration_f_ms_per_deg", r.aware_main_sequence.duration_ms.b);
  return h;
}

std::vector<SeedComparison> compare_motor_noise(const MotorNoiseResult& r) {
  std::vector<SeedComparison> rows;
  auto add = [&](const std::string& what, double ours, const std::string& human, const std::string& unit) {
    rows.push_back({what, ours, std::nullopt, human, unit, ""});
  };
  std::vector<double> sd_ratio;
  int failed = 0;
  for (const MotorNoiseResult::Saccade& s : r.saccades) {
    const SpeedProfile& a = s.aware;
    if (!a.ok) {
      ++failed;
      continue;
    }
    if (a.horizontal && a.goal_amplitude_deg >= 10) {
      add("time to peak, " + s.name, a.time_to_peak_ms, "15-35", "ms");
      if (a.goal_amplitude_deg >= 20) add("time to peak / duration, " + s.name, a.time_to_peak_share, "<= 0.4", "");
    }
    const std::optional<MonteCarloSpread>& mc = s.monte_carlo;
    if (mc && mc->runs > 1 && mc->predicted_end_sd_deg > 0)
      sd_ratio.push_back(mc->end_sd_deg / mc->predicted_end_sd_deg);
  }
  add("Vpk D slope m, noise-aware plans (eq. 7)", r.aware_main_sequence.vpk_times_d_deg.b, "1.4-1.7", "");
  add("duration slope f, noise-aware plans", r.aware_main_sequence.duration_ms.b, "> 0", "ms/deg");
  if (!sd_ratio.empty()) {
    double m = 0.0;
    for (double x : sd_ratio) m += x;
    add("end-point SD, Monte Carlo / predicted (mean over saccades)", m / static_cast<double>(sd_ratio.size()),
        "0.8-1.2", "");
  }
  add("plans whose noise-free run stopped (commands beyond the accepted range)", failed, "0", "");
  return rows;
}

}  // namespace eyeplant
