// The outer loop over the saccade duration (000 eq. 1, 002 eq. S10), written once for every planner: each
// candidate D is solved by the planner's inner optimization and the D of least total cost is kept. The candidates
// are the seeds' coarse sweep (30:20:210 ms) or, on the nonlinear routes, a bracket of its minimum walked downhill
// from 70 and 90 ms (docs/model.md "Duration search"). Then the best duration is refined on the planner's own grid
// (1 ms linear, 3 ms on the surrogate): the vertex of the parabola through the best and its two tried neighbours is
// solved, and again with the new neighbours, so that the chosen duration is a continuous function of the amplitude
// instead of a step of the coarse grid. J(D) is near-unimodal (docs/model.md "Continuous durations"); at the range's
// edge nothing is refined.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "eyeplant/planners/cost_table.hpp"

namespace eyeplant {

// The seeds' candidates: 30:20:210 ms.
std::vector<int> default_durations_ms();

// The vertex of the parabola through (x0, f0), (x1, f1), (x2, f2), x0 < x1 < x2, within [x0, x2] (x1 when the three
// points are not convex).
double parabola_vertex(double x0, double f0, double x1, double f1, double x2, double f2);

// Refinements of the default sweep: two parabolic steps add 5-17 % to a plan's time (docs/model.md "Continuous
// durations").
inline constexpr int kDurationRefinements = 2;

// The bracket: the first two candidates, and the step downhill from the better, growing by kBracketGrowth.
// Chosen on J(D) of the 24 targets on the 3 ms grid: the fewest candidates at a J within the sweep's
// (docs/model.md "Duration search").
inline constexpr int kBracketStartMs = 70, kBracketStepMs = 20;
inline constexpr double kBracketGrowth = 1.5;

struct DurationSearch {
  int grid_ms = 1;                                      // the planner's grid: a duration is a whole number of its steps
  int refinements = 0;                                  // parabolic refinements after the coarse candidates
  DurationStrategy strategy = DurationStrategy::Sweep;  // Bracket: `durations` gives the range, its least and greatest
  // The bracket's first candidate and first step (a warm start brackets around its own duration, in smaller steps).
  int start_ms = kBracketStartMs, step_ms = kBracketStepMs;
};

// A planner's search for a request: exactly the durations it names, unrefined; else the planner's own strategy,
// refined.
DurationSearch duration_search_for(DurationStrategy own, const std::vector<int>& asked_ms, int grid_ms);
// The candidates of that search: the durations asked for, or the seeds' range.
std::vector<int> candidate_durations_ms(const std::vector<int>& asked_ms);

// solve(D) returns std::optional<Candidate> (empty when D has no solution); Candidate has `costs.total`; D is a
// multiple of the grid. Every candidate is reported by on_candidate(D, candidate), coarse and refined. ahead(D) is
// told, before a candidate is solved, the duration asked for next (the sweep's next; the bracket's next if the walk
// goes on), to solve it meanwhile on a spare core (planners/candidates_ahead.hpp); what is tried does not depend on it.
template <class Candidate, class Solve, class OnCandidate, class Ahead>
std::optional<Candidate> search_duration(const std::vector<int>& durations, Solve&& solve, OnCandidate&& on_candidate,
                                         const DurationSearch& how, Ahead&& ahead) {
  std::optional<Candidate> best;
  std::map<int, double> tried;  // duration on the grid -> total cost
  auto on_grid = [&](double d) {
    return std::max(how.grid_ms, how.grid_ms * static_cast<int>(std::lround(d / how.grid_ms)));
  };
  auto attempt =
      [&](int d) -> std::pair<int, double> {  // the duration on the grid, and its cost (infinite: no solution)
    d = on_grid(d);
    if (auto t = tried.find(d); t != tried.end()) return *t;
    std::optional<Candidate> c = solve(d);
    tried[d] = c ? c->costs.total : INFINITY;
    if (c) {
      on_candidate(d, *c);
      if (!best || c->costs.total < best->costs.total) best = std::move(c);
    }
    return {d, tried[d]};
  };
  if (how.strategy == DurationStrategy::Bracket && !durations.empty()) {
    // downhill from the start in steps growing 1.5x until the cost rises or the range ends (a discrete mnbrak)
    const auto [lo, hi] = std::minmax_element(durations.begin(), durations.end());
    auto within = [&](double d) { return on_grid(std::clamp(static_cast<int>(std::lround(d)), *lo, *hi)); };
    const int x0 = within(how.start_ms);
    double step = std::max(how.step_ms, how.grid_ms);
    ahead(within(x0 + step));
    std::pair<int, double> x = attempt(x0);
    std::pair<int, double> y = attempt(within(x0 + step));
    const double dir = y.second < x.second ? 1.0 : -1.0;
    if (dir < 0.0) {
      ahead(within(x0 - step - step * kBracketGrowth));
      y = attempt(within(x0 - step));
    }
    while (y.second < x.second) {
      x = y;
      step *= kBracketGrowth;
      ahead(within(x.first + dir * step * (1.0 + kBracketGrowth)));
      y = attempt(within(x.first + dir * step));
    }
    if (!best)
      for (int d : durations) attempt(d);  // nothing solved on the way: every candidate of the range
  } else {
    for (std::size_t i = 0; i < durations.size(); ++i) {
      if (i + 1 < durations.size()) ahead(on_grid(durations[i + 1]));
      attempt(durations[i]);
    }
  }
  for (int r = 0; r < how.refinements; ++r) {
    auto b =
        std::min_element(tried.begin(), tried.end(), [](const auto& x, const auto& y) { return x.second < y.second; });
    if (b == tried.begin() || std::next(b) == tried.end() || !std::isfinite(b->second)) break;
    const auto l = std::prev(b), h = std::next(b);
    if (!std::isfinite(l->second) || !std::isfinite(h->second)) break;  // a neighbour without a solution: no parabola
    const double v = parabola_vertex(l->first, l->second, b->first, b->second, h->first, h->second);
    const int d = how.grid_ms * static_cast<int>(std::lround(v / how.grid_ms));
    if (tried.count(d)) break;  // the vertex is a duration already solved: nothing finer on this grid
    attempt(d);
  }
  return best;
}

template <class Candidate, class Solve, class OnCandidate>
std::optional<Candidate> search_duration(const std::vector<int>& durations, Solve&& solve, OnCandidate&& on_candidate,
                                         const DurationSearch& how = {}) {
  return search_duration<Candidate>(durations, std::forward<Solve>(solve), std::forward<OnCandidate>(on_candidate), how,
                                    [](int) {});
}

}  // namespace eyeplant
