// The plan atlas' file and its cache beside the plant's surrogate ($XDG_CACHE_HOME/eyeplant/<plant hash>/
// atlas-<planner>-<key>.json): versioned JSON with the key of the planner it was built by (plant, dynamics, options,
// weights, grid: plan_atlas.hpp) and a checksum of all the rest, as the surrogate's file (surrogate/narx_file.hpp),
// so that an atlas of another plant or planner, or one altered after it was written, is never used.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>

#include "eyeplant/planners/atlas/plan_atlas.hpp"

namespace eyeplant {

inline constexpr const char* kAtlasFormat = "eyeplant-atlas/1";

void save_atlas(const std::filesystem::path& path, const PlanAtlas& atlas);
// Throws std::runtime_error with a sentence: unreadable, corrupt (not JSON, another format, sizes, non-finite numbers,
// a checksum that does not match), or built for another planner (its key against `expected_key`; empty skips it).
PlanAtlas load_atlas(const std::filesystem::path& path, const std::string& expected_key = {});

// Where the atlas of this planner and grid is cached.
std::filesystem::path cached_atlas_path(const ShootingPlanner& planner, const AtlasGrid& grid = {});
// The cached atlas when it is sound, else empty (a file that is not is left for load_or_build_atlas to replace).
std::optional<PlanAtlas> cached_atlas(const ShootingPlanner& planner, const AtlasGrid& grid = {});

using AtlasLog = std::function<void(const std::string&)>;
// The cached atlas, or (once per machine: a process that finds another building waits for it, a lock beside the
// file) built with the planner on `threads` threads and cached; an unusable cached file is said in the log and
// replaced.
PlanAtlas load_or_build_atlas(const ShootingPlanner& planner, const AtlasGrid& grid = {}, int threads = 1,
                              const AtlasLog& log = {}, const AtlasFraction& fraction = {},
                              const std::atomic<bool>* cancel = nullptr);

}  // namespace eyeplant
