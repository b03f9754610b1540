// The queue between the DDS reader thread (decode and enqueue only) and the worker pool. An idle worker looks
// for work for a short while before it blocks: a request that follows its predecessor's reply closely (a step
// session) then starts without a futex wake-up, which costs tens of microseconds on a busy machine.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <thread>
#include <deque>
#include <mutex>
#include <optional>

namespace eyeplant::server {

template <class Job>
class JobQueue {
 public:
  explicit JobQueue(std::chrono::microseconds spin = std::chrono::microseconds(200)) : spin_(spin) {}

  void push(Job j) {
    {
      std::lock_guard lock(m_);
      q_.push_back(std::move(j));
      size_.store(q_.size(), std::memory_order_release);
    }
    cv_.notify_one();
  }
  // Blocks until a job or close(); empty once closed and drained.
  std::optional<Job> pop() {
    for (const auto until = std::chrono::steady_clock::now() + spin_;
         size_.load(std::memory_order_acquire) == 0 && std::chrono::steady_clock::now() < until;)
      std::this_thread::yield();
    std::unique_lock lock(m_);
    cv_.wait(lock, [&] { return closed_ || !q_.empty(); });
    if (q_.empty()) return std::nullopt;
    Job j = std::move(q_.front());
    q_.pop_front();
    size_.store(q_.size(), std::memory_order_release);
    return j;
  }
  void close() {
    {
      std::lock_guard lock(m_);
      closed_ = true;
    }
    cv_.notify_all();
  }
  std::size_t size() const {
    std::lock_guard lock(m_);
    return q_.size();
  }

 private:
  mutable std::mutex m_;
  std::condition_variable cv_;
  std::deque<Job> q_;
  std::atomic<std::size_t> size_{0};
  bool closed_ = false;
  std::chrono::microseconds spin_;
};

}  // namespace eyeplant::server
