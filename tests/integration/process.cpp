#include "process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace eyeplant::test {

Process::Process(const std::vector<std::string>& argv, const std::string& log) : log_(log) {
  if (const auto dir = std::filesystem::path(log).parent_path(); !dir.empty()) std::filesystem::create_directories(dir);
  // emptied here, before the child runs: a log of an earlier process of the same name must not be read as this one's
  // (the child truncating it after fork let start_until find the earlier process's `ready` line)
  std::ofstream(log, std::ios::trunc);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    execv(args[0], args.data());
    _exit(127);
  }
}

Process::~Process() {
  if (!reaped_ && pid_ > 0) {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
}

void Process::signal(int sig) {
  if (!reaped_) kill(pid_, sig);
}

bool Process::running() {
  if (reaped_) return false;
  const pid_t r = waitpid(pid_, &status_, WNOHANG);
  if (r == pid_) reaped_ = true;
  return !reaped_;
}

int Process::wait(std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (running()) {
    if (std::chrono::steady_clock::now() > until) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return WIFEXITED(status_) ? WEXITSTATUS(status_) : -2;
}

std::string Process::output() const {
  std::ifstream in(log_);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::pair<int, std::string> run(const std::vector<std::string>& argv, const std::string& log,
                                std::chrono::milliseconds timeout) {
  Process p(argv, log);
  const int st = p.wait(timeout);
  return {st, p.output()};
}

std::string test_dir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::path(EYEPLANT_TEST_TMP) / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}

std::string csv_cell(const std::string& line, std::size_t column) {
  std::istringstream cells(line);
  std::string c;
  for (std::size_t k = 0; k <= column; ++k)
    if (!std::getline(cells, c, ',')) return {};
  return c;
}

std::unique_ptr<Process> start_until(const std::vector<std::string>& argv, const std::string& log,
                                     const std::string& ready, std::chrono::milliseconds timeout) {
  auto p = std::make_unique<Process>(argv, log);
  eventually([&] { return p->output().find(ready) != std::string::npos || !p->running(); }, timeout);
  return p;
}

bool eventually(const std::function<bool()>& pred, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!pred()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

}  // namespace eyeplant::test
