// Figures drawn by gnuplot (Debian's gnuplot-nox): a script is written beside its PNG and run in that folder,
// so that the script names its data by paths relative to itself and can be run again anywhere the folder goes.
#pragma once

#include <filesystem>
#include <string>

namespace eyeplant {

// Which files a figure is drawn as: PNG and PDF, or the PNG alone (`--figures png`: a PDF of many points, a vector
// path each, costs several times its PNG).
enum class FigureFormats { PngAndPdf, Png };

// A folder of figures and the formats they are drawn in.
struct FigureFolder {
  FigureFolder(std::filesystem::path d, FigureFormats f = FigureFormats::PngAndPdf) : dir(std::move(d)), formats(f) {}
  std::filesystem::path dir;
  FigureFormats formats;
};

// Writes DIR/NAME.gp and draws DIR/NAME.png and, unless the folder's formats are PNG alone, DIR/NAME.pdf (the
// script's `format` variable), running gnuplot in DIR: the script's data files are named relative to DIR. gnuplot draws
// on a pipe and the figure is written whole or not at all (common/atomic_file.hpp). A missing or failing gnuplot is a
// warning on stderr, never an error: the numbers stand alone; a figure or script that cannot be written (a full disk)
// throws WriteError.
void plot_figure(const FigureFolder& folder, const std::string& name, const std::string& script, int width = 900,
                 int height = 700, int font_size = 11);
// Ends the gnuplot drawing now (another thread's plot_figure), if any, and draws nothing more: what an interrupted
// program calls before it exits (nothing half drawn is ever on disk).
void stop_drawing();

}  // namespace eyeplant
