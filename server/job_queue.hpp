// The queue between the endpoint (decode and enqueue only) and the worker pool, fair between clients: each
// client's jobs wait in a queue of their own, bounded, and the workers take them client by client in turn, so a
// client with many requests queued delays another client's request by at most one job per worker. An idle worker
// looks for work for a short while before it blocks: a request that follows its predecessor's reply closely (a
// step session) then starts without a futex wake-up, which costs tens of microseconds on a busy machine.
// A job a worker took and set aside (it waits for its plant's surrogate) still counts against its key's bound
// until it is queued again or answered (park, requeue, unpark): a client cannot park more than it may queue.
// Cost-aware: a job the `heavy` classifier calls heavy (a plan estimated to take long: plan_cost.hpp) is taken only
// while fewer than `heavy_slots` heavy jobs are being worked on (done() ends one), so that with heavy_slots below the
// workers some worker is always free for light jobs: a light request then waits for light jobs only, not for a
// client's seconds-long plans. A key whose oldest job is heavy waits its turn with its later jobs behind it (each
// client's jobs start in the order they came).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

namespace eyeplant::server {

template <class Key, class Job>
class FairQueue {
 public:
  using Heavy = std::function<bool(const Job&)>;
  explicit FairQueue(std::size_t per_key, std::chrono::microseconds spin = std::chrono::microseconds(200),
                     Heavy heavy = {}, std::size_t heavy_slots = std::numeric_limits<std::size_t>::max())
      : per_key_(per_key), spin_(spin), heavy_(std::move(heavy)), heavy_slots_(heavy_slots) {}

  // False (and the job stays with the caller) when the key has per_key jobs waiting or parked already, or the
  // queue is closed.
  bool push(const Key& key, Job& j) {
    {
      std::lock_guard lock(m_);
      if (closed_) return false;
      const auto parked = parked_.find(key);
      const std::size_t aside = parked == parked_.end() ? 0 : parked->second;
      if (aside >= per_key_) return false;  // before queues_[key]: pop() must never find an empty queue
      std::deque<Job>& q = queues_[key];
      if (q.size() + aside >= per_key_) return false;
      q.push_back(std::move(j));
      size_.store(++count_, std::memory_order_release);
    }
    cv_.notify_one();
    return true;
  }
  // A job of `key` that pop() handed out waits aside; it keeps counting against the key's bound.
  void park(const Key& key) {
    std::lock_guard lock(m_);
    ++parked_[key];
  }
  // A parked job comes back into the queue, within the bound it was counted in; false (and the job stays with the
  // caller, no longer counted) once the queue is closed.
  bool requeue(const Key& key, Job& j) {
    {
      std::lock_guard lock(m_);
      unpark_locked(key);
      if (closed_) return false;
      queues_[key].push_back(std::move(j));
      size_.store(++count_, std::memory_order_release);
    }
    cv_.notify_one();
    return true;
  }
  // A parked job was answered where it waited.
  void unpark(const Key& key) {
    std::lock_guard lock(m_);
    unpark_locked(key);
  }
  std::size_t parked(const Key& key) const {
    std::lock_guard lock(m_);
    const auto it = parked_.find(key);
    return it == parked_.end() ? 0 : it->second;
  }
  // The next key's oldest job that may start (a heavy one while a heavy slot is free), keys in turn; blocks until
  // there is one or close(); empty once closed and drained.
  std::optional<Job> pop() {
    for (const auto until = std::chrono::steady_clock::now() + spin_;
         size_.load(std::memory_order_acquire) == 0 && std::chrono::steady_clock::now() < until;)
      std::this_thread::yield();
    std::unique_lock lock(m_);
    auto it = queues_.end();
    cv_.wait(lock, [&] { return (it = next_locked()) != queues_.end() || (closed_ && count_ == 0); });
    if (it == queues_.end()) return std::nullopt;
    last_ = it->first;
    Job j = std::move(it->second.front());
    it->second.pop_front();
    if (it->second.empty()) queues_.erase(it);
    if (is_heavy(j)) ++heavy_running_;
    size_.store(--count_, std::memory_order_release);
    return j;
  }
  // The worker is done with a job pop() handed out: a heavy one frees its slot.
  void done(const Job& j) {
    if (!is_heavy(j)) return;
    {
      std::lock_guard lock(m_);
      --heavy_running_;
    }
    cv_.notify_all();
  }
  // Drops what a key still has waiting (its client has gone); returns how many.
  std::size_t drop(const Key& key) {
    std::lock_guard lock(m_);
    const auto it = queues_.find(key);
    if (it == queues_.end()) return 0;
    const std::size_t n = it->second.size();
    count_ -= n;
    size_.store(count_, std::memory_order_release);
    queues_.erase(it);
    return n;
  }
  // From now on push() refuses; pop() hands out what is queued, then returns empty.
  void close() {
    {
      std::lock_guard lock(m_);
      closed_ = true;
    }
    cv_.notify_all();
  }
  std::size_t size() const { return size_.load(std::memory_order_acquire); }
  bool closed() const {
    std::lock_guard lock(m_);
    return closed_;
  }

 private:
  mutable std::mutex m_;
  std::condition_variable cv_;
  bool is_heavy(const Job& j) const { return heavy_ && heavy_(j); }
  // The key after the one served last, round the ring, whose oldest job may start; end() when none may.
  typename std::map<Key, std::deque<Job>>::iterator next_locked() {
    if (queues_.empty()) return queues_.end();
    const bool heavy_free = heavy_running_ < heavy_slots_;
    auto it = queues_.upper_bound(last_);
    for (std::size_t n = 0; n < queues_.size(); ++n, ++it) {
      if (it == queues_.end()) it = queues_.begin();
      if (heavy_free || !is_heavy(it->second.front())) return it;
    }
    return queues_.end();
  }
  void unpark_locked(const Key& key) {
    const auto it = parked_.find(key);
    if (it != parked_.end() && --it->second == 0) parked_.erase(it);
  }
  std::map<Key, std::deque<Job>> queues_;  // only keys with jobs waiting
  std::map<Key, std::size_t> parked_;      // only keys with jobs parked
  Key last_{};
  std::size_t count_ = 0;
  std::atomic<std::size_t> size_{0};
  bool closed_ = false;
  std::size_t per_key_;
  std::chrono::microseconds spin_;
  Heavy heavy_;
  std::size_t heavy_slots_;
  std::size_t heavy_running_ = 0;
};

}  // namespace eyeplant::server
