// The surrogate's model file: versioned JSON that records the hash of the canonical plant configuration
// it was trained on, so nothing plans with a surrogate of another plant, and a checksum of all the rest (format,
// plant hash, recipe, sizes, weights, info), so that a file altered into other valid JSON is told from the one
// that was written (issue 35).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "eyeplant/surrogate/narx.hpp"

namespace eyeplant {

inline constexpr const char* kNarxFormat = "eyeplant-narx/1";

// `info` (training data, options, scores) is stored beside the weights; `recipe` ("default-r2") names the recipe
// it was trained by (empty: none).
void save_narx(const std::filesystem::path& path, const NarxModel& model, const nlohmann::json& info = {},
               const std::string& recipe = {});

// Throws std::runtime_error that says which: unreadable, corrupt (not JSON, wrong format, sizes, a checksum
// that does not match), or trained on another plant (its hash against `expected_plant_hash`; empty skips the
// check). A file without a checksum (written before them) loads, unless `expected_recipe` is given: then the
// file must carry a checksum and that recipe (a cached file).
NarxModel load_narx(const std::filesystem::path& path, const std::string& expected_plant_hash,
                    nlohmann::json* info = nullptr, const std::string& expected_recipe = {});

}  // namespace eyeplant
