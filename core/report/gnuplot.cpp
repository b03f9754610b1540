#include "eyeplant/report/gnuplot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <sstream>
#include <string_view>
#include <vector>

#include "eyeplant/common/atomic_file.hpp"

extern char** environ;

namespace eyeplant {

namespace {
// The gnuplot drawing now, for stop_drawing() from another thread.
std::mutex g_drawing_mutex;
pid_t g_drawing_pid = 0;
bool g_stopping = false;  // after stop_drawing(): the program is ending, nothing more is drawn or said

struct Drawn {
  std::string figure;  // the figure's bytes, as gnuplot wrote them on its standard output
  std::string why;     // empty when gnuplot ended well, else a sentence ("not installed" is said once)
};

std::string read_all(int fd) {
  std::string out;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n > 0) out.append(buf, static_cast<std::size_t>(n));
    if (n == 0 || (n < 0 && errno != EINTR)) return out;
  }
}

// Runs gnuplot in `dir` with `args`, the figure on a pipe: its bytes are written by this process, which sees the
// errors (a full disk) that gnuplot does not report (it exits 0 with a truncated file).
Drawn run_gnuplot(const std::filesystem::path& dir, const std::vector<std::string>& args) {
  int out[2];
  if (::pipe2(out, O_CLOEXEC) != 0) return {{}, std::string("could not be started: ") + std::strerror(errno)};
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addchdir_np(&files, dir.c_str());  // the script names its data relative to its folder
  posix_spawn_file_actions_adddup2(&files, out[1], 1);
  posix_spawn_file_actions_addopen(&files, 2, "/dev/null", O_WRONLY, 0);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  std::unique_lock lock(g_drawing_mutex);
  const int spawned = g_stopping ? ECANCELED : posix_spawnp(&pid, "gnuplot", &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  ::close(out[1]);
  if (spawned != 0) {
    ::close(out[0]);
    return {{},
            spawned == ECANCELED ? "was not started (the program is ending)"
            : spawned == ENOENT  ? "not installed"
                                 : std::string("could not be started: ") + std::strerror(spawned)};
  }
  g_drawing_pid = pid;
  lock.unlock();
  Drawn d{read_all(out[0]), {}};
  ::close(out[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  lock.lock();
  g_drawing_pid = 0;
  if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0))
    d.why = WIFSIGNALED(status) ? "was stopped by signal " + std::to_string(WTERMSIG(status))
                                : "failed (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
  return d;
}

// The length of the whole PNG at the start of `bytes` (its signature, then chunks of length, type, data and CRC up
// to IEND), or 0 when there is none.
std::size_t png_length(std::string_view bytes) {
  static constexpr std::string_view kSignature("\x89PNG\r\n\x1a\n", 8);
  if (!bytes.starts_with(kSignature)) return 0;
  for (std::size_t at = kSignature.size(); at + 12 <= bytes.size();) {
    std::size_t length = 0;
    for (int i = 0; i < 4; ++i) length = length << 8 | static_cast<unsigned char>(bytes[at + i]);
    const std::size_t end = at + 12 + length;
    if (end > bytes.size()) return 0;
    if (bytes.substr(at + 4, 4) == "IEND") return end;
    at = end;
  }
  return 0;
}

// A PDF ends with %%EOF.
bool whole_pdf(std::string_view figure) {
  return figure.size() > 5 && figure.find("%%EOF", figure.size() > 32 ? figure.size() - 32 : 0) != std::string::npos;
}

// Says why a figure was not drawn (on stderr, as a warning), unless the program is ending.
void warn(const std::filesystem::path& dir, const std::string& name, const std::string& format,
          const std::string& why) {
  {
    std::lock_guard lock(g_drawing_mutex);
    if (g_stopping) return;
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
    std::fprintf(stderr, "warning: gnuplot %s while drawing %s.%s; its script is %s\n", why.c_str(), name.c_str(),
                 format.c_str(), (dir / (name + ".gp")).c_str());
}

// Draws the PNG, then (after a reset, as a fresh gnuplot would) the PDF, in one gnuplot run (each run costs its
// start-up, a good part of a small figure's time), one after the other on its standard output: the PNG's own chunks
// say where it ends. Each is written whole (common/atomic_file.hpp), or not with a warning; the PDF only after a
// whole PNG; with `png_only`, the PNG alone.
void draw(const std::filesystem::path& dir, const std::string& name, bool png_only) {
  const std::string script = name + ".gp";
  std::vector<std::string> args = {"gnuplot", "-e", "format='png'; outfile='-'", script};
  if (!png_only) args.insert(args.end(), {"-e", "reset; format='pdf'", script});
  const Drawn d = run_gnuplot(dir, args);
  const std::string_view bytes = d.figure;
  const std::size_t png = png_length(bytes);
  if (png == 0) return warn(dir, name, "png", d.why.empty() ? "drew no whole figure" : d.why);
  write_file_atomically(dir / (name + ".png"), bytes.substr(0, png));  // a full disk is the command's error
  if (png_only) return;
  if (!d.why.empty() || !whole_pdf(bytes.substr(png)))
    return warn(dir, name, "pdf", d.why.empty() ? "drew no whole figure" : d.why);
  write_file_atomically(dir / (name + ".pdf"), bytes.substr(png));
}
}  // namespace

void plot_figure(const FigureFolder& folder, const std::string& name, const std::string& script, int width, int height,
                 int font_size) {
  const std::filesystem::path& dir = folder.dir;
  std::filesystem::create_directories(dir);
  const int w = width, h = height;
  std::ostringstream gp;
  gp << "# " << name << ".png: gnuplot " << name << ".gp; " << name << ".pdf: gnuplot -e \"format='pdf'\" " << name
     << ".gp\n"
     << "if (!exists('format')) format = 'png'\n"
     << "if (!exists('outfile')) outfile = '" << name << ".' . format\n"
     << "if (format eq 'pdf') {\n  set terminal pdfcairo size " << w / 150.0 << "in," << h / 150.0 << "in font ',"
     << font_size - 2 << "'\n} else {\n"
     << "  set terminal pngcairo size " << w << "," << h << " font '," << font_size << "'\n}\n"
     << "if (outfile eq '-') { set output } else { set output outfile }\n"
     << script;
  write_file_atomically(dir / (name + ".gp"), gp.view());
  draw(dir, name, folder.formats == FigureFormats::Png);
}

void stop_drawing() {
  std::lock_guard lock(g_drawing_mutex);
  g_stopping = true;
  if (g_drawing_pid > 0) kill(g_drawing_pid, SIGKILL);
}

}  // namespace eyeplant
