#include "eyeplant/io/fit_spec_json.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "eyeplant/common/csv_cells.hpp"
#include "eyeplant/common/hash.hpp"
#include "eyeplant/common/rotation.hpp"
#include "eyeplant/plant/plant_config.hpp"

namespace eyeplant {

using nlohmann::json;

namespace {
[[noreturn]] void refuse_fit_spec(const std::string& why) { throw std::invalid_argument("fit spec: " + why); }

std::string column_names() {
  std::string s;
  for (const char* c : kFitColumns) s += (s.empty() ? "" : ", ") + std::string(c);
  return s;
}

int column_index(const std::string& name) {
  for (int c = 0; c < kFitColumnCount; ++c)
    if (name == kFitColumns[c]) return c;
  return -1;
}

// A data file: comment lines (#) first, then a header and one row per saccade. amplitude_deg and direction_deg are
// needed; a measured column's empty cell is a saccade without that measure. A saccades.csv of a recording keeps its
// rows whose status is ok, and of those the primary saccades (kind; the main sequence is the primaries').
std::vector<FitRow> read_data(const std::string& path, std::vector<std::string>& header) {
  std::ifstream in(path);
  if (!in) refuse_fit_spec("cannot read the data file '" + path + "'");
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty() && line[0] != '#') break;
  }
  header = csv_header(line);
  auto find = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    return -1;
  };
  const int amp = find("amplitude_deg"), dir = find("direction_deg"), saz = find("start_az_deg"),
            sel = find("start_el_deg"), status = find("status"), kind = find("kind");
  if (amp < 0 || dir < 0)
    refuse_fit_spec("the data file '" + path + "' needs the columns amplitude_deg and direction_deg");
  std::array<int, kFitColumnCount> measured{};
  for (int c = 0; c < kFitColumnCount; ++c) measured[c] = find(kFitColumns[c]);
  std::vector<FitRow> rows;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string_view> cells = split_csv_line(line);
    auto cell = [&](int c) { return c >= 0 && c < static_cast<int>(cells.size()) ? cells[c] : std::string_view(); };
    auto where = [&](int c) { return "'" + path + "' line " + std::to_string(line_no) + ", " + header[c]; };
    auto needed = [&](int c) {
      const std::optional<double> v = csv_number(cell(c));
      if (!v) refuse_fit_spec(where(c) + ": '" + std::string(cell(c)) + "' is not a number");
      return *v;
    };
    if ((status >= 0 && cell(status) != "ok") || (kind >= 0 && cell(kind) == "corrective")) continue;
    FitRow r;
    r.amplitude_deg = needed(amp);
    r.direction_deg = needed(dir);
    if (saz >= 0) r.start_az_deg = needed(saz);
    if (sel >= 0) r.start_el_deg = needed(sel);
    if (!(r.amplitude_deg > 0.0)) refuse_fit_spec(where(amp) + ": an amplitude must be above 0 deg");
    for (int c = 0; c < kFitColumnCount; ++c) {
      r.measured[c] = std::numeric_limits<double>::quiet_NaN();
      if (measured[c] < 0 || cell(measured[c]).empty()) continue;
      r.measured[c] = needed(measured[c]);
      if (!(r.measured[c] > 0.0)) refuse_fit_spec(where(measured[c]) + ": a measure must be above 0");
    }
    rows.push_back(r);
  }
  if (rows.empty()) refuse_fit_spec("the data file '" + path + "' holds no saccade");
  return rows;
}

// Whether the seeds' plant holds the field at that dotted path as a whole number (and that it is a number at all).
bool plant_field_is_whole(const std::string& path) {
  static const json seeds = [] {
    PlantParams p = default_plant_params();
    p.motor_noise.multiplicative_sd = 0.01;  // the noise's fields are written only when it is on
    return plant_params_to_json(p);
  }();
  const json* at = &seeds;
  std::size_t from = 0;
  for (std::size_t dot;; from = dot + 1) {
    dot = path.find('.', from);
    const std::string key = path.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    if (!at->is_object() || !at->contains(key)) return false;  // an unknown field is refused by sweep_cell
    at = &(*at)[key];
    if (dot == std::string::npos) break;
  }
  if (!at->is_number()) refuse_fit_spec("'plant." + path + "' is not a number and cannot be fitted");
  return at->is_number_integer();
}

