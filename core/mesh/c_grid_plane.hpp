// One plane of a C-grid round a section, in the section's own chords (leading edge at (0, 0),
// trailing edge at (1, 0), the plane x-z): the 2D generators' grid (naca_c_grid.hpp) and each
// span plane of the 3D wing grid (wing_c_h_grid.hpp) are built by this one function.
//
//   j: the lower wake cut (outflow to trailing edge), the section as given (lower trailing
//      edge, leading edge, upper trailing edge), the upper wake cut (trailing edge to outflow)
//   k: from the wall and the wake cut (k = 0) to the far field, first cell height at the wall
//      given, tanh stretching (Vinokur, J. Comput. Phys. 50, 1983)
//
// The far field is a semicircle of radius far_field + 1/2 about mid-chord closed by straight
// lines to the outflow plane at x = 1 + far_field.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace gustwb::mesh {

struct CGridPlaneSettings {
  std::size_t points_normal = 65;
  std::size_t points_wake = 41;  // on each wake cut, the trailing edge included
  double far_field = 50.0;       // [c]
  double wall_spacing = 2e-3;    // [c]
  // The first cell's height on the wake cuts grows from wall_spacing at the trailing edge to
  // this many times it at the outflow, geometrically in x (1: the same everywhere).
  double wake_spacing_ratio = 1.0;
  // And at least the wake cut's cell length over this (0: no bound): the cells along the cut,
  // coupled across it only explicitly by LU-SGS, are kept from becoming needles.
  double wake_aspect_ratio = 0.0;
  // Over this distance from the wall [c] the grid lines leave it along its normal and then
  // bend smoothly onto the straight line to the far field (0: straight lines throughout).
  double orthogonal_wall = 0.0;
  // Where the section's lines end on the far-field circle: 0 evenly by index, 1 where the wall
  // normal points (in between, a blend of the two).
  double far_field_follow = 0.0;
  // The far field's semicircle: centre (centre_x, 0) and radius [c], and the outflow plane's x
  // [c]; 0 for the defaults (about mid-chord, radius far_field + 1/2, outflow at 1 + far_field).
  // A 3D grid's planes share one far field, so each plane's is given in its own chords.
  double centre_x = 0.5, radius = 0.0, outflow_x = 0.0;
};

struct CGridPlane {
  std::size_t nj = 0, nk = 0;
  std::vector<Eigen::Vector3d> x;  // index j + nj k, y = 0
  // Per point of the C, where its line ends on the far-field semicircle, 0 (lower trailing
  // edge) to 1 (upper); the wake cuts' entries are unused.
  std::vector<double> g;
  const Eigen::Vector3d& at(std::size_t j, std::size_t k) const { return x[j + nj * k]; }
};

// section: an odd number of points, lower trailing edge (1, 0) over the leading edge (0, 0) to
// the upper trailing edge (1, 0). far_field_ends: the g of another plane to use instead of this
// section's own (so that the planes of a 3D grid end their lines alike); empty: this section's.
// normals_of: a section of as many points whose wall normals the lines start along (a slit beyond
// a wing's tip takes the tip section's, so that its lines leave as the wing's do); empty: this
// section's own.
CGridPlane cGridPlane(const std::vector<Eigen::Vector3d>& section, const CGridPlaneSettings& s,
                      const std::vector<double>& far_field_ends = {},
                      const std::vector<Eigen::Vector3d>& normals_of = {});

}  // namespace gustwb::mesh
