#include "render/friction_plots.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "io/history_table.hpp"
#include "render/line_plot.hpp"

namespace gustwb::render {

namespace {

double blasius(double re_x) {
  return 0.664 / std::sqrt(re_x);
}

double whiteChristoph(double re_x) {
  const double l = std::log(0.056 * re_x);
  return 0.42 / (l * l);
}

}  // namespace

std::optional<std::filesystem::path> writeFrictionPlot(const std::filesystem::path& run_dir,
                                                       const std::string& case_name,
                                                       double reynolds_per_chord) {
  const auto file = run_dir / "surface.csv";
  if (!std::filesystem::exists(file)) return std::nullopt;
  const io::HistoryTable surface = io::HistoryTable::read(file);
  if (!surface.has("cf_x") || !surface.has("x [c]")) return std::nullopt;
  const auto x = surface.column("x [c]"), cf = surface.column("cf_x");
  // The plate's faces by x (the upper surface of a one-sided plate: each x once).
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  Series computed;
  computed.name = "gustwb";
  computed.colour = seriesColour(0);
  computed.markers = true;
  for (std::size_t n : order)
    if (x[n] > 0.0 && cf[n] > 0.0) {
      computed.x.push_back(reynolds_per_chord * x[n]);
      computed.y.push_back(cf[n]);
    }
  if (computed.x.empty()) return std::nullopt;
  Series laminar, turbulent;
  laminar.name = "Blasius 0.664 / sqrt(Re_x)";
  turbulent.name = "White-Christoph 0.42 / ln^2(0.056 Re_x)";
  laminar.colour = seriesColour(1);
  turbulent.colour = seriesColour(2);
  // From the first face to the trailing edge, 100 points a decade apart evenly in log Re_x
  // (the turbulent law from Re_x = 1e3 on, where its logarithm is well above zero).
  const double lo = computed.x.front(), hi = reynolds_per_chord;
  for (int k = 0; k <= 100; ++k) {
    const double re_x = lo * std::pow(hi / lo, k / 100.0);
    laminar.x.push_back(re_x);
    laminar.y.push_back(blasius(re_x));
    if (re_x >= 1e3) {
      turbulent.x.push_back(re_x);
      turbulent.y.push_back(whiteChristoph(re_x));
    }
  }
  LinePlot plot;
  plot.title = fmt::format("{}: skin friction, Re_c = {:.3g}", case_name, reynolds_per_chord);
  plot.x_label = "Re_x [-]";
  plot.y_label = "cf [-]";
  plot.log_x = plot.log_y = true;
  plot.series.push_back(std::move(computed));
  plot.series.push_back(std::move(laminar));
  if (!turbulent.x.empty()) plot.series.push_back(std::move(turbulent));
  std::filesystem::create_directories(run_dir / "plots");
  const auto png = run_dir / "plots" / "cf.png";
  writeLinePlot(plot, png);
  return png;
}

}  // namespace gustwb::render
