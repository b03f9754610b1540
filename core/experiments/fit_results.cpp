// What a fit writes: DIR/fit.json, DIR/table.csv and DIR/figures/ (experiments/fit.hpp).
#include <cmath>
#include <fstream>
#include <sstream>

#include "eyeplant/analysis/population.hpp"
#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/experiments/fit.hpp"
#include "eyeplant/report/gnuplot.hpp"
#include "eyeplant/report/paradigm_figures.hpp"

namespace eyeplant {

using nlohmann::json;

namespace {
std::string cell(double v) {
  if (!std::isfinite(v)) return "";
  std::ostringstream o;
  o.precision(8);
  o << v;
  return o.str();
}

double share(const FitMeasures& m) { return m[2] / m[0]; }  // time to peak over duration

// Per column: the RMS relative error over the rows that measure it, and how many they are.
json column_errors(const FitSpec& s, const FitResult& r) {
  json out = json::object();
  for (int c = 0; c < kFitColumnCount; ++c) {
    double sum = 0.0;
    int n = 0, failed = 0;
    for (std::size_t i = 0; i < s.rows.size(); ++i) {
      const double m = s.rows[i].measured[c], p = r.predictions[i].predicted[c];
      if (!std::isfinite(m)) continue;
      if (!std::isfinite(p)) {
        ++failed;
        continue;
      }
      sum += (p - m) * (p - m) / (m * m), ++n;
    }
    if (n + failed == 0) continue;
    const bool fitted = std::find(s.fitted.begin(), s.fitted.end(), c) != s.fitted.end();
    out[kFitColumns[c]] = {{"role", fitted ? "fitted" : "predicted"},
                           {"rows", n + failed},
                           {"failed", failed},
                           {"rms_relative_error", n > 0 ? json(std::sqrt(sum / n)) : json()}};
  }
  return out;
}
}  // namespace

json write_fit_results(const std::filesystem::path& dir, const FitSpec& s, const FitResult& r, const json& provenance) {
  json j;
  j["fitted"] = json::object();
  j["start"] = json::object();
  for (std::size_t k = 0; k < s.free.size(); ++k) {
    j["fitted"][s.free[k].name] = s.free[k].whole ? json(std::llround(r.optimum[k])) : json(r.optimum[k]);
    j["start"][s.free[k].name] = s.free[k].whole ? json(std::llround(r.start[k])) : json(r.start[k]);
    j["bounds"][s.free[k].name] = {s.free[k].low, s.free[k].high};
  }
  json iv = {
      {"method",
       "profile: each parameter's values where the objective, the other continuous parameters fitted anew, stays "
       "within J* (1 + F(0.95; 1, N - p) / (N - p)); whole-numbered parameters held at the optimum in the "
       "others' profiles"},
      {"residuals_N", r.residuals},
      {"parameters_p", s.free.size()}};
  if (!r.intervals_note.empty()) iv["note"] = r.intervals_note;
  if (!r.intervals.empty()) {
    iv["threshold"] = r.threshold;
    for (std::size_t k = 0; k < s.free.size(); ++k) {
      const FitInterval& i = r.intervals[k];
      iv["ci95"][s.free[k].name] = {i.low, i.high};
      if (i.at_low_bound || i.at_high_bound) iv["reaches_bound"][s.free[k].name] = {i.at_low_bound, i.at_high_bound};
    }
  }
  j["intervals"] = iv;
  j["objective"] = {
      {"start", r.objective_start},
      {"optimum", r.objective_optimum},
      {"definition",
       "sum over the fitted columns of the mean over the rows that measure it of ((predicted - measured) / "
       "measured)^2; a failed saccade counts as a relative error of " +
           std::to_string(static_cast<int>(kFailedSaccadeError))}};
  j["columns"] = column_errors(s, r);
  std::size_t failed = 0;
  for (const FitPrediction& p : r.predictions) failed += p.status != "ok";
  j["failed_saccades_at_optimum"] = failed;
  j["evaluations"] = {{"calls", r.calls + r.calls_for_intervals},
                      {"for_the_optimum", r.calls},
                      {"for_the_intervals", r.calls_for_intervals},
                      {"computed_now", r.computed},
                      {"reused", r.reused},
                      {"seconds_computing", r.seconds_computing},
                      {"max_evaluations", s.max_evaluations}};
  j["optimizer"] = "NLopt LN_BOBYQA on the continuous parameters scaled to [0, 1] (LN_COBYLA for a single one), xtol " +
                   std::to_string(s.xtol) +
                   "; whole-numbered parameters a step at a time, each value with the continuous fitted";
  j["provenance"] = provenance;
  j["provenance"]["spec"] = s.source;
  j["provenance"]["data_hash"] = s.data_hash;
  write_file_atomically(dir / "fit.json", j.dump(2) + "\n");

  write_file_atomically(dir / "table.csv", [&](std::ostream& o) {
    o << "index,amplitude_deg,direction_deg,start_az_deg,start_el_deg,status,model_amplitude_deg";
    for (const char* c : kFitColumns) o << "," << c << "_measured," << c << "_predicted";
    o << ",time_to_peak_share_measured,time_to_peak_share_predicted\n";
    for (std::size_t i = 0; i < s.rows.size(); ++i) {
      const FitRow& row = s.rows[i];
      const FitPrediction& p = r.predictions[i];
      o << i << "," << cell(row.amplitude_deg) << "," << cell(row.direction_deg) << "," << cell(row.start_az_deg) << ","
        << cell(row.start_el_deg) << "," << p.status << "," << cell(p.amplitude_deg);
      for (int c = 0; c < kFitColumnCount; ++c) o << "," << cell(row.measured[c]) << "," << cell(p.predicted[c]);
      o << "," << cell(share(row.measured)) << "," << cell(share(p.predicted)) << "\n";
    }
  });
  return j;
}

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
