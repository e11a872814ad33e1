#include "render/convergence_plots.hpp"

#include <cmath>

#include <fmt/format.h>

#include "io/history_table.hpp"
#include "render/line_plot.hpp"

namespace gustwb::render {

std::vector<std::filesystem::path> writeConvergencePlots(const std::filesystem::path& run_dir,
                                                         const std::string& case_name) {
  std::vector<std::filesystem::path> written;
  const auto file = run_dir / "convergence.csv";
  if (!std::filesystem::exists(file)) return written;
  const io::HistoryTable table = io::HistoryTable::read(file);
  if (table.rows() < 2 || !table.has("iteration")) return written;
  const auto iteration = table.column("iteration");
  const auto folder = run_dir / "plots";
  std::filesystem::create_directories(folder);
  for (const std::string& column : table.columns()) {
    if (column == "iteration") continue;
    const bool residual = column.rfind("residual", 0) == 0;
    const std::string symbol = residual ? "residual" : column;
    LinePlot plot;
    plot.title = fmt::format("{}: steady convergence, {}", case_name, symbol);
    plot.x_label = "multigrid cycle";
    plot.y_label = residual ? "log10 " + column : column;
    Series s;
    s.name = symbol;
    s.colour = seriesColour(0);
    const auto y = table.column(column);
    for (std::size_t r = 0; r < y.size(); ++r) {
      if (residual && !(y[r] > 0.0)) continue;
      s.x.push_back(iteration[r]);
      s.y.push_back(residual ? std::log10(y[r]) : y[r]);
    }
    if (s.x.size() < 2) continue;
    plot.series.push_back(std::move(s));
    const auto png = folder / ("convergence_" + symbol + ".png");
    writeLinePlot(plot, png);
    written.push_back(png);
  }
  return written;
}

}  // namespace gustwb::render
