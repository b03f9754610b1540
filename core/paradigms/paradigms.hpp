// The paradigms of 001 section 2.2 and the 24-target set of 000 Fig. 7, seeded and reproducible.
// The planner's goal is the absolute orientation r_G; in the continuous paradigms each saccade starts
// where the last one ended on the physics.
#pragma once

#include <string>
#include <vector>

#include "eyeplant/paradigms/targets.hpp"

namespace eyeplant {

struct Paradigm {
  std::string name;
  bool continuous = false;  // each start is the previous end
  std::vector<Target> goals;
};

// "targets-24", "zero-initial" (199 goals uniform in [-0.3, 0.3] rad/2 for G_y and G_z, from primary
// position), "continuous" (298, same range, chained), "horizontal-continuous" (202 on the horizontal axis,
// G_z drawn from the 51 values -0.3:0.012:0.3, chained). Throws std::invalid_argument for another name.
Paradigm make_paradigm(const std::string& name, unsigned seed = 1);
const std::vector<std::string>& paradigm_names();

}  // namespace eyeplant
