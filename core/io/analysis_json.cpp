#include "eyeplant/io/analysis_json.hpp"

#include <cmath>
#include <string>

namespace eyeplant {

namespace {
nlohmann::json optional_number(const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(); }

nlohmann::json line(const LineFit& f, const std::string& a = "a", const std::string& b = "b") {
  return {{a, f.a},
          {b, f.b},
          {"r2", f.r2},
          {"n", f.n},
          {"se_" + a, f.se_a},
          {"se_" + b, f.se_b},
          {"ci95_" + a, {f.ci95_a[0], f.ci95_a[1]}},
          {"ci95_" + b, {f.ci95_b[0], f.ci95_b[1]}}};
}

nlohmann::json accuracy_json(const Accuracy& a) {
  return {{"azimuth", line(a.azimuth)},
          {"elevation", line(a.elevation)},
          {"error_sd_deg", {{"azimuth", a.error_sd_azimuth_deg}, {"elevation", a.error_sd_elevation_deg}}},
          {"relative_error", a.relative_error}};
}

nlohmann::json main_sequence_json(const MainSequenceFit& f) {
  return {{"duration_ms", line(f.duration_ms, "e", "f")},
          {"vpk_times_d_deg", line(f.vpk_times_d_deg, "k", "m")},
          {"saturation_deg_s", optional_number(f.saturation_deg_s)}};
}

nlohmann::json component_json(const ComponentCoupling& c) {
  if (c.n == 0) return {{"n", 0}};
  return {{"n", c.n},
          {"rms_common_source_deg_s", c.rms_common_source_deg_s},
          {"rms_printed_eq12_deg_s", c.rms_printed_eq12_deg_s},
          {"rms_independent_deg_s", c.rms_independent_deg_s},
          {"r_common_source", c.r_common_source},
          {"best", c.best}};
}

nlohmann::json initial_position_json(const std::optional<InitialPositionEffect>& e) {
  if (!e) return nullptr;
  return {{"n", e->n},
          {"g_R1", e->g_R1},
          {"r2_amplitude", e->r2_amplitude},
          {"g_R2", e->g_R2},
          {"g_Hon", e->g_Hon},
          {"r2_amplitude_and_position", e->r2_amplitude_and_position},
          {"F_position", e->F_position}};
}

nlohmann::json direction_json(const DirectionDependence& d) {
  nlohmann::json bins = nlohmann::json::array();
  for (const DirectionBin& b : d.bins) {
    nlohmann::json sectors = nlohmann::json::array();
    for (const DirectionSector& s : b.sectors)
      sectors.push_back({{"direction_deg", s.direction_deg},
                         {"n", s.n},
                         {"duration_ms", s.duration_ms},
                         {"peak_velocity_deg_s", s.peak_velocity_deg_s}});
    nlohmann::json bin = {{"amplitude_deg", {b.from_deg, b.to_deg}}, {"sectors", sectors}};
    if (b.vertical_over_horizontal_peak_velocity)
      bin["vertical_over_horizontal_peak_velocity"] = *b.vertical_over_horizontal_peak_velocity;
    bins.push_back(bin);
  }
  return {{"bins", bins},
          {"vertical_over_horizontal_peak_velocity", optional_number(d.vertical_over_horizontal_peak_velocity)}};
}

nlohmann::json skewness_json(const Skewness& s) {
  nlohmann::json bins = nlohmann::json::array();
  for (const SkewnessBin& b : s.by_amplitude)
    bins.push_back({{"amplitude_deg", b.amplitude_deg},
                    {"n", b.n},
                    {"time_to_peak_ms", b.time_to_peak_ms},
                    {"time_to_peak_over_duration", b.time_to_peak_over_duration}});
  return {{"time_to_peak_ms", line(s.time_to_peak_ms)},
          {"time_to_peak_over_duration", s.time_to_peak_over_duration},
          {"by_amplitude", bins}};
}

nlohmann::json listing_plane_json(const ListingPlane& l) {
  nlohmann::json bins = nlohmann::json::array();
  for (const ListingDeviation& b : l.by_amplitude)
    bins.push_back({{"amplitude_deg", {b.from_deg, b.to_deg}},
                    {"sd_deg", b.sd_deg},
                    {"max_deg", b.max_deg},
                    {"samples", b.samples}});
  const ListingFit& f = l.fit;
  return {{"alpha", f.alpha},
          {"beta", f.beta},
          {"se_alpha", f.se_alpha},
          {"se_beta", f.se_beta},
          {"ci95_alpha", {f.ci95_alpha[0], f.ci95_alpha[1]}},
          {"ci95_beta", {f.ci95_beta[0], f.ci95_beta[1]}},
          {"independent_saccades", f.independent},
          {"width_deg", f.width_deg},
          {"tilt_xy_deg", l.tilt_xy_deg},
          {"tilt_xz_deg", l.tilt_xz_deg},
          {"primary_position_deg", l.primary_position_deg},
          {"by_amplitude", bins}};
}

nlohmann::json p50_max_json(const P50Max& p) {
  return {{"p50", optional_number(p.p50)}, {"max", optional_number(p.max)}};
}
}  // namespace

nlohmann::json corrective_saccades_json(const CorrectiveSaccades& c) {
  return {{"primary_saccades", c.primary_saccades},
          {"corrected_primaries", c.corrected_primaries},
          {"corrective_saccades", c.corrective_saccades},
          {"per_primary",
           {{"mean", c.per_primary_mean}, {"max", c.per_primary_max}, {"histogram", c.per_primary_histogram}}},
          {"saccades_with_feedback", c.saccades_with_feedback},
          {"primary_error_deg", p50_max_json(c.primary_error_deg)},
          {"final_error_deg", p50_max_json(c.final_error_deg)}};
}

nlohmann::json analysis_json(const SaccadeAnalysis& a) {
  const Curvature& c = a.curvature;
  const HvVelocityCorrelation& hv = a.hv_velocity_correlation;
  const Synergies& s = a.synergies;
  return {{"saccades", a.saccades},
          {"accuracy", accuracy_json(a.accuracy)},
          {"main_sequence", main_sequence_json(a.main_sequence)},
          {"cross_coupling",
           {{"horizontal", component_json(a.cross_coupling.horizontal)},
            {"vertical", component_json(a.cross_coupling.vertical)}}},
          {"initial_position", initial_position_json(a.initial_position)},
          {"by_direction", direction_json(a.by_direction)},
          {"skewness", skewness_json(a.skewness)},
          {"listing_plane", listing_plane_json(a.listing_plane)},
          {"curvature",
           {{"straight_fraction", c.straight_fraction},
            {"curved_fraction", c.curved_fraction},
            {"histogram_from_-0.5_by_0.05", c.histogram}}},
          {"hv_velocity_correlation", {{"oblique_saccades", hv.oblique_saccades}, {"mean", hv.mean}, {"sd", hv.sd}}},
          {"synergies",
           {{"LR_MR", s.lr_mr}, {"SR_IR", s.sr_ir}, {"SO_IO", s.so_io}, {"SR_IO", s.sr_io}, {"SO_IR", s.so_ir}}},
          {"saccades_with_slack", a.saccades_with_slack},
          {"corrective_saccades", corrective_saccades_json(a.corrective_saccades)}};
}

nlohmann::json comparison_json(const std::vector<SeedComparison>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const SeedComparison& r : rows) {
    nlohmann::json row = {{"property", r.property}, {"ours", r.ours}, {"unit", r.unit}};
    if (r.seeds) {
      row["seeds"] = *r.seeds;
      row["gap"] = r.ours - *r.seeds;
    } else {
      row["seeds"] = r.seeds_worded;
    }
    if (!r.source.empty()) row["source"] = r.source;
    out.push_back(row);
  }
  return out;
}

std::vector<SeedComparison> comparison_from_json(const nlohmann::json& rows) {
  auto text = [](const nlohmann::json& row, const char* key) {
    return row.contains(key) && row[key].is_string() ? row[key].get<std::string>() : std::string();
  };
  std::vector<SeedComparison> out;
  for (const nlohmann::json& row : rows) {
    if (!row.is_object()) continue;
    SeedComparison r;
    r.property = text(row, "property");
    r.ours = row.contains("ours") && row["ours"].is_number() ? row["ours"].get<double>() : NAN;
    if (row.contains("seeds") && row["seeds"].is_number())
      r.seeds = row["seeds"].get<double>();
    else
      r.seeds_worded = text(row, "seeds");
    r.unit = text(row, "unit");
    r.source = text(row, "source");
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace eyeplant
