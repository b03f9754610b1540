// Figures drawn by gnuplot (Debian's gnuplot-nox): a script is written beside its PNG and run.
#pragma once

#include <filesystem>
#include <string>

namespace eyeplant {

// Writes DIR/NAME.gp and draws DIR/NAME.png; '@' in the script stands for DIR (with a trailing slash), where
// the script's data files are. A missing gnuplot is a warning on stderr, never an error: the numbers stand alone.
void plot_figure(const std::filesystem::path& dir, const std::string& name, std::string script);

}  // namespace eyeplant
