#include "trainings.hpp"

#include <algorithm>
#include <exception>

#include "eyeplant/plant/plant_config.hpp"

namespace eyeplant::server {

Trainings::Trainings(TrainingLimits limits, Done done, std::function<void(const std::string&)> log)
    : limits_(limits), done_(std::move(done)), log_(std::move(log)) {
  limits_.at_once = std::max(1, limits_.at_once);
  for (int i = 0; i < limits_.at_once; ++i) threads_.emplace_back([this] { work(); });
}

Trainings::~Trainings() { stop(); }

bool Trainings::enqueue(std::shared_ptr<PlannerSet> plant) {
  {
    std::lock_guard lock(m_);
    // a pool thread that is free takes the plant at once: it does not wait, whatever the bound of those that do
    const std::size_t free = static_cast<std::size_t>(limits_.at_once - busy_);
    if (stopped_ || queue_.size() >= limits_.waiting + free) return false;
    queue_.push_back(std::move(plant));
  }
  cv_.notify_one();
  return true;
}

void Trainings::stop() {
  std::deque<std::shared_ptr<PlannerSet>> dropped;  // let go outside the lock: a plant may be destroyed here
  {
    std::lock_guard lock(m_);
    stopped_ = true;
    dropped.swap(queue_);
  }
  cv_.notify_all();
  for (std::thread& t : threads_)
    if (t.joinable()) t.join();
}

std::size_t Trainings::queued() const {
  std::lock_guard lock(m_);
  return queue_.size();
}

void Trainings::work() {
  for (;;) {
    std::shared_ptr<PlannerSet> plant;
    std::size_t left = 0;
    {
      std::unique_lock lock(m_);
      cv_.wait(lock, [&] { return stopped_ || !queue_.empty(); });
      if (stopped_) return;
      plant = std::move(queue_.front());
      queue_.pop_front();
      left = queue_.size();
      ++busy_;
    }
    const int now = ++running_;
    for (int most = most_.load(); now > most && !most_.compare_exchange_weak(most, now);) {
    }
    if (log_)
      log_("surrogate of plant " + plant_hash(plant->model().params()) + ": " + std::to_string(now) +
           " training(s) running of at most " + std::to_string(limits_.at_once) + ", " + std::to_string(left) +
           " plant(s) waiting");
    bool cancelled = false;
    try {
      plant->surrogate();
    } catch (const TrainingCancelled&) {
      cancelled = true;
    } catch (const std::exception&) {
      // kept in surrogate_failure() for the requests that waited
    }
    --running_;
    done_(plant.get(), cancelled);
    plant.reset();  // perhaps the last holder: destroyed here, on a thread no plant joins
    std::lock_guard lock(m_);
    --busy_;
  }
}

}  // namespace eyeplant::server
