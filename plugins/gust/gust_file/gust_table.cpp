#include "gust_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <map>
#include <string>

#include <fmt/format.h>

#include "gustwb/error.hpp"

namespace gustwb::gust_file {
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string::npos ? comma : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

}  // namespace

GustTable readGustTable(const std::filesystem::path& file, std::size_t max_points) {
  std::ifstream in(file);
  if (!in)
    throw Error(fmt::format("{}: cannot be read (no such file, or not readable)", file.string()));
  return parseGustTable(in, file.string(), max_points);
}

GustTable parseGustTable(std::istream& in, const std::string& name, std::size_t max_points) {
  std::string line;
  long number = 0;
  std::vector<std::string> header;
  int col_x = -1, col_y = -1;
  std::array<int, 3> col_c{-1, -1, -1};
  static const std::array<const char*, 3> kComponents{"u", "v", "w"};
  struct Row {
    double x, y;
    std::array<double, 3> c;
    long line;
  };
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto cells = split(t);
    if (header.empty()) {
      header = cells;
      for (std::size_t k = 0; k < cells.size(); ++k) {
        int* slot = nullptr;
        if (cells[k] == "x") slot = &col_x;
        if (cells[k] == "y") slot = &col_y;
        for (int c = 0; c < 3; ++c)
          if (cells[k] == kComponents[std::size_t(c)]) slot = &col_c[std::size_t(c)];
        if (!slot)
          throw Error(
              fmt::format("{}:{}: expected a header of x, y, u, v, w (x and one of u, v, w "
                          "at least), found the column '{}'",
                          name, number, cells[k]));
        if (*slot >= 0)
          throw Error(fmt::format("{}:{}: the column '{}' is there twice", name, number, cells[k]));
        *slot = int(k);
      }
      if (col_x < 0 || (col_c[0] < 0 && col_c[1] < 0 && col_c[2] < 0))
        throw Error(
            fmt::format("{}:{}: expected a header with x and at least one of u, v, w, found '{}'",
                        name, number, t));
      continue;
    }
    if (cells.size() != header.size())
      throw Error(fmt::format("{}:{}: expected {} values (as the header), found {}", name, number,
                              header.size(), cells.size()));
    std::vector<double> v(cells.size());
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const char* b = cells[k].data();
      const char* e = b + cells[k].size();
      const auto [p, ec] = std::from_chars(b, e, v[k]);
      if (ec != std::errc() || p != e || !std::isfinite(v[k]))
        throw Error(fmt::format("{}:{}: expected a finite number in column '{}', found '{}'", name,
                                number, header[k], cells[k]));
    }
    if (rows.size() >= max_points)
      throw Error(fmt::format("{}:{}: more than {} points, the most a gust table may have", name,
                              number, max_points));
    Row r{v[std::size_t(col_x)], col_y >= 0 ? v[std::size_t(col_y)] : 0.0, {0, 0, 0}, number};
    for (int c = 0; c < 3; ++c)
      if (col_c[std::size_t(c)] >= 0) r.c[std::size_t(c)] = v[std::size_t(col_c[std::size_t(c)])];
    rows.push_back(r);
  }
  if (header.empty()) throw Error(fmt::format("{}: no header and no data", name));
  GustTable table;
  for (const Row& r : rows) {
    table.x.push_back(r.x);
    table.y.push_back(r.y);
  }
  for (auto* axis : {&table.x, &table.y}) {
    std::sort(axis->begin(), axis->end());
    axis->erase(std::unique(axis->begin(), axis->end()), axis->end());
  }
  const std::size_t nx = table.x.size(), ny = table.y.size();
  if (nx < 2) throw Error(fmt::format("{}: expected at least two values of x, found {}", name, nx));
  if (rows.size() != nx * ny)
    throw Error(
        fmt::format("{}: expected a grid of {} x by {} y values ({} points), found {} "
                    "points: some (x, y) are missing or there twice",
                    name, nx, ny, nx * ny, rows.size()));
  std::vector<long> seen(nx * ny, 0);
  for (int c = 0; c < 3; ++c)
    if (col_c[std::size_t(c)] >= 0) table.values[std::size_t(c)].assign(nx * ny, 0.0);
  for (const Row& r : rows) {
    const auto i =
        std::size_t(std::lower_bound(table.x.begin(), table.x.end(), r.x) - table.x.begin());
    const auto j =
        std::size_t(std::lower_bound(table.y.begin(), table.y.end(), r.y) - table.y.begin());
    long& first = seen[j * nx + i];
    if (first)
      throw Error(fmt::format("{}:{}: the point x = {}, y = {} is there twice (first at line {})",
                              name, r.line, r.x, r.y, first));
    first = r.line;
    for (int c = 0; c < 3; ++c)
      if (!table.values[std::size_t(c)].empty())
        table.values[std::size_t(c)][j * nx + i] = r.c[std::size_t(c)];
  }
  return table;
}

}  // namespace gustwb::gust_file
