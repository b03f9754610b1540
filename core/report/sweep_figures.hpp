// A sweep's figures: for every swept parameter one figure, a panel per headline figure against that parameter,
// a line per combination of the other parameters' values.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace eyeplant {

struct SweepFigureCell {
  std::vector<double> params;   // the swept parameters' values, as numbers
  std::vector<double> figures;  // the headlines
};

// DIR/<parameter>.png (and .gp and .dat) per swept parameter.
void write_sweep_figures(const std::filesystem::path& dir, const std::vector<std::string>& swept,
                         const std::vector<std::string>& headlines, const std::vector<SweepFigureCell>& cells);

}  // namespace eyeplant
