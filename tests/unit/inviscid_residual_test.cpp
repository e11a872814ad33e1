// The inviscid residual's batched kernel (flow/inviscid_residual.hpp) against a face-by-face
// reference written from its definition: each face's states from the MUSCL of its four cells
// (first order where they are not admissible), one flux call a face, and each cell's R the sum
// over its faces in the kernel's order of directions (the contiguous one, then the others).
//
// The kernel batches a whole grid line along the contiguous direction and a stretch of at most
// 64 faces of a row across it, carries the left states and fluxes from one face row to the
// next, and reads the halo rows at both ends; the reference carries nothing. A wrong index, a
// batch's end or a halo row shows as a difference of the size of R itself. The tolerance, 1e-12
// of the largest |R|, leaves room for the flux plugin's vector lanes against its one-face path
// (a few ulps where it contracts a product and a sum into one instruction) and nothing else; on
// the machine it was written on the two agree bit for bit. Leaving the last cell of a short
// batch (6 faces here) out of the R update makes the difference 0.046 of the largest |R|; reading
// the first face's stencil one cell off fails all three tests as well.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "flow/flow_block.hpp"
#include "flow/inviscid_residual.hpp"
#include "flow/muscl.hpp"
#include "mesh/structured_block.hpp"
#include "support/test_support.hpp"

