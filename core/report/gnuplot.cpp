#include "report/gnuplot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <vector>

extern char** environ;

namespace eyeplant {

namespace {
// The gnuplot drawing now and the file it writes, for stop_drawing() from another thread.
std::mutex g_drawing_mutex;
pid_t g_drawing_pid = 0;
std::filesystem::path g_drawing_part;
bool g_stopping = false;  // after stop_drawing(): the program is ending, nothing more is drawn or said

// How one gnuplot run ended: 0 drawn, else a sentence (already said once for a missing gnuplot).
std::string run_gnuplot(const std::filesystem::path& dir, const std::vector<std::string>& args,
                        const std::filesystem::path& part) {
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addchdir_np(&files, dir.c_str());  // the script names its data relative to its folder
  posix_spawn_file_actions_addopen(&files, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&files, 2, "/dev/null", O_WRONLY, 0);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  std::unique_lock lock(g_drawing_mutex);
  if (g_stopping) return "was not started (the program is ending)";
  const int spawned = posix_spawnp(&pid, "gnuplot", &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (spawned != 0)
    return spawned == ENOENT ? "not installed" : std::string("could not be started: ") + std::strerror(spawned);
  g_drawing_pid = pid;
  g_drawing_part = dir / part;
  lock.unlock();
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  lock.lock();
  g_drawing_pid = 0;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return {};
  return WIFSIGNALED(status) ? "was stopped by signal " + std::to_string(WTERMSIG(status))
                             : "failed (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
}

// Draws one format into NAME.FORMAT.part and renames it into place: a figure is whole or absent, never half drawn.
bool draw(const std::filesystem::path& dir, const std::string& name, const std::string& format) {
  const std::string part = name + "." + format + ".part";
  const std::string why =
      run_gnuplot(dir, {"gnuplot", "-e", "format='" + format + "'; outfile='" + part + "'", name + ".gp"}, part);
  std::error_code ec;
  if (why.empty()) {
    std::filesystem::rename(dir / part, dir / (name + "." + format), ec);
    if (!ec) return true;
  }
  std::filesystem::remove(dir / part, ec);
  {
    std::lock_guard lock(g_drawing_mutex);
    if (g_stopping) return false;
  }
  static std::once_flag said_missing;
  if (why == "not installed")
    std::call_once(said_missing, [&] {
      std::fprintf(
          stderr,
          "warning: gnuplot is not installed (Debian's gnuplot-nox): no figures are drawn; their scripts are in %s\n",
          dir.c_str());
    });
  else
    std::fprintf(stderr, "warning: gnuplot %s while drawing %s.%s; its script is %s\n",
                 why.empty() ? "could not rename its output" : why.c_str(), name.c_str(), format.c_str(),
                 (dir / (name + ".gp")).c_str());
  return false;
}
}  // namespace

void plot_figure(const std::filesystem::path& dir, const std::string& name, const std::string& script, int width,
                 int height, int font_size) {
  std::filesystem::create_directories(dir);
  const int w = width, h = height;
  std::ofstream(dir / (name + ".gp")) << "# " << name << ".png: gnuplot " << name << ".gp; " << name
                                      << ".pdf: gnuplot -e \"format='pdf'\" " << name << ".gp\n"
                                      << "if (!exists('format')) format = 'png'\n"
                                      << "if (!exists('outfile')) outfile = '" << name << ".' . format\n"
                                      << "if (format eq 'pdf') {\n  set terminal pdfcairo size " << w / 150.0 << "in,"
                                      << h / 150.0 << "in font '," << font_size - 2 << "'\n} else {\n"
                                      << "  set terminal pngcairo size " << w << "," << h << " font '," << font_size
                                      << "'\n}\n"
                                      << "set output outfile\n"
                                      << script;
  if (draw(dir, name, "png")) draw(dir, name, "pdf");
}

void stop_drawing() {
  std::lock_guard lock(g_drawing_mutex);
  g_stopping = true;
  if (g_drawing_pid <= 0) return;
  kill(g_drawing_pid, SIGKILL);
  std::error_code ec;
  std::filesystem::remove(g_drawing_part, ec);
}

}  // namespace eyeplant