FitParameter free_parameter(const std::string& name, const json& bounds, const json& start) {
  FitParameter p;
  p.name = name;
  if (!bounds.is_array() || bounds.size() != 2 || !bounds[0].is_number() || !bounds[1].is_number())
    refuse_fit_spec("the free parameter '" + name + "' needs bounds [low, high] (got " + bounds.dump() + ")");
  p.low = bounds[0].get<double>();
  p.high = bounds[1].get<double>();
  if (!(p.low < p.high) || !std::isfinite(p.low) || !std::isfinite(p.high))
    refuse_fit_spec("the bounds of '" + name + "' must be finite with low < high (got " + bounds.dump() + ")");
  if (name == "window") {
    p.whole = true;
  } else if (name.rfind("plant.", 0) == 0) {
    p.whole = plant_field_is_whole(name.substr(6));
  } else if (name != "beta" && name.rfind("weights.", 0) != 0) {
    refuse_fit_spec("'" + name +
                    "' cannot be fitted (free parameters are beta, window, weights.<term> and numeric plant.<field>)");
  }
  if (p.whole && (p.low != std::round(p.low) || p.high != std::round(p.high)))
    refuse_fit_spec("'" + name + "' is a whole number: its bounds must be whole (got " + bounds.dump() + ")");
  p.start = p.whole ? std::round(0.5 * (p.low + p.high)) : 0.5 * (p.low + p.high);
  if (!start.is_null()) {
    if (!start.is_number() || !(start.get<double>() >= p.low && start.get<double>() <= p.high))
      refuse_fit_spec("the start of '" + name + "' must be a number within its bounds (got " + start.dump() + ")");
    p.start = p.whole ? std::round(start.get<double>()) : start.get<double>();
  }
  return p;
}

void read_free(FitSpec& s, const json& j) {
  if (!j.contains("free") || !j["free"].is_object() || j["free"].empty())
    refuse_fit_spec("'free' must name at least one parameter with its bounds, e.g. {\"beta\": [0.002, 0.02]}");
  const json start = j.value("start", json::object());
  if (!start.is_object()) refuse_fit_spec("'start' must be an object of parameter values");
  for (auto it = start.begin(); it != start.end(); ++it)
    if (!j["free"].contains(it.key())) refuse_fit_spec("'start' names '" + it.key() + "', which is not free");
  for (auto it = j["free"].begin(); it != j["free"].end(); ++it) {
    if (s.fixed.contains(it.key())) refuse_fit_spec("'" + it.key() + "' is both free and fixed");
    s.free.push_back(free_parameter(it.key(), it.value(), start.value(it.key(), json())));
  }
}

void read_columns(FitSpec& s, const json& j, const std::vector<std::string>& header) {
  if (!j.contains("fit") || !j["fit"].is_array() || j["fit"].empty())
    refuse_fit_spec("'fit' must list the columns the fit uses (of " + column_names() + ")");
  for (const json& c : j["fit"]) {
    const int i = c.is_string() ? column_index(c.get<std::string>()) : -1;
    if (i < 0) refuse_fit_spec("'fit' names " + c.dump() + ", not a column a fit compares (" + column_names() + ")");
    if (std::find(header.begin(), header.end(), kFitColumns[i]) == header.end())
      refuse_fit_spec("the data file '" + s.data_file + "' has no column " + kFitColumns[i] + ", which 'fit' names");
    std::size_t n = 0;
    for (const FitRow& r : s.rows) n += std::isfinite(r.measured[i]);
    if (n == 0) refuse_fit_spec("the data file's column " + std::string(kFitColumns[i]) + " holds no value");
    s.fitted.push_back(i);
  }
}

// Every free parameter at both bounds (the others at their start) is a cell the plant and planner accept, and every
// row's start and goal lie in the plant's range.
void check_cells(const FitSpec& s) {
  std::vector<double> x;
  for (const FitParameter& p : s.free) x.push_back(p.start);
  for (std::size_t k = 0; k <= s.free.size(); ++k)
    for (int side = 0; side < (k < s.free.size() ? 2 : 1); ++side) {
      std::vector<double> at = x;
      if (k < s.free.size()) at[k] = side == 0 ? s.free[k].low : s.free[k].high;
      SweepCell c;
      try {
        c = fit_cell(s, at);
      } catch (const std::invalid_argument& e) {
        if (k == s.free.size()) refuse_fit_spec(std::string("at the start: ") + e.what());
        std::ostringstream b;
        b << s.free[k].name << " at its " << (side == 0 ? "low" : "high") << " bound " << at[k];
        refuse_fit_spec(b.str() + ": " + e.what());
      }
      if (k < s.free.size()) continue;
      const PlantModel model(c.plant);
      const std::vector<PlanRequest> requests = fit_requests(s, c);
      for (std::size_t i = 0; i < requests.size(); ++i)
        if (const std::string why = validate_request(model, requests[i]); !why.empty())
          refuse_fit_spec("data row " + std::to_string(i + 1) + " (amplitude " +
                          std::to_string(s.rows[i].amplitude_deg) + " deg, direction " +
                          std::to_string(s.rows[i].direction_deg) + " deg): " + why);
    }
}
}  // namespace

