// Blocks are the unit of distribution and of line-implicit work: a grid source splits its
// blocks until none holds more than a given number of cells. A block is cut in two across its
// longest splittable direction, at a cell index that is a multiple of `multiple` (2^(levels-1),
// so that every multigrid level of each piece is whole), leaving each piece two multiples or more
// (two cells along it on the coarsest level), and as near the middle as that allows;
// the pieces share the points of the cut, so their faces there coincide and become a 1-to-1
// interface (flow/boundaries.hpp finds it). Directions the caller marks unsplittable (the
// wall-normal one: its lines are solved whole, and Baldwin-Lomax searches them) are never cut.
#pragma once

#include <array>
#include <vector>

#include "mesh/boundary_kind.hpp"
#include "mesh/structured_block.hpp"

namespace gustwb::mesh {

struct SplitPiece {
  StructuredBlock block;
  std::size_t parent = 0;                      // index of the block it came from
  std::array<std::size_t, 3> offset{0, 0, 0};  // its first point in the parent's
};

// Throws gustwb::Error when a block larger than max_cells cannot be cut further (every
// splittable direction below 4 `multiple` cells), naming the block.
std::vector<SplitPiece> splitBlocks(const std::vector<StructuredBlock>& blocks,
                                    std::size_t max_cells, std::size_t multiple,
                                    std::array<bool, 3> splittable);

// The kinds of a piece's faces from its parent's: the whole faces' kinds as they are, the
// patches and sheet regions moved into the piece's face cells and cut to them (those of a parent
// face the piece does not lie on dropped). parent_points: the parent block's point counts.
FaceKinds pieceKinds(const FaceKinds& parent, const std::array<std::size_t, 3>& parent_points,
                     const SplitPiece& piece);

}  // namespace gustwb::mesh
