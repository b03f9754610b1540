// A small surrogate trained on little data, so that the tests that plan on one stay fast.
#pragma once

#include "eyeplant/plant/plant_model.hpp"
#include "eyeplant/surrogate/narx.hpp"

namespace eyeplant::test {

// Trained once per test process (a few seconds on two threads): 3 episodes of 21 s, 20 hidden units.
const NarxModel& small_surrogate(const PlantModel& model);

}  // namespace eyeplant::test
