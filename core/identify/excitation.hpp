// An excitation for identification, as motor commands one per period: holds at equilibria spread over the oculomotor
// range (each orientation's pretension, 000 eq. 28), and about each a PRBS-like motion of every motor (each steps to a
// random level within +-amplitude of the hold every min..max dwell), with a rest on the hold before and after; the
// moves between holds are ramps. Every command stays inside the motor range and under its slew limit.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "eyeplant/identify/identification_data.hpp"
#include "eyeplant/plant/plant_model.hpp"

namespace eyeplant {

struct ExcitationDesign {
  int holds = 5;            // primary, then holds-1 orientations on a circle of range_deg about it
  double range_deg = 15.0;  // eccentricity of those holds
  int rest_ms = 200;        // on each hold before and after its motion
  int motion_ms = 1500;     // of PRBS about each hold
  double amplitude = 0.4;   // rad
  int min_dwell_ms = 30, max_dwell_ms = 120;
  int ramp_ms = 100;         // from one hold to the next
  double margin = 0.05;      // rad kept from the motor range's bounds
  double max_slew = 1000.0;  // rad/s, under the bridge's default 1500
  std::uint64_t seed = 1;
  MotorRange range;
  std::array<bool, kCables> excited = {true, true, true, true, true, true};  // the others hold the pretension
};

// Why the design is meaningless (no holds, a range outside 0..30 deg, lengths or dwell not positive, amplitude
// outside 0..2 rad, a motor range narrower than twice the margin), or empty.
std::string excitation_violation(const ExcitationDesign& d);

// The commands (one per period of the model's sample time) and, in `hold_u` when given, the first hold's pretension
// the robot should rest on before them. Throws std::invalid_argument with excitation_violation's sentence, and
// PretensionError when an orientation cannot be held.
std::vector<Vec6> identification_excitation(const PlantModel& model, const ExcitationDesign& d, Vec6* hold_u = nullptr);

}  // namespace eyeplant
