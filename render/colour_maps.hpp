// The colour maps of the field images and the values their colour bars label (issue 21: the
// rainbow and its unrounded ticks went):
//
//   CoolToWarm  diverging, for a field with a meaningful middle (Cp): Moreland's blue-grey-red,
//               ParaView's default ("Diverging Color Maps for Scientific Visualization", 2009)
//   Viridis     sequential and perceptually uniform, for a magnitude (|displacement|, Mach):
//               matplotlib's default, from five of its 256 entries (matplotlib _cm_listed.py)
#pragma once

#include <array>
#include <vector>

#include <vtkLookupTable.h>
#include <vtkSmartPointer.h>

namespace gustwb::render {

enum class ColourMap { CoolToWarm, Viridis };

// A 256-entry table over the range.
vtkSmartPointer<vtkLookupTable> lookupTable(std::array<double, 2> range, ColourMap map);

// Round values for a colour bar's labels: multiples of 1, 2 or 5 times a power of ten, 3 to 8 of
// them inside the range (the ends included when they fall on one).
std::vector<double> roundTicks(std::array<double, 2> range);

}  // namespace gustwb::render
