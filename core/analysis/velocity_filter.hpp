// Savitzky-Golay smoothing of measured trajectories before the analyses differentiate them (eye-movement labs
// filter recordings before they take velocities): each sample becomes the value at its time of the polynomial of
// degree `order` fitted by least squares to the `window` samples around it (at the ends, to the first or last
// window). Physics runs keep their exact states; robot runs and recordings are filtered (docs/experiments.md).
#pragma once

#include <vector>

#include "eyeplant/sim/simulation.hpp"

namespace eyeplant {

struct VelocityFilter {
  int window = 0;  // samples, odd; 0: off
  int order = 3;   // polynomial degree, below the window
  bool on() const { return window > 0; }
};

// Why the filter cannot be used (an even window, an order not below it), or empty.
std::string velocity_filter_violation(const VelocityFilter& f);

// The smoothed series and its derivative per sample (the derivative of the fitted polynomial); a series shorter
// than the window is returned as it is, with a zero derivative.
std::vector<double> savitzky_golay(const std::vector<double>& y, const VelocityFilter& f, int derivative = 0);

// The samples with r and omega smoothed component by component (tensions, slack and time as they were).
std::vector<Sample> filtered_samples(const std::vector<Sample>& samples, const VelocityFilter& f);

}  // namespace eyeplant
