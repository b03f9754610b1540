#include "io/gnuplot.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace eyeplant {

void plot_figure(const std::filesystem::path& dir, const std::string& name, std::string script) {
  std::filesystem::create_directories(dir);
  const std::string data = (dir / "").string();
  for (std::size_t at = script.find('@'); at != std::string::npos; at = script.find('@', at + data.size())) script.replace(at, 1, data);
  const std::filesystem::path gp = dir / (name + ".gp");
  std::ofstream(gp) << "set terminal pngcairo size 900,700 font ',11'\nset output '" << (dir / (name + ".png")).string() << "'\n" << script;
  const std::string cmd = "gnuplot '" + gp.string() + "' > /dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "warning: gnuplot could not draw %s (is gnuplot installed?)\n", name.c_str());
}

}  // namespace eyeplant
