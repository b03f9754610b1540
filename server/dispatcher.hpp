// The worker pool between the endpoint and core: requests wait in one queue (filled by the endpoint), a fixed
// pool of workers plans and steps, and each reply is handed to the endpoint as soon as its work is done, in any order.
#pragma once

#include <atomic>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "endpoint.hpp"
#include "job_queue.hpp"
#include "planners/planner_set.hpp"
#include "sessions.hpp"

namespace eyeplant::server {

using Job = std::variant<PlanJob, StepJob>;
using Jobs = FairQueue<ClientKey, Job>;

// What a job answers, without DDS: the handlers a worker runs.
wire::PlanReplyOut answer_plan(PlannerSet& planners, const PlanJob& job, const std::string& server_id);
wire::StepReplyOut answer_step(Sessions& sessions, const StepJob& job, const std::string& server_id);
// The reply to a request that is not worked on: the server shuts down (the client sends it elsewhere) or the
// client has as many requests queued as one may.
wire::PlanReplyOut refuse_plan(const PlanJob& job, wire::ReplyStatus why, const std::string& server_id);
wire::StepReplyOut refuse_step(const StepJob& job, wire::ReplyStatus why, const std::string& server_id);

// Queues a job for the workers, or answers it at once (through the endpoint) when its client is over the limit
// or the queue is closed.
void submit(Jobs& jobs, Endpoint& endpoint, Job job, const std::string& server_id);

// The workers: they take the jobs the endpoint put into `queue` and hand the replies back to it.
class Dispatcher {
 public:
  Dispatcher(Jobs& queue, PlannerSet& planners, Sessions& sessions, Endpoint& endpoint, std::string server_id, int workers);
  ~Dispatcher();
  Dispatcher(const Dispatcher&) = delete;
  Dispatcher& operator=(const Dispatcher&) = delete;

  // What is queued from now on is answered with shutting_down; the work in flight finishes.
  void stop_taking() { stopping_ = true; }
  // stop_taking, then the queue closes (later requests are refused at once) and the workers join when it is empty.
  void stop();

  std::size_t queued() const { return queue_.size(); }
  int in_flight() const { return in_flight_.load(); }
  std::uint64_t served() const { return served_.load(); }

 private:
  void work();

  PlannerSet& planners_;
  Sessions& sessions_;
  Endpoint& endpoint_;
  std::string id_;
  Jobs& queue_;
  std::atomic<int> in_flight_{0};
  std::atomic<std::uint64_t> served_{0};
  std::atomic<bool> stopping_{false};
  std::vector<std::thread> workers_;
};

}  // namespace eyeplant::server
