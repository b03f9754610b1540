#include "eyeplant/common/spare_threads.hpp"

#include <sys/resource.h>
#include <unistd.h>

namespace eyeplant {

SpareThreads::SpareThreads(int cores, int helpers) : cores_(cores), idle_helpers_(helpers) {
  for (int i = 0; i < helpers; ++i) helpers_.emplace_back([this] { help(); });
}

SpareThreads::~SpareThreads() {
  {
    std::lock_guard lock(m_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : helpers_) t.join();
}

SpareThreads::Busy::Busy(SpareThreads& s) : s_(s) {
  std::lock_guard lock(s_.m_);
  ++s_.busy_;
}

SpareThreads::Busy::~Busy() {
  std::lock_guard lock(s_.m_);
  --s_.busy_;
}

bool SpareThreads::try_run(std::function<void()> task) {
  {
    std::lock_guard lock(m_);
    if (stop_ || idle_helpers_ == static_cast<int>(tasks_.size()) ||
        busy_ + running_ + static_cast<int>(tasks_.size()) >= cores_ || (owner_idle_ && !owner_idle_()))
      return false;
    tasks_.push_back(std::move(task));
    ++lent_;
  }
  wake_.notify_one();
  return true;
}

void SpareThreads::lend_only_while(std::function<bool()> idle) {
  std::lock_guard lock(m_);
  owner_idle_ = std::move(idle);
}

int SpareThreads::lent() const {
  std::lock_guard lock(m_);
  return lent_;
}

void SpareThreads::help() {
  // A lent task may still run when its owner's work arrives (a task is not preempted): at nice 10 it then takes a
  // tenth of a core from the owner's threads instead of half (Linux's per-thread priority; refused, it stays at 0).
  setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 10);
  std::unique_lock lock(m_);
  for (;;) {
    wake_.wait(lock, [this] { return stop_ || !tasks_.empty(); });
    if (tasks_.empty()) return;  // stopping, nothing left
    std::function<void()> task = std::move(tasks_.front());
    tasks_.pop_front();
    --idle_helpers_;
    ++running_;
    lock.unlock();
    task();
    lock.lock();
    --running_;
    ++idle_helpers_;
  }
}

}  // namespace eyeplant
