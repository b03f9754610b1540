#include "eyeplant/analysis/direction.hpp"

#include <array>
#include <cmath>

namespace eyeplant {

DirectionDependence direction_dependence(const std::vector<SaccadeMeasures>& meas) {
  constexpr int kBins = 5, kSectors = 8;
  struct Cell {
    int n = 0;
    double duration = 0.0, vpk = 0.0;
  };
  std::array<std::array<Cell, kSectors>, kBins> cells{};
  for (const SaccadeMeasures& x : meas) {
    if (x.amplitude_deg <= 1.0) continue;
    const int b = std::min(kBins - 1, static_cast<int>(x.amplitude_deg / 10.0));
    const int s = static_cast<int>(std::floor((x.direction_deg + 22.5) / 45.0) + kSectors) %
                  kSectors;  // sector 0 is centred on 0 deg
    Cell& c = cells[b][s];
    ++c.n;
    c.duration += x.duration_ms;
    c.vpk += x.peak_velocity_deg_s;
  }
  DirectionDependence out;
  double ratio_sum = 0.0;
  int ratio_bins = 0;
  for (int b = 0; b < kBins; ++b) {
    DirectionBin& bin = out.bins[static_cast<std::size_t>(b)];
    bin.from_deg = 10.0 * b;
    bin.to_deg = b + 1 < kBins ? 10.0 * (b + 1) : 90.0;
    Cell vertical, horizontal;
    for (int s = 0; s < kSectors; ++s) {
      const Cell& c = cells[b][s];
      bin.sectors[static_cast<std::size_t>(s)] = {s <= 4 ? 45.0 * s : 45.0 * s - 360.0, c.n,
                                                  c.n ? c.duration / c.n : 0.0, c.n ? c.vpk / c.n : 0.0};
      Cell* pool = (s == 2 || s == 6) ? &vertical : (s == 0 || s == 4) ? &horizontal : nullptr;
      if (pool) pool->n += c.n, pool->vpk += c.vpk;
    }
    if (vertical.n > 0 && horizontal.n > 0) {
      const double r = (vertical.vpk / vertical.n) / (horizontal.vpk / horizontal.n);
      bin.vertical_over_horizontal_peak_velocity = r;
      ratio_sum += r;
      ++ratio_bins;
    }
  }
  if (ratio_bins) out.vertical_over_horizontal_peak_velocity = ratio_sum / ratio_bins;
  return out;
}

}  // namespace eyeplant
