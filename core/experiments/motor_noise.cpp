#include "experiments/motor_noise.hpp"

#include <cmath>
#include <sstream>

#include "analysis/main_sequence.hpp"
#include "analysis/saccade_measures.hpp"
#include "common/atomic_file.hpp"
#include "integrate/integrator.hpp"
#include "planners/noise_sensitivity.hpp"
#include "report/experiment_figures.hpp"
#include "sim/motor_noise.hpp"

namespace eyeplant {

using nlohmann::json;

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

json profile(const Goal& g, const Trajectory& t) {
  if (!t.ok())
    return {{"name", g.name},
            {"horizontal", g.horizontal},
            {"goal_amplitude_deg", g.amplitude_deg},
            {"ok", false},
            {"message", t.message}};
  const SaccadeMeasures m = measure_saccade(t.samples);
  json speed = json::array();
  for (int k = m.onset - 5; k <= m.offset + 10; ++k)
    if (k >= 0 && k < static_cast<int>(t.samples.size()))
      speed.push_back({k - m.onset, t.samples[k].omega.norm() * kDegPerRad});
  return {{"name", g.name},
          {"horizontal", g.horizontal},
          {"goal_amplitude_deg", g.amplitude_deg},
          {"ok", true},
          {"amplitude_deg", m.amplitude_deg},
          {"duration_ms", m.duration_ms},
          {"time_to_peak_ms", m.time_to_peak_ms},
          {"time_to_peak_share", m.time_to_peak_ms / std::max(1.0, m.duration_ms)},
          {"peak_velocity_deg_s", m.peak_velocity_deg_s},
          {"speed", speed}};
}

// `executions` noisy runs of the plan: the orientation at the end of the window (D + W) against the mean, and each
// run's measures.
json monte_carlo(const PlantModel& noisy, const Saccade& s, const Goal& g, int executions, std::uint64_t seed) {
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
  return {{"runs", ends.size()},
          {"end_sd_deg", ends.size() > 1 ? std::sqrt(ss / static_cast<double>(ends.size() - 1)) : NAN},
          {"predicted_end_sd_deg", std::sqrt(cov.block<3, 3>(0, 0).trace()) * kDegPerRad},
          {"final_error_mean_deg", mean(errors)},
          {"duration_sd_ms", sd(durations)},
          {"peak_velocity_sd_deg_s", sd(peaks)},
          {"duration_mean_ms", mean(durations)},
          {"peak_velocity_mean_deg_s", mean(peaks)}};
}

// How much a command sample moves the orientation at the end of the window, by its lag before that end: the norm
// of the orientation rows of the linearized plant's A^(lag-1) B at the goal (what weighs the noise of each sample
// in the expected accuracy; docs/motor-noise.md).
json sensitivity_by_lag(const PlantModel& model, const Saccade& s, const Goal& g, double dt_ms, int lags) {
  const NoisePropagation p =
      noise_propagation(model, g.goal, s.plan.rest_goal, s.plan.rest_start, dt_ms, Mat6::Identity());
  json out = json::array();
  Mat6 power = Mat6::Identity();
  for (int lag = 1; lag <= lags; ++lag) {
    out.push_back({lag * dt_ms, (power * p.bd).topRows<3>().norm() * kDegPerRad});
    power = p.ad * power;
  }
  return out;
}

// Vpk D = k + m R and D = e + f R over a set of profiles (001 eq. 7, analysis/main_sequence.hpp).
json main_sequence(const json& profiles) {
  std::vector<MainSequencePoint> points;
  for (const json& p : profiles)
    if (p["ok"].get<bool>()) points.push_back({p["amplitude_deg"], p["duration_ms"], p["peak_velocity_deg_s"]});
  const MainSequenceFit f = fit_main_sequence(points);
  return {{"duration_e_ms", f.duration_ms.a},
          {"duration_f_ms_per_deg", f.duration_ms.b},
          {"vpk_d_k", f.vpk_times_d_deg.a},
          {"vpk_d_m", f.vpk_times_d_deg.b},
          {"vpk_d_r2", f.vpk_times_d_deg.r2}};
}
}  // namespace

