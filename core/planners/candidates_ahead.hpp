// Candidate durations solved ahead on a borrowed core (019: durations in parallel). The duration search says which
// duration it will probably ask for next (ahead(d)); when a core is idle that candidate is solved there, in a second
// workspace, while the search solves the current one here. solve(d) takes a candidate solved ahead (waiting for it if
// it is under way) or solves it here. A candidate's solution depends on its duration alone, so the search's choices,
// and the plan, are the same whether or not anything was solved ahead.
#pragma once

#include <future>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "common/spare_threads.hpp"

namespace eyeplant {

// What solving one duration gave: the candidate, or why there is none.
template <class Candidate>
struct Solved {
  std::optional<Candidate> candidate;
  std::string failure;
};

// solve_in(d, slot) solves duration d in workspace `slot` (0 here, 1 ahead); at most one candidate is solved ahead at
// a time. The destructor waits for it: nothing outlives the plan's workspaces.
template <class Candidate, class SolveIn>
class CandidatesAhead {
 public:
  CandidatesAhead(SpareThreads* spare, SolveIn solve_in) : spare_(spare), solve_in_(std::move(solve_in)) {}
  ~CandidatesAhead() {
    if (pending_.valid()) pending_.wait();
  }
  CandidatesAhead(const CandidatesAhead&) = delete;
  CandidatesAhead& operator=(const CandidatesAhead&) = delete;

  void ahead(int d) {
    if (!spare_ || done_.count(d)) return;
    if (pending_.valid()) {
      if (pending_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;  // the core is still at it
      done_[pending_d_] = pending_.get();
    }
    if (done_.count(d)) return;
    auto task = std::make_shared<std::packaged_task<Solved<Candidate>()>>([this, d] { return solve_in_(d, 1); });
    std::future<Solved<Candidate>> f = task->get_future();
    if (spare_->try_run([task] { (*task)(); })) {
      pending_ = std::move(f);
      pending_d_ = d;
    }
  }

  Solved<Candidate> solve(int d) {
    if (pending_.valid() && pending_d_ == d) return pending_.get();
    if (auto it = done_.find(d); it != done_.end()) {
      Solved<Candidate> s = std::move(it->second);
      done_.erase(it);
      return s;
    }
    return solve_in_(d, 0);
  }

 private:
  SpareThreads* spare_;
  SolveIn solve_in_;
  std::future<Solved<Candidate>> pending_;
  int pending_d_ = 0;
  std::map<int, Solved<Candidate>> done_;  // solved ahead and not yet asked for
};

}  // namespace eyeplant
