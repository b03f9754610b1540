#include "eyeplant/identify/excitation.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "eyeplant/common/rotation.hpp"
#include "eyeplant/pretension/pretension.hpp"

namespace eyeplant {

std::string excitation_violation(const ExcitationDesign& d) {
  if (d.holds < 1) return "an excitation needs at least one hold";
  if (!(d.range_deg >= 0.0 && d.range_deg <= 30.0)) return "the excitation's holds must lie within 0..30 deg";
  if (d.rest_ms < 0 || d.motion_ms <= 0 || d.ramp_ms <= 0 || d.min_dwell_ms <= 0 || d.max_dwell_ms < d.min_dwell_ms)
    return "the excitation's rests, motions, ramps and dwells must be positive (and dwells min <= max)";
  if (!(d.amplitude > 0.0 && d.amplitude <= 2.0)) return "the excitation's amplitude must be in (0, 2] rad";
  if (!(d.max_slew > 0.0)) return "the excitation's slew limit must be positive";
  if (!(d.range.u_max - d.range.u_min > 2.0 * d.margin && d.margin >= 0.0))
    return "the motor range must be wider than twice the excitation's margin";
  return {};
}

namespace {
// Appends the moves from `from` to `to` that keep every motor under the slew limit, over at least ramp periods.
// `from` by value: it is often u.back(), which the appending moves.
void ramp(std::vector<Vec6>& u, const Vec6 from, const Vec6& to, int periods, double max_step) {
  const int n = std::max(periods, static_cast<int>(std::ceil((to - from).cwiseAbs().maxCoeff() / max_step)));
  for (int k = 1; k <= n; ++k) u.push_back(from + (to - from) * (static_cast<double>(k) / n));
}
}  // namespace

std::vector<Vec6> identification_excitation(const PlantModel& model, const ExcitationDesign& d, Vec6* hold_u) {
  if (const std::string why = excitation_violation(d); !why.empty()) throw std::invalid_argument(why);
  const double period_ms = 1e3 * model.params().integrator.sample_time;
  const auto periods = [&](int ms) { return static_cast<int>(std::lround(ms / period_ms)); };
  const double max_step = d.max_slew * model.params().integrator.sample_time;
  const double lo = d.range.u_min + d.margin, hi = d.range.u_max - d.margin;
  const PretensionSolver solver(model);
  std::mt19937_64 rng(d.seed);
  std::uniform_real_distribution<double> level(-d.amplitude, d.amplitude);
  std::uniform_int_distribution<int> dwell(periods(d.min_dwell_ms), periods(d.max_dwell_ms));

  std::vector<Vec6> u;
  Vec6 last = Vec6::Zero();
  for (int h = 0; h < d.holds; ++h) {
    const double dir = 2.0 * M_PI * (h - 1) / std::max(1, d.holds - 1);
    const Vec3 r =
        h == 0 ? Vec3::Zero() : rvec_from_az_el_deg(d.range_deg * std::cos(dir), d.range_deg * std::sin(dir));
    const Vec6 hold = solver.solve(r).u.cwiseMax(lo).cwiseMin(hi);
    if (h == 0) {
      if (hold_u) *hold_u = hold;
      last = hold;
    } else {
      ramp(u, last, hold, periods(d.ramp_ms), max_step);
    }
    u.insert(u.end(), static_cast<std::size_t>(periods(d.rest_ms)), hold);
    // each motor's PRBS about the hold: a new level every dwell, reached under the slew limit
    const std::size_t start = u.size();
    u.insert(u.end(), static_cast<std::size_t>(periods(d.motion_ms)), hold);
    for (int m = 0; m < kCables; ++m) {
      if (!d.excited[static_cast<std::size_t>(m)]) continue;
      double now = hold(m);
      for (std::size_t i = start; i < u.size();) {
        const double target = std::clamp(hold(m) + level(rng), lo, hi);
        for (int k = dwell(rng); k > 0 && i < u.size(); --k, ++i) {
          now += std::clamp(target - now, -max_step, max_step);
          u[i](m) = now;
        }
      }
    }
    ramp(u, u.back(), hold, periods(d.ramp_ms) / 4, max_step);
    u.insert(u.end(), static_cast<std::size_t>(periods(d.rest_ms)), hold);
    last = hold;
  }
  return u;
}

}  // namespace eyeplant
