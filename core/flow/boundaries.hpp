// Boundary conditions of the flow solver, applied by filling the two halo layers of every block
// face with primitive states:
//
//   slip wall / symmetry  mirror of the interior, velocity relative to the (moving) face
//                         reflected about it; a slip wall optionally curvature-corrected
//                         (setSlipWall, flow/wall_curvature.hpp)
//   far field             characteristic (Riemann invariants of the face-normal flow), about
//                         the freestream or, for a 2D lifting section, about the freestream
//                         plus the compressible point vortex of the section's circulation
//   extrapolation         the interior cell, zeroth order
//   outflow               the interior cell with the free-stream pressure (a subsonic outlet:
//                         the one quantity that comes in), the interior cell where supersonic
//   interface             the cells of the matching block (1-to-1, found from coincident
//                         faces, a block's own wake cut included); through one exchange, so
//                         that a distributed run replaces the copy by a message
//   thin                  the two faces of a 2D (one cell thick) direction: no halo, no flux
//
// Every face cell has its own kind: a face given as "wall" may hold a wake cut whose cells match
// other cells of the same face, and those are interfaces.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "flow/flow_block.hpp"
#include "flow/wall_curvature.hpp"
#include "mesh/boundary_kind.hpp"
#include "parallel/block_threads.hpp"

namespace gustwb::flow {

using mesh::BoundaryKind;

// The far field's point vortex of a 2D lifting section (Thomas and Salas, "Far-field boundary
// conditions for transonic lifting solutions to the Euler equations", AIAA J. 24(7), 1986): at
// distance r and polar angle theta about `centre`, in the x-z plane, the velocity of a vortex of
// circulation Gamma in Prandtl-Glauert's stretched coordinates is added to the freestream,
//
//   u = u_inf + Gamma beta sin(theta) / (2 pi r (1 - M^2 sin^2(theta - alpha)))
//   w = w_inf - Gamma beta cos(theta) / (2 pi r (1 - M^2 sin^2(theta - alpha))),
//
// beta = sqrt(1 - M^2), and the speed of sound follows from the freestream's total enthalpy, the
// density and pressure isentropically. The lift's error of a far field at R chords falls from
// O(c / R) to O((c / R)^2). Gamma = L' / (rho_inf V_inf) (Kutta-Joukowski), L' the lift per unit
// span, is positive for lift along +z; for subsonic freestreams only (at M >= 1 none is added).
struct FarFieldVortex {
  bool on = false;
  double gamma = 0.0;                                // circulation [V_inf c]
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // [c]
};

struct Freestream {
  double rho = 1.0, u = 1.0, v = 0.0, w = 0.0, p = 1.0;  // nondimensional
  double gamma = 1.4;
  // What the far field departs from the uniform state by (the loads' p_inf stays p above).
  FarFieldVortex vortex;
};

// rho = 1, |u| = 1 at angle of attack alpha in the x-z plane, p = 1 / (gamma M^2).
Freestream freestream(double mach, double alpha_rad, double gamma = 1.4);

// The state the far field imposes at point x [c]: the freestream, plus the point vortex when it is
// on (nondimensional, as Freestream; gamma and the vortex carried over unchanged).
Freestream farFieldState(const Freestream& inf, const Eigen::Vector3d& x);

using mesh::FaceKinds;  // per block, by position in the list

struct FaceBoundary {
  int face = 0;                      // BlockFace
  std::array<long, 2> extent{0, 0};  // face cells along the two tangential directions
  std::vector<BoundaryKind> kind;    // per face cell, a + extent[0] c
};

// A run of face cells of one physical kind, consecutive along the face's direction contiguous in
// memory where it has one (else its second tangential direction): what apply() walks, stepping
// the indices of the cells and of the faces' metrics instead of computing them a face cell at a
// time. Built once; the metrics' values (a moving grid's) are read at each apply.
struct BoundaryRun {
  int face = 0;  // BlockFace
  BoundaryKind kind = BoundaryKind::Thin;
  long a = 0, c = 0;     // the first face cell
  bool c_inner = false;  // the run steps c (else a)
  long count = 0;        // face cells
  long m_1 = 0;          // the first face cell's interior cell next to the face
  long m_step = 0;       // ... and the step to the next face cell's
  std::size_t f = 0;     // the first face cell's face in the metrics (FaceVectors::index)
  long f_step = 0;       // ... and the step to the next one's
};

// How a slip wall (inviscid; not a symmetry plane) fills its halo layers:
//   Symmetry            the mirror, dp/dn = 0 (the symmetry technique of Dadone and Grossman)
//   CurvatureCorrected  their curvature-corrected symmetry technique: the halo cell at -h
//                       below the face, the mirror of the interior cell at +h, takes
//
//     p_h = p exp(-2 h rho kappa |u_t|^2 / p)                                 (eq. 1 over 2h)
//     rho_h = rho (p_h / p)^(1 / gamma)                       (the interior cell's entropy)
//     |u_t,h|^2 = |u_t|^2 + 2 gamma / (gamma - 1) (p / rho - p_h / rho_h)   (its enthalpy)
//
//                       with u_t,h along u_t and the normal velocity mirrored as before. The
//                       exponential is p - 2 h dp/dn to first order, and stays positive where
//                       h kappa is not small (a leading edge's radius of a few cells).
enum class SlipWallTreatment { Symmetry, CurvatureCorrected };

struct HaloCopy {
  int target_block;
  long target;  // a halo cell
  int donor_block;
  long donor;  // an interior cell
};

class Boundaries {
 public:
  // Finds the interfaces and assigns every other face cell the kind its face was given; throws
  // gustwb::Error naming block and face when a face cell has neither.
  Boundaries(const std::vector<FlowBlock>& blocks, const std::vector<FaceKinds>& kinds);

