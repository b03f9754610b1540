// The surrogate trainings of the plants that requests name (issue 35): at most `at_once` run together, each on a
// thread of this pool's own, and at most `waiting` plants wait for one; a plant beyond that is refused by the
// caller, with a sentence. A training holds its plant while it runs and lets go on the pool's thread, after `done`:
// whatever holds a plant last (the pool, a worker, the plant cache) may destroy it, because no plant owns a thread
// and none is ever joined by the thread it would join. The pool's threads are joined by stop() alone.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "eyeplant/planners/planner_set.hpp"

namespace eyeplant::server {

struct TrainingLimits {
  int at_once = 1;          // trainings that run together (each uses the training's own threads too)
  std::size_t waiting = 8;  // plants queued for a training; more are refused
};

class Trainings {
 public:
  // done: the plant's surrogate is ready or failed (PlannerSet::surrogate_failure), `cancelled` when it failed
  // because the process stops (the recipe's cancel flag); called on a pool thread, with no lock of the pool held.
  using Done = std::function<void(PlannerSet* plant, bool cancelled)>;
  // log: a line as each training starts (how many run, how many wait)
  Trainings(TrainingLimits limits, Done done, std::function<void(const std::string&)> log = {});
  ~Trainings();
  Trainings(const Trainings&) = delete;
  Trainings& operator=(const Trainings&) = delete;

  // Queues the training of the plant's surrogate (taken at once by a free pool thread); false when every thread is
  // busy and `waiting` plants wait already, or after stop().
  bool enqueue(std::shared_ptr<PlannerSet> plant);
  // The plants still queued are dropped (their done is never called), the trainings running finish, the threads
  // join. Idempotent.
  void stop();

  const TrainingLimits& limits() const { return limits_; }
  std::size_t queued() const;
  int running() const { return running_.load(); }
  // The most trainings that ever ran at once (the status and tests read it).
  int most_at_once() const { return most_.load(); }

 private:
  void work();
  TrainingLimits limits_;
  Done done_;
  std::function<void(const std::string&)> log_;
  mutable std::mutex m_;
  std::condition_variable cv_;
  std::deque<std::shared_ptr<PlannerSet>> queue_;
  bool stopped_ = false;
  int busy_ = 0;  // pool threads that hold a plant (guarded by m_)
  std::atomic<int> running_{0}, most_{0};
  std::vector<std::thread> threads_;
};

}  // namespace eyeplant::server