json motor_noise_experiment(SaccadeService& saccades, const PlantParams& plant, const std::filesystem::path& dir,
                            const PlanRequest& base, std::uint64_t seed, const MotorNoiseOptions& o,
                            const ExperimentProgress& progress) {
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
  json rows = json::array(), aware_profiles = json::array(), unaware_profiles = json::array();
  std::ostringstream csv;
  const char* columns[] = {"amplitude_deg", "duration_ms", "time_to_peak_ms", "time_to_peak_share",
                           "peak_velocity_deg_s"};
  const char* mc_columns[] = {
      "runs", "end_sd_deg", "predicted_end_sd_deg", "final_error_mean_deg", "duration_sd_ms", "peak_velocity_sd_deg_s"};
  csv << "name,planned_duration_ms";
  for (const char* c : columns) csv << "," << c;
  csv << ",unaware_time_to_peak_ms,unaware_time_to_peak_share";
  for (const char* c : mc_columns) csv << "," << c;
  csv << "\n";
  auto num = [](const json& j, const char* key) {
    return j.contains(key) && j[key].is_number() ? j[key].get<double>() : NAN;
  };
  for (std::size_t i = 0; i < g.size(); ++i) {
    const json a = profile(g[i], noise_free_run(quiet, aware[i])),
               un = profile(g[i], noise_free_run(quiet, unaware[i]));
    const json mc =
        noisy ? monte_carlo(noisy_model, aware[i], g[i], o.executions, derived_seed(seed, i)) : json::object();
    aware_profiles.push_back(a);
    unaware_profiles.push_back(un);
    rows.push_back({{"name", g[i].name},
                    {"planned_duration_ms", aware[i].plan.duration_ms},
                    {"aware", a},
                    {"unaware", un},
                    {"monte_carlo", mc}});
    csv << g[i].name << "," << aware[i].plan.duration_ms;
    for (const char* c : columns) csv << "," << num(a, c);
    csv << "," << num(un, "time_to_peak_ms") << "," << num(un, "time_to_peak_share");
    for (const char* c : mc_columns) csv << "," << num(mc, c);
    csv << "\n";
  }
  write_file_atomically(dir / "motor_noise.csv", csv.view());
  std::size_t mid = 0;  // the horizontal saccade nearest 15 deg: the one whose sensitivity is reported
  for (std::size_t i = 0; i < g.size(); ++i)
    if (g[i].horizontal && std::abs(g[i].amplitude_deg - 15) < std::abs(g[mid].amplitude_deg - 15)) mid = i;
  const json result = {
      {"noise",
       noisy ? json({{"multiplicative_sd", plant.motor_noise.multiplicative_sd},
                     {"additive_sd_rad", plant.motor_noise.additive_sd},
                     {"hold_ms", plant.motor_noise.hold_ms},
                     {"scales", plant.motor_noise.scales == NoiseScales::Absolute ? "absolute" : "change_from_rest"}})
             : json()},
      {"executions", noisy ? o.executions : 0},
      {"saccades", rows},
      {"main_sequence", {{"aware", main_sequence(aware_profiles)}, {"unaware", main_sequence(unaware_profiles)}}},
      {"sensitivity_by_lag", sensitivity_by_lag(quiet, aware[mid], g[mid], 1e3 * plant.integrator.sample_time, 60)},
      {"sensitivity_of", g[mid].name}};
  plot_speed_profiles(dir / "figures", aware_profiles, unaware_profiles, noisy);
  return result;
}

json motor_noise_headlines(const json& r) {
  json h = json::object();
  std::vector<double> shares;
  for (const json& s : r["saccades"]) {
    const json &a = s["aware"], &mc = s["monte_carlo"];
    if (a["ok"].get<bool>() && a["horizontal"].get<bool>() && a["goal_amplitude_deg"].get<int>() >= 10)
      shares.push_back(a["time_to_peak_share"]);
    const std::string n = s["name"];
    if (n != "H10" && n != "H20" && n != "H30" && n != "V20") continue;
    auto num = [](const json& j, const char* key) {
      return j.contains(key) && j[key].is_number() ? j[key].get<double>() : NAN;
    };
    h["time_to_peak_ms_" + n] = num(a, "time_to_peak_ms");
    h["time_to_peak_share_" + n] = num(a, "time_to_peak_share");
    h["duration_ms_" + n] = num(a, "duration_ms");
    h["peak_velocity_deg_s_" + n] = num(a, "peak_velocity_deg_s");
    h["end_sd_deg_" + n] = num(mc, "end_sd_deg");
  }
  h["time_to_peak_share_mean_H10_H30"] = mean(shares);
  h["vpk_d_m"] = r["main_sequence"]["aware"]["vpk_d_m"];
  h["duration_f_ms_per_deg"] = r["main_sequence"]["aware"]["duration_f_ms_per_deg"];
  return h;
}

json compare_motor_noise(const json& r) {
  json rows = json::array();
  auto add = [&](const std::string& what, double ours, const json& human, const std::string& unit) {
    rows.push_back({{"property", what}, {"ours", ours}, {"seeds", human}, {"unit", unit}});
  };
  std::vector<double> sd_ratio;
  int failed = 0;
  for (const json& s : r["saccades"]) {
    const json& a = s["aware"];
    if (!a["ok"].get<bool>()) {
      ++failed;
      continue;
    }
    const int amp = a["goal_amplitude_deg"];
    if (a["horizontal"].get<bool>() && amp >= 10) {
      const std::string name = s["name"];
      add("time to peak, " + name, a["time_to_peak_ms"], "15-35", "ms");
      if (amp >= 20) add("time to peak / duration, " + name, a["time_to_peak_share"], "<= 0.4", "");
    }
    const json& mc = s["monte_carlo"];
    if (mc.contains("end_sd_deg") && mc["runs"].get<int>() > 1 && mc["predicted_end_sd_deg"].get<double>() > 0)
      sd_ratio.push_back(mc["end_sd_deg"].get<double>() / mc["predicted_end_sd_deg"].get<double>());
  }
  add("Vpk D slope m, noise-aware plans (eq. 7)", r["main_sequence"]["aware"]["vpk_d_m"], "1.4-1.7", "");
  add("duration slope f, noise-aware plans", r["main_sequence"]["aware"]["duration_f_ms_per_deg"], "> 0", "ms/deg");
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
