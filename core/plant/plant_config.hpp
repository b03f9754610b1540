// The plant configuration file (JSON): every constant of PlantParams, with units in the field names.
// A file may give only the fields it changes; the rest keep the seeds' defaults. Unknown fields,
// wrong types and meaningless values are refused with a sentence naming the field.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "eyeplant/plant/plant_params.hpp"

namespace eyeplant {

inline constexpr const char* kPlantConfigFormat = "eyeplant-plant/1";

nlohmann::json plant_params_to_json(const PlantParams& p);
// Starts from `base` and applies the fields present in j; validates the result.
PlantParams plant_params_from_json(const nlohmann::json& j, const PlantParams& base = default_plant_params());
// Reads a file; errors name the file and the field.
PlantParams load_plant_config(const std::string& path);

// Hash (FNV-1a 64, hex) of the canonical JSON of everything that shapes the dynamics (all but "ranges" and
// "motor_noise"), so a surrogate or a cached table can tell which plant it belongs to.
std::string plant_hash(const PlantParams& p);
// Hash of the whole configuration, ranges included: two plants a server serves apart (their checks differ) even
// when they share a surrogate.
std::string plant_config_hash(const PlantParams& p);

}  // namespace eyeplant
