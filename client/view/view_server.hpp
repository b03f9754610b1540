// The small HTTP and WebSocket server of `eyeplant view` (Boost.Beast), on 127.0.0.1 only: GET / and the page's files
// from `web_dir`, /three.min.js and /OrbitControls.js from Debian's
// libjs-three, and the WebSocket /ws, on which each page first receives the
// scene, then the frames of a replay at once, or the live states as they come (the newest only, at most `rate_hz`).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

namespace eyeplant::view {

// The newest live state, for any number of pages: `newer` waits up to `timeout` for a state after `version` and
// fills both when there is one.
class StateFeed {
 public:
  virtual ~StateFeed() = default;
  virtual bool newer(std::uint64_t& version, std::string& frame_json, std::chrono::milliseconds timeout) = 0;
};

struct ViewContent {
  std::string scene_json;   // {"type": "scene", ...}
  std::string frames_json;  // {"type": "frames", ...}; empty when live
  StateFeed* live = nullptr;
};

struct ViewOptions {
  int port = 8765;  // 0: any free port
  std::filesystem::path web_dir, three_js;
  double rate_hz = 60.0;
};

class ViewServer {
 public:
  // Listens at once; throws std::runtime_error with a sentence when it cannot (a port in use, a missing page).
  ViewServer(const ViewOptions& options, ViewContent content);
  ~ViewServer();
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;

  int port() const;
  // Serves until SIGINT or SIGTERM, or until stop().
  void run();
  void stop();
  std::uint64_t pages_served() const { return pages_.load(); }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::atomic<std::uint64_t> pages_{0};
};

}  // namespace eyeplant::view
