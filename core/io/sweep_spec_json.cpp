#include "eyeplant/io/sweep_spec_json.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <stdexcept>

#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/common/hash.hpp"
#include "eyeplant/plant/plant_config.hpp"

namespace eyeplant {

using nlohmann::json;

namespace {
[[noreturn]] void refuse_sweep_spec(const std::string& why) { throw std::invalid_argument("sweep spec: " + why); }

// Sets `value` at the dotted path of `j` ("head.enabled"), making the objects on the way.
void set_path(json& j, const std::string& path, const json& value) {
  json* at = &j;
  std::size_t from = 0;
  for (std::size_t dot; (dot = path.find('.', from)) != std::string::npos; from = dot + 1) {
    json& next = (*at)[path.substr(from, dot - from)];
    if (!next.is_object()) next = json::object();
    at = &next;
  }
  (*at)[path.substr(from)] = value;
}

double number(const json& v, const std::string& key) {
  if (!v.is_number()) refuse_sweep_spec("'" + key + "' must be a number (got " + v.dump() + ")");
  return v.get<double>();
}

int whole(const json& v, const std::string& key) {
  if (!v.is_number_integer()) refuse_sweep_spec("'" + key + "' must be a whole number (got " + v.dump() + ")");
  // checked before narrowing: 4294967301 would wrap to 5
  if (v.is_number_unsigned() ? v.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<int>::max())
                             : v.get<std::int64_t>() < std::numeric_limits<int>::min() ||
                                   v.get<std::int64_t>() > std::numeric_limits<int>::max())
    refuse_sweep_spec("'" + key + "' is " + v.dump() + ", beyond any whole number it may hold");
  return v.get<int>();
}

// Applies one parameter to a cell (its plant fields collected in `plant`, applied once all are known).
void apply(SweepCell& c, json& plant, const std::string& key, const json& v) {
  if (key == "planner") {
    if (!v.is_string() || !planner_kind(v.get<std::string>()))
      refuse_sweep_spec("'planner' must name a planner (got " + v.dump() + ")");
    c.planner = v.get<std::string>();
  } else if (key == "seed") {
    const int s = whole(v, key);
    if (s < 0) refuse_sweep_spec("'seed' must not be negative");
    c.seed = static_cast<unsigned>(s);
  } else if (key == "durations") {
    if (!v.is_array() || v.empty())
      refuse_sweep_spec("'durations' must be a list of whole milliseconds (got " + v.dump() + ")");
    c.base.durations_ms.clear();
    for (const json& d : v) c.base.durations_ms.push_back(whole(d, key));
  } else if (key == "hold_ms") {
    c.base.execution.hold_ms = whole(v, key);
  } else if (key == "goal") {
    const std::optional<GoalKind> g = v.is_string() ? goal_kind_named(v.get<std::string>()) : std::nullopt;
    if (!g)
      refuse_sweep_spec(
          "'goal' must be \"3d\" (the orientation) or \"2d\" (the line of sight; the costs choose the torsion) (got " +
          v.dump() + ")");
    c.base.goal_kind = *g;
  } else if (key == "beta") {
    c.base.weights.beta = number(v, key);
  } else if (key == "window") {
    c.base.weights.window = whole(v, key);
  } else if (key.rfind("weights.", 0) == 0) {
    const std::optional<CostTerm> t = cost_term_named(key.substr(8));
    if (!t) refuse_sweep_spec("unknown cost term in '" + key + "' (the terms are " + cost_term_names() + ")");
    c.base.weights.lambda[static_cast<int>(*t)] = number(v, key);
  } else if (key.rfind("plant.", 0) == 0 && key.size() > 6) {
    set_path(plant, key.substr(6), v);
  } else {
    refuse_sweep_spec("unknown parameter '" + key + "' (the parameters are " + sweep_parameter_names() + ")");
  }
}

std::vector<json> cartesian(const json& grid, std::vector<std::string>& swept) {
  std::vector<json> cells = {json::object()};
  for (auto it = grid.begin(); it != grid.end(); ++it) {
    if (!it.value().is_array() || it.value().empty())
      refuse_sweep_spec("the grid's '" + it.key() + "' must be a non-empty list of values");
    swept.push_back(it.key());
    std::vector<json> next;
    for (const json& c : cells)
      for (const json& v : it.value()) {
        json d = c;
        d[it.key()] = v;
        next.push_back(d);
      }
    cells = std::move(next);
  }
  return cells;
}
}  // namespace

std::string sweep_parameter_names() {
  return "planner, seed, durations, hold_ms, goal (3d or 2d), beta, window, weights.<term> (" + cost_term_names() +
         "), plant.<field> (a dotted path of the plant configuration, e.g. plant.spindle_radius_m)";
}

SweepCell sweep_cell(const std::string& planner, const json& fixed, const json& params) {
  SweepCell c;
  c.planner = planner;
  json plant = json::object();
  for (auto it = fixed.begin(); it != fixed.end(); ++it) apply(c, plant, it.key(), it.value());
  for (auto it = params.begin(); it != params.end(); ++it) apply(c, plant, it.key(), it.value());
  c.plant = plant_params_from_json(plant);  // the checks of --config
  if (const std::string why = validate_request(PlantModel(c.plant), c.base); !why.empty()) refuse_sweep_spec(why);
  if (!plant.empty()) c.plant_json = plant_params_to_json(c.plant).dump();
  c.params = params;
  return c;
}

