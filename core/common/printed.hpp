// Numbers as people read them: a value that rounds to zero at the printed precision loses its minus sign, so
// that no output reads "-0.00" (printf keeps the sign of -0.001 and of -0.0).
#pragma once

#include <cmath>

namespace eyeplant {

inline double printed(double v, int decimals) { return std::abs(v) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : v; }

}  // namespace eyeplant
