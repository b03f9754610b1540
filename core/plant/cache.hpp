// Where eyeplant keeps what it computes once per plant: $XDG_CACHE_HOME/eyeplant/<plant hash>/,
// else ~/.cache/eyeplant/<plant hash>/. Bounded by prune_cache: the least recently used plants' folders go first.
#pragma once

#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "eyeplant/plant/plant_params.hpp"

namespace eyeplant {

std::filesystem::path cache_root();
// Created on demand; marked used now (its folder's time), for prune_cache.
std::filesystem::path plant_cache_dir(const PlantParams& params);

// Removes plant folders of the cache, least recently used first, until the cache takes at most `max_bytes`. A folder
// named in `keep` (plant hashes in use) or one whose lock another process holds (a training) is left. Returns the
// hashes removed.
std::vector<std::string> prune_cache(std::uintmax_t max_bytes, const std::set<std::string>& keep = {});

}  // namespace eyeplant
