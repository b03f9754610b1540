// Corrective saccades counted apart from their primaries (analysis/population.hpp).
#include <algorithm>
#include <cmath>

#include "eyeplant/analysis/population.hpp"
#include "eyeplant/common/rotation.hpp"

namespace eyeplant {

namespace {
// The end's error as accuracy() measures it: its azimuth and elevation (001 eq. 6) against the target's, deg.
double miss_deg(const Vec3& end, const Vec3& goal) {
  return std::hypot(azimuth_deg(end) - azimuth_deg(goal), elevation_deg(end) - elevation_deg(goal));
}

P50Max p50_max(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v.back()};
}
}  // namespace

CorrectiveSaccades corrective_saccades(const std::vector<SaccadeRecord>& primaries) {
  std::vector<double> primary_error, final_error;
  std::vector<int> histogram;  // primaries by their number of corrective saccades
  std::size_t corrective = 0, corrected = 0, with_feedback = 0;
  for (const SaccadeRecord& p : primaries) {
    const std::size_t n = p.corrections.size();
    if (histogram.size() <= n) histogram.resize(n + 1, 0);
    ++histogram[n];
    corrective += n;
    corrected += n > 0;
    with_feedback += p.feedback;
    for (const SaccadeRecord& c : p.corrections) with_feedback += c.feedback;
    if (p.samples.empty()) continue;
    const std::vector<Sample>& last = n > 0 ? p.corrections.back().samples : p.samples;
    primary_error.push_back(miss_deg(resting_orientation(p.samples), p.goal));
    final_error.push_back(miss_deg(resting_orientation(last), p.goal));
  }
  const double per = primaries.empty() ? 0.0 : static_cast<double>(corrective) / static_cast<double>(primaries.size());
  return {primaries.size(),
          corrected,
          corrective,
          per,
          histogram.empty() ? 0 : histogram.size() - 1,
          histogram,
          with_feedback,
          p50_max(primary_error),
          p50_max(final_error)};
}

}  // namespace eyeplant
