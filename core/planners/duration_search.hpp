// The outer loop over the saccade duration (000 eq. 1, 002 eq. S10), written once for every planner: each
// candidate D is solved by the planner's inner optimization and the D of least total cost is kept. After the
// seeds' coarse sweep (30:20:210 ms), the best duration is refined on the planner's own grid (1 ms linear, 3 ms on
// the surrogate): the vertex of the parabola through the best and its two tried neighbours is solved, and again
// with the new neighbours, so that the chosen duration is a continuous function of the amplitude instead of a
// step of the coarse grid. J(D) is near-unimodal (docs/model.md "Continuous durations"); at the sweep's edge nothing is
// refined.
#pragma once

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <vector>

namespace eyeplant {

// The seeds' candidates: 30:20:210 ms.
std::vector<int> default_durations_ms();

// The vertex of the parabola through (x0, f0), (x1, f1), (x2, f2), x0 < x1 < x2, within [x0, x2] (x1 when the three
// points are not convex).
double parabola_vertex(double x0, double f0, double x1, double f1, double x2, double f2);

// Refinements of the default sweep: two parabolic steps add 5-17 % to a plan's time (docs/model.md "Continuous durations").
inline constexpr int kDurationRefinements = 2;

struct DurationSearch {
  int grid_ms = 1;       // the planner's grid: a duration is a whole number of its steps
  int refinements = 0;   // parabolic refinements after the coarse sweep
};

// solve(D) returns std::optional<Candidate> (empty when D has no solution); Candidate has `costs.total`; D is a
// multiple of the grid. Every candidate is reported by on_candidate(D, candidate), coarse and refined.
template <class Candidate, class Solve, class OnCandidate>
std::optional<Candidate> search_duration(const std::vector<int>& durations, Solve&& solve, OnCandidate&& on_candidate,
                                         const DurationSearch& how = {}) {
  std::optional<Candidate> best;
  std::map<int, double> tried;  // duration on the grid -> total cost
  auto attempt = [&](int d) {
    d = std::max(how.grid_ms, how.grid_ms * static_cast<int>(std::lround(static_cast<double>(d) / how.grid_ms)));
    if (tried.count(d)) return;
    std::optional<Candidate> c = solve(d);
    tried[d] = c ? c->costs.total : INFINITY;
    if (!c) return;
    on_candidate(d, *c);
    if (!best || c->costs.total < best->costs.total) best = std::move(c);
  };
  for (int d : durations) attempt(d);
  for (int r = 0; r < how.refinements; ++r) {
    auto b = std::min_element(tried.begin(), tried.end(), [](const auto& x, const auto& y) { return x.second < y.second; });
    if (b == tried.begin() || std::next(b) == tried.end() || !std::isfinite(b->second)) break;
    const auto l = std::prev(b), h = std::next(b);
    const double v = parabola_vertex(l->first, l->second, b->first, b->second, h->first, h->second);
    const int d = how.grid_ms * static_cast<int>(std::lround(v / how.grid_ms));
    if (tried.count(d)) break;  // the vertex is a duration already solved: nothing finer on this grid
    attempt(d);
  }
  return best;
}

}  // namespace eyeplant
