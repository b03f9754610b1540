#include "eyeplant/experiments/saccade_service.hpp"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>

namespace eyeplant {

LocalSaccades::LocalSaccades(const Planner& planner, const PlantModel& model, int threads)
    : planner_(planner), model_(model), threads_(std::max(1, threads)) {}

void LocalSaccades::run(const std::vector<PlanRequest>& requests, const Done& done) {
  std::atomic<std::size_t> next{0};
  std::mutex report;
  std::exception_ptr failure;
  auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < requests.size();) {
      try {
        Saccade s = plan_and_execute(planner_, model_, requests[i]);
        std::lock_guard lock(report);
        if (!failure) done(i, std::move(s), planner_.name());
      } catch (...) {
        std::lock_guard lock(report);
        if (!failure) failure = std::current_exception();
        next = requests.size();
      }
    }
  };
  const int n = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads_), requests.size()));
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace eyeplant
