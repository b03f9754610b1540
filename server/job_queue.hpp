// The queue between the DDS reader thread (decode and enqueue only) and the worker pool.
#pragma once

#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>

namespace eyeplant::server {

template <class Job>
class JobQueue {
 public:
  void push(Job j) {
    {
      std::lock_guard lock(m_);
      q_.push_back(std::move(j));
    }
    cv_.notify_one();
  }
  // Blocks until a job or close(); empty once closed and drained.
  std::optional<Job> pop() {
    std::unique_lock lock(m_);
    cv_.wait(lock, [&] { return closed_ || !q_.empty(); });
    if (q_.empty()) return std::nullopt;
    Job j = std::move(q_.front());
    q_.pop_front();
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
  bool closed_ = false;
};

}  // namespace eyeplant::server