FitSpec parse_fit_spec(const json& j, const std::filesystem::path& base_dir) {
  if (!j.is_object()) refuse_fit_spec("must be a JSON object");
  static const std::set<std::string> top = {"data",  "fit",   "planner",         "free",
                                            "fixed", "start", "max_evaluations", "intervals"};
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!top.count(it.key()))
      refuse_fit_spec("unknown key '" + it.key() +
                      "' (the keys are data, fit, planner, free, fixed, start, max_evaluations, intervals)");
  FitSpec s;
  s.source = j;
  if (!j.contains("data") || !j["data"].is_string())
    refuse_fit_spec("'data' must name a CSV file of measured saccades");
  std::filesystem::path data = j["data"].get<std::string>();
  if (data.is_relative() && !base_dir.empty()) data = (base_dir / data).lexically_normal();
  s.data_file = data.string();
  s.source["data"] = s.data_file;
  std::vector<std::string> header;
  s.rows = read_data(s.data_file, header);
  {
    std::ifstream in(s.data_file, std::ios::binary);
    s.data_hash = hash_hex(std::string(std::istreambuf_iterator<char>(in), {}));
  }
  s.planner = j.value("planner", default_planner_name());
  if (!j.value("planner", json("")).is_string() || !planner_kind(s.planner))
    refuse_fit_spec("'planner' must name a planner (got " + j["planner"].dump() + ")");
  s.fixed = j.value("fixed", json::object());
  if (!s.fixed.is_object()) refuse_fit_spec("'fixed' must be an object of parameters");
  read_free(s, j);
  read_columns(s, j, header);
  if (j.contains("max_evaluations")) {
    if (!j["max_evaluations"].is_number_integer() || j["max_evaluations"].get<long long>() < 1 ||
        j["max_evaluations"].get<long long>() > 100000)
      refuse_fit_spec("'max_evaluations' must be a whole number from 1 to 100000");
    s.max_evaluations = j["max_evaluations"].get<int>();
  }
  if (j.contains("intervals")) {
    if (!j["intervals"].is_boolean()) refuse_fit_spec("'intervals' must be true or false");
    s.intervals = j["intervals"].get<bool>();
  }
  check_cells(s);
  return s;
}

FitSpec load_fit_spec(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read the fit spec '" + path + "'");
  const json j = json::parse(in, nullptr, false);
  if (j.is_discarded()) throw std::invalid_argument("the fit spec '" + path + "' is not valid JSON");
  return parse_fit_spec(j, std::filesystem::absolute(path).parent_path());
}

json fit_parameters(const FitSpec& s, std::span<const double> x) {
  json p = json::object();
  for (std::size_t k = 0; k < s.free.size(); ++k) {
    if (s.free[k].whole)
      p[s.free[k].name] = static_cast<long long>(std::llround(x[k]));
    else
      p[s.free[k].name] = x[k];
  }
  return p;
}

SweepCell fit_cell(const FitSpec& s, std::span<const double> x) {
  return sweep_cell(s.planner, s.fixed, fit_parameters(s, x));
}

std::vector<PlanRequest> fit_requests(const FitSpec& s, const SweepCell& cell) {
  std::vector<PlanRequest> out;
  for (const FitRow& r : s.rows) {
    PlanRequest q = cell.base;
    const double d = r.direction_deg / kDegPerRad;
    q.start = rvec_from_az_el_deg(r.start_az_deg, r.start_el_deg);
    q.goal = rvec_from_az_el_deg(r.start_az_deg + r.amplitude_deg * std::cos(d),
                                 r.start_el_deg + r.amplitude_deg * std::sin(d));
    out.push_back(q);
  }
  return out;
}

}  // namespace eyeplant
