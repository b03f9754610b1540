#include "eyeplant/io/fit_json.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/common/hash.hpp"
#include "eyeplant/io/provenance.hpp"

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

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(); }
double number_of(const json& v) { return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN(); }

double share(const FitMeasures& m) { return m[2] / m[0]; }  // time to peak over duration

json columns_json(const FitProblem& s, const FitResult& r) {
  json out = json::object();
  for (const FitColumnError& e : fit_column_errors(s, r))
    out[kFitColumns[e.column]] = {{"role", e.fitted ? "fitted" : "predicted"},
                                  {"rows", e.rows},
                                  {"failed", e.failed},
                                  {"rms_relative_error", e.rms_relative_error ? json(*e.rms_relative_error) : json()}};
  return out;
}

json intervals_json(const FitProblem& s, const FitResult& r) {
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
  return iv;
}

void write_table(const std::filesystem::path& file, const FitProblem& s, const FitResult& r) {
  write_file_atomically(file, [&](std::ostream& o) {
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
}
}  // namespace

json fit_json(const FitProblem& s, const FitResult& r, const json& spec, const Provenance& provenance) {
  json j;
  j["fitted"] = json::object();
  j["start"] = json::object();
  for (std::size_t k = 0; k < s.free.size(); ++k) {
    j["fitted"][s.free[k].name] = s.free[k].whole ? json(std::llround(r.optimum[k])) : json(r.optimum[k]);
    j["start"][s.free[k].name] = s.free[k].whole ? json(std::llround(r.start[k])) : json(r.start[k]);
    j["bounds"][s.free[k].name] = {s.free[k].low, s.free[k].high};
  }
  j["intervals"] = intervals_json(s, r);
  std::string definition =
      "sum over the fitted columns of the mean over the rows that measure it of ((predicted - measured) / "
      "measured)^2; a failed saccade counts as a relative error of ";
  definition += std::to_string(static_cast<int>(kFailedSaccadeError));
  j["objective"] = {{"start", r.objective_start}, {"optimum", r.objective_optimum}, {"definition", definition}};
  j["columns"] = columns_json(s, r);
  j["failed_saccades_at_optimum"] = failed_saccades(r);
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
  j["provenance"] = provenance_json(provenance);
  j["provenance"]["spec"] = spec;
  j["provenance"]["data_hash"] = s.data_hash;
  return j;
}

void write_fit_results(const std::filesystem::path& dir, const FitProblem& s, const FitResult& r, const json& spec,
                       const Provenance& provenance) {
  write_file_atomically(dir / "fit.json", fit_json(s, r, spec, provenance).dump(2) + "\n");
  write_table(dir / "table.csv", s, r);
}

std::string evaluation_key(const FitSpec& spec, std::span<const double> x) {
  json k = {{"planner", spec.planner},
            {"fixed", spec.fixed},
            {"free", fit_parameters(spec, x)},
            {"measures", "10 % threshold, one movement 0.8"}};
  std::string geometry;
  for (const FitRow& r : spec.rows) {
    char b[128];
    std::snprintf(b, sizeof b, "%.17g,%.17g,%.17g,%.17g;", r.amplitude_deg, r.direction_deg, r.start_az_deg,
                  r.start_el_deg);
    geometry += b;
  }
  k["rows"] = hash_hex(geometry);
  return hash_hex(k.dump());
}

std::string evaluation_line(const std::string& key, const FitSpec& spec, std::span<const double> x,
                            const std::set<std::string>& sources, const std::vector<FitPrediction>& rows) {
  json line = {{"key", key}, {"params", fit_parameters(spec, x)}, {"sources", sources}, {"rows", json::array()}};
  for (const FitPrediction& p : rows) {
    json r = {{"status", p.status}, {"amplitude_deg", number_or_null(p.amplitude_deg)}};
    for (int c = 0; c < kFitColumnCount; ++c) r[kFitColumns[c]] = number_or_null(p.predicted[c]);
    line["rows"].push_back(r);
  }
  return line.dump() + "\n";
}

std::optional<HeldEvaluation> parse_evaluation_line(const std::string& line, std::size_t rows) {
  const json j = json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.contains("key") || !j.contains("rows") || j["rows"].size() != rows) return std::nullopt;
  HeldEvaluation e;
  try {
    for (const json& r : j["rows"]) {
      FitPrediction p;
      p.status = r.at("status").get<std::string>();
      p.amplitude_deg = number_of(r.at("amplitude_deg"));
      for (int c = 0; c < kFitColumnCount; ++c) p.predicted[c] = number_of(r.at(kFitColumns[c]));
      e.rows.push_back(p);
    }
    e.key = j["key"].get<std::string>();
  } catch (const json::exception&) {
    return std::nullopt;
  }
  return e;
}

}  // namespace eyeplant
