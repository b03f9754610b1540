// The 24-target set of 000 Fig. 7: horizontal, vertical and oblique goals of 5-33 deg from straight ahead.
// The figure does not tabulate them; this project fixes them as the 8 directions (4 cardinal, 4 oblique)
// at component sizes 0.05, 0.1 and 0.2 rad/2 (5.7, 11.4 and 22.6 deg, the amplitudes of 000 Figs. 14 and 19;
// the obliques [22.6, 22.6] deg of Fig. 15 are 32 deg from straight ahead).
#pragma once

#include <string>
#include <vector>

#include "eyeplant/common/types.hpp"

namespace eyeplant {

struct Target {
  std::string name;  // e.g. "R11" (right 11.4 deg), "UL23" (up-left, 22.6 deg components)
  Vec3 goal;         // r_G, zero torsion (half-radians)
};

std::vector<Target> targets_24();

}  // namespace eyeplant
