// One structured block of the flow solver: its metrics and its cell-centred state with two
// halo layers, laid out for line-by-line sweeps (one contiguous array per variable, i fastest).
//
// Nondimensional throughout (the paper's normalisation): density by rho_inf, velocity by V_inf,
// length by the chord c, pressure by rho_inf V_inf^2, time by c / V_inf. The freestream is then
// rho = 1, |u| = 1, p = 1 / (gamma M^2).
//
// Cells (i, j, k), 0 <= i < cells[0] and so on; halo cells run from -2 to cells + 1, except in
// a thin (2D) direction, which has none: nothing reads them, and a 2D case then costs 2D.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/boundary_kind.hpp"
#include "mesh/metrics.hpp"
#include "mesh/structured_block.hpp"

namespace gustwb::flow {

inline constexpr int kHalo = 2;
inline constexpr int kVars = 5;  // rho, rho u, rho v, rho w, E (conserved); rho, u, v, w, p

// The six faces of a block.
enum BlockFace { IMin = 0, IMax = 1, JMin = 2, JMax = 3, KMin = 4, KMax = 5 };

struct Field {
  std::array<std::vector<double>, kVars> v;
  void resize(std::size_t n) {
    for (auto& c : v) c.assign(n, 0.0);
  }
};

struct FlowBlock {
  std::string name;
  mesh::StructuredBlock grid;
  mesh::BlockMetrics metrics;
  std::array<long, 3> cells{0, 0, 0};
  std::array<long, 3> stride{0, 0, 0};            // index step along i, j, k (with halos)
  std::array<bool, 3> thin{false, false, false};  // one cell thick: a 2D direction, no flux
  std::array<long, 3> halo{kHalo, kHalo, kHalo};  // halo layers: none in a thin direction

  Field W;                       // primitive state, every cell including halos
  Field Q;                       // conserved state
  Field R;                       // residual: net flux out of the cell
  Field dQ;                      // LU-SGS update
  Field P;                       // multigrid forcing of a coarse level (empty on the finest)
  std::vector<double> diagonal;  // LU-SGS diagonal D [c^3 / (c / V)]
  // The grid direction whose neighbours LU-SGS takes implicitly, line by line (flow/lusgs.hpp);
  // -1: none, point sweeps. Lines are numbered a + n_a b over the other two directions in
  // increasing order (n_a the cells of the first); line_partner holds, per line, the line of
  // this block it continues in through the block's own interface on its lower face (a C-grid's
  // wake cut), or -1 (empty: none anywhere). The two are then solved as one.
  int implicit_line = -1;
  std::vector<long> line_partner;

  // A moving grid and the unsteady terms (all empty for a steady solution on a fixed grid):
  //   grid_flux      G_f of every face, along +i, +j, +k like the metrics' faces: the rate at
  //                  which the face sweeps volume, less the gust's flux through it (field
  //                  velocity); the face's normal speed is G_f / |S_f| [c^3 / (c/V)]
  //   gust_flux_sum  per cell, the gust's part of G summed over the outward faces: the GCL
  //                  source of Eq. 1 is Q_i times it (zero for a divergence-free gust in the
  //                  limit, the discrete remainder otherwise) [c^3 / (c/V)]
  //   time_diagonal  (1 + phi) V_i^(n+1) / dt, the BDF2 (Eq. 2) coefficient of Q^(n+1) [c^3 /
  //   (c/V)] time_source    the BDF2 terms of the past, [-(1 + 2 phi) V^n Q^n + phi V^(n-1)
  //   Q^(n-1)] / dt
  std::array<std::vector<double>, 3> grid_flux;
  //   point_velocity the velocity of every grid point over the step, BDF2-consistent with G:
  //                  [(1 + phi) (x^(n+1) - x^n) - phi (x^n - x^(n-1))] / dt, held as a block
  //                  whose "coordinates" are the velocity components [V_inf]; empty (no points)
  //                  on a fixed grid. A no-slip wall moves with it (flow/boundaries.hpp).
  mesh::StructuredBlock point_velocity;
  // Viscous flow (empty or -1 for an inviscid one): the grid direction of the thin-layer terms
  // (normal to the block's walls), the eddy viscosity of every cell [mu_inf], and the viscous
  // spectral radius of the faces of that direction (flow/viscous_residual.hpp).
  int viscous_direction = -1;
  std::vector<double> mu_t;
  std::array<std::vector<double>, 3> viscous_lambda;
  // Per face of each direction (indexed as the metrics' faces): 1 where the face is a cell's of
  // a region where the grid expects a captured vortex sheet (mesh::SheetRegion), else 0; empty
  // in a direction without such faces. The flux schemes see it (FaceStates::sheet).
  std::array<std::vector<std::uint8_t>, 3> sheet_face;
  std::vector<double> gust_flux_sum;
  std::vector<double> time_diagonal;
  Field time_source;