void hold_spec_in(const std::filesystem::path& dir, const json& source, const std::string& what) {
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "spec.json";
  if (std::filesystem::exists(file)) {
    std::ifstream in(file);
    const json held = json::parse(in, nullptr, false);
    if (held != source)
      throw std::invalid_argument("'" + dir.string() + "' holds another " + what +
                                  " (its spec.json differs from this spec); use another --out");
    return;
  }
  write_file_atomically(file, source.dump(2) + "\n");
}

void check_experiment_name(const std::string& name, const std::vector<std::string>& experiments) {
  if (std::find(experiments.begin(), experiments.end(), name) != experiments.end()) return;
  std::string known;
  for (const auto& n : experiments) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown experiment '" + name + "' (known: " + known + ")");
}

SweepSpec parse_sweep_spec(const json& j, const std::vector<std::string>& experiments) {
  if (!j.is_object()) refuse_sweep_spec("must be a JSON object");
  static const std::set<std::string> top = {"experiment", "goals", "planner", "seeds", "fixed", "grid", "cells"};
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!top.count(it.key()))
      refuse_sweep_spec("unknown key '" + it.key() +
                        "' (the keys are experiment, goals, planner, seeds, fixed, grid, cells)");
  if (j.contains("experiment") == j.contains("goals"))
    refuse_sweep_spec("name either an \"experiment\" or a \"goals\" file");
  SweepSpec spec;
  spec.source = j;
  std::string experiment = "goals", goals;
  if (j.contains("experiment")) {
    if (!j["experiment"].is_string()) refuse_sweep_spec("'experiment' must be a name");
    experiment = j["experiment"];
    check_experiment_name(experiment, experiments);
  } else {
    if (!j["goals"].is_string()) refuse_sweep_spec("'goals' must be a file name");
    goals = j["goals"];
    if (!std::ifstream(goals)) refuse_sweep_spec("cannot read the goals file '" + goals + "'");
  }
  if (j.contains("grid") == j.contains("cells"))
    refuse_sweep_spec("give either a \"grid\" of values or a list of \"cells\"");
  std::vector<json> cells;
  if (j.contains("grid")) {
    if (!j["grid"].is_object()) refuse_sweep_spec("'grid' must be an object of lists");
    cells = cartesian(j["grid"], spec.swept);
  } else {
    if (!j["cells"].is_array() || j["cells"].empty()) refuse_sweep_spec("'cells' must be a non-empty list of objects");
    std::set<std::string> keys;
    for (const json& c : j["cells"]) {
      if (!c.is_object()) refuse_sweep_spec("every cell must be an object of parameters");
      for (auto it = c.begin(); it != c.end(); ++it)
        if (keys.insert(it.key()).second) spec.swept.push_back(it.key());
      cells.push_back(c);
    }
  }
  if (j.contains("seeds")) {  // the seeds multiply the cells
    if (!j["seeds"].is_array() || j["seeds"].empty()) refuse_sweep_spec("'seeds' must be a non-empty list");
    std::vector<json> seeded;
    for (const json& c : cells)
      for (const json& s : j["seeds"]) {
        json d = c;
        d["seed"] = s;
        seeded.push_back(d);
      }
    cells = std::move(seeded);
    if (std::find(spec.swept.begin(), spec.swept.end(), "seed") == spec.swept.end()) spec.swept.push_back("seed");
  }
  const json fixed = j.value("fixed", json::object());
  if (!fixed.is_object()) refuse_sweep_spec("'fixed' must be an object of parameters");
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (j.contains("planner") && (!j["planner"].is_string() || !planner_kind(j["planner"].get<std::string>())))
      refuse_sweep_spec("'planner' must name a planner");
    SweepCell c;
    try {
      c = sweep_cell(j.value("planner", default_planner_name()), fixed, cells[i]);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("sweep spec, cell " + std::to_string(i) + " " + cells[i].dump() + ": " + e.what());
    }
    c.experiment = experiment;
    c.goals_file = goals;
    char id[32];
    std::snprintf(id, sizeof id, "%03zu-%.8s", i, hash_hex(cells[i].dump()).c_str());
    c.id = id;
    spec.cells.push_back(std::move(c));
  }
  return spec;
}

SweepSpec load_sweep_spec(const std::string& path, const std::vector<std::string>& experiments) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read the sweep spec '" + path + "'");
  json j = json::parse(in, nullptr, false);
  if (j.is_discarded()) throw std::invalid_argument("the sweep spec '" + path + "' is not valid JSON");
  if (j.is_object() && j.contains("goals") && j["goals"].is_string()) {
    const std::filesystem::path goals = j["goals"].get<std::string>();
    if (goals.is_relative())
      j["goals"] = (std::filesystem::absolute(path).parent_path() / goals).lexically_normal().string();
  }
  return parse_sweep_spec(j, experiments);
}

}  // namespace eyeplant
