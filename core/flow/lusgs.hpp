// The LU-SGS implicit solver of Yoon and Jameson (AIAA J. 26(9), 1988), matrix-free with a
// spectral-radius diagonal, in the form of Sharov and Nakahashi for finite volumes:
//
//   D_i = V_i / dt_i + (omega / 2) sum_f lambda_f,   lambda_f = |u . S| + a |S|
//   forward:  dQ*_i = D_i^-1 [ -R_i + 1/2 sum_(lower j) (lambda_ij dQ*_j - dF_j . S_ij) ]
//   backward: dQ_i  = dQ*_i + D_i^-1 1/2 sum_(upper j) (lambda_ij dQ_j - dF_j . S_ij)
//
// with dF_j = A(Q_j) dQ_j the flux Jacobian of Q_j applied to dQ_j (never stored) and S_ij the
// face vector out of cell i towards j. Local time stepping: dt_i = CFL V_i / (sum_f
// lambda_f / 2), so V_i / dt_i = sum_f lambda_f / (2 CFL). Neighbours outside the block (halo
// cells) contribute nothing (explicit boundary conditions).
//
// Time-accurate (Eq. 2, the Newton-like subiteration): D_i gains (1 + phi) V_i / dt (the
// block's time_diagonal), and the pseudo-time term sum_f lambda_f / (2 CFL) goes with an infinite
// CFL. On a moving grid lambda_f = |u . S - G_f| + a |S| and dF_j gains -G_f dQ_j (G_f the face's
// grid flux).
//
// Line-implicit sweeps (FlowBlock::implicit_line = d): the neighbours along d are taken into the
// implicit operator instead of lagged. With T the coupling along the lines, the factorisation
// (D + T + L) (D + T)^-1 (D + T + U) replaces (D + L) D^-1 (D + U): each sweep solves, line by
// line, the block tridiagonal system
//
//   D dQ_i + sum_(j along d) K_ij dQ_j = rhs_i,   K_ij = 1/2 (A_j(S_ij) - (lambda_ij + G_ij) I)
//
// (Thomas' algorithm on 5 x 5 blocks) with the lower (forward) or upper (backward) neighbours of
// the other directions on the right as above. On cells of high aspect ratio (the boundary
// layer's, 1e3 to 1e4) the coupling normal to the wall dominates the diagonal, and lagging it is
// what makes point LU-SGS slow there.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "flow/flow_block.hpp"
#include "flow/flux_jacobian.hpp"

namespace gustwb::flow {

class LuSgs {
 public:
  explicit LuSgs(double gamma) : gamma_(gamma) {}

  // dQ of every interior cell from the residual R and the state Q, W (halos valid).
  // Along lines of b.implicit_line when that is a direction with fluxes, else point by point.
  void solve(FlowBlock& b, double cfl, double omega);

 private:
  using Block = Eigen::Matrix<double, 5, 5>;
  void spectralRadiiAndDiagonal(FlowBlock& b, double cfl, double omega);
  void sweepPoints(FlowBlock& b);
  void sweepLines(FlowBlock& b, int line);
  // Adds neighbour j's lagged term -K_ij dQ_j = 1/2 ((lambda + G) dQ_j - A_j dQ_j . S_ij) to rhs,
  // S_ij = sign * S_f the face vector out of the cell towards j.
  void addNeighbour(const FlowBlock& b, double rhs[5], long m_j, int d, std::size_t f,
                    double sign) const;
  // addNeighbour's terms of n neighbours m_j0 + i through faces f0 + i of direction d, into
  // T[0..4][i] (the point sweeps' neighbours across a line, all at once).
  void neighbourTerms(const FlowBlock& b, long m_j0, int d, std::size_t f0, double sign, long n,
                      double* const T[5]) const;
  // K_ij itself (the line sweeps' off-diagonal block).
  Block coupling(const FlowBlock& b, long m_j, int d, std::size_t f, double sign) const;

  double gamma_;
  std::array<std::vector<double>, 3> lambda_;  // spectral radius of every face, per direction
  std::vector<double> sound_;                  // speed of sound of every cell
  // The point sweeps' terms of the neighbours across the line being swept, per direction
  // after the contiguous one, per variable, per cell of the line.
  std::array<std::array<std::vector<double>, 5>, 2> across_;
  std::vector<double> zeros_;  // a row of zero grid fluxes (a fixed grid), at least n_a + 1
  // The line sweeps' block LU factors, one set per interior cell (in line order), from the
  // forward sweep for the backward one: (D + T) = lower-triangular blocks (K to the previous cell,
  // pivot) times unit upper ones (pivot^-1 K to the next cell). A pivot is held as its own L U
  // factors, or as its inverse where those would need row exchanges.
  std::vector<Block> pivot_, lower_, upper_;
  std::vector<bool> pivot_is_inverse_;
};

// One neighbour's contribution 1/2 (lambda dQ_j - dF_j . S_ij), S_ij = sign * S_face, with
// dF_j = A(Q_j) dQ_j the flux Jacobian of Q_j times dQ_j: its coefficients come from W_j alone,
// so the sweep's chain from one cell's dQ to the next carries no division. Inline (here, not in
// lusgs.cpp): it is the sweeps' inner kernel, and a call per neighbour cost a fifth of an
// iteration.
inline void LuSgs::addNeighbour(const FlowBlock& b, double rhs[5], long m_j, int d, std::size_t f,
                                double sign) const {
  const mesh::FaceVectors& S = b.metrics.faces[d];
  const JacobianState state{b.W.v[0][m_j], b.W.v[1][m_j], b.W.v[2][m_j],
                            b.W.v[3][m_j], b.W.v[4][m_j], b.Q.v[4][m_j]};
  const double dq[5] = {b.dQ.v[0][m_j], b.dQ.v[1][m_j], b.dQ.v[2][m_j], b.dQ.v[3][m_j],
                        b.dQ.v[4][m_j]};
  double dF[5];
  fluxJacobianTimes(state, sign * S.x[f], sign * S.y[f], sign * S.z[f], gamma_, dq, dF);
  // Through a moving face the flux is F . S - Q G, so its change has the extra -G dQ.
  const double G = b.grid_flux[d].empty() ? 0.0 : sign * b.grid_flux[d][f];
  const double lam = lambda_[d][f];
  for (int c = 0; c < 5; ++c) rhs[c] += 0.5 * ((lam + G) * dq[c] - dF[c]);
}

// Q from W (every cell), and W from Q (interior cells); the latter throws gustwb::Error naming
// the block and cell when a density or pressure is not positive.
void conservedFromPrimitive(FlowBlock& b, double gamma);
void primitiveFromConserved(FlowBlock& b, double gamma);
// Q += dQ on the interior cells, then W from Q as primitiveFromConserved.
void updateConserved(FlowBlock& b, double gamma);

}  // namespace gustwb::flow
