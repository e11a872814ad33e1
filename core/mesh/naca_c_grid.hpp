// A C-grid with a wake cut around a NACA 4-digit section (Abbott and von Doenhoff, Theory of
// Wing Sections, sec. 6.4), in chords, in the x-z plane, one cell thick in span (y from 0 to -1),
// laid out like the shared test grid:
//
//   j: the lower wake cut (outflow to trailing edge), the section (lower trailing edge, leading
//      edge, upper trailing edge; cosine spacing), the upper wake cut (trailing edge to outflow)
//   k: from the wall and the wake cut (k = 0) to the far field, first cell height at the wall
//      given, tanh stretching (Vinokur, J. Comput. Phys. 50, 1983)
//   i: the span, two planes
//
// The far field is a semicircle of radius far_field + 1/2 about mid-chord closed by straight
// lines to the outflow plane at x = 1 + far_field. Grid lines run straight from the wall to the
// far field (transfinite in k).
#pragma once

#include <string>
#include <vector>

#include "mesh/boundary_kind.hpp"
#include "mesh/c_grid_plane.hpp"
#include "mesh/section_table.hpp"
#include "mesh/structured_block.hpp"

namespace gustwb::mesh {

// The thickness form's trailing edge:
//   closed  the x^4 coefficient -0.1036 instead of -0.1015 closes it at x = 1 (the common form)
//   sharp   the original equation (-0.1015, an open edge 0.126 % thick at x = 1) extended in
//           chord to where its thickness vanishes, x = 1.0089304 (included angle 16.15 deg), the
//           reference chord staying 1: the section of Vassberg and Jameson's grid-convergence
//           study (J. Aircraft 47(4), 2010)
enum class NacaTrailingEdge { Closed, Sharp };
inline constexpr double kSharpTrailingEdgeX = 1.0089304;  // [c]

// The plane's settings (c_grid_plane.hpp: counts normal and in the wake, far field, wall
// spacing, wake growth, orthogonal start, far-field line ends) and the section's.
struct NacaCGridSettings : CGridPlaneSettings {
  std::string naca = "0012";
  NacaTrailingEdge trailing_edge = NacaTrailingEdge::Closed;
  std::size_t points_around = 257;  // odd, the wake cuts' points included
  // The section from a table of coordinates instead of the NACA designation (not owned).
  const SectionTable* section = nullptr;
};

// The section's surface z at chord station x in [0, 1] (sharp: [0, 1.0089304]), upper (+1) or
// lower (-1) side, and the point it lands at (the thickness is laid normal to the camber line).
Eigen::Vector3d nacaSurface(const std::string& naca, double x, int side,
                            NacaTrailingEdge trailing_edge = NacaTrailingEdge::Closed);

// The section's points the grid is built on, lower trailing edge over the leading edge to the upper
// trailing edge (cosine spacing in x), in the section's own chord (trailing edge at (1, 0)).
std::vector<Eigen::Vector3d> nacaCGridSection(const NacaCGridSettings& settings);

// The largest turn of the wall normal between neighbouring points of a section [rad]: at the
// leading edge of a section of few points, the fan a grid line that follows the normal opens in
// one cell (38 deg with 24 intervals a side on the NACA 0012, 9.7 with 104).
double largestNormalTurn(const std::vector<Eigen::Vector3d>& section);

// Throws gustwb::Error for a designation that is not four digits, or counts that do not fit.
StructuredBlock nacaCGrid(const NacaCGridSettings& settings);

// Its boundary conditions: the wall on k = 0 (the wake cut matches itself), far field elsewhere.
FaceKinds nacaCGridBoundaries();

}  // namespace gustwb::mesh
