// What a fit draws: DIR/figures/ (experiments/fit.hpp; fit.json and table.csv are io/fit_json's).
#include <cmath>
#include <fstream>

#include "eyeplant/analysis/population.hpp"
#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/experiments/fit.hpp"
#include "eyeplant/report/gnuplot.hpp"
#include "eyeplant/report/paradigm_figures.hpp"

namespace eyeplant {

void write_fit_figures(const std::filesystem::path& dir, const FitSpec& s, const FitResult& r,
                       const std::vector<PlanRequest>& requests, const std::vector<Saccade>& saccades) {
  const std::filesystem::path fig = dir / "figures";
  std::filesystem::create_directories(fig);
  write_file_atomically(fig / "fit.dat", [&](std::ostream& d) {
    d << "# amplitude measured(duration peak_velocity time_to_peak) predicted(same) model_amplitude\n";
    for (std::size_t i = 0; i < s.rows.size(); ++i) {
      d << s.rows[i].amplitude_deg;
      for (double v : s.rows[i].measured) d << " " << (std::isfinite(v) ? v : NAN);
      for (double v : r.predictions[i].predicted) d << " " << (std::isfinite(v) ? v : NAN);
      d << " " << r.predictions[i].amplitude_deg << "\n";
    }
  });
  std::string script =
      "set multiplot layout 1,3 title 'Data (o) and the fitted model (+) against amplitude'\nset xlabel 'amplitude "
      "(deg)'\nset key top left\nset xrange [0:*]\nset yrange [0:*]\nset offsets 0, graph 0.05, graph 0.1, 0\n";
  const char* labels[] = {"duration (ms)", "peak velocity (deg/s)", "time to peak (ms)"};
  for (int c = 0; c < kFitColumnCount; ++c) {
    const bool fitted = std::find(s.fitted.begin(), s.fitted.end(), c) != s.fitted.end();
    script += std::string("set ylabel '") + labels[c] + "'\nset title '" + (fitted ? "fitted" : "predicted") + "'\n";
    script += "plot 'fit.dat' u 1:" + std::to_string(2 + c) +
              " w p pt 6 ps 1.5 t 'data', '' u 1:" + std::to_string(5 + c) + " w p pt 1 ps 1.5 t 'model'\n";
  }
  script += "unset multiplot\n";
  plot_figure(fig, "fit_data_model", script, 1500, 500);
  std::vector<SaccadeRecord> records;
  for (std::size_t i = 0; i < saccades.size(); ++i)
    if (saccades[i].ok())
      records.push_back({"row" + std::to_string(i),
                         requests[i].start,
                         requests[i].goal,
                         saccades[i].execution.trajectory.samples,
                         saccades[i].driving_commands(),
                         false,
                         {}});
  if (records.size() < 3) return;  // too few for the main sequence's fits
  try {
    write_paradigm_figures(fig, records, analyze_saccades(records), "");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "warning: the fitted model's paradigm figures were not drawn: %s\n", e.what());
  }
}

}  // namespace eyeplant
