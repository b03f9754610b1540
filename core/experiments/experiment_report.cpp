#include "eyeplant/experiments/experiment_report.hpp"

#include <cmath>

#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/io/experiment_json.hpp"
#include "eyeplant/io/mat_file.hpp"
#include "eyeplant/report/experiment_figures.hpp"
#include "eyeplant/report/paradigm_figures.hpp"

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

// The figures of `r` into DIR/figures, in `formats`.
void draw(const std::filesystem::path& dir, const ExperimentResult& r, FigureFormats formats) {
  const FigureFolder figures(dir / "figures", formats);
  struct Draw {
    const FigureFolder& figures;
    const ExperimentResult& r;
    void operator()(const SaccadeAnalysis& a) const { write_paradigm_figures(figures, r.records, a, r.experiment); }
    void operator()(const StimulationLrMrResult& x) const { plot_stimulation_lr_mr(figures, x, "../stimulation.csv"); }
    void operator()(const StimulationSoResult& x) const { plot_stimulation_so(figures, x); }
    void operator()(const HalfAngleResult& x) const { plot_half_angle(figures, x); }
    void operator()(const PreferredTorsionResult& x) const { plot_preferred_torsion(figures, x); }
    void operator()(const MotorNoiseResult& x) const { plot_speed_profiles(figures, x); }
  };
  std::visit(Draw{figures, r}, r.data);
}
}  // namespace

ExperimentResult paradigm_result(const std::string& paradigm, std::vector<SaccadeRecord> records,
                                 const Provenance& provenance) {
  ExperimentResult r;
  r.experiment = paradigm;
  const SaccadeAnalysis analysis = analyze_saccades(records);
  r.comparison = compare_with_seeds(analysis, paradigm);
  r.data = analysis;
  r.records = std::move(records);
  r.provenance = provenance;
  return r;
}

void write_experiment_report(const std::filesystem::path& dir, const ExperimentResult& r, const ReportOptions& o) {
  std::filesystem::create_directories(dir);
  const nlohmann::json summary = experiment_summary_json(r, r.provenance);
  write_file_atomically(dir / "summary.json", summary.dump(2) + "\n");
  if (o.mat && std::holds_alternative<SaccadeAnalysis>(r.data))
    write_results_mat(dir / "results.mat", summary, r.records);
  if (o.figures) draw(dir, r, *o.figures);
}

}  // namespace eyeplant
