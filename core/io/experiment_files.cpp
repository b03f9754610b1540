#include "eyeplant/io/experiment_files.hpp"

#include <cmath>

#include "eyeplant/analysis/saccade_measures.hpp"
#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/common/rotation.hpp"
#include "eyeplant/io/experiment_json.hpp"
#include "eyeplant/io/mat_file.hpp"

namespace eyeplant {

namespace {
// DIR/results.mat: the summary, and a column per measure with a row per saccade.
void write_results_mat(const std::filesystem::path& file, const nlohmann::json& summary,
                       const std::vector<SaccadeRecord>& recs) {
  MatColumns table;
  for (const char* n : {"start_az_deg", "start_el_deg", "goal_az_deg", "goal_el_deg", "end_az_deg", "end_el_deg",
                        "end_torsion_deg", "amplitude_deg", "direction_deg", "duration_ms", "peak_velocity_deg_s",
                        "time_to_peak_ms", "curvature", "hv_velocity_correlation"})
    table.emplace_back(n, std::vector<double>());
  for (const SaccadeRecord& r : recs) {
    const SaccadeMeasures x = measure_saccade(r.samples);
    const Vec3 st = r.start, end = r.samples.back().r;
    const double row[] = {azimuth_deg(st),
                          elevation_deg(st),
                          azimuth_deg(r.goal),
                          elevation_deg(r.goal),
                          azimuth_deg(end),
                          elevation_deg(end),
                          2.0 * std::atan(end.x()) * kDegPerRad,
                          x.amplitude_deg,
                          x.direction_deg,
                          x.duration_ms,
                          x.peak_velocity_deg_s,
                          x.time_to_peak_ms,
                          x.curvature,
                          x.hv_velocity_correlation};
    for (std::size_t c = 0; c < table.size(); ++c) table[c].second.push_back(row[c]);
  }
  write_mat(file.string(), summary, table);
}
}  // namespace

void write_experiment_summary(const std::filesystem::path& dir, const ExperimentFindings& findings,
                              const Provenance& provenance, bool mat) {
  const nlohmann::json summary = experiment_summary_json(findings, provenance);
  write_file_atomically(dir / "summary.json", summary.dump(2) + "\n");
  if (mat && std::holds_alternative<SaccadeAnalysis>(findings.data))
    write_results_mat(dir / "results.mat", summary, findings.records);
}

}  // namespace eyeplant
