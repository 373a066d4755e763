// PNG pictures through gnuplot (Debian's gnuplot-nox, pngcairo terminal): the one
// plotting tool of the project. Data and script go to a temporary directory; the PNG
// is written to a temporary name and renamed into place.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace suspension::plot {

struct Series {
  std::string title;
  std::vector<double> x, y;
  std::vector<double> y_error;  // optional: error bars (same length as y)
  std::string style = "lines";  // gnuplot style: "lines", "points", "linespoints", "yerrorbars"
  std::string extra;            // extra gnuplot 'with' options, e.g. "lw 2 dt 2"
};

struct Figure {
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  std::vector<Series> series;
  int width = 900, height = 600;
  std::string x_range, y_range;  // gnuplot ranges like "[0:0.6]"; empty = auto
  std::string extra_commands;    // raw gnuplot lines added before plot
};


// True when a `gnuplot` with the pngcairo terminal can be run.
bool available();
// Draw the figure to `png`. Throws suspension::Error when gnuplot is missing or fails.
void to_png(const Figure& figure, const std::filesystem::path& png);
// Several figures stacked vertically or in a grid in one PNG (rows x cols panels).
void to_png(const std::vector<Figure>& panels, int rows, int cols, const std::filesystem::path& png);

}  // namespace suspension::plot
