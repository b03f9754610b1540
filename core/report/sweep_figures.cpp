#include "eyeplant/report/sweep_figures.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "eyeplant/common/atomic_file.hpp"
#include "eyeplant/report/gnuplot.hpp"

namespace eyeplant {

namespace {
std::string file_name(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '_';
  return s;
}

// A name as a gnuplot single-quoted string, shown as written: the plot sets noenhanced text, so that _N is no
// subscript, and a quote is doubled.
std::string title(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}
}  // namespace

void write_sweep_figures(const std::filesystem::path& dir, const std::vector<std::string>& swept,
                         const std::vector<std::string>& headlines, const std::vector<SweepFigureCell>& cells) {
  if (swept.empty() || headlines.empty() || cells.empty()) return;
  std::filesystem::create_directories(dir);
  for (std::size_t p = 0; p < swept.size(); ++p) {
    // a line per combination of the other parameters' values
    std::map<std::vector<double>, std::vector<const SweepFigureCell*>> lines;
    for (const SweepFigureCell& c : cells) {
      std::vector<double> others;
      for (std::size_t q = 0; q < swept.size(); ++q)
        if (q != p) others.push_back(c.params[q]);
      lines[others].push_back(&c);
    }
    const std::string name = file_name(swept[p]);
    std::vector<std::string> labels;
    {
      std::ostringstream dat;
      for (auto& [others, members] : lines) {
        std::sort(members.begin(), members.end(),
                  [&](const auto* a, const auto* b) { return a->params[p] < b->params[p]; });
        std::ostringstream label;
        for (std::size_t q = 0, k = 0; q < swept.size(); ++q)
          if (q != p) {
            label << (k ? ", " : "") << swept[q] << " = " << others[k];
            ++k;
          }
        labels.push_back(label.str().empty() ? "cells" : label.str());
        for (const SweepFigureCell* c : members) {
          dat << c->params[p];
          for (double f : c->figures) dat << " " << (std::isfinite(f) ? std::to_string(f) : "NaN");
          dat << "\n";
        }
        dat << "\n\n";
      }
      write_file_atomically(dir / (name + ".dat"), dat.view());
    }
    const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(headlines.size()))));
    const int rows = static_cast<int>((headlines.size() + cols - 1) / cols);
    std::ostringstream gp;
    gp << "set termoption noenhanced\nset multiplot layout " << rows << "," << cols << " title "
       << title("against " + swept[p]) << "\nset key font ',7' top left\n"
       << "set xlabel " << title(swept[p]) << "\n";
    for (std::size_t h = 0; h < headlines.size(); ++h) {
      gp << "set title " << title(headlines[h]) << "\nplot ";
      for (std::size_t g = 0; g < labels.size(); ++g)
        gp << (g ? ", " : "") << "'" << name << ".dat' index " << g << " u 1:" << h + 2 << " w lp pt 7 t "
           << title(h == 0 ? labels[g] : "");
      gp << "\n";
    }
    gp << "unset multiplot\n";
    plot_figure(dir, name, gp.str(), 360 * cols, 280 * rows, 9);
  }
}

}  // namespace eyeplant
