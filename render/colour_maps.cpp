#include "render/colour_maps.hpp"

#include <cmath>

#include <vtkColorTransferFunction.h>
#include <vtkNew.h>

namespace gustwb::render {

vtkSmartPointer<vtkLookupTable> lookupTable(std::array<double, 2> range, ColourMap map) {
  vtkNew<vtkColorTransferFunction> colours;
  if (map == ColourMap::CoolToWarm) {
    colours->SetColorSpaceToDiverging();
    colours->AddRGBPoint(0.0, 0.231373, 0.298039, 0.752941);
    colours->AddRGBPoint(0.5, 0.865003, 0.865003, 0.865003);
    colours->AddRGBPoint(1.0, 0.705882, 0.0156863, 0.14902);
  } else {
    colours->SetColorSpaceToLab();
    colours->AddRGBPoint(0.0, 0.267004, 0.004874, 0.329415);   // entry 0
    colours->AddRGBPoint(0.25, 0.229739, 0.322361, 0.545706);  // 64
    colours->AddRGBPoint(0.5, 0.127568, 0.566949, 0.550556);   // 128
    colours->AddRGBPoint(0.75, 0.369214, 0.788888, 0.382914);  // 192
    colours->AddRGBPoint(1.0, 0.993248, 0.906157, 0.143936);   // 255
  }
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  const int n = 256;
  lut->SetNumberOfTableValues(n);
  for (int k = 0; k < n; ++k) {
    double rgb[3];
    colours->GetColor(double(k) / double(n - 1), rgb);
    lut->SetTableValue(k, rgb[0], rgb[1], rgb[2], 1.0);
  }
  lut->SetRange(range[0], range[1]);
  return lut;
}

std::vector<double> roundTicks(std::array<double, 2> range) {
  const double span = range[1] - range[0];
  if (!(span > 0.0) || !std::isfinite(span)) return {range[0]};
  auto ticksOf = [&](double step) {
    std::vector<double> ticks;
    const double tol = 1e-9 * step;
    for (double n = std::ceil((range[0] - tol) / step); n * step <= range[1] + tol; n += 1.0)
      ticks.push_back(std::abs(n) < 0.5 ? 0.0 : n * step);  // no "-0"
    return ticks;
  };
  // The 1, 2 or 5 x 10^n steps from small to large: the first that gives at most 6 intervals,
  // or the one before it when that leaves fewer than 3 ticks inside the range (0.02 to 1.4 by
  // 0.5 has two; by 0.2, seven).
  const double decade = std::pow(10.0, std::floor(std::log10(span / 6.0)));
  const double steps[] = {0.5 * decade, decade, 2.0 * decade, 5.0 * decade, 10.0 * decade};
  std::size_t k = 1;
  while (span / steps[k] > 6.0) ++k;  // steps[4] = 10 decade > span / 6 always fits
  auto ticks = ticksOf(steps[k]);
  return ticks.size() >= 3 ? ticks : ticksOf(steps[k - 1]);
}

}  // namespace gustwb::render
