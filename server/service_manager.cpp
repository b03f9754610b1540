#include "service_manager.hpp"

#include <systemd/sd-daemon.h>

#include <algorithm>
#include <cstdint>

namespace eyeplant::server {

ServiceManager::ServiceManager() {
  std::uint64_t usec = 0;
  if (sd_watchdog_enabled(0, &usec) > 0) watchdog_ = std::chrono::microseconds(usec);
}

void ServiceManager::ready(const std::string& status) const { sd_notify(0, ("READY=1\nSTATUS=" + status).c_str()); }

void ServiceManager::status(const std::string& status) const { sd_notify(0, ("STATUS=" + status).c_str()); }

void ServiceManager::keep_alive() {
  if (watchdog_.count() == 0) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ping_ < watchdog_ / 2) return;
  sd_notify(0, "WATCHDOG=1");
  last_ping_ = now;
}

std::chrono::milliseconds ServiceManager::wait_at_most(std::chrono::milliseconds usual) const {
  if (watchdog_.count() == 0) return usual;
  return std::min(usual, std::max(std::chrono::milliseconds(1),
                                  std::chrono::duration_cast<std::chrono::milliseconds>(watchdog_ / 4)));
}

void ServiceManager::stopping() const { sd_notify(0, "STOPPING=1\nSTATUS=stopping"); }

}  // namespace eyeplant::server
