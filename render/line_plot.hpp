// A line plot as a PNG, drawn off screen with VTK's charts: axis titles with units, a legend
// beside the plot area (never over the data), several series overlaid (each with its own x),
// optionally a reversed y axis (Cp plots) and a second x axis in other units.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace gustwb::render {

struct Series {
  std::string name;  // the legend entry
  std::vector<double> x, y;
  std::array<unsigned char, 3> colour{0, 0, 0};
  bool markers = false;  // points instead of a line
};

struct LinePlot {
  std::string title;
  std::string x_label, y_label;  // with units: "t [s]", "CL"
  std::vector<Series> series;
  bool reverse_y = false;  // the y axis growing downwards (Cp, as aerodynamicists plot it)
  bool log_x = false, log_y = false;  // logarithmic axes (spectra); non-positive values unshown
  // A second x axis at the top, in other units of the same quantity (t in c/V over t in s):
  // shown when its label is given, at x2 = x2_per_x x.
  std::string x2_label;
  double x2_per_x = 1.0;
  int width = 1000, height = 600;
};

// Where the data went in the image: the pixel columns and rows (row 0 at the top, as in the
// PNG) of the axis ends, and the data ranges the axes show. A data point (x, y) is drawn at
// column x_pixel[0] + (x - x_range[0]) / (x_range[1] - x_range[0]) (x_pixel[1] - x_pixel[0]),
// and the like for rows. On a logarithmic axis the ranges are of log10 of the data.
struct PlotFrame {
  std::array<double, 2> x_pixel{0, 0}, y_pixel{0, 0};
  std::array<double, 2> x_range{0, 1}, y_range{0, 1};
  double column(double x) const {
    return x_pixel[0] + (x - x_range[0]) / (x_range[1] - x_range[0]) * (x_pixel[1] - x_pixel[0]);
  }
  double row(double y) const {
    return y_pixel[0] + (y - y_range[0]) / (y_range[1] - y_range[0]) * (y_pixel[1] - y_pixel[0]);
  }
};

// Draws the plot into `png` (written whole or not at all). Needs a display (HeadlessDisplay).
PlotFrame writeLinePlot(const LinePlot& plot, const std::filesystem::path& png);

// Distinct colours for overlaid series, the first the darkest.
std::array<unsigned char, 3> seriesColour(std::size_t index);

}  // namespace gustwb::render
