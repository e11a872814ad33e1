// The line plot: a known sine history lands where the axes say it should; a steady run's
// convergence.csv becomes its convergence plots.
#include <cmath>
#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>

#include <fstream>

#include "render/convergence_plots.hpp"
#include "render/headless_display.hpp"
#include "render/line_plot.hpp"
#include "render_test_support.hpp"

namespace gustwb::render {
namespace {

TEST(LinePlot, SineCurveIsWhereTheAxesSay) {
  const auto dir = scratchFolder("line_plot");
  LinePlot plot;
  plot.title = "sine";
  plot.x_label = "t [s]";
  plot.y_label = "y [m]";
  Series s;
  s.name = "sin t";
  s.colour = {200, 0, 0};
  for (int n = 0; n <= 400; ++n) {
    const double t = 2.0 * std::numbers::pi * n / 400.0;
    s.x.push_back(t);
    s.y.push_back(std::sin(t));
  }
  plot.series.push_back(s);
  const auto png = dir / "sine.png";
  const PlotFrame frame = writeLinePlot(plot, png);
  const Image image = readPng(png);
  ASSERT_EQ(image.width, plot.width);
  ASSERT_EQ(image.height, plot.height);
  // On the curve (within 3 pixels of where the frame puts it): red.
  for (double t : {0.5, 1.5, 2.5, 4.0, 5.5}) {
    const double col = frame.column(t), row = frame.row(std::sin(t));
    EXPECT_TRUE(nearColour(image, col, row, {200, 0, 0}, 3))
        << "t = " << t << " at (" << col << ", " << row << ")";
    // Half the axis height away from the curve: no red.
    const double away = frame.row(std::sin(t) > 0 ? std::sin(t) - 1.0 : std::sin(t) + 1.0);
    EXPECT_FALSE(nearColour(image, col, away, {200, 0, 0}, 3)) << "t = " << t;
  }
}

TEST(ConvergencePlots, ASteadyRunsResidualAndLoadsArePlottedAgainstTheCycle) {
  const auto dir = scratchFolder("convergence_plots");
  {
    std::ofstream csv(dir / "convergence.csv");
    csv << "iteration,residual [rho],CL,CD,Cm\n";
    for (int n = 1; n <= 200; ++n)
      csv << n << "," << std::pow(10.0, -0.05 * n) << "," << 0.3 * (1.0 - std::exp(-0.05 * n))
          << "," << 0.02 << "," << -0.1 << "\n";
  }
  const auto written = writeConvergencePlots(dir, "steady");
  ASSERT_EQ(written.size(), 4u);
  for (const char* name : {"convergence_residual.png", "convergence_CL.png", "convergence_CD.png",
                           "convergence_Cm.png"}) {
    const Image image = readPng(dir / "plots" / name);
    EXPECT_EQ(image.width, 1000) << name;
    EXPECT_GT(distinctColours(image, 0, 0, image.width, image.height), 10u) << name;
  }
  // A run without a steady solution has none.
  std::filesystem::remove(dir / "convergence.csv");
  EXPECT_TRUE(writeConvergencePlots(dir, "steady").empty());
}

}  // namespace
}  // namespace gustwb::render
