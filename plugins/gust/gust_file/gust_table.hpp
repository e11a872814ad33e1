// A gridded gust field from a file: a CSV table of the velocity at points x (along the flight
// path) and optionally y (along the span), as a turbulence box or a measured gust comes.
//
//   # comments and blank lines are skipped
//   x,y,w            <- the header: x; optionally y; any of u, v, w (the rest are zero)
//   0,-10,0.0
//   0.5,-10,0.3
//   ...
//
// The points form a tensor grid: nx values of x (increasing) for each of ny values of y
// (increasing), in any row order, each pair once. Values are in the file's units (the plugin
// scales them). Every fault is a gustwb::Error naming the file and its line.
#pragma once

#include <array>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace gustwb::gust_file {

struct GustTable {
  std::vector<double> x, y;  // the grid's lines, increasing (y: one value 0 without a y column)
  // Components u, v, w at (x_i, y_j): values[c][j * x.size() + i]; empty for a component the
  // file does not have.
  std::array<std::vector<double>, 3> values;
};

// Throws gustwb::Error for an unreadable file or table; at most max_points rows.
GustTable readGustTable(const std::filesystem::path& file, std::size_t max_points);
// The same from a stream, its errors naming `name` (the fuzz target's entry).
GustTable parseGustTable(std::istream& in, const std::string& name, std::size_t max_points);

}  // namespace gustwb::gust_file
