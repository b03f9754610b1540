#include "report/gnuplot.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace eyeplant {

namespace {
// The shell's single-quoted form of a path.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

void plot_figure(const std::filesystem::path& dir, const std::string& name, const std::string& script, int width, int height, int font_size) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir / (name + ".gp")) << "set terminal pngcairo size " << width << "," << height << " font '," << font_size << "'\nset output '"
                                      << name << ".png'\n"
                                      << script;
  const std::string cmd = "cd " + quoted(dir.string()) + " && gnuplot " + quoted(name + ".gp") + " > /dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "warning: gnuplot could not draw %s (is gnuplot installed?)\n", name.c_str());
}

}  // namespace eyeplant
