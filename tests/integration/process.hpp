// Real processes for the integration tests: the server and the clients run as separate programs,
// each test in a DDS domain of its own over the loopback-only configuration.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace eyeplant::test {

class Process {
 public:
  // Starts argv[0] with its arguments; standard output and error go to `log`.
  Process(const std::vector<std::string>& argv, const std::string& log);
  ~Process();  // kills what is still running
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  void signal(int sig);
  // Waits for the exit; returns the exit status, or -1 on timeout, -2 when killed by a signal.
  int wait(std::chrono::milliseconds timeout);
  bool running();
  std::string output() const;
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  std::string log_;
  bool reaped_ = false;
  int status_ = 0;
};

// Runs to completion (or timeout) and returns {exit status, output}.
std::pair<int, std::string> run(const std::vector<std::string>& argv, const std::string& log,
                                std::chrono::milliseconds timeout = std::chrono::milliseconds(120000));

// Starts argv and waits until its output says `ready` or it exits; the process either way (running() tells).
std::unique_ptr<Process> start_until(const std::vector<std::string>& argv, const std::string& log,
                                     const std::string& ready,
                                     std::chrono::milliseconds timeout = std::chrono::seconds(60));

// A fresh directory for one test.
std::string test_dir(const std::string& name);
// Cell `column` (from 0) of a CSV line, or empty (saccades.csv's source is column kSourceColumn).
std::string csv_cell(const std::string& line, std::size_t column);
inline constexpr std::size_t kSourceColumn = 18;
// Polls `pred` every 20 ms until true or timeout.
bool eventually(const std::function<bool()>& pred, std::chrono::milliseconds timeout);

}  // namespace eyeplant::test
