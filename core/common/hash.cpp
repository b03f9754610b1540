#include "eyeplant/common/hash.hpp"

#include <cstdio>

namespace eyeplant {

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string hex64(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string hash_hex(std::string_view bytes) { return hex64(fnv1a64(bytes)); }

}  // namespace eyeplant
