// The volume a cell face sweeps as the grid moves from one position to the next, for the
// geometric conservation law (GCL) of a moving grid.
//
// The swept region of face f is the hexahedron with the old face at its bottom and the new face
// on top; its volume is computed with the same divergence formula as the cell volumes
// (mesh/metrics.hpp: sum of xbar . S / 3 over its faces, S = (p3 - p1) x (p4 - p2) / 2). Every
// side face of a swept hexahedron belongs to one cell edge and enters the two faces that share the
// edge with opposite signs, so the outward swept volumes of a cell add up to V_new - V_old to
// round-off, on any grid, planar faces or not: the discrete GCL holds by construction.
//
// Sign: positive when the face moves along its area vector (+i, +j, +k). Units c^3.
#pragma once

#include <array>
#include <vector>

#include "mesh/metrics.hpp"
#include "mesh/structured_block.hpp"

namespace gustwb::mesh {

// Swept volumes of every face of the block, stored like BlockMetrics::faces (per direction, the
// same indexing); from and to must have the same points. The faces of the directions in `skip`
// (a 2D block's thin one, through which no flux passes) get zero, without the work.
std::array<std::vector<double>, 3> sweptVolumes(const StructuredBlock& from,
                                                const StructuredBlock& to,
                                                std::array<bool, 3> skip = {false, false, false});

}  // namespace gustwb::mesh
