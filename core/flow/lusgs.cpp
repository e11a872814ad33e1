#include "flow/lusgs.hpp"

#include <cmath>

#include <fmt/format.h>

#include "gustwb/error.hpp"
#include "gustwb/vector_kernel.hpp"

#include "flow/flux_jacobian.hpp"

namespace gustwb::flow {

void conservedFromPrimitive(FlowBlock& b, double gamma) {
  const std::size_t n = b.size();
  for (std::size_t m = 0; m < n; ++m) {
    const double rho = b.W.v[0][m], u = b.W.v[1][m], v = b.W.v[2][m], w = b.W.v[3][m],
                 p = b.W.v[4][m];
    b.Q.v[0][m] = rho;
    b.Q.v[1][m] = rho * u;
    b.Q.v[2][m] = rho * v;
    b.Q.v[3][m] = rho * w;
    b.Q.v[4][m] = p / (gamma - 1.0) + 0.5 * rho * (u * u + v * v + w * w);
  }
}

namespace {

// Q += dQ along a line of n cells (one vectorised loop a variable).
GUSTWB_VECTOR_KERNEL void addLine(double* const q[5], const double* const dq[5], long n) {
  for (int v = 0; v < kVars; ++v) {
    double* q_v = q[v];
    const double* dq_v = dq[v];
    for (long i = 0; i < n; ++i) q_v[i] += dq_v[i];
  }
}

// W from Q along a line of n cells, in one vectorised loop; false if a cell's density or
// pressure is not positive (or not a number).
GUSTWB_VECTOR_KERNEL bool primitiveLine(const double* const Q[5], double* const W[5], long n,
                                        double gamma) {
  const double *Q0 = Q[0], *Q1 = Q[1], *Q2 = Q[2], *Q3 = Q[3], *Q4 = Q[4];
  double *W0 = W[0], *W1 = W[1], *W2 = W[2], *W3 = W[3], *W4 = W[4];
  int bad = 0;
#pragma GCC ivdep
  for (long i = 0; i < n; ++i) {
    const double rho = Q0[i];
    const double u = Q1[i] / rho, v = Q2[i] / rho, w = Q3[i] / rho;
    const double p = (gamma - 1.0) * (Q4[i] - 0.5 * rho * (u * u + v * v + w * w));
    bad |= !(rho > 0.0 && p > 0.0);
    W0[i] = rho;
    W1[i] = u;
    W2[i] = v;
    W3[i] = w;
    W4[i] = p;
  }
  return bad == 0;
}

// W from Q on the interior cells, line by line; with `update`, Q += dQ first, in the same pass
// over the line (the halos' Q, which the boundaries' W replaces, is left as it is). A cell that
// is not a flow stops it with gustwb::Error naming the block and the line's first such cell.
template <bool update>
void primitiveOfInterior(FlowBlock& b, double gamma) {
  const int a = b.contiguous();
  const long n = b.cells[a];
  forEachLine(b, [&](const std::array<long, 3>& ijk) {
    const long m0 = b.index(ijk[0], ijk[1], ijk[2]);
    double* const Q[5] = {b.Q.v[0].data() + m0, b.Q.v[1].data() + m0, b.Q.v[2].data() + m0,
                          b.Q.v[3].data() + m0, b.Q.v[4].data() + m0};
    double* const W[5] = {b.W.v[0].data() + m0, b.W.v[1].data() + m0, b.W.v[2].data() + m0,
                          b.W.v[3].data() + m0, b.W.v[4].data() + m0};
    if constexpr (update) {
      const double* const dQ[5] = {b.dQ.v[0].data() + m0, b.dQ.v[1].data() + m0,
                                   b.dQ.v[2].data() + m0, b.dQ.v[3].data() + m0,
                                   b.dQ.v[4].data() + m0};
      addLine(Q, dQ, n);
    }
    if (primitiveLine(Q, W, n, gamma)) return;
    for (long i = 0; i < n; ++i) {
      const double rho = W[0][i], p = W[4][i];
      if (rho > 0.0 && p > 0.0) continue;
      std::array<long, 3> at = ijk;
      at[std::size_t(a)] = i;
      throw Error(
          fmt::format("flow solver: block '{}' cell ({}, {}, {}) has density {:.4g} "
                      "and pressure {:.4g}: the solution has diverged there",
                      b.name, at[0] + 1, at[1] + 1, at[2] + 1, rho, p));
    }
  });
}

}  // namespace

void primitiveFromConserved(FlowBlock& b, double gamma) {
  primitiveOfInterior<false>(b, gamma);
}

void updateConserved(FlowBlock& b, double gamma) {
  primitiveOfInterior<true>(b, gamma);
}

void LuSgs::solve(FlowBlock& b, double cfl, double omega) {
  spectralRadiiAndDiagonal(b, cfl, omega);
  const int line = b.implicit_line;
  if (line >= 0 && line < 3 && !b.thin[std::size_t(line)])
    sweepLines(b, line);
  else
    sweepPoints(b);
}

// Face by face and cell by cell in rows along the direction contiguous in memory (as the
// sweeps), so that the loops run long and vectorise where i is thin.
GUSTWB_VECTOR_KERNEL void LuSgs::spectralRadiiAndDiagonal(FlowBlock& b, double cfl, double omega) {
  const double g = gamma_;
  const int a = b.contiguous();
  const std::array<int, 2> t{(a + 1) % 3, (a + 2) % 3};
  // The speed of sound of every cell (halos included), once.
  sound_.resize(b.size());
  // A fixed grid's zero grid fluxes along a row of faces (the longest: n_a + 1); never written,
  // so only grown.
  if (zeros_.size() < std::size_t(b.cells[a] + 1)) zeros_.assign(std::size_t(b.cells[a] + 1), 0.0);
  {
    const double *rho = b.W.v[0].data(), *p = b.W.v[4].data();
    double* sound = sound_.data();
    const std::size_t n = b.size();
    for (std::size_t m = 0; m < n; ++m)
      sound[m] = rho[m] > 0.0 ? std::sqrt(g * p[m] / rho[m]) : 0.0;
  }
  // Spectral radii of every face from the mean of its two cells.
  for (int d = 0; d < 3; ++d) {
    const mesh::FaceVectors& S = b.metrics.faces[d];
    if (b.thin[d]) {
      lambda_[d].assign(S.x.size(), 0.0);
      continue;
    }
    lambda_[d].resize(S.x.size());  // every face is written below
    const long s = b.stride[d];
    const double* G = b.grid_flux[d].empty() ? nullptr : b.grid_flux[d].data();
    const double* viscous = b.viscous_lambda[d].empty() ? nullptr : b.viscous_lambda[d].data();
    const double *u = b.W.v[1].data(), *v = b.W.v[2].data(), *w = b.W.v[3].data();
    const double* sound = sound_.data();
    const double* area = S.area.data();
    double* lambda = lambda_[d].data();
    const long n = long(S.count[std::size_t(a)]);
    for (std::size_t c = 0; c < S.count[std::size_t(t[1])]; ++c)
      for (std::size_t l = 0; l < S.count[std::size_t(t[0])]; ++l) {
        std::array<std::size_t, 3> ijk{0, 0, 0};
        ijk[std::size_t(t[0])] = l;
        ijk[std::size_t(t[1])] = c;
        const std::size_t f0 = S.index(ijk[0], ijk[1], ijk[2]);
        const long r0 = b.index(long(ijk[0]), long(ijk[1]), long(ijk[2])), l0 = r0 - s;
        // Without a branch in the loop (a load under a condition keeps it scalar, and a lambda
        // this function's AVX2 clone calls is compiled for the baseline): a fixed grid's G is a
        // row of zeros (x - 0 is x, bit for bit), and the viscous radius is added after, as the
        // sum's last term.
        const double* G_row = G ? G + f0 : zeros_.data();
        const double *Sx = S.x.data() + f0, *Sy = S.y.data() + f0, *Sz = S.z.data() + f0;
        const double* area_row = area + f0;
        double* lambda_row = lambda + f0;
#pragma GCC ivdep
        for (long i = 0; i < n; ++i) {
          const long l_ = l0 + i, r_ = r0 + i;
          const double uf = 0.5 * (u[l_] + u[r_]), vf = 0.5 * (v[l_] + v[r_]),
                       wf = 0.5 * (w[l_] + w[r_]);
          const double af = 0.5 * (sound[l_] + sound[r_]);
          lambda_row[i] =
              std::abs(uf * Sx[i] + vf * Sy[i] + wf * Sz[i] - G_row[i]) + af * area_row[i];
        }
        if (viscous)
          for (long i = 0; i < n; ++i) lambda[f0 + std::size_t(i)] += viscous[f0 + std::size_t(i)];
      }
  }
  // D_i: the half sum of the spectral radii of the cell's faces, per direction lower plus upper.
  const bool unsteady = !b.time_diagonal.empty();
  const double scale = 1.0 / cfl + omega;
  const long n = b.cells[a];
  forEachLine(b, [&](const std::array<long, 3>& ijk) {
    const long m0 = b.index(ijk[0], ijk[1], ijk[2]);
    double* D = b.diagonal.data() + m0;
    std::fill_n(D, n, 0.0);
    for (int d = 0; d < 3; ++d) {
      if (b.thin[d]) continue;
      const auto& S = b.metrics.faces[d];
      std::array<std::size_t, 3> up{std::size_t(ijk[0]), std::size_t(ijk[1]), std::size_t(ijk[2])};
      up[std::size_t(d)] += 1;
      const double* lo = lambda_[d].data() +
                         S.index(std::size_t(ijk[0]), std::size_t(ijk[1]), std::size_t(ijk[2]));
      const double* hi = lambda_[d].data() + S.index(up[0], up[1], up[2]);
      for (long i = 0; i < n; ++i) D[i] += lo[i] + hi[i];
    }
    const double* time = unsteady ? b.time_diagonal.data() + m0 : nullptr;
    for (long i = 0; i < n; ++i) D[i] = 0.5 * D[i] * scale + (time ? time[i] : 0.0);
  });
}

LuSgs::Block LuSgs::coupling(const FlowBlock& b, long m_j, int d, std::size_t f,
                             double sign) const {
  const mesh::FaceVectors& S = b.metrics.faces[d];
  const JacobianState state{b.W.v[0][m_j], b.W.v[1][m_j], b.W.v[2][m_j],
                            b.W.v[3][m_j], b.W.v[4][m_j], b.Q.v[4][m_j]};
  const double G = b.grid_flux[d].empty() ? 0.0 : sign * b.grid_flux[d][f];
  Block K = 0.5 * fluxJacobian(state, sign * S.x[f], sign * S.y[f], sign * S.z[f], gamma_);
  K.diagonal().array() -= 0.5 * (lambda_[d][f] + G);
  return K;
}

// The terms of n neighbours j = m_j0 + i across a line (i = 0 .. n - 1, faces f0 + i), each as
// addNeighbour's: T_i = 1/2 ((lambda + G) dQ_j - A_j dQ_j . S_ij). They are final before the
// line is swept (they lie in the line or plane before it), so one loop without a recurrence
// computes them all, and the compiler vectorises it.
GUSTWB_VECTOR_KERNEL void LuSgs::neighbourTerms(const FlowBlock& b, long m_j0, int d,
                                                std::size_t f0, double sign, long n,
                                                double* const T[5]) const {
  const double *rho = b.W.v[0].data() + m_j0, *u = b.W.v[1].data() + m_j0,
               *v = b.W.v[2].data() + m_j0, *w = b.W.v[3].data() + m_j0,
               *p = b.W.v[4].data() + m_j0, *E = b.Q.v[4].data() + m_j0;
  const double *dq0 = b.dQ.v[0].data() + m_j0, *dq1 = b.dQ.v[1].data() + m_j0,
               *dq2 = b.dQ.v[2].data() + m_j0, *dq3 = b.dQ.v[3].data() + m_j0,
               *dq4 = b.dQ.v[4].data() + m_j0;
  const mesh::FaceVectors& S = b.metrics.faces[d];
  const double *sx = S.x.data() + f0, *sy = S.y.data() + f0, *sz = S.z.data() + f0;
  const double* lambda = lambda_[d].data() + f0;
  // On a fixed grid G is a row of zeros: lam + (+-0) is lam, bit for bit, and one loop without
  // a branch (or a lambda, which this function's AVX2 clone would call compiled for the
  // baseline) vectorises.
  const double* G = b.grid_flux[d].empty() ? zeros_.data() : b.grid_flux[d].data() + f0;
  double *T0 = T[0], *T1 = T[1], *T2 = T[2], *T3 = T[3], *T4 = T[4];
  const double g = gamma_;
#pragma GCC ivdep
  for (long i = 0; i < n; ++i) {
    const JacobianState state{rho[i], u[i], v[i], w[i], p[i], E[i]};
    const double dq[5] = {dq0[i], dq1[i], dq2[i], dq3[i], dq4[i]};
    double dF[5];
    fluxJacobianTimes(state, sign * sx[i], sign * sy[i], sign * sz[i], g, dq, dF);
    const double Gi = sign * G[i];
    const double lam = lambda[i];
    T0[i] = 0.5 * ((lam + Gi) * dq[0] - dF[0]);
    T1[i] = 0.5 * ((lam + Gi) * dq[1] - dF[1]);
    T2[i] = 0.5 * ((lam + Gi) * dq[2] - dF[2]);
    T3[i] = 0.5 * ((lam + Gi) * dq[3] - dF[3]);
    T4[i] = 0.5 * ((lam + Gi) * dq[4] - dF[4]);
  }
}

// Line by line along the direction contiguous in memory, a (i, or j in a 2D block thin in i):
// the same cells in the same order as a loop over k, j, i. Only the neighbour along a is on the
// sweep's recurrence; the neighbours across the line are final before it and are computed for
// the whole line first (neighbourTerms), then added cell by cell in the order of the directions
// across, before the neighbour along the line, whose term alone waits for the cell before: the
// recurrence's chain from one cell's dQ to the next is that term, an addition and a product.
//
// In 3D the lines (l1, l2) and (l1 - 1, l2 + 1) of the two directions across do not need each
// other, and sweeping such pairs cell by cell together (the same bits) was tried to run two
// chains side by side: in one noisy sitting the coarse M6 wing's sweep pair came out 0.75-1.16
// of this one's, the medium's 1.0-1.7 and the extruded section's iteration 0.75-1.0, so it was
// not kept (stop 41; tests/unit/lusgs_points_test.cpp checks any order against the factored
// system).
void LuSgs::sweepPoints(FlowBlock& b) {
  const int a = b.contiguous();
  // The directions with fluxes (a first: it is the first that is not thin), and each one's
  // step between a cell's lower and upper face.
  int dirs[3], n_dirs = 0;
  std::array<std::size_t, 3> face_step{};
  for (int d = 0; d < 3; ++d) {
    if (b.thin[d]) continue;
    dirs[n_dirs++] = d;
    face_step[std::size_t(d)] = b.metrics.faces[d].step(d);
  }
  const long n = b.cells[a];
  for (auto& direction : across_)
    for (auto& v : direction) v.resize(std::size_t(n));
  // The line from cell ijk: its first cell, the lower face of that cell per direction, and
  // whether the line has neighbours below and above across it.
  struct Line {
    long m0;
    std::size_t face0[3];
    bool lower[3], upper[3];
  };
  auto line = [&](const std::array<long, 3>& ijk) {
    Line L{b.index(ijk[0], ijk[1], ijk[2]), {}, {}, {}};
    for (int k = 0; k < n_dirs; ++k) {
      const int d = dirs[k];
      L.face0[k] =
          b.metrics.faces[d].index(std::size_t(ijk[0]), std::size_t(ijk[1]), std::size_t(ijk[2]));
      L.lower[k] = ijk[std::size_t(d)] > 0;
      L.upper[k] = ijk[std::size_t(d)] < b.cells[d] - 1;
    }
    return L;
  };
  auto across = [&](int k) {
    auto& T = across_[std::size_t(k - 1)];
    return std::array<double*, 5>{T[0].data(), T[1].data(), T[2].data(), T[3].data(), T[4].data()};
  };

  // Forward sweep: it sets dQ* of every interior cell (the halos' dQ is never read).
  forEachLine(b, [&](const std::array<long, 3>& ijk) {
    const Line L = line(ijk);
    for (int k = 1; k < n_dirs; ++k)
      if (L.lower[k])
        neighbourTerms(b, L.m0 - b.stride[dirs[k]], dirs[k], L.face0[k], -1.0, n, across(k).data());
    for (long i = 0; i < n; ++i) {
      const long m = L.m0 + i;
      double rhs[5];
      for (int v = 0; v < 5; ++v) rhs[v] = -b.R.v[v][m];
      for (int k = 1; k < n_dirs; ++k)
        if (L.lower[k])
          for (int v = 0; v < 5; ++v) rhs[v] += across_[std::size_t(k - 1)][v][std::size_t(i)];
      // The neighbour along the line last: its term is the one on the recurrence from cell to
      // cell, and the sums before it are off that chain.
      if (i > 0) addNeighbour(b, rhs, m - 1, a, L.face0[0] + std::size_t(i), -1.0);
      const double inv = 1.0 / b.diagonal[std::size_t(m)];
      for (int v = 0; v < 5; ++v) b.dQ.v[v][m] = rhs[v] * inv;
    }
  });
  // Backward sweep.
  forEachLine(
      b,
      [&](const std::array<long, 3>& ijk) {
        const Line L = line(ijk);
        for (int k = 1; k < n_dirs; ++k)
          if (L.upper[k])
            neighbourTerms(b, L.m0 + b.stride[dirs[k]], dirs[k],
                           L.face0[k] + face_step[std::size_t(dirs[k])], 1.0, n, across(k).data());
        for (long i = n - 1; i >= 0; --i) {
          const long m = L.m0 + i;
          double rhs[5] = {0, 0, 0, 0, 0};
          for (int k = 1; k < n_dirs; ++k)
            if (L.upper[k])
              for (int v = 0; v < 5; ++v) rhs[v] += across_[std::size_t(k - 1)][v][std::size_t(i)];
          if (i < n - 1) addNeighbour(b, rhs, m + 1, a, L.face0[0] + std::size_t(i) + 1, 1.0);
          const double inv = 1.0 / b.diagonal[std::size_t(m)];
          for (int v = 0; v < 5; ++v) b.dQ.v[v][m] += rhs[v] * inv;
        }
      },
      true);
}

}  // namespace gustwb::flow
