// Where eyeplant keeps what it computes once per plant: $XDG_CACHE_HOME/eyeplant/<plant hash>/,
// else ~/.cache/eyeplant/<plant hash>/.
#pragma once

#include <filesystem>

#include "plant/plant_params.hpp"

namespace eyeplant {

std::filesystem::path cache_root();
// Created on demand.
std::filesystem::path plant_cache_dir(const PlantParams& params);

}  // namespace eyeplant
