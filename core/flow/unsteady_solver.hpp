// The time-accurate flow solver: the Newton-like subiteration LU-SGS with three-point backward
// differencing of Eq. 2 on moving and deforming grids, with gusts by the field-velocity method.
//
// One physical step n -> n + 1 of dt [c/V]:
//
//   beginStep(dt, phi)          the BDF2 terms of the past, from Q^n, Q^(n-1), V^n, V^(n-1)
//   per subiteration p:
//     moveGrid(grids)           optional: the grid at t^(n+1) for the current structural iterate
//     setGust(gust, t, x_ref)   optional: the gust at t^(n+1) at every face
//     subiterate(...)           the residual R*(Q^p) of Eq. 2 and one LU-SGS sweep pair
//   endStep()                   Q^(n+1), V^(n+1) and the grid become level n
//
// Eq. 2 in finite-volume form, with G_f the face's grid flux (volume swept per time, less the
// gust's flux, field-velocity method) and S_GCL the gust's part of sum_f G_f:
//
//   R*(Q) = [(1 + phi) V^(n+1) Q - (1 + 2 phi) V^n Q^n + phi V^(n-1) Q^(n-1)] / dt
//           + sum_f (F . S - Q G)_f + Q sum_f G_gust,f
//
// The grid part of G_f is [(1 + phi) dV_f^(n+1) - phi dV_f^n] / dt from the swept volumes
// (mesh/swept_volume.hpp), which makes sum_f G_f dt equal the BDF2 combination of the volumes
// exactly: a uniform flow stays uniform on any moving and deforming grid (the discrete GCL).
// phi = 0 with one subiteration is the first-order scheme.
//
// Units: nondimensional as the flow solver (flow/flow_block.hpp); grids in chords, t in c/V.
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "flow/multigrid.hpp"
#include "flow/steady_solver.hpp"
#include "gustwb/gust_profile.hpp"
#include "io/byte_stream.hpp"

namespace gustwb::flow {

class UnsteadyFlow {
 public:
  // The solver's current state becomes time levels n and n - 1 (a flow at rest in time: the
  // cruise), its grids levels n and n - 1 (no motion before t = 0).
  // multigrid_levels > 1: each subiteration is a FAS cycle in dual time (flow/multigrid.hpp;
  // cycle_index 2, a W-cycle, by default) instead of one LU-SGS sweep pair on the finest grid.
  // On the CT5 pitching case at 100 steps a cycle (129 x 33, 3 levels) 4 W-cycles a step give CL
  // within 0.35 % of 20 W-cycles, where V-cycles need 10 (0.41 %) and single-grid LU-SGS misses
  // by 5 % even at 20.
  explicit UnsteadyFlow(FlowSolver& solver, int multigrid_levels = 1, double damping = 1.0,
                        int cycle_index = 2);
  ~UnsteadyFlow();

  void beginStep(double dt, double phi);
  // The grid of every block at t^(n+1) (the same points as the solver's blocks).
  void moveGrid(const std::vector<mesh::StructuredBlock>& grids);
  // The gust at t^(n+1) [c/V] on every face; x_ref [c] is the reference point of GustQuery.
  void setGust(const GustProfile& gust, double t_next, double x_ref);
  // One Newton-like subiteration: R* of Eq. 2 and one LU-SGS sweep pair with pseudo-time CFL
  // (infinite: none, the paper's scheme). Returns the RMS of R*_rho / V before the update.
  double subiterate(double cfl = std::numeric_limits<double>::infinity(), double omega = 1.0);
  void endStep();

  // Checkpoints: time levels n and n - 1 of every block (state, volumes, grid, swept volumes).
  // restore() also puts level n into the solver's blocks, as endStep() left them.
  void save(io::ByteWriter& out) const;
  void restore(io::ByteReader& in);

  // The grid of a block at level n - 1 (after endStep: one step before the solver's) [c].
  const mesh::StructuredBlock& gridBefore(std::size_t block) const { return before_[block].grid; }
  double dt() const { return dt_; }
  double phi() const { return phi_; }
  bool moving() const { return moving_; }

 private:
  struct Level {
    Field Q;                                   // conserved state, interior cells (block layout)
    std::vector<double> V;                     // cell volumes (metrics layout) [c^3]
    mesh::StructuredBlock grid;                // [c]
    std::array<std::vector<double>, 3> swept;  // swept volumes of the step that ended here
  };
  void updateGridFlux(std::size_t block);  // the grid part of G and (1 + phi) V / dt
  void compose(std::size_t block);         // G = grid part + gust part, and the GCL source

  FlowSolver& solver_;
  std::unique_ptr<Multigrid> multigrid_;
  std::vector<Level> now_, before_;                             // levels n and n - 1, per block
  std::vector<std::array<std::vector<double>, 3>> swept_next_;  // from level n to now
  std::vector<std::array<std::vector<double>, 3>> mesh_flux_, gust_flux_;  // the parts of G
  double dt_ = 0.0, phi_ = 0.5;
  bool moving_ = false;       // the grid has moved at some point
  bool gust_ = false;         // a gust was set this step
  bool coarse_stale_ = true;  // the finest level changed since the coarse levels followed it
};

}  // namespace gustwb::flow