  // Whether this rank holds the block's flow arrays and its metrics (BlockStorage below): false
  // for a block that another rank owns, whose state this rank has not been sent (or, for the
  // metrics, on a rank other than 0).
  bool holdsState() const { return !Q.v[0].empty(); }
  bool holdsMetrics() const { return !metrics.volume.empty(); }

  long index(long i, long j, long k) const {
    return (i + halo[0]) + stride[1] * (j + halo[1]) + stride[2] * (k + halo[2]);
  }
  std::size_t size() const {
    return std::size_t((cells[0] + 2 * halo[0]) * (cells[1] + 2 * halo[1]) *
                       (cells[2] + 2 * halo[2]));
  }
  double volume(long i, long j, long k) const {
    return metrics.volume[metrics.cell(std::size_t(i), std::size_t(j), std::size_t(k))];
  }
  // The direction contiguous in memory: i, or the first after it that is not thin (j in a 2D
  // block thin in i). The directions before it have one cell and no halos, so its stride is 1,
  // and so is the step along it between the faces of any direction.
  int contiguous() const {
    int a = 0;
    while (a < 2 && thin[std::size_t(a)]) ++a;
    return a;
  }
};

// Calls line(ijk) with the first cell (ijk[a] = 0) of every line of interior cells along the
// contiguous direction a, in memory order (reversed: backwards): the kernels' loops run along a,
// long and with unit stride, also where i is thin (a loop over k, j, i would have one cell in its
// inner loop).
template <class Line>
void forEachLine(const FlowBlock& b, Line&& line, bool reversed = false) {
  const int a = b.contiguous();
  const std::size_t t0 = std::size_t(a + 1) % 3, t1 = std::size_t(a + 2) % 3;
  const long n0 = b.cells[t0], n1 = b.cells[t1];
  for (long c_ = 0; c_ < n1; ++c_)
    for (long l_ = 0; l_ < n0; ++l_) {
      std::array<long, 3> ijk{0, 0, 0};
      ijk[t0] = reversed ? n0 - 1 - l_ : l_;
      ijk[t1] = reversed ? n1 - 1 - c_ : c_;
      line(ijk);
    }
}

// What a rank holds of a block (DESIGN.md, Parallel):
//   Full      its owner: the grid, the metrics, the state and the work arrays (W, Q, R, dQ, the
//             LU-SGS diagonal);
//   Geometry  the grid and the metrics: every rank's view of another rank's block while the
//             solver is set up (the interfaces are matched on the faces' areas), and rank 0's
//             after it (its section cuts; it is sent the others' Q and W when it writes the
//             whole field: FlowSolver::gatherState);
//   Grid      the grid points alone: the other ranks' view of another rank's block once the
//             solver is set up.
// So a rank of an N-rank run holds no flow arrays (about 170 bytes a cell, halos counted) and,
// but on rank 0, no metrics (104 bytes a cell) of the (N - 1) / N of the grid it does not own.
enum class BlockStorage { Full, Geometry, Grid };

// Sets up the block from its grid: metrics, strides, the thin directions (a direction one cell
// thick must be an extrusion: its two faces equal and opposite), and the flow arrays of
// `storage`.
FlowBlock makeFlowBlock(const mesh::StructuredBlock& grid,
                        BlockStorage storage = BlockStorage::Full);

// Gives the block what `storage` holds: Full allocates the missing flow arrays (zero) and
// computes the metrics again if they were released; Geometry releases every cell array of the
// flow (the state, the work arrays, the multigrid forcing, the eddy viscosity, the unsteady
// terms), so that their memory goes back; Grid the metrics too (their counts stay).
void setStorage(FlowBlock& b, BlockStorage storage);

// b.sheet_face from the block's sheet regions (FaceKinds::sheets): every face of each of their
// cells, in the directions that are not thin. No regions: every direction empty.
void markSheetFaces(FlowBlock& b, const std::vector<mesh::SheetRegion>& sheets);

// A block one cell thick in d is an extrusion when its two d-faces are equal (the same area
// vectors, to 1e-12 relative): then no flux crosses them.
bool isExtrusion(const mesh::BlockMetrics& metrics, int d);

}  // namespace gustwb::flow
