// Candidate durations solved ahead on a borrowed core (019: durations in parallel). The duration search says which
// duration it will probably ask for next (ahead(d)); when a core is idle that candidate is solved there, in a second
// workspace, while the search solves the current one here. solve(d) takes a candidate solved ahead (waiting for it if
// it is under way) or solves it here. A candidate's solution depends on its duration alone, so the search's choices,
// and the plan, are the same whether or not anything was solved ahead.
#pragma once

#include <atomic>
#include <chrono>
#include <exception>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "eyeplant/common/spare_threads.hpp"
#include "eyeplant/planners/duration_search.hpp"

namespace eyeplant {

// What solving one duration gave: the candidate, or why there is none.
template <class Candidate>
struct Solved {
  std::optional<Candidate> candidate;
  std::string failure;
};

// solve_in(d, slot) solves duration d in workspace `slot` (0 here, 1 ahead); at most one candidate is solved ahead at
// a time. One asked for before a helper took it is solved here instead. The destructor waits for one under way:
// nothing outlives the plan's workspaces.
template <class Candidate, class SolveIn>
class CandidatesAhead {
 public:
  CandidatesAhead(SpareThreads* spare, SolveIn solve_in) : spare_(spare), solve_in_(std::move(solve_in)) {}
  ~CandidatesAhead() {
    if (pending_ && pending_->taken.exchange(true)) pending_->result.wait();  // under way: wait; else it never starts
  }
  CandidatesAhead(const CandidatesAhead&) = delete;
  CandidatesAhead& operator=(const CandidatesAhead&) = delete;

  void ahead(int d) {
    if (!spare_ || done_.count(d)) return;
    if (pending_) {
      if (pending_->result.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
        return;  // the core is still at it
      done_[pending_->d] = pending_->result.get();
      pending_.reset();
    }
    auto a = std::make_shared<Ahead>();
    a->d = d;
    a->result = a->promise.get_future();
    if (spare_->try_run([this, a] {
          if (a->taken.exchange(true)) return;  // solved here meanwhile, or the plan is over
          try {
            a->promise.set_value(solve_in_(a->d, 1));
          } catch (...) {
            a->promise.set_exception(std::current_exception());
          }
        }))
      pending_ = std::move(a);
  }

  Solved<Candidate> solve(int d) {
    if (pending_ && pending_->d == d) {
      std::shared_ptr<Ahead> a = std::move(pending_);
      if (!a->taken.exchange(true)) return solve_in_(d, 0);  // no helper took it yet: here, at once
      return a->result.get();
    }
    if (auto it = done_.find(d); it != done_.end()) {
      Solved<Candidate> s = std::move(it->second);
      done_.erase(it);
      return s;
    }
    return solve_in_(d, 0);
  }

 private:
  struct Ahead {
    int d = 0;
    std::atomic<bool> taken{false};  // by the helper that solves it, or by the plan that no longer waits for it
    std::promise<Solved<Candidate>> promise;
    std::future<Solved<Candidate>> result;
  };
  SpareThreads* spare_;
  SolveIn solve_in_;
  std::shared_ptr<Ahead> pending_;
  std::map<int, Solved<Candidate>> done_;  // solved ahead and not yet asked for
};

// The duration search over candidates solved here or ahead; `failure` keeps why the last unsolved one had no solution.
template <class Candidate, class SolveIn, class OnCandidate>
std::optional<Candidate> search_duration_ahead(const std::vector<int>& durations,
                                               CandidatesAhead<Candidate, SolveIn>& ahead, OnCandidate&& on_candidate,
                                               const DurationSearch& how, std::string& failure) {
  return search_duration<Candidate>(
      durations,
      [&](int d) {
        Solved<Candidate> s = ahead.solve(d);
        if (!s.candidate) failure = s.failure;
        return s.candidate;
      },
      std::forward<OnCandidate>(on_candidate), how, [&](int d) { ahead.ahead(d); });
}

}  // namespace eyeplant
