// The line plot: a known sine history lands where the axes say it should, the legend leaves the
// data visible; a steady run's convergence.csv becomes its convergence plots, a pitching run's
// history its CL and Cm loops.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include <fstream>

#include "render/convergence_plots.hpp"
#include "render/friction_plots.hpp"
#include "render/headless_display.hpp"
#include "render/history_plots.hpp"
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

// The legend sits beside the plot area: a curve that ends in the top right corner, where an
// inline legend would be drawn, is visible there; with a second x axis (t in c/V) a dark axis line
// runs along the plot area's top, which without one holds no dark pixel.
TEST(LinePlot, TheLegendLeavesTheDataVisibleAndASecondAxisIsDrawnAtTheTop) {
  const auto dir = scratchFolder("line_plot_legend");
  LinePlot plot;
  plot.title = "ramp";
  plot.x_label = "t [s]";
  plot.y_label = "CL";
  for (int r = 0; r < 3; ++r) {
    Series s;
    s.name = "a long legend entry, run " + std::to_string(r);
    s.colour = r == 0 ? std::array<unsigned char, 3>{200, 0, 0} : seriesColour(r);
    for (int n = 0; n <= 100; ++n) {
      s.x.push_back(0.01 * n);
      s.y.push_back(0.01 * n * (1.0 - 0.3 * r));
    }
    plot.series.push_back(s);
  }
  const PlotFrame plain = writeLinePlot(plot, dir / "plain.png");
  const Image image = readPng(dir / "plain.png");
  for (double t : {0.9, 0.95, 0.99})
    EXPECT_TRUE(nearColour(image, plain.column(t), plain.row(t), {200, 0, 0}, 3)) << "t = " << t;
  const double middle = 0.5 * (plain.x_pixel[0] + plain.x_pixel[1]);
  const double top = std::min(plain.y_pixel[0], plain.y_pixel[1]);
  EXPECT_FALSE(nearColour(image, middle, top - 1.0, {0, 0, 0}, 1));

  plot.x2_label = "t [c/V]";
  plot.x2_per_x = 250.0;
  const PlotFrame framed = writeLinePlot(plot, dir / "two_axes.png");
  const Image two = readPng(dir / "two_axes.png");
  const double top2 = std::min(framed.y_pixel[0], framed.y_pixel[1]);
  EXPECT_TRUE(nearColour(two, 0.5 * (framed.x_pixel[0] + framed.x_pixel[1]), top2, {0, 0, 0}, 1));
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

// A forced pitch's history (alpha [deg] varying) gets its CL and Cm loops; a history at a fixed
// angle (a gust on a fixed section) gets none.
TEST(HistoryPlots, AMovingAngleOfAttackGetsItsLoopsAndAFixedOneNone) {
  const auto dir = scratchFolder("history_loops");
  auto write = [&](const std::filesystem::path& csv, double amplitude_deg) {
    std::ofstream out(csv);
    out << "step,t [c/V],t [s],CL,CD,Cm,alpha [deg]\n";
    for (int n = 0; n <= 100; ++n) {
      const double t = 0.386 * n, phase = 0.1628 * t;  // 2 k t with k = 0.0814
      const double alpha = 0.016 + amplitude_deg * std::sin(phase);
      out << n << "," << t << "," << t / 256.0 << "," << 0.11 * alpha + 0.01 * std::cos(phase)
          << ",0.01," << -0.01 * std::sin(phase + 0.3) << "," << alpha << "\n";
    }
  };
  write(dir / "history.csv", 2.51);
  const auto written = writeHistoryPlots(findHistories(dir, "cfd"), "ct5", dir / "plots");
  for (const char* name : {"CL_alpha.png", "Cm_alpha.png"}) {
    EXPECT_NE(std::find(written.begin(), written.end(), dir / "plots" / name), written.end())
        << name;
    const Image image = readPng(dir / "plots" / name);
    EXPECT_GT(distinctColours(image, 0, 0, image.width, image.height), 10u) << name;
  }
  std::filesystem::remove_all(dir / "plots");
  write(dir / "history.csv", 0.0);
  const auto fixed = writeHistoryPlots(findHistories(dir, "cfd"), "gust", dir / "plots");
  EXPECT_FALSE(fixed.empty());
  EXPECT_FALSE(std::filesystem::exists(dir / "plots" / "CL_alpha.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "plots" / "Cm_alpha.png"));
}

// A flat plate's cf (here Blasius' own, at Re_c 1e5) is drawn against Re_x with both
// correlations; an inviscid surface.csv (no cf_x) and a run without one get no plot.
TEST(FrictionPlot, AFlatPlatesSkinFrictionIsDrawnAndAnInviscidRunHasNone) {
  const auto dir = scratchFolder("friction_plot");
  EXPECT_FALSE(writeFrictionPlot(dir, "plate", 1e5));
  {
    std::ofstream csv(dir / "surface.csv");
    csv << "x [c],y [c],z [c],Cp,Mach\n0.5,0,0,0.01,0.2\n";
  }
  EXPECT_FALSE(writeFrictionPlot(dir, "plate", 1e5));
  {
    std::ofstream csv(dir / "surface.csv");
    csv << "x [c],y [c],z [c],Cp,Mach,cf_x,cf_z\n";
    for (int n = 0; n < 64; ++n) {
      const double x = (n + 0.5) / 64.0;
      csv << x << ",0,0,0," << 0.2 << "," << 0.664 / std::sqrt(1e5 * x) << ",0\n";
    }
  }
  const auto png = writeFrictionPlot(dir, "plate", 1e5);
  ASSERT_TRUE(png);
  EXPECT_EQ(*png, dir / "plots" / "cf.png");
  const Image image = readPng(*png);
  EXPECT_GT(distinctColours(image, 0, 0, image.width, image.height), 10u);
}

}  // namespace
}  // namespace gustwb::render