  // Which rank holds which block (threads.owner()): the interface copies between blocks of two
  // ranks become messages. Without owners (one rank) every copy is local.
  void distribute(const parallel::BlockThreads& threads);

  // Fills every halo layer of every block this rank owns: the interface values from other ranks
  // (one message a peer), each block's physical boundaries, then the interface copies into each
  // block's halos, a block a thread. Collective when distributed.
  void apply(std::vector<FlowBlock>& blocks, const Freestream& inf,
             const parallel::BlockThreads& threads = {}) const;

  // The interface halo cells of a per-cell field (as the eddy viscosity) take their donors'
  // values; blocks whose field is empty are left alone.
  void exchange(std::vector<FlowBlock>& blocks, std::vector<double> FlowBlock::*field) const;
  // The same for a five-variable field held beside the blocks (fields[bi] laid out as block bi's
  // cells, halos included; empty for a block this rank does not hold), as a multigrid level's
  // coarse correction.
  void exchange(std::vector<Field>& fields) const;

  // Walls without slip (a viscous flow): the halo velocity is the mirror of the interior's
  // through the wall's velocity (its normal grid speed; the tangential motion of a moving wall
  // is not yet taken), the pressure mirrored (no normal gradient), and the temperature
  // mirrored (adiabatic) or reflected through wall_theta = p / rho at the wall (isothermal).
  void setNoSlip(bool adiabatic, double wall_theta) {
    no_slip_ = true;
    adiabatic_ = adiabatic;
    wall_theta_ = wall_theta;
  }
  bool noSlip() const { return no_slip_; }

  void setSlipWall(SlipWallTreatment treatment);
  SlipWallTreatment slipWall() const { return slip_wall_; }
  // The pressure on slip-wall face cell (a, c) of block bi's face `face`, from the state
  // w (rho, u, v, w, p) of the cell next to it: p itself with the mirror, and with the
  // curvature correction p exp(-h rho kappa |u_t|^2 / p), eq. 1 over the cell's height h (the
  // halo's formula half-way) [rho_inf V_inf^2].
  double wallPressure(const FlowBlock& b, std::size_t bi, int face, long a, long c,
                      const std::array<double, 5>& w) const;

  const std::vector<std::array<FaceBoundary, 6>>& faces() const { return faces_; }
  std::size_t interfaceCells() const { return copies_.size() / kHalo; }
  // The rank of each block and the ranks (empty owner: one rank holds every block).
  const std::vector<int>& owner() const { return owner_; }
  const parallel::Ranks& ranks() const { return ranks_ ? *ranks_ : parallel::Ranks::single(); }
  // Every interface halo cell and its donor, in the order of their target blocks.
  const std::vector<HaloCopy>& copies() const { return copies_; }

 private:
  std::vector<std::array<FaceBoundary, 6>> faces_;
  std::vector<std::vector<BoundaryRun>> runs_;  // per block: its physical face cells
  std::vector<HaloCopy> copies_;
  std::vector<std::size_t> first_copy_;  // per block, where its copies begin; one past: the end
  // Distributed: per peer rank, the copies whose donors it sends here (their targets are this
  // rank's) and those this rank sends it, both in the order of copies_; per copy, where its
  // donor's value is in the message from its peer (-1: a local copy).
  struct Peer {
    std::vector<std::size_t> receive, send;
  };
  std::vector<Peer> peers_;  // empty: one rank
  std::vector<long> remote_at_;
  std::vector<int> remote_from_;
  std::vector<int> owner_;  // the rank of each block (empty: one rank)
  const parallel::Ranks* ranks_ = nullptr;
  // The donors' values of one field for every peer (`width` doubles a copy, from pack).
  void exchangeRemote(const std::function<void(const HaloCopy&, double*)>& pack, int width,
                      std::vector<std::vector<double>>& received) const;
  bool no_slip_ = false, adiabatic_ = true;
  double wall_theta_ = 0.0;
  SlipWallTreatment slip_wall_ = SlipWallTreatment::Symmetry;
  // CurvatureCorrected: per block and face, the curvature of each slip-wall face cell (by
  // a + extent[0] c; empty for a face without one), built from the metrics whose id it holds (0:
  // none yet) and rebuilt when a moving grid's metrics change. Each block's entry is touched by
  // the thread that applies its boundaries only.
  struct WallCurvatures {
    std::uint64_t metrics_id = 0;
    std::array<std::vector<WallFaceCurvature>, 6> face;
  };
  mutable std::vector<WallCurvatures> curvature_;
  const WallCurvatures& curvatures(const FlowBlock& b, std::size_t bi) const;
};

// The tangential directions of a face's normal direction d, in cyclic order.
inline std::array<int, 2> tangential(int d) {
  return {(d + 1) % 3, (d + 2) % 3};
}

// (i, j, k) of the cell at depth `layer` from face `face` at face cell (a, c): layer 1, 2 are
// the interior cells next to the face, layer -1, -2 the halo cells beyond it.
std::array<long, 3> faceCell(const FlowBlock& b, int face, long a, long c, int layer);

// The (i, j, k) of the face `face` at face cell (a, c), as the metrics index it.
std::array<std::size_t, 3> faceIndex(const FlowBlock& b, int face, long a, long c);

// Its centre [c].
inline Eigen::Vector3d boundaryFaceCentre(const FlowBlock& b, int face, long a, long c) {
  const auto f = faceIndex(b, face, a, c);
  return mesh::faceCentre(b.grid, face / 2, f[0], f[1], f[2]);
}

// The outward area vector of face `face` at face cell (a, c) [c^2].
Eigen::Vector3d outwardArea(const FlowBlock& b, int face, long a, long c);

BoundaryKind boundaryKind(const std::string& name, const std::string& where);

}  // namespace gustwb::flow
