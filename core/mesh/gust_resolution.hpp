// How finely a grid resolves the gust it carries (issue 21). The cfd model imposes the gust at
// every cell (the field-velocity approach, flow/unsteady_solver.hpp): a cell samples it at its
// centre, so the cells about the body must be short along the stream (x, the gust's direction of
// travel) next to the gust's shortest rise and fall L (GustExtent::feature_length, else its
// whole length). With dx the largest streamwise extent of a cell whose centre lies within one
// reference chord of the walls' bounding box, L / dx cells a length are
//
//   fewer than 4     refused: the gust is not on the grid where the loads come from
//   fewer than 20    a warning, as for the time step (coupling/gust_in_time.hpp)
//
// Lengths in reference chords [c].
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

#include "mesh/structured_block.hpp"

namespace gustwb::mesh {

inline constexpr double kGustCellsRefused = 4.0;
inline constexpr double kGustCellsWarned = 20.0;

struct StreamwiseCell {
  double dx = 0.0;  // the cell's extent along x [c]
  std::size_t block = 0;
  std::array<std::size_t, 3> cell{0, 0, 0};  // (i, j, k), 0-based
  std::size_t cells_near = 0;                // cells whose centres lie in the box
};

// The longest cell along x among those whose centre lies in `near` [c].
StreamwiseCell longestStreamwiseCell(const std::vector<const StructuredBlock*>& blocks,
                                     const Eigen::AlignedBox3d& near);

}  // namespace gustwb::mesh
