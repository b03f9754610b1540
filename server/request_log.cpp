#include "request_log.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

namespace eyeplant::server {

RequestLog::RequestLog(std::string server_id, std::chrono::seconds period)
    : id_(std::move(server_id)), period_(period) {}

void RequestLog::record(std::uint64_t client, std::int64_t sequence, const std::string& what, wire::ReplyStatus status,
                        double ms) {
  spdlog::debug("server {}: client {:016x} request {}: {} -> {} in {:.1f} ms", id_, client, sequence, what,
                wire::to_string(status), ms);
  std::lock_guard lock(m_);
  ++served_;
  if (status != wire::ReplyStatus::Ok) ++failed_;
  if (what.rfind("plan", 0) == 0 && status == wire::ReplyStatus::Ok) plan_ms_.push_back(ms);
}

void RequestLog::summarize_if_due(std::size_t queued) {
  std::lock_guard lock(m_);
  const auto now = std::chrono::steady_clock::now();
  if (now - since_ < period_) return;
  double p50 = 0.0;
  if (!plan_ms_.empty()) {
    const auto mid = plan_ms_.begin() + static_cast<std::ptrdiff_t>(plan_ms_.size() / 2);
    std::nth_element(plan_ms_.begin(), mid, plan_ms_.end());
    p50 = *mid;
  }
  spdlog::info("server {}: in the last {} s served {}, failed {}, plan time p50 {:.1f} ms over {} plan(s), {} queued",
               id_, std::chrono::duration_cast<std::chrono::seconds>(now - since_).count(), served_, failed_, p50,
               plan_ms_.size(), queued);
  since_ = now;
  served_ = failed_ = 0;
  plan_ms_.clear();
}

}  // namespace eyeplant::server
