#include "eyeplant/plant/plant_config.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <stdexcept>

#include "eyeplant/common/hash.hpp"
#include "eyeplant/plant/plant_validation.hpp"

namespace eyeplant {

using nlohmann::json;

namespace {
// 12 significant digits: unit conversions then round-trip exactly, so a printed file hashes as the plant did.
double canonical(double v) {
  if (v == 0.0) return 0.0;  // no "-0.0" from the flipped vertical axis
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return std::strtod(buf, nullptr);
}

json vec(const Vec3& v, double scale = 1.0) {
  return json::array({canonical(scale * v.x()), canonical(scale * v.y()), canonical(scale * v.z())});
}

double number(const json& j, const std::string& field) {
  if (!j.is_number()) refuse_plant_field(field, "must be a number");
  return j.get<double>();
}

// A whole number within its field's range, checked before it is narrowed to an int (4294967297 would wrap to 1).
int whole(const json& j, const std::string& field, const char* unit) {
  if (!j.is_number_integer())
    refuse_plant_field(field, std::string("must be a whole number") + (*unit ? " of " : "") + unit);
  const PlantFieldRange& r = plant_field_range(field);
  const double v =
      j.is_number_unsigned() ? static_cast<double>(j.get<std::uint64_t>()) : static_cast<double>(j.get<std::int64_t>());
  if (std::string why = plant_range_violation(r, field, v); !why.empty()) throw std::invalid_argument(why);
  return static_cast<int>(j.get<std::int64_t>());
}

Vec3 vec3(const json& j, const std::string& field, double scale = 1.0) {
  if (!j.is_array() || j.size() != 3) refuse_plant_field(field, "must be an array of three numbers");
  Vec3 v;
  for (int i = 0; i < 3; ++i) v(i) = scale * number(j[i], field + "[" + std::to_string(i) + "]");
  return v;
}

// Applies each present key of object j through its handler; any other key is refused.
void apply(const json& j, const std::string& where,
           const std::map<std::string, std::function<void(const json&, const std::string&)>>& handlers) {
  if (!j.is_object()) refuse_plant_field(where.empty() ? "(top level)" : where, "must be a JSON object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string field = where.empty() ? it.key() : where + "." + it.key();
    const auto h = handlers.find(it.key());
    if (h == handlers.end()) refuse_plant_field(field, "is not a known field");
    h->second(it.value(), field);
  }
}

const char* integrator_name(IntegratorKind k) { return k == IntegratorKind::Cvode ? "cvode" : "rk4"; }
}  // namespace

json plant_params_to_json(const PlantParams& p) {
  json cables = json::object();
  for (int m = 0; m < kCables; ++m) {
    const CableParams& c = p.cables[m];
    cables[std::string(kCableNames[m])] = {{"eye_insertion_mm", vec(c.eye_insertion, 1e3)},
                                           {"head_insertion_mm", vec(c.head_insertion, 1e3)},
                                           {"rest_length_mm", canonical(1e3 * c.rest_length)}};
  }
  json j = {
      {"format", kPlantConfigFormat},
      {"eye",
       {{"inertia_kg_m2", vec(p.inertia)}, {"damping_N_m_s", vec(p.damping)}, {"radius_m", canonical(p.eye_radius)}}},
      {"cable_stiffness_N", canonical(p.cable_stiffness)},
      {"spindle_radius_m", canonical(p.spindle_radius)},
      {"cables", cables},
      {"head",
       {{"enabled", p.head.enabled},
        {"inertia_kg_m2", vec(p.head.inertia)},
        {"neck_stiffness_N_m_per_rad", vec(p.head.neck_stiffness)},
        {"neck_damping_N_m_s", vec(p.head.neck_damping)}}},
      {"ranges",
       {{"goal_range_half_rad", canonical(p.ranges.goal_range)},
        {"runaway_angle_deg", canonical(p.ranges.runaway_angle_deg)},
        {"tension_floor_N", canonical(p.ranges.tension_floor)},
        {"motor_min_rad", canonical(p.ranges.motor_min)},
        {"motor_max_rad", canonical(p.ranges.motor_max)},
        {"command_margin_rad", canonical(p.ranges.command_margin)}}},
      {"integrator",
       {{"method", integrator_name(p.integrator.kind)},
        {"sample_time_s", canonical(p.integrator.sample_time)},
        {"rk4_substeps", p.integrator.rk4_substeps},
        {"cvode_rtol", canonical(p.integrator.cvode_rtol)},
        {"cvode_atol", canonical(p.integrator.cvode_atol)}}},
  };
  if (p.cable_wrapping) j["cable_wrapping"] = true;  // omitted when off: straight-cable plants keep their hash
  if (p.pulleys.enabled) {                           // likewise
    json at = json::object();
    for (int m = 0; m < kRecti; ++m) at[std::string(kCableNames[m])] = vec(p.pulleys.position[m], 1e3);
    j["pulleys"] = {{"fraction", canonical(p.pulleys.fraction)}, {"positions_mm", at}};
  }
  if (p.motor_noise.on())  // omitted when off; never in the hash (the dynamics and their surrogate are the same)
    j["motor_noise"] = {{"multiplicative_sd", canonical(p.motor_noise.multiplicative_sd)},
                        {"additive_sd_rad", canonical(p.motor_noise.additive_sd)},
                        {"hold_ms", p.motor_noise.hold_ms},
                        {"scales", p.motor_noise.scales == NoiseScales::Absolute ? "absolute" : "change_from_rest"}};
  return j;
}

PlantParams plant_params_from_json(const json& j, const PlantParams& base) {
  PlantParams p = base;
  std::array<bool, kRecti> pulley_given{};  // the others are placed once the geometry is known
  pulley_given.fill(base.pulleys.enabled);
  apply(
      j, "",
      {
          {"pulleys",
           [&](const json& v, const std::string& f) {
             p.pulleys.enabled = true;
             apply(v, f,
                   {{"enabled",
                     [&](const json& x, const std::string& g) {
                       if (!x.is_boolean()) refuse_plant_field(g, "must be true or false");
                       p.pulleys.enabled = x.get<bool>();
                     }},
                    {"fraction", [&](const json& x, const std::string& g) { p.pulleys.fraction = number(x, g); }},
                    {"positions_mm", [&](const json& x, const std::string& g) {
                       std::map<std::string, std::function<void(const json&, const std::string&)>> per_rectus;
                       for (int m = 0; m < kRecti; ++m)
                         per_rectus[std::string(kCableNames[m])] = [&, m](const json& y, const std::string& h) {
                           p.pulleys.position[m] = vec3(y, h, 1e-3);
                           pulley_given[m] = true;
                         };
                       apply(x, g, per_rectus);
                     }}});
           }},
          {"format",
           [](const json& v, const std::string& f) {
             if (!v.is_string() || v.get<std::string>() != kPlantConfigFormat)
               refuse_plant_field(f, std::string("must be \"") + kPlantConfigFormat + "\"");
           }},
          {"eye",
           [&](const json& v, const std::string& f) {
             apply(v, f,
                   {{"inertia_kg_m2", [&](const json& x, const std::string& g) { p.inertia = vec3(x, g); }},
                    {"damping_N_m_s", [&](const json& x, const std::string& g) { p.damping = vec3(x, g); }},
                    {"radius_m", [&](const json& x, const std::string& g) { p.eye_radius = number(x, g); }}});
           }},
          {"cable_stiffness_N", [&](const json& v, const std::string& f) { p.cable_stiffness = number(v, f); }},
          {"spindle_radius_m", [&](const json& v, const std::string& f) { p.spindle_radius = number(v, f); }},
          {"cable_wrapping",
           [&](const json& v, const std::string& f) {
             if (!v.is_boolean()) refuse_plant_field(f, "must be true or false");
             p.cable_wrapping = v.get<bool>();
           }},
          {"cables",
           [&](const json& v, const std::string& f) {
             std::map<std::string, std::function<void(const json&, const std::string&)>> per_cable;
             for (int m = 0; m < kCables; ++m) {
               CableParams& c = p.cables[m];
               per_cable[std::string(kCableNames[m])] = [&c](const json& x, const std::string& g) {
                 apply(x, g,
                       {{"eye_insertion_mm",
                         [&](const json& y, const std::string& h) { c.eye_insertion = vec3(y, h, 1e-3); }},
                        {"head_insertion_mm",
                         [&](const json& y, const std::string& h) { c.head_insertion = vec3(y, h, 1e-3); }},
                        {"rest_length_mm",
                         [&](const json& y, const std::string& h) { c.rest_length = 1e-3 * number(y, h); }}});
               };
             }
             apply(v, f, per_cable);
           }},
          {"motor_noise",
           [&](const json& v, const std::string& f) {
             apply(v, f,
                   {{"multiplicative_sd",
                     [&](const json& x, const std::string& g) { p.motor_noise.multiplicative_sd = number(x, g); }},
                    {"additive_sd_rad",
                     [&](const json& x, const std::string& g) { p.motor_noise.additive_sd = number(x, g); }},
                    {"hold_ms",
                     [&](const json& x, const std::string& g) { p.motor_noise.hold_ms = whole(x, g, "milliseconds"); }},
                    {"scales", [&](const json& x, const std::string& g) {
                       const std::string s = x.is_string() ? x.get<std::string>() : "";
                       if (s == "change_from_rest")
                         p.motor_noise.scales = NoiseScales::ChangeFromRest;
                       else if (s == "absolute")
                         p.motor_noise.scales = NoiseScales::Absolute;
                       else
                         refuse_plant_field(g, "must be \"change_from_rest\" or \"absolute\"");
                     }}});
           }},
          {"head",
           [&](const json& v, const std::string& f) {
             apply(v, f,
                   {{"enabled",
                     [&](const json& x, const std::string& g) {
                       if (!x.is_boolean()) refuse_plant_field(g, "must be true or false");
                       p.head.enabled = x.get<bool>();
                     }},
                    {"inertia_kg_m2", [&](const json& x, const std::string& g) { p.head.inertia = vec3(x, g); }},
                    {"neck_stiffness_N_m_per_rad",
                     [&](const json& x, const std::string& g) { p.head.neck_stiffness = vec3(x, g); }},
                    {"neck_damping_N_m_s",
                     [&](const json& x, const std::string& g) { p.head.neck_damping = vec3(x, g); }}});
           }},
          {"ranges",
           [&](const json& v, const std::string& f) {
             apply(v, f,
                   {{"goal_range_half_rad",
                     [&](const json& x, const std::string& g) { p.ranges.goal_range = number(x, g); }},
                    {"runaway_angle_deg",
                     [&](const json& x, const std::string& g) { p.ranges.runaway_angle_deg = number(x, g); }},
                    {"tension_floor_N",
                     [&](const json& x, const std::string& g) { p.ranges.tension_floor = number(x, g); }},
                    {"motor_min_rad", [&](const json& x, const std::string& g) { p.ranges.motor_min = number(x, g); }},
                    {"motor_max_rad", [&](const json& x, const std::string& g) { p.ranges.motor_max = number(x, g); }},
                    {"command_margin_rad",
                     [&](const json& x, const std::string& g) { p.ranges.command_margin = number(x, g); }}});
           }},
          {"integrator",
           [&](const json& v, const std::string& f) {
             apply(
                 v, f,
                 {{"method",
                   [&](const json& x, const std::string& g) {
                     const std::string s = x.is_string() ? x.get<std::string>() : "";
                     if (s == "rk4")
                       p.integrator.kind = IntegratorKind::Rk4;
                     else if (s == "cvode")
                       p.integrator.kind = IntegratorKind::Cvode;
                     else
                       refuse_plant_field(g, "must be \"rk4\" or \"cvode\"");
                   }},
                  {"sample_time_s",
                   [&](const json& x, const std::string& g) { p.integrator.sample_time = number(x, g); }},
                  {"rk4_substeps",
                   [&](const json& x, const std::string& g) { p.integrator.rk4_substeps = whole(x, g, ""); }},
                  {"cvode_rtol", [&](const json& x, const std::string& g) { p.integrator.cvode_rtol = number(x, g); }},
                  {"cvode_atol",
                   [&](const json& x, const std::string& g) { p.integrator.cvode_atol = number(x, g); }}});
           }},
      });
  if (p.pulleys.enabled) {
    const std::array<Vec3, kRecti> at = default_pulley_positions(p);
    for (int m = 0; m < kRecti; ++m)
      if (!pulley_given[m]) p.pulleys.position[m] = at[m];
  }
  validate_plant_params(p);
  return p;
}

PlantParams load_plant_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read the plant configuration file '" + path + "'");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw std::invalid_argument("plant configuration file '" + path + "' is not valid JSON: " + e.what());
  }
  try {
    return plant_params_from_json(j);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("'" + path + "': " + e.what());
  }
}

std::string plant_config_hash(const PlantParams& p) { return hash_hex(plant_params_to_json(p).dump()); }

std::string plant_hash(const PlantParams& p) {
  json j = plant_params_to_json(p);
  j.erase("ranges");
  j.erase("motor_noise");
  return hash_hex(j.dump());
}

}  // namespace eyeplant
