#include "flow/inviscid_residual.hpp"

#include <algorithm>
#include <cmath>

#include "gustwb/vector_kernel.hpp"

namespace gustwb::flow {

namespace {

// Asks for the cache lines of m doubles from p (a software prefetch: no effect on the results).
inline void prefetchRow(const double* p, long m, bool for_writing) {
  for (long i = 0; i < m; i += 8) {
    if (for_writing)
      __builtin_prefetch(p + i, 1, 3);
    else
      __builtin_prefetch(p + i, 0, 3);
  }
}

}  // namespace

InviscidResidual::InviscidResidual(const FluxScheme& flux, GasModel gas,
                                   Reconstruction reconstruction)
    : flux_(flux), gas_(gas), reconstruction_(reconstruction) {}

void InviscidResidual::resize(std::size_t faces) {
  if (fluxes_[0].size() >= faces) return;
  for (auto& v : states_) v.resize(faces);
  vn_grid_.resize(faces);
  for (auto& v : fluxes_) v.resize(faces);
  for (auto& v : fluxes_below_) v.resize(faces);
  for (auto& v : next_left_) v.resize(faces);
}

const std::array<std::array<std::vector<double>, 3>, 3>& InviscidResidual::unitFaces(
    const FlowBlock& b) {
  UnitFaces* cache = nullptr;
  for (UnitFaces& u : unit_faces_)
    if (u.block == &b) cache = &u;
  if (!cache) cache = &unit_faces_.emplace_back(UnitFaces{&b, 0, {}});
  if (cache->metrics_id == b.metrics.id) return cache->faces;
  for (int d = 0; d < 3; ++d) {
    const mesh::FaceVectors& S = b.metrics.faces[d];
    auto& u = cache->faces[std::size_t(d)];
    for (auto& v : u) v.resize(S.x.size());
    for (std::size_t f = 0; f < S.x.size(); ++f) {
      const double area = S.area[f];
      u[0][f] = S.x[f] / area;
      u[1][f] = S.y[f] / area;
      u[2][f] = S.z[f] / area;
    }
  }
  cache->metrics_id = b.metrics.id;
  return cache->faces;
}

void InviscidResidual::compute(FlowBlock& b) {
  const auto& unit = unitFaces(b);
  // The contiguous direction a first: its pass sets every interior cell's R (a memset of the
  // whole array and a read of it would otherwise come first), the others add to it. R's halo
  // cells are zero from the allocation on and no pass writes them (the viscous terms skip halo
  // cells; ViscousUnsteady.TheResidualsHaloCellsStayZero), so they are not cleared here (on a 3D
  // block they are about 0.6 as many as the interior cells; clearing them was 1 % of a 3D
  // iteration's profile).
  const int a = b.contiguous();  // i, or j where i is thin (a 2D block in the j-k plane)
  computeAlongLines(b, a, unit[std::size_t(a)]);
  for (int d = 0; d < 3; ++d)
    if (d != a && !b.thin[d]) computeAcrossRows(b, d, a, unit[std::size_t(d)]);
}

void InviscidResidual::fallBackToFirstOrder(const FlowBlock& b, long faces, long left_of_face0,
                                            long right_of_face0) {
  // Where the reconstruction is not admissible (strong shocks), the face takes its two cells'
  // values: face f lies between cells left_of_face0 + f and right_of_face0 + f.
  for (long f = 0; f < faces; ++f) {
    if (states_[0][f] > 0.0 && states_[4][f] > 0.0 && states_[5][f] > 0.0 && states_[9][f] > 0.0)
      continue;
    for (int v = 0; v < kVars; ++v) {
      states_[v][f] = b.W.v[v][left_of_face0 + f];
      states_[5 + v][f] = b.W.v[v][right_of_face0 + f];
    }
  }
}

void InviscidResidual::callFlux(std::size_t faces, const double* const geometry[5],
                                const std::uint8_t* sheet) {
  const FaceStates in{faces,
                      states_[0].data(),
                      states_[1].data(),
                      states_[2].data(),
                      states_[3].data(),
                      states_[4].data(),
                      states_[5].data(),
                      states_[6].data(),
                      states_[7].data(),
                      states_[8].data(),
                      states_[9].data(),
                      geometry[0],
                      geometry[1],
                      geometry[2],
                      geometry[3],
                      geometry[4],
                      sheet};
  flux_.flux(gas_, in,
             FaceFluxes{fluxes_[0].data(), fluxes_[1].data(), fluxes_[2].data(), fluxes_[3].data(),
                        fluxes_[4].data()});
}

// Along the contiguous direction a: a batch is a grid line along a, its cells and faces
// contiguous in memory.
GUSTWB_VECTOR_KERNEL void InviscidResidual::computeAlongLines(
    FlowBlock& b, int a, const std::array<std::vector<double>, 3>& u) {
  const long n = b.cells[a];
  const std::size_t faces = std::size_t(n + 1);
  resize(faces);
  const mesh::FaceVectors& S = b.metrics.faces[a];
  const bool moving = !b.grid_flux[a].empty();
  const std::vector<std::uint8_t>& sheets = b.sheet_face[std::size_t(a)];
  if (!moving) std::fill_n(vn_grid_.begin(), faces, 0.0);
  // The lines by hand, not by forEachLine: a lambda called from this AVX2 clone would be
  // compiled for the baseline (GCC's target_clones clone the function, not what it calls).
  const std::size_t t0 = std::size_t(a + 1) % 3, t1 = std::size_t(a + 2) % 3;
  for (long c = 0; c < b.cells[t1]; ++c)
    for (long l = 0; l < b.cells[t0]; ++l) {
      std::array<long, 3> ijk{0, 0, 0};
      ijk[t0] = l;
      ijk[t1] = c;
      const long base = b.index(ijk[0], ijk[1], ijk[2]);  // cell 0 of the line
      const std::size_t face0 =
          S.index(std::size_t(ijk[0]), std::size_t(ijk[1]), std::size_t(ijk[2]));
      // Face states: face f lies between cells f - 1 and f. Cell m gives the left state of
      // face m + 1 and the right state of face m; the halo cells -1 and n give one each.
      for (int v = 0; v < kVars; ++v) {
        const double* q = b.W.v[v].data() + base;
        double* left = states_[v].data();
        double* right = states_[5 + v].data();
        const Reconstruction& r = reconstruction_;
        left[0] = faceValues(q[-2], q[-1], q[0], r).upper;
#pragma GCC ivdep
        for (long m = 0; m < n; ++m) {
          const CellFaceValues c = faceValues(q[m - 1], q[m], q[m + 1], r);
          left[m + 1] = c.upper;
          right[m] = c.lower;
        }
        right[n] = faceValues(q[n - 1], q[n], q[n + 1], r).lower;
      }
      fallBackToFirstOrder(b, long(faces), base - 1, base);
      // The face normal speed [V]: the grid flux over the area.
      if (moving) {
        const double* G = b.grid_flux[a].data() + face0;
        const double* area = S.area.data() + face0;
        double* vn = vn_grid_.data();
        for (std::size_t f = 0; f < faces; ++f) vn[f] = G[f] / area[f];
      }
      const double* geometry[5] = {u[0].data() + face0, u[1].data() + face0, u[2].data() + face0,
                                   S.area.data() + face0, vn_grid_.data()};
      callFlux(faces, geometry, sheets.empty() ? nullptr : sheets.data() + face0);
      for (int v = 0; v < kVars; ++v) {
        double* r = b.R.v[v].data() + base;
        const double* F = fluxes_[v].data();
        // Out through the face above, in through the face below: the first pass sets R.
        for (long f = 0; f < n; ++f) r[f] = F[f + 1] - F[f];
      }
    }
}

// The other directions d: a batch is a stretch of a row of faces along a at one index along d,
// so that every read and write runs along a, contiguous, instead of striding a whole plane from
// face to face; kRowBatch faces at most, so that the batch's 25 buffers stay in the L1 cache.
// The face rows are walked along d; cell row m's reconstruction gives the right states of face
// row m and (kept for the next row) the left states of face row m + 1, and the fluxes of the
// face row below are kept to close cell row m - 1, so that every value is computed once and
// the arithmetic is the line-wise one's, in the same order.
GUSTWB_VECTOR_KERNEL void InviscidResidual::computeAcrossRows(
    FlowBlock& b, int d, int a, const std::array<std::vector<double>, 3>& u) {
  const int e = 3 - d - a;  // the third direction, across the rows
  const long ni = b.cells[a], n = b.cells[d];
  resize(std::size_t(kRowBatch));
  const mesh::FaceVectors& S = b.metrics.faces[d];
  const long s = b.stride[d];
  const bool far_rows = s * long(sizeof(double)) > 4096;
  const bool moving = !b.grid_flux[d].empty();
  const std::vector<std::uint8_t>& sheets = b.sheet_face[std::size_t(d)];
  if (!moving) std::fill_n(vn_grid_.begin(), kRowBatch, 0.0);
  const Reconstruction& r = reconstruction_;
  for (long c = 0; c < b.cells[e]; ++c)
    for (long i0 = 0; i0 < ni; i0 += kRowBatch) {
      const long m = std::min(kRowBatch, ni - i0);  // faces in the batch
      std::array<long, 3> ijk{0, 0, 0};
      ijk[std::size_t(a)] = i0;
      ijk[std::size_t(e)] = c;
      const long row0 = b.index(ijk[0], ijk[1], ijk[2]);  // cell row 0 along d
      // The left states of face row 0: the upper values of the halo row -1.
      for (int v = 0; v < kVars; ++v) {
        const double* q = b.W.v[v].data() + row0 - s;
        double* next_left = next_left_[v].data();
#pragma GCC ivdep
        for (long i = 0; i < m; ++i) next_left[i] = faceValues(q[i - s], q[i], q[i + s], r).upper;
      }
      for (long f = 0; f <= n; ++f) {
        const long row = row0 + f * s;  // cell row f, above face row f (the halo row n at the top)
        // What the next step reads first: cell row f + 2 (its reconstruction's new row), face
        // row f + 1 and the residual row f. Across j-k planes these lie a plane apart, beyond the
        // stride the hardware prefetcher follows (rows nearer than a page it finds itself).
        if (far_rows && f + 2 <= n + 1)
          for (int v = 0; v < kVars; ++v) prefetchRow(b.W.v[v].data() + row + 2 * s, m, false);
        if (far_rows && f < n) {
          std::array<std::size_t, 3> at{std::size_t(ijk[0]), std::size_t(ijk[1]),
                                        std::size_t(ijk[2])};
          at[std::size_t(d)] = std::size_t(f + 1);
          const std::size_t next = S.index(at[0], at[1], at[2]);
          for (const auto& component : u) prefetchRow(component.data() + next, m, false);
          prefetchRow(S.area.data() + next, m, false);
          for (int v = 0; v < kVars; ++v) prefetchRow(b.R.v[v].data() + row, m, true);
        }
        for (int v = 0; v < kVars; ++v) {
          std::swap(states_[v], next_left_[v]);
          const double* q = b.W.v[v].data() + row;
          double* right = states_[5 + v].data();
          double* next_left = next_left_[v].data();
          if (f < n) {
#pragma GCC ivdep
            for (long i = 0; i < m; ++i) {
              const CellFaceValues cv = faceValues(q[i - s], q[i], q[i + s], r);
              right[i] = cv.lower;
              next_left[i] = cv.upper;
            }
          } else {
#pragma GCC ivdep
            for (long i = 0; i < m; ++i) right[i] = faceValues(q[i - s], q[i], q[i + s], r).lower;
          }
        }
        fallBackToFirstOrder(b, m, row - s, row);  // face i: between cells row - s + i, row + i
        ijk[std::size_t(d)] = f;
        const std::size_t face0 =
            S.index(std::size_t(ijk[0]), std::size_t(ijk[1]), std::size_t(ijk[2]));
        if (moving) {
          const double* G = b.grid_flux[d].data() + face0;
          const double* area = S.area.data() + face0;
          double* vn = vn_grid_.data();
          for (long i = 0; i < m; ++i) vn[i] = G[i] / area[i];
        }
        const double* geometry[5] = {u[0].data() + face0, u[1].data() + face0, u[2].data() + face0,
                                     S.area.data() + face0, vn_grid_.data()};
        std::swap(fluxes_, fluxes_below_);
        callFlux(std::size_t(m), geometry, sheets.empty() ? nullptr : sheets.data() + face0);
        if (f == 0) continue;
        for (int v = 0; v < kVars; ++v) {
          double* R = b.R.v[v].data() + row - s;  // cell row f - 1
          const double* F_above = fluxes_[v].data();
          const double* F_below = fluxes_below_[v].data();
          // Out through the face above, in through the face below.
          for (long i = 0; i < m; ++i) R[i] += F_above[i] - F_below[i];
        }
      }
    }
}

}  // namespace gustwb::flow
