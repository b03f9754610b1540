// What the server did, for its log (spdlog, `--log-level`): one debug line per request answered by a worker
// (client, request, planner or session, status, time) and, once a minute, an info line of that minute (served,
// failed, p50 plan time, queue depth). Shared by the workers.
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "eyeplant/wire/service/status.hpp"

namespace eyeplant::server {

class RequestLog {
 public:
  explicit RequestLog(std::string server_id, std::chrono::seconds period = std::chrono::seconds(60));
  // `what`: "plan narx" or "step session 7"; `ms`: the worker's time on it.
  void record(std::uint64_t client, std::int64_t sequence, const std::string& what, wire::ReplyStatus status,
              double ms);
  // The summary line of the period, once it has passed (its counts then start again).
  void summarize_if_due(std::size_t queued);

 private:
  std::string id_;
  std::chrono::seconds period_;
  std::mutex m_;
  std::chrono::steady_clock::time_point since_ = std::chrono::steady_clock::now();
  std::uint64_t served_ = 0, failed_ = 0;
  std::vector<double> plan_ms_;
};

}  // namespace eyeplant::server
