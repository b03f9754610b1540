#include "eyeplant/io/experiment_json.hpp"

#include <cmath>
#include <type_traits>

#include "eyeplant/io/analysis_json.hpp"
#include "eyeplant/io/provenance.hpp"

namespace eyeplant {

using nlohmann::json;

namespace {
json fit_json(const LineFit& f) { return {{"intercept", f.a}, {"slope", f.b}, {"r2", f.r2}, {"n", f.n}}; }

json plane_json(const ListingFit& plane) {
  return {{"alpha", plane.alpha},
          {"beta", plane.beta},
          {"tilt_xy_deg", std::atan(plane.alpha) * kDegPerRad},
          {"tilt_xz_deg", std::atan(plane.beta) * kDegPerRad},
          {"width_deg", plane.width_deg},
          {"primary_position_deg", primary_position_deg(plane.alpha, plane.beta)},
          {"n", plane.n}};
}

json main_sequence_json(const MainSequenceFit& f) {
  return {{"duration_e_ms", f.duration_ms.a},
          {"duration_f_ms_per_deg", f.duration_ms.b},
          {"vpk_d_k", f.vpk_times_d_deg.a},
          {"vpk_d_m", f.vpk_times_d_deg.b},
          {"vpk_d_r2", f.vpk_times_d_deg.r2}};
}

json monte_carlo_json(const std::optional<MonteCarloSpread>& m) {
  if (!m) return json::object();
  return {{"runs", m->runs},
          {"end_sd_deg", m->end_sd_deg},
          {"predicted_end_sd_deg", m->predicted_end_sd_deg},
          {"final_error_mean_deg", m->final_error_mean_deg},
          {"duration_sd_ms", m->duration_sd_ms},
          {"peak_velocity_sd_deg_s", m->peak_velocity_sd_deg_s},
          {"duration_mean_ms", m->duration_mean_ms},
          {"peak_velocity_mean_deg_s", m->peak_velocity_mean_deg_s}};
}

json noise_json(const std::optional<MotorNoiseParams>& n) {
  if (!n) return json();
  return {{"multiplicative_sd", n->multiplicative_sd},
          {"additive_sd_rad", n->additive_sd},
          {"hold_ms", n->hold_ms},
          {"scales", n->scales == NoiseScales::Absolute ? "absolute" : "change_from_rest"}};
}
}  // namespace

json result_json(const StimulationLrMrResult& r) {
  auto muscle = [](const StimulationLrMrResult::Muscle& m) {
    return json{{"delta_rx_vs_ry", fit_json(m.delta_rx_vs_ry)},
                {"start_ry", m.start_ry},
                {"delta_rx", m.delta_rx},
                {"horizontal_movement_deg_at_primary", m.horizontal_movement_deg_at_primary}};
  };
  return {
      {"LR", muscle(r.lr)}, {"MR", muscle(r.mr)}, {"seeds", {{"LR_slope", 0.16}, {"MR_slope", -0.23}, {"r2", 0.995}}}};
}

json result_json(const StimulationSoResult& r) {
  return {{"SO", {{"delta_rx_vs_rz", fit_json(r.delta_rx_vs_rz)}, {"start_rz", r.start_rz}, {"delta_rx", r.delta_rx}}},
          {"seeds", {{"intercept", -0.04}, {"slope", 0.15}, {"r2", 0.992}}}};
}

json result_json(const HalfAngleResult& r) {
  auto muscle = [](const HalfAngleResult::Muscle& m) {
    return json{{"peak_wx_vs_ry", fit_json(m.peak_wx_vs_ry)},
                {"axis_tilt_vs_ry", fit_json(m.axis_tilt_vs_ry)},
                {"start_ry", m.start_ry},
                {"peak_wx", m.peak_wx},
                {"axis_tilt", m.axis_tilt}};
  };
  return {{"LR", muscle(r.lr)},
          {"MR", muscle(r.mr)},
          {"seeds",
           {{"rightward", {{"intercept", 0.099}, {"slope", -7.626}}},
            {"leftward", {{"intercept", -0.095}, {"slope", 3.416}}}}}};
}

json result_json(const PreferredTorsionResult& r) {
  json grid = json::array();
  for (const PreferredTorsionResult::Gaze& g : r.grid)
    grid.push_back({{"azimuth_deg", g.azimuth_deg},
                    {"elevation_deg", g.elevation_deg},
                    {"r_y", g.r_y},
                    {"r_z", g.r_z},
                    {"preferred_r_x", g.preferred_r_x},
                    {"effort_at_preferred", g.effort_at_preferred},
                    {"effort_at_zero_torsion", g.effort_at_zero_torsion},
                    {"line_of_sight_torsion_deg", g.line_of_sight_torsion_deg}});
  return {{"grid", grid}, {"plane", plane_json(r.plane)}, {"line_of_sight_plane", plane_json(r.line_of_sight_plane)}};
}

json result_json(const SpeedProfile& p) {
  json j = {{"name", p.name}, {"horizontal", p.horizontal}, {"goal_amplitude_deg", p.goal_amplitude_deg}, {"ok", p.ok}};
  if (!p.ok) {
    j["message"] = p.message;
    return j;
  }
  json speed = json::array();
  for (const auto& [t, v] : p.speed) speed.push_back({t, v});
  j["amplitude_deg"] = p.amplitude_deg;
  j["duration_ms"] = p.duration_ms;
  j["time_to_peak_ms"] = p.time_to_peak_ms;
  j["time_to_peak_share"] = p.time_to_peak_share;
  j["peak_velocity_deg_s"] = p.peak_velocity_deg_s;
  j["speed"] = speed;
  return j;
}

json result_json(const MotorNoiseResult& r) {
  json saccades = json::array();
  for (const MotorNoiseResult::Saccade& s : r.saccades)
    saccades.push_back({{"name", s.name},
                        {"planned_duration_ms", s.planned_duration_ms},
                        {"aware", result_json(s.aware)},
                        {"unaware", result_json(s.unaware)},
                        {"monte_carlo", monte_carlo_json(s.monte_carlo)}});
  json lags = json::array();
  for (const auto& [lag, v] : r.sensitivity_by_lag) lags.push_back({lag, v});
  return {{"noise", noise_json(r.noise)},
          {"executions", r.executions},
          {"saccades", saccades},
          {"main_sequence",
           {{"aware", main_sequence_json(r.aware_main_sequence)},
            {"unaware", main_sequence_json(r.unaware_main_sequence)}}},
          {"sensitivity_by_lag", lags},
          {"sensitivity_of", r.sensitivity_of}};
}

json headlines_json(const Headlines& h) {
  json j = json::object();
  for (const auto& [name, v] : h) j[name] = v;
  return j;
}

Headlines headlines_from_json(const json& h) {
  Headlines out;
  for (const auto& [name, v] : h.items()) out.emplace_back(name, v.is_number() ? v.get<double>() : NAN);
  return out;
}

json experiment_summary_json(const ExperimentFindings& f, const Provenance& provenance) {
  json summary = std::visit(
      [&](const auto& r) {
        if constexpr (std::is_same_v<std::decay_t<decltype(r)>, SaccadeAnalysis>) {
          json j = analysis_json(r);
          j["paradigm"] = f.experiment;
          j["planned"] = f.planned;
          return j;
        } else {
          return result_json(r);
        }
      },
      f.data);
  summary["comparison"] = comparison_json(f.comparison);
  if (!f.headlines.empty()) summary["headlines"] = headlines_json(f.headlines);
  summary["provenance"] = provenance_json(provenance);
  return summary;
}

}  // namespace eyeplant
