// The outer loop over the saccade duration (000 eq. 1, 002 eq. S10), written once for every planner:
// each candidate D is solved by the planner's inner optimization and the D of least total cost is kept.
#pragma once

#include <optional>
#include <vector>

namespace eyeplant {

// The seeds' candidates: 30:20:210 ms.
std::vector<int> default_durations_ms();

// solve(D) returns std::optional<Candidate> (empty when D has no solution); Candidate has `costs.total`.
// Every candidate's cost is appended to `sweep` by on_candidate(D, candidate).
template <class Candidate, class Solve, class OnCandidate>
std::optional<Candidate> search_duration(const std::vector<int>& durations, Solve&& solve, OnCandidate&& on_candidate) {
  std::optional<Candidate> best;
  for (int d : durations) {
    std::optional<Candidate> c = solve(d);
    if (!c) continue;
    on_candidate(d, *c);
    if (!best || c->costs.total < best->costs.total) best = std::move(c);
  }
  return best;
}

}  // namespace eyeplant
