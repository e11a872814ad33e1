// The images of one field output (PNG, off screen), each with a caption (case, time in c/V and
// seconds, CL) and, where colours carry a field, a colour bar with the field's name and unit:
//
//   pressure     3D: the wall coloured by Cp, from the workflow's camera; 2D: the flow around
//                the section coloured by Cp, seen from its side; cool-to-warm, interpolated
//                between the points, over the settings' fixed range if it has one
//   mach         (drawn for a transonic frame) the same with the Mach number, in viridis, and
//                the sonic line in black
//   cp           2D only: Cp against x/c, upper and lower surface, the Cp axis reversed
//   grid         3D only: the wall's grid and the symmetry plane's, at the cruise
//   deformation  (drawn when the grid moves) the wall where it is now, its displacement from
//                the cruise magnified by a stated factor and coloured by its magnitude [m],
//                over the undeformed wall in grey (2D: the section's outline and its motion)
//
// The same scene at every output of a run (a fixed camera from the undeformed wall), so frames
// make a movie.
#pragma once

#include <array>
#include <filesystem>
#include <string>

#include "render/field_snapshot.hpp"
#include "render/image_settings.hpp"

namespace gustwb::render {

// What an image shows, for its checks: the colour bar's range and the data's.
struct ColourScale {
  std::string title;  // "Cp [-]"
  std::array<double, 2> bar{0, 0};
  std::array<double, 2> data{0, 0};
  long long iso_line_points = 0;  // points of the black iso-line drawn (the sonic line)
};

// The Cp range of the frame's shown cells (made non-empty: scene.hpp's nonEmpty), the default
// fixed range of a series' pressure images when taken from its first frame.
std::array<double, 2> cpRange(const FieldSnapshot& snapshot);
// The frame holds both subsonic and supersonic cells: it has a sonic line to draw.
bool transonic(const FieldSnapshot& snapshot);

ColourScale writePressureImage(const FieldSnapshot& snapshot, const ImageSettings& settings,
                               const std::filesystem::path& png);
// The Mach number in viridis with the sonic line M = 1 in black (drawn for transonic frames).
ColourScale writeMachImage(const FieldSnapshot& snapshot, const ImageSettings& settings,
                           const std::filesystem::path& png);
void writePressureChart(const FieldSnapshot& snapshot, const std::filesystem::path& png);
ColourScale writeDeformationImage(const FieldSnapshot& snapshot, const ImageSettings& settings,
                                  const std::filesystem::path& png);
// 3D: the wall's grid (its faces with their edges) and the grid of every block face in the
// plane y = 0 (a half model's symmetry plane; a face more than half of whose points lie in it,
// so that a wing-body's root plane, partly on the body, counts), from the workflow's camera.
// Returns how many block faces lie in that plane.
int writeGridImage(const FieldSnapshot& snapshot, const ImageSettings& settings,
                   const std::filesystem::path& png);

// "case: t = 12.300 c/V (0.04510 s), CL = 0.33695"
std::string caption(const FrameInfo& info);

}  // namespace gustwb::render
