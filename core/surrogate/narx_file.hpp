// The surrogate's model file: versioned JSON that records the hash of the canonical plant configuration
// it was trained on, so nothing plans with a surrogate of another plant.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "surrogate/narx.hpp"

namespace eyeplant {

inline constexpr const char* kNarxFormat = "eyeplant-narx/1";

// `info` (training data, options, scores) is stored beside the weights.
void save_narx(const std::filesystem::path& path, const NarxModel& model, const nlohmann::json& info = {});

// Throws std::runtime_error that says which: unreadable, corrupt (not JSON, wrong format, sizes), or
// trained on another plant (its hash against `expected_plant_hash`; empty skips the check).
NarxModel load_narx(const std::filesystem::path& path, const std::string& expected_plant_hash, nlohmann::json* info = nullptr);

}  // namespace eyeplant
