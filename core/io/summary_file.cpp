#include "eyeplant/io/summary_file.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "eyeplant/io/analysis_json.hpp"
#include "eyeplant/io/experiment_json.hpp"

namespace eyeplant {

using nlohmann::json;

namespace {
double at(const json& j, std::initializer_list<const char*> path) {
  const json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return NAN;
    p = &(*p)[k];
  }
  return p->is_number() ? p->get<double>() : NAN;
}

// A paradigm's headline figures, under the names of a sweep's columns (analysis_json's layout).
Headlines paradigm_figures(const json& s) {
  Headlines h = {{"accuracy_slope_azimuth", at(s, {"accuracy", "azimuth", "b"})},
                 {"accuracy_r2_azimuth", at(s, {"accuracy", "azimuth", "r2"})},
                 {"accuracy_slope_elevation", at(s, {"accuracy", "elevation", "b"})},
                 {"accuracy_r2_elevation", at(s, {"accuracy", "elevation", "r2"})},
                 {"relative_error", at(s, {"accuracy", "relative_error"})},
                 {"duration_e_ms", at(s, {"main_sequence", "duration_ms", "e"})},
                 {"duration_f_ms_per_deg", at(s, {"main_sequence", "duration_ms", "f"})},
                 {"vpk_d_k_deg", at(s, {"main_sequence", "vpk_times_d_deg", "k"})},
                 {"vpk_d_m", at(s, {"main_sequence", "vpk_times_d_deg", "m"})},
                 {"saturation_deg_s", at(s, {"main_sequence", "saturation_deg_s"})},
                 {"listing_width_deg", at(s, {"listing_plane", "width_deg"})},
                 {"listing_tilt_xy_deg", at(s, {"listing_plane", "tilt_xy_deg"})},
                 {"listing_tilt_xz_deg", at(s, {"listing_plane", "tilt_xz_deg"})},
                 {"straight_fraction", at(s, {"curvature", "straight_fraction"})},
                 {"curved_fraction", at(s, {"curvature", "curved_fraction"})}};
  for (const json& b : s["skewness"].value("by_amplitude", json::array())) {
    const std::string deg = std::to_string(b["amplitude_deg"].get<int>());
    const bool any = b["n"].get<int>() > 0;
    h.emplace_back("time_to_peak_ms_" + deg, any ? b["time_to_peak_ms"].get<double>() : NAN);
    h.emplace_back("time_to_peak_share_" + deg, any ? b["time_to_peak_over_duration"].get<double>() : NAN);
  }
  h.emplace_back("saccades_with_slack", at(s, {"saccades_with_slack"}));
  return h;
}
}  // namespace

SummaryFile read_summary_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  const json s = json::parse(in, nullptr, false);
  if (s.is_discarded() || !s.is_object()) throw std::runtime_error(file.string() + " is missing or not JSON");
  SummaryFile out;
  out.planned = s.contains("planned");
  if (out.planned) out.paradigm_figures = paradigm_figures(s);
  if (s.contains("headlines")) out.headlines = headlines_from_json(s["headlines"]);
  out.comparison = comparison_from_json(s.value("comparison", json::array()));
  return out;
}

}  // namespace eyeplant
