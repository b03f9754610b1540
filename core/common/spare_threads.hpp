// Cores a computation may borrow while they are idle (019: a plan solves candidate durations ahead on one). The
// owner of the cores (the server's worker pool, a command's process) counts the threads it keeps busy with busy();
// try_run hands a task to a helper thread only while fewer threads than cores are busy, so under load nothing is
// lent; a task lent just before the owner's work arrives runs on at a lower priority (nice 10) until it ends.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace eyeplant {

class SpareThreads {
 public:
  // cores: how many threads may run at once, the owner's and the helpers'; helpers: threads that run lent tasks.
  SpareThreads(int cores, int helpers);
  ~SpareThreads();  // waits for the tasks under way
  SpareThreads(const SpareThreads&) = delete;
  SpareThreads& operator=(const SpareThreads&) = delete;

  // Counts the calling thread as busy while the returned token lives.
  class Busy {
   public:
    explicit Busy(SpareThreads& s);
    ~Busy();
    Busy(const Busy&) = delete;
    Busy& operator=(const Busy&) = delete;

   private:
    SpareThreads& s_;
  };
  Busy busy() { return Busy(*this); }

  // Starts task on an idle helper and returns true when a core is idle; else returns false and runs nothing.
  bool try_run(std::function<void()> task);
  // Lends only while `idle` also says so (the server: while no request waits for a worker); empty: always.
  void lend_only_while(std::function<bool()> idle);
  int lent() const;  // tasks handed out so far

 private:
  void help();
  const int cores_;
  mutable std::mutex m_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> tasks_;
  std::function<bool()> owner_idle_;
  int busy_ = 0, running_ = 0, lent_ = 0;
  int idle_helpers_;  // helpers not running a task (a task queued for one counts it idle until it is taken)
  bool stop_ = false;
  std::vector<std::thread> helpers_;
};

}  // namespace eyeplant
