#pragma once
// PNG plots of a driver's CSV output, drawn by tools/plot.py (matplotlib;
// installed as share/libopt/plot.py next to the installed drivers).
// Plotting is best effort: a machine without python3-matplotlib still gets
// its JSON and CSV results, and the caller is told why no plot was drawn.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace driver {

struct PlotPanel {
  std::string csv;                 // file name inside the output directory
  std::string x;                   // column for the abscissa
  std::vector<std::string> y;      // columns drawn on this panel
  std::string title, xlabel, ylabel;
  bool logy = false;
};

struct PlotFigure {
  std::string png;                 // file name inside the output directory
  std::string title;
  int columns = 1;
  std::vector<PlotPanel> panels;
};

// Draws every figure into `directory`. Returns an empty string on success,
// else a message saying why plots were not drawn.
std::string render_plots(const std::string& directory, const std::vector<PlotFigure>& figures);

}  // namespace driver