namespace gustwb::flow {
namespace {

// A grid of n points a direction [c]: a curved, stretched box. A direction with 2 points is an
// extrusion (straight and unit thick, as makeFlowBlock wants a thin direction to be).
mesh::StructuredBlock curvedBox(std::array<std::size_t, 3> n) {
  mesh::StructuredBlock g;
  g.name = "box";
  g.points = n;
  g.x.resize(g.pointCount());
  g.y.resize(g.pointCount());
  g.z.resize(g.pointCount());
  auto bend = [&](int d, double s, double t) {
    return n[std::size_t(d)] == 2 ? 0.0 : 0.1 * std::sin(s + t);
  };
  for (std::size_t k = 0; k < n[2]; ++k)
    for (std::size_t j = 0; j < n[1]; ++j)
      for (std::size_t i = 0; i < n[0]; ++i) {
        const double a = double(i) / double(n[0] - 1), b = double(j) / double(n[1] - 1),
                     c = double(k) / double(n[2] - 1);
        const std::size_t m = g.index(i, j, k);
        // Stretched along each direction, each line bent by the other two indices (not by a
        // thin direction's, so that the block is an extrusion of one plane there).
        const double ba = n[0] == 2 ? 0.0 : a, bb = n[1] == 2 ? 0.0 : b, bc = n[2] == 2 ? 0.0 : c;
        g.x[m] = (n[0] == 2 ? double(i) : 2.0 * a * a + a) + bend(0, 2.0 * bb, 3.0 * bc);
        g.y[m] = (n[1] == 2 ? double(j) : b + 0.3 * b * b) + bend(1, 2.5 * ba, 1.5 * bc);
        g.z[m] = (n[2] == 2 ? double(k) : c + 0.5 * c * c * c) + bend(2, 1.7 * ba, 2.2 * bb);
      }
  return g;
}

// A flow with smooth variation, a jump across i = ni / 2 that the limiter must act on, and
// values in every halo cell.
void fillState(FlowBlock& b) {
  for (long k = -b.halo[2]; k < b.cells[2] + b.halo[2]; ++k)
    for (long j = -b.halo[1]; j < b.cells[1] + b.halo[1]; ++j)
      for (long i = -b.halo[0]; i < b.cells[0] + b.halo[0]; ++i) {
        const long m = b.index(i, j, k);
        const double s = 0.3 * double(i) + 0.7 * double(j) + 1.1 * double(k);
        const double jump = i < b.cells[0] / 2 ? 1.0 : 1.6;
        b.W.v[0][std::size_t(m)] = jump * (1.0 + 0.1 * std::sin(s));
        b.W.v[1][std::size_t(m)] = 0.8 + 0.2 * std::cos(1.3 * s);
        b.W.v[2][std::size_t(m)] = 0.1 * std::sin(0.9 * s);
        b.W.v[3][std::size_t(m)] = -0.05 + 0.1 * std::cos(0.4 * s);
        b.W.v[4][std::size_t(m)] = jump * (0.714 + 0.05 * std::cos(0.6 * s));
      }
}

// R of every interior cell, face by face.
std::array<std::vector<double>, 5> referenceResidual(const FlowBlock& b, const FluxScheme& flux,
                                                     const GasModel& gas, const Reconstruction& r) {
  std::array<std::vector<double>, 5> R;
  for (auto& v : R) v.assign(b.size(), 0.0);
  const int a = b.contiguous();
  std::vector<int> order{a};  // the contiguous direction first, then the others
  for (int d = 0; d < 3; ++d)
    if (d != a) order.push_back(d);
  bool first = true;
  for (int d : order) {
    if (b.thin[std::size_t(d)]) continue;
    const mesh::FaceVectors& S = b.metrics.faces[std::size_t(d)];
    const long s = b.stride[std::size_t(d)];
    for (long k = 0; k < b.cells[2]; ++k)
      for (long j = 0; j < b.cells[1]; ++j)
        for (long i = 0; i < b.cells[0]; ++i) {
          const long m = b.index(i, j, k);
          std::array<double, 5> F_below{}, F_above{};
          for (int side = 0; side < 2; ++side) {  // the cell's lower face, then its upper face
            const long right = m + side * s;      // the face lies between right - s and right
            std::array<double, 5> wl{}, wr{};
            for (int v = 0; v < 5; ++v) {
              const double* q = b.W.v[v].data();
              wl[std::size_t(v)] = faceValues(q[right - 2 * s], q[right - s], q[right], r).upper;
              wr[std::size_t(v)] = faceValues(q[right - s], q[right], q[right + s], r).lower;
            }
            if (!(wl[0] > 0.0 && wl[4] > 0.0 && wr[0] > 0.0 && wr[4] > 0.0))
              for (int v = 0; v < 5; ++v) {
                wl[std::size_t(v)] = b.W.v[v][std::size_t(right - s)];
                wr[std::size_t(v)] = b.W.v[v][std::size_t(right)];
              }
            std::array<std::size_t, 3> at{std::size_t(i), std::size_t(j), std::size_t(k)};
            at[std::size_t(d)] += std::size_t(side);
            const std::size_t f = S.index(at[0], at[1], at[2]);
            const double nx = S.x[f] / S.area[f], ny = S.y[f] / S.area[f], nz = S.z[f] / S.area[f],
                         vn = 0.0;
            std::array<double, 5> out{};
            const FaceStates in{1,      &wl[0], &wl[1],     &wl[2], &wl[3], &wl[4],
                                &wr[0], &wr[1], &wr[2],     &wr[3], &wr[4], &nx,
                                &ny,    &nz,    &S.area[f], &vn,    nullptr};
            flux.flux(gas, in, FaceFluxes{&out[0], &out[1], &out[2], &out[3], &out[4]});
            (side == 0 ? F_below : F_above) = out;
          }
          for (int v = 0; v < 5; ++v) {
            const double net = F_above[std::size_t(v)] - F_below[std::size_t(v)];
            R[std::size_t(v)][std::size_t(m)] =
                first ? net : R[std::size_t(v)][std::size_t(m)] + net;
          }
        }
    first = false;
  }
  return R;
}

// The largest difference of the kernel's R from the reference's over the interior cells, over
// the largest |R| there.
double relativeDifference(std::array<std::size_t, 3> points, const std::string& scheme) {
  FlowBlock b = makeFlowBlock(curvedBox(points));
  fillState(b);
  const GasModel gas{1.4};
  const Reconstruction r{};
  const FluxScheme& flux = test::fluxScheme(scheme);
  InviscidResidual residual(flux, gas, r);
  residual.compute(b);
  const auto reference = referenceResidual(b, flux, gas, r);
  double largest = 0.0, difference = 0.0;
  for (long k = 0; k < b.cells[2]; ++k)
    for (long j = 0; j < b.cells[1]; ++j)
      for (long i = 0; i < b.cells[0]; ++i) {
        const auto m = std::size_t(b.index(i, j, k));
        for (int v = 0; v < 5; ++v) {
          largest = std::max(largest, std::abs(reference[std::size_t(v)][m]));
          difference = std::max(difference, std::abs(b.R.v[v][m] - reference[std::size_t(v)][m]));
        }
      }
  EXPECT_GT(largest, 1e-3) << "the test flow must have a residual to compare";
  return difference / largest;
}

// 70 cells along i: a row across it is a batch of 64 faces and one of 6.
TEST(InviscidResidual, A3DBlockMatchesTheFaceByFaceSum) {
  EXPECT_LT(relativeDifference({71, 6, 5}, "hllew"), 1e-12);
  EXPECT_LT(relativeDifference({71, 6, 5}, "roe"), 1e-12);
}

TEST(InviscidResidual, A2DBlockThinInKMatchesTheFaceByFaceSum) {
  EXPECT_LT(relativeDifference({71, 9, 2}, "hllew"), 1e-12);
}

// Thin in i, as the shared NACA 0012 grid: the contiguous direction is j.
TEST(InviscidResidual, A2DBlockThinInIMatchesTheFaceByFaceSum) {
  EXPECT_LT(relativeDifference({2, 70, 9}, "hllew"), 1e-12);
}

}  // namespace
}  // namespace gustwb::flow
