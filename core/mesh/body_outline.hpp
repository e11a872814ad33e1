// The wing-body grid's root plane fitted to the body's outline (body_wrap.hpp). On the root
// plane the body is the region |z_c - z_axis| < 2 R(x): its edge, which the wrap puts on the
// crowns where body and symmetry plane meet, cuts the C-grid's normal lines anywhere, and the
// faces across it straddle the two: a saw-tooth ridge along the body's top and bottom that
// carried most of the SST body's Euler drag (docs/sst_results.md). Here every normal line of
// the root plane is redistributed so that one and the same point j_b of each lies on the edge:
// the edge becomes the grid line j = j_b, the faces below it the body's, those above the
// symmetry plane's.
//
// Along each line (arc length s, natural points s_j, j = 0..N) the edge is crossed at s*; the
// new points are two Vinokur distributions (stretching.hpp), 0 to s* in j_b intervals and s* to
// s_N in N - j_b, keeping the first interval (the wall's first cell, so a viscous grid's y+)
// and the last, and meeting at s* with the smaller of s* / j_b and the natural interval there. j_b
// is the median of the natural crossings. Where the edge comes closer to the wall or the wake cut
// than the natural point j_b / 2 (the tail's last few centimetres, R -> 0) or the line misses the
// body (the wake behind it), that point's arc length stands in for s*, and the edge is the faces'
// again there (where R is small, so is their ridge). The span planes inboard of the wrap's blend
// span take the same redistribution faded as the wrap's radius, b(y_c / y_blend), so that the cells
// between planes are not sheared.
//
// The block is in the wrap's computational space (metres): i along the C, j from the wall and
// the wake cut to the far field, k the span planes.
#pragma once

#include <cstddef>

#include "mesh/body_wrap.hpp"
#include "mesh/structured_block.hpp"

namespace gustwb::mesh {

// Returns j_b, the grid line on the body's outline.
std::size_t fitRootPlaneToBody(StructuredBlock& b, const BodyWrap& wrap);

}  // namespace gustwb::mesh
