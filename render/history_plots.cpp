#include "render/history_plots.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "io/history_table.hpp"
#include "render/line_plot.hpp"

namespace gustwb::render {

namespace {

constexpr const char* kTime = "t [s]";
constexpr const char* kTimeConvective = "t [c/V]";
constexpr const char* kAlpha = "alpha [deg]";

// "dn [g]" -> "dn", "q1 [m]" -> "q1".
std::string symbol(const std::string& column) {
  const auto bracket = column.find(" [");
  return bracket == std::string::npos ? column : column.substr(0, bracket);
}

bool generalized(const std::string& column) {
  return column.size() > 1 && (column[0] == 'q' || column[0] == 'F') &&
         std::isdigit(static_cast<unsigned char>(column[1]));
}

// V / c in 1/s from a history's last row (t [c/V] over t [s]), 0 when it has no time yet.
double convectivePerSecond(const io::HistoryTable& h) {
  if (!h.has(kTime) || !h.has(kTimeConvective) || h.rows() < 2) return 0.0;
  const double t_s = h.column(kTime).back(), t_c = h.column(kTimeConvective).back();
  return t_s > 0.0 ? t_c / t_s : 0.0;
}

// The angle of attack moves (a forced or free pitch, a plunge's induced angle): by more than
// round-off in the history's column.
bool alphaVaries(const io::HistoryTable& h) {
  if (!h.has(kAlpha) || h.rows() < 2) return false;
  const auto a = h.column(kAlpha);
  const auto [lo, hi] = std::minmax_element(a.begin(), a.end());
  return *hi - *lo > 1e-9 * std::max(1.0, std::abs(*hi));
}

// plots/<coefficient>_alpha.png: the coefficient against the angle of attack, each run's loop.
std::optional<std::filesystem::path> writeLoop(const std::vector<io::HistoryTable>& tables,
                                               const std::vector<HistoryRun>& runs,
                                               const std::string& coefficient,
                                               const std::string& case_name,
                                               const std::filesystem::path& folder) {
  LinePlot plot;
  plot.title = fmt::format("{}: {} against alpha", case_name, coefficient);
  plot.x_label = kAlpha;
  plot.y_label = coefficient;
  for (std::size_t r = 0; r < tables.size(); ++r) {
    if (!alphaVaries(tables[r]) || !tables[r].has(coefficient)) continue;
    Series s;
    s.name = runs[r].label;
    s.colour = seriesColour(r);
    const auto a = tables[r].column(kAlpha), y = tables[r].column(coefficient);
    s.x.assign(a.begin(), a.end());
    s.y.assign(y.begin(), y.end());
    plot.series.push_back(std::move(s));
  }
  if (plot.series.empty()) return std::nullopt;
  const auto png = folder / (coefficient + "_alpha.png");
  writeLinePlot(plot, png);
  return png;
}

}  // namespace

std::vector<HistoryRun> findHistories(const std::filesystem::path& run_dir,
                                      const std::string& main_label) {
  std::vector<HistoryRun> runs;
  if (std::filesystem::exists(run_dir / "history.csv"))
    runs.push_back({run_dir / "history.csv", main_label});
  std::vector<HistoryRun> others;
  for (const auto& entry : std::filesystem::directory_iterator(run_dir)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with("history_") && name.ends_with(".csv"))
      others.push_back({entry.path(), name.substr(8, name.size() - 12)});
  }
  std::sort(others.begin(), others.end(),
            [](const HistoryRun& a, const HistoryRun& b) { return a.file < b.file; });
  runs.insert(runs.end(), others.begin(), others.end());
  return runs;
}

std::vector<std::filesystem::path> writeHistoryPlots(const std::vector<HistoryRun>& runs,
                                                     const std::string& case_name,
                                                     const std::filesystem::path& folder) {
  std::vector<io::HistoryTable> tables;
  for (const HistoryRun& run : runs) tables.push_back(io::HistoryTable::read(run.file));
  std::vector<std::filesystem::path> written;
  if (tables.empty()) return written;
  std::filesystem::create_directories(folder);
  const double per_second = convectivePerSecond(tables.front());  // the top axis's scale
  // Every column of any history, in the order they first appear: a rigid run overlaid on a
  // flexible one still shows the flexible one's q_i.
  std::vector<std::string> columns;
  for (const auto& table : tables)
    for (const std::string& column : table.columns())
      if (std::find(columns.begin(), columns.end(), column) == columns.end())
        columns.push_back(column);
  for (const std::string& column : columns) {
    if (column == "step" || column == kTimeConvective || column == kTime || column == "z [c]")
      continue;
    LinePlot plot;
    plot.title = fmt::format("{}: {}", case_name, symbol(column));
    plot.x_label = kTime;
    if (per_second > 0.0) {
      plot.x2_label = kTimeConvective;
      plot.x2_per_x = per_second;
    }
    plot.y_label = column;
    bool nonzero = false;
    for (std::size_t r = 0; r < tables.size(); ++r) {
      // A history of one row (a steady run) has no time to plot against.
      if (!tables[r].has(column) || !tables[r].has(kTime) || tables[r].rows() < 2) continue;
      Series s;
      s.name = runs[r].label;
      s.colour = seriesColour(r);
      const auto t = tables[r].column(kTime);
      const auto y = tables[r].column(column);
      s.x.assign(t.begin(), t.end());
      s.y.assign(y.begin(), y.end());
      nonzero = nonzero || std::any_of(s.y.begin(), s.y.end(), [](double v) { return v != 0.0; });
      plot.series.push_back(std::move(s));
    }
    if (plot.series.empty() || (!nonzero && !generalized(column))) continue;
    const auto png = folder / (symbol(column) + ".png");
    writeLinePlot(plot, png);
    written.push_back(png);
  }
  // The loops of a moving angle of attack (a forced pitch: AGARD CT5's CL and Cm loops).
  for (const char* coefficient : {"CL", "Cm"})
    if (auto png = writeLoop(tables, runs, coefficient, case_name, folder)) written.push_back(*png);
  return written;
}

}  // namespace gustwb::render
