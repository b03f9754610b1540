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
  const int w = width, h = height;
  std::ofstream(dir / (name + ".gp")) << "# " << name << ".png: gnuplot " << name << ".gp; " << name << ".pdf: gnuplot -e \"format='pdf'\" "
                                      << name << ".gp\n"
                                      << "if (!exists('format')) format = 'png'\n"
                                      << "if (format eq 'pdf') {\n  set terminal pdfcairo size " << w / 150.0 << "in," << h / 150.0
                                      << "in font '," << font_size - 2 << "'\n  set output '" << name << ".pdf'\n} else {\n"
                                      << "  set terminal pngcairo size " << w << "," << h << " font '," << font_size << "'\n  set output '" << name
                                      << ".png'\n}\n"
                                      << script;
  // one cd for both: a relative folder (--out DIR) is relative to where the program runs, not to itself
  const std::string cmd = "cd " + quoted(dir.string()) + " && gnuplot " + quoted(name + ".gp") + " > /dev/null 2>&1 && gnuplot -e \"format='pdf'\" " +
                          quoted(name + ".gp") + " > /dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "warning: gnuplot could not draw %s (is gnuplot installed?)\n", name.c_str());
}

}  // namespace eyeplant
