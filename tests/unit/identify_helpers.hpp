// Identification data for tests: a robot recorded as the bridge records it.
#pragma once

#include <string>
#include <vector>

#include "eyeplant/identify/excitation.hpp"
#include "eyeplant/identify/identification_data.hpp"
#include "eyeplant/plant/plant_params.hpp"

namespace eyeplant {

// What the bridge records of the robot: the commands sent and the states measured, one run from rest at primary
// with the motors on u0, through the emulated robot (latency in periods, sensor noise SDs noise_r, noise_w).
IdentificationData record(const PlantParams& robot, const Vec6& u0, const std::vector<Vec6>& commands, int latency,
                          double noise_r = 0.0, double noise_w = 0.0);

// The robot recorded under the excitation the nominal model designs.
IdentificationData excited(const PlantParams& nominal, const PlantParams& robot, const ExcitationDesign& d, int latency,
                           double noise_r = 0.0, double noise_w = 0.0);

// The data as `eyeplant bridge --record` writes them (its header, a row per period, its precision); row gap_at has no
// state, as the bridge's recorder writes a period without one.
void write_recording(const std::string& path, const IdentificationData& d, std::size_t gap_at);

}  // namespace eyeplant
