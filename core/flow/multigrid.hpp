// Full approximation storage (FAS) multigrid over structured grids coarsened by two in every
// direction that is not thin (Brandt, Math. Comp. 31, 1977; Jameson, Appl. Math. Comput. 13,
// 1983). Each level smooths with one LU-SGS iteration; a coarse level solves
//
//   R_H(Q_H) + P_H = 0,   P_H = sum(R_h + P_h) - R_H(I Q_h),
//
// with I Q_h the volume-weighted average of the fine cells (first-order reconstruction on the
// coarse levels), and its correction Q_H - I Q_h, interpolated and damped, is added to the fine
// cells (across a block interface from the neighbour block's coarse cells, as within a block, so
// that splitting a grid leaves the cycle as it was), which are then smoothed once more (a V(1,1)
// cycle, or W(1,1) with cycle index 2). The finest level's residual is the one reported, so
// convergence means the fine equations are met.
#pragma once

#include <memory>
#include <vector>

#include "flow/steady_solver.hpp"

namespace gustwb::flow {

// The grid with every other point in each direction of more than one cell; throws
// gustwb::Error naming the block and direction when a cell count is odd.
mesh::StructuredBlock coarsen(const mesh::StructuredBlock& fine, const std::array<bool, 3>& thin);

class Multigrid {
 public:
  // damping: the fraction of each coarse correction applied to the finer level; cycle_index:
  // 1 a V-cycle, 2 a W-cycle (each coarse level visits the next one twice).
  Multigrid(FlowSolver& finest, int levels, double damping, int cycle_index = 1);
  ~Multigrid();

  // One V-cycle; returns the finest level's density residual before it.
  double cycle(double cfl, double omega);
  // Dual time (the unsteady subiterations, Eq. 2): carries the finest level's grid motion and
  // unsteady terms to the coarse levels. Coarse grids take the fine grid's points; a coarse
  // face's grid flux is the sum of its fine faces', a coarse cell's BDF2 diagonal and gust
  // source the sums of its children's; the past (time_source) is a constant, so it enters only
  // the forcing. Call it whenever the fine grid or gust changes (each subiteration).
  void followFinest();
  int levels() const { return int(coarse_.size()) + 1; }

 private:
  void descend(std::size_t level, double cfl, double omega);

  FlowSolver& finest_;
  double damping_;
  int cycle_index_;
  std::vector<std::unique_ptr<FlowSolver>> coarse_;  // level 1, 2, ...
  // I Q_h of each coarse level, per block; once the level is smoothed, Q_H - I Q_h in its place,
  // with the first halo layer filled for the interpolation (descend).
  std::vector<std::vector<Field>> restricted_;
  // Per coarse level and block: 1 for each halo cell that an interface fills (from a neighbour
  // block, or the block itself across a C-grid's wake cut), indexed as the block's cells.
  std::vector<std::vector<std::vector<char>>> interface_halo_;
};

}  // namespace gustwb::flow
