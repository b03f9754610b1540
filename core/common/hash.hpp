// The one hash of the project: FNV-1a 64 over bytes, written as 16 hex digits. Plants, surrogates and cached
// tables are named by it (never for security: it only tells configurations apart).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace eyeplant {

std::uint64_t fnv1a64(std::string_view bytes);
std::string hex64(std::uint64_t h);
// hex64(fnv1a64(bytes))
std::string hash_hex(std::string_view bytes);

}  // namespace eyeplant
