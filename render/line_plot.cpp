#include "render/line_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include "gustwb/error.hpp"
#include "render/png_output.hpp"

namespace gustwb::render {

namespace {

// The data range of the series along x or y, widened by 4 % (and around a constant); on a
// logarithmic axis of the positive values, widened by a factor of 1.2.
std::array<double, 2> range(const std::vector<Series>& series, bool along_x, bool log) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Series& s : series)
    for (double v : along_x ? s.x : s.y)
      if (std::isfinite(v) && (!log || v > 0.0)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  if (!std::isfinite(lo)) return {log ? 0.1 : 0.0, 1.0};
  if (log) {
    if (hi == lo) hi = 10.0 * lo;
    // Six decades below the top at most: a spectrum's leakage beyond its band is not news.
    return along_x ? std::array<double, 2>{lo, hi}
                   : std::array<double, 2>{std::max(lo, 1e-6 * hi) / 1.2, hi * 1.2};
  }
  if (along_x) {
    if (hi == lo) hi = lo + 1.0;
    return {lo, hi};
  }
  double pad = 0.04 * (hi - lo);
  if (pad == 0.0) pad = std::max(1e-12, 0.04 * std::abs(hi) + (hi == 0.0 ? 1.0 : 0.0));
  return {lo - pad, hi + pad};
}

}  // namespace

std::array<unsigned char, 3> seriesColour(std::size_t index) {
  static constexpr std::array<std::array<unsigned char, 3>, 6> kColours = {
      {{31, 70, 160}, {214, 96, 20}, {40, 150, 60}, {170, 40, 40}, {120, 70, 160}, {90, 90, 90}}};
  return kColours[index % kColours.size()];
}

PlotFrame writeLinePlot(const LinePlot& plot, const std::filesystem::path& png) {
  if (plot.series.empty())
    throw Error(fmt::format("{}: a plot needs at least one series", png.string()));
  vtkNew<vtkContextView> view;
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  vtkRenderWindow* window = view->GetRenderWindow();
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(plot.width, plot.height);

  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(plot.title);
  chart->GetTitleProperties()->SetFontSize(18);
  chart->SetShowLegend(plot.series.size() > 1 || !plot.series.front().name.empty());
  // Outside the plot area: the chart narrows its axes to make room (issue 21: legends over the
  // data).
  chart->GetLegend()->SetInline(false);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  chart->GetLegend()->GetLabelProperties()->SetFontSize(14);

  std::vector<vtkSmartPointer<vtkTable>> tables;
  for (const Series& s : plot.series) {
    if (s.x.size() != s.y.size())
      throw Error(fmt::format("{}: series '{}' has {} x and {} y values", png.string(), s.name,
                              s.x.size(), s.y.size()));
    auto table = vtkSmartPointer<vtkTable>::New();
    vtkNew<vtkDoubleArray> x, y;
    x->SetName(plot.x_label.c_str());
    y->SetName(s.name.empty() ? plot.y_label.c_str() : s.name.c_str());
    // A logarithmic axis shows only the positive values.
    for (std::size_t n = 0; n < s.x.size(); ++n)
      if ((!plot.log_x || s.x[n] > 0.0) && (!plot.log_y || s.y[n] > 0.0)) {
        x->InsertNextValue(s.x[n]);
        y->InsertNextValue(s.y[n]);
      }
    table->AddColumn(x);
    table->AddColumn(y);
    tables.push_back(table);
    vtkPlot* line = chart->AddPlot(s.markers ? vtkChart::POINTS : vtkChart::LINE);
    line->SetInputData(table, 0, 1);
    line->SetColor(s.colour[0], s.colour[1], s.colour[2], 255);
    line->SetWidth(2.0);
    if (s.markers)
      if (auto* points = vtkPlotPoints::SafeDownCast(line))
        points->SetMarkerStyle(vtkPlotPoints::CIRCLE);
  }
  const auto xr = range(plot.series, true, plot.log_x);
  const auto yr = range(plot.series, false, plot.log_y);
  vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
  vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
  bottom->SetTitle(plot.x_label);
  left->SetTitle(plot.y_label);
  for (vtkAxis* axis : {bottom, left}) {
    axis->GetTitleProperties()->SetFontSize(16);
    axis->GetLabelProperties()->SetFontSize(14);
    axis->SetBehavior(vtkAxis::FIXED);
  }
  // A logarithmic axis takes its range in data units (SetUnscaledRange), a linear one in its own.
  bottom->SetLogScale(plot.log_x);
  left->SetLogScale(plot.log_y);
  if (plot.log_x)
    bottom->SetUnscaledRange(xr[0], xr[1]);
  else
    bottom->SetRange(xr[0], xr[1]);
  const std::array<double, 2> y_ends = plot.reverse_y ? std::array<double, 2>{yr[1], yr[0]} : yr;
  if (plot.log_y)
    left->SetUnscaledRange(y_ends[0], y_ends[1]);
  else
    left->SetRange(y_ends[0], y_ends[1]);
  // The chart shows only the axes its plots use unless told which (AutoAxes off).
  chart->SetAutoAxes(false);
  chart->GetAxis(vtkAxis::RIGHT)->SetVisible(false);
  chart->GetAxis(vtkAxis::TOP)->SetVisible(false);
  if (!plot.x2_label.empty() && !plot.log_x) {
    vtkAxis* top = chart->GetAxis(vtkAxis::TOP);
    top->SetVisible(true);
    top->SetTitle(plot.x2_label);
    top->GetTitleProperties()->SetFontSize(16);
    top->GetLabelProperties()->SetFontSize(14);
    top->SetBehavior(vtkAxis::FIXED);
    top->SetRange(plot.x2_per_x * xr[0], plot.x2_per_x * xr[1]);
  }
  window->Render();
  writeWindowPng(window, png);

  // The axes' ends in scene coordinates (origin at the bottom left), to image rows.
  PlotFrame frame;
  frame.x_pixel = {bottom->GetPoint1()[0], bottom->GetPoint2()[0]};
  frame.x_range = {bottom->GetMinimum(), bottom->GetMaximum()};
  const double h = plot.height;
  frame.y_pixel = {h - 1.0 - left->GetPoint1()[1], h - 1.0 - left->GetPoint2()[1]};
  frame.y_range = {left->GetMinimum(), left->GetMaximum()};
  return frame;
}

}  // namespace gustwb::render
