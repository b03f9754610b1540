// The figure of a plant identification's check: the orientation measured on the held-out part of a recording against
// the orientation simulated there with the nominal and with the identified plant (core/identify).
#pragma once

#include <filesystem>
#include <vector>

#include "eyeplant/common/types.hpp"

namespace eyeplant {

// One sample per period of the held-out part, runs one after another (a blank line between runs): rotation vectors
// (half-radians) measured and simulated.
struct HeldOutSeries {
  std::vector<double> t_ms;  // from the held-out part's start, runs end to end
  std::vector<bool> run_start;
  std::vector<Vec3> measured, nominal, identified;
};

// DIR/held_out.dat and DIR/held_out.png (gnuplot, report/gnuplot.hpp): horizontal, vertical and torsional
// orientation (deg: azimuth, elevation and torsion of 001 eq. 6, common/rotation.hpp) against time, one panel each.
void write_held_out_figure(const std::filesystem::path& dir, const HeldOutSeries& s, double rms_nominal_deg,
                           double rms_identified_deg);

}  // namespace eyeplant
