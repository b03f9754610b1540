// Before a surrogate serves (issue 35): its free run against the physics it claims to model, on data of a seed of
// its own (neither its training nor its test data), held to what the file claims of itself (the free-run error on
// its held-out data, stored in its info under its checksum). A checksum catches a cached file altered after it was
// written; this catches a file that is whole and wrong (weights scaled, signs flipped, an output scale of 0), which
// would plan with errors of degrees under status ok.
#pragma once

#include <optional>

#include "eyeplant/plant/plant_model.hpp"
#include "eyeplant/surrogate/narx.hpp"

namespace eyeplant {

struct PhysicsCheck {
  double free_run_rms_deg = 0.0;  // the free run's orientation error, RMS over the check's data
  double bound_deg = 0.0;         // 2 x the claimed error + 0.25 deg, or 3 deg for a file that claims none
  double simulated_ms = 0.0;
  bool passed() const { return free_run_rms_deg <= bound_deg; }
};

// Simulates one 21 s episode of the seeds' pseudo-random commands (surrogate/training_data.hpp) and runs the
// surrogate free over it; `claimed_deg` is the file's own free-run error on its test data.
PhysicsCheck check_against_physics(const PlantModel& model, const NarxModel& surrogate,
                                   std::optional<double> claimed_deg);

}  // namespace eyeplant
