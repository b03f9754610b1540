// Telling systemd how the server is (sd_notify, for the unit's Type=notify and WatchdogSec=): READY=1 once it
// serves (its surrogate loaded or trained), WATCHDOG=1 at half the watchdog's interval while its loop runs,
// STATUS= lines, STOPPING=1. Without $NOTIFY_SOCKET (not started by systemd) every call does nothing.
#pragma once

#include <chrono>
#include <string>

namespace eyeplant::server {

class ServiceManager {
 public:
  ServiceManager();
  void ready(const std::string& status) const;
  void status(const std::string& status) const;
  // Pings the watchdog when half its interval has passed since the last ping.
  void keep_alive();
  // How long the caller's loop may wait between keep_alive() calls (a quarter of the watchdog's interval), at most
  // `usual`.
  std::chrono::milliseconds wait_at_most(std::chrono::milliseconds usual) const;
  void stopping() const;

 private:
  std::chrono::microseconds watchdog_{0};  // 0: no watchdog
  std::chrono::steady_clock::time_point last_ping_ = std::chrono::steady_clock::now();
};

}  // namespace eyeplant::server
