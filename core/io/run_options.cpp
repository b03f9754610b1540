#include "eyeplant/io/run_options.hpp"

#include <fstream>

#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/io/provenance.hpp"

namespace eyeplant {

using nlohmann::json;

json run_options_json(const std::string& experiment, const Provenance& provenance, const std::string& goals_hash,
                      const std::optional<FilterProvenance>& filter) {
  json o = {{"experiment", experiment}};
  const json p = provenance_json(provenance);
  for (const char* key : {"planner", "plant_hash", "surrogate_hash", "seed", "goal", "hold_ms", "durations_ms",
                          "duration_search", "weights", "robot"})
    if (p.contains(key)) o[key] = p[key];
  if (!goals_hash.empty()) o["goals_hash"] = goals_hash;
  if (filter) o["velocity_filter"] = {filter->window_samples, filter->order};
  return o;
}

namespace {
void add_differences(const json& held, const json& now, const std::string& prefix, std::string& out) {
  std::vector<std::string> keys;
  for (const auto& [k, v] : held.items()) keys.push_back(k);
  for (const auto& [k, v] : now.items())
    if (!held.contains(k)) keys.push_back(k);
  for (const std::string& k : keys) {
    const json a = held.value(k, json()), b = now.value(k, json());
    if (a == b) continue;
    if (a.is_object() && b.is_object()) {
      add_differences(a, b, prefix + k + ".", out);
      continue;
    }
    auto text = [](const json& v) {
      return v.is_null() ? std::string("none") : v.is_string() ? v.get<std::string>() : v.dump();
    };
    out += (out.empty() ? "" : "; ") + prefix + k + " " + text(a) + " (now " + text(b) + ")";
  }
}

}  // namespace

std::string options_differences(const json& held, const json& now) {
  std::string out;
  add_differences(held, now, "", out);
  return out;
}

namespace {
json options_json(const RunOptions& o) { return run_options_json(o.experiment, o.provenance, o.goals_hash, o.filter); }
}  // namespace

void write_run_options(const std::filesystem::path& file, const RunOptions& options) {
  write_file_atomically(file, options_json(options).dump(2) + "\n");
}

std::optional<std::string> run_options_differences(const std::filesystem::path& file, const RunOptions& now,
                                                   const std::vector<std::string>& unknown) {
  std::ifstream in(file);
  json held = json::parse(in, nullptr, false), options = options_json(now);
  if (held.is_discarded()) return std::nullopt;
  for (const std::string& k : unknown) held.erase(k), options.erase(k);
  return options_differences(held, options);
}

}  // namespace eyeplant
