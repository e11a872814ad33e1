// A flow solution on file: the conserved state (rho, rho u, rho v, rho w, E; nondimensional as
// the flow solver, flow/flow_block.hpp) of every interior cell of every block, so that a
// time-accurate run can start from a cruise computed before instead of computing it again. The
// solver derives W from Q, so a run started from the file continues bit for bit.
//
// Format "gustwb-flow 2", little-endian: the 16-byte magic "gustwb-flow 2\n\0\0", the flight
// condition it was computed at (Mach number, angle of attack [rad], Reynolds number per chord,
// 0 for inviscid flow: 3 doubles), the block count (uint64), per block its cell counts (3 x
// uint64), then per block the five variables in turn, each cells[0] x cells[1] x cells[2]
// doubles, i fastest; then the FNV-1a 64-bit hash of all bytes before it. Version 1 (written
// before the flight condition was stored) is the same without the condition, and is still read.
// Written with io::writeFileAtomically, so a stopped run never leaves half a file.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "flow/flow_block.hpp"

namespace gustwb::io {

// The flight condition a solution was computed at.
struct FlowCondition {
  double mach = 0.0;
  double alpha_rad = 0.0;
  double reynolds = 0.0;  // per reference chord; 0: inviscid
};

// Every block's state: under mpirun rank 0's to write, after FlowSolver::gatherState (a block
// whose state this rank does not hold is refused).
void writeFlowSolution(const std::filesystem::path& file,
                       const std::vector<flow::FlowBlock>& blocks, const FlowCondition& condition);

// Sets Q of the interior cells (and W from it) of the blocks whose state this rank holds (under
// mpirun its own: flow/flow_block.hpp), reading past the others; throws gustwb::Error naming the
// file and what is wrong (not this format, another grid's block count or cell counts, truncated,
// corrupt).
void readFlowSolution(const std::filesystem::path& file, std::vector<flow::FlowBlock>& blocks,
                      double gamma);

// The file checked as readFlowSolution checks it (but for the state itself), without setting
// anything: its flight condition, or nullopt for a version-1 file, which has none.
std::optional<FlowCondition> readFlowCondition(const std::filesystem::path& file,
                                               const std::vector<flow::FlowBlock>& blocks);

}  // namespace gustwb::io
