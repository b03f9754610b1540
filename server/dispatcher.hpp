// The worker pool between the endpoint and core: requests wait in one queue, fair between clients (filled by the
// endpoint), a fixed pool of workers plans and steps, and each reply is handed to the endpoint as soon as its work
// is done, in any order. A request that needs a surrogate still being loaded or trained for its plant waits aside,
// not on a worker, and goes back into the queue when the surrogate is ready; other plants' requests, and linear
// plans and physics steps for that plant, are answered meanwhile. Trainings are bounded (trainings.hpp): a plant
// that finds the trainings' queue full is refused, and a request waiting aside counts against its client's bound
// of queued requests.
#pragma once

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "endpoint.hpp"
#include "job_queue.hpp"
#include "plants.hpp"
#include "request_log.hpp"
#include "sessions.hpp"
#include "trainings.hpp"

namespace eyeplant::server {

using Job = std::variant<PlanJob, StepJob>;
using Jobs = FairQueue<ClientKey, Job>;

// What a job answers, without DDS: the handlers a worker runs, on the request's plant.
wire::PlanReplyOut answer_plan(PlannerSet& plant, const PlanJob& job, const std::string& server_id);
wire::StepReplyOut answer_step(Sessions& sessions, const std::shared_ptr<PlannerSet>& plant, const StepJob& job,
                               const std::string& server_id);
// The reply to a request that is not worked on, with why.
wire::PlanReplyOut refuse_plan(const PlanJob& job, wire::ReplyStatus why, const std::string& message,
                               const std::string& server_id);
wire::StepReplyOut refuse_step(const StepJob& job, wire::ReplyStatus why, const std::string& message,
                               const std::string& server_id);

// Queues a job for the workers, or answers it at once (through the endpoint) when its client is over the limit
// or the queue is closed.
void submit(Jobs& jobs, Endpoint& endpoint, Job job, const std::string& server_id);

// The workers: they take the jobs the endpoint put into `queue` and hand the replies back to it.
class Dispatcher {
 public:
  Dispatcher(Jobs& queue, Plants& plants, Sessions& sessions, Endpoint& endpoint, std::string server_id, int workers,
             std::chrono::seconds log_summary = std::chrono::seconds(60), TrainingLimits trainings = {});
  ~Dispatcher();
  Dispatcher(const Dispatcher&) = delete;
  Dispatcher& operator=(const Dispatcher&) = delete;

  // What is queued from now on is answered with shutting_down; the work in flight finishes.
  void stop_taking() { stopping_ = true; }
  // stop_taking, then the queue closes (later requests are refused at once), the workers join when it is empty,
  // the trainings running finish (those queued do not start), and what waited for a surrogate is answered with
  // shutting_down.
  void stop();

  std::size_t queued() const { return queue_.size(); }
  std::size_t waiting_for_surrogates() const;
  int in_flight() const { return in_flight_.load(); }
  std::uint64_t served() const { return served_.load(); }
  RequestLog& log() { return log_; }
  const Trainings& trainings() const { return trainings_; }

 private:
  using Clock = std::chrono::steady_clock;
  void work();
  // t0: when a worker took the job
  void handle(const PlanJob& j, Clock::time_point t0);
  void handle(const StepJob& j, Clock::time_point t0);
  // Every reply of a worker: logged, then handed to the endpoint.
  void reply(const PlanJob& j, wire::PlanReplyOut r, Clock::time_point t0);
  void reply(const StepJob& j, wire::StepReplyOut r, Clock::time_point t0);
  // Keeps a job aside until its plant's surrogate is ready (its training queued if need be), or refuses it when
  // the trainings' queue is full.
  void wait_for_surrogate(const std::shared_ptr<PlannerSet>& plant, Job job);
  // The surrogate of `plant` is ready, or failed: its jobs go back into the queue, or are answered with why
  // (shutting_down when its training was cancelled by the stop).
  void release(PlannerSet* plant, bool cancelled = false);
  void reply_refused(const Job& job, wire::ReplyStatus why, const std::string& message);

  Plants& plants_;
  Sessions& sessions_;
  Endpoint& endpoint_;
  std::string id_;
  Jobs& queue_;
  RequestLog log_;
  std::atomic<int> in_flight_{0};
  std::atomic<std::uint64_t> served_{0};
  std::atomic<bool> stopping_{false};
  struct Waiting {
    std::shared_ptr<PlannerSet> plant;
    std::vector<Job> jobs;
  };
  mutable std::mutex waiting_mutex_;
  std::map<PlannerSet*, Waiting> waiting_;
  Trainings trainings_;  // after waiting_: its threads release into it until stop() joins them
  std::vector<std::thread> workers_;
};

}  // namespace eyeplant::server
