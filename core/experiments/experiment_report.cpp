#include "eyeplant/experiments/experiment_report.hpp"

#include "eyeplant/io/experiment_files.hpp"
#include "eyeplant/report/experiment_figures.hpp"
#include "eyeplant/report/paradigm_figures.hpp"

namespace eyeplant {

namespace {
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
  write_experiment_summary(dir, r, r.provenance, o.mat);
  if (o.figures) draw(dir, r, *o.figures);
}

}  // namespace eyeplant
