#include "eyeplant/paradigms/targets.hpp"

namespace eyeplant {

std::vector<Target> targets_24() {
  // (horizontal sign, vertical sign, name): rightward is r_z < 0, upward is r_y < 0 (001 eq. 6).
  struct Dir {
    int h, v;
    const char* name;
  };
  const Dir dirs[] = {{1, 0, "R"},  {1, 1, "UR"},   {0, 1, "U"},  {-1, 1, "UL"},
                      {-1, 0, "L"}, {-1, -1, "DL"}, {0, -1, "D"}, {1, -1, "DR"}};
  const struct {
    double r;
    const char* deg;
  } sizes[] = {{0.05, "6"}, {0.1, "11"}, {0.2, "23"}};
  std::vector<Target> t;
  for (const auto& s : sizes)
    for (const Dir& d : dirs) t.push_back({std::string(d.name) + s.deg, Vec3(0.0, -d.v * s.r, -d.h * s.r)});
  return t;
}

}  // namespace eyeplant
