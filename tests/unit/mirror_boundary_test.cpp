// The mirrored halos of symmetry planes and slip walls (flow/boundaries.hpp), which apply() fills a
// run of face cells at a time, stepping the cells' and the metrics' indices: on a skewed block
// moving through its grid fluxes, every halo cell of every face against the formula evaluated
// here face cell by face cell from the face's own area vector,
//
//   n = S / |S|,  v_f = G / |S|,  u_halo = u - 2 (u . n - v_f) n,  rho and p copied,
//
// S outward and G the grid flux through it (flow_block.hpp). The faces cover both kinds of runs:
// the j and k faces' cells run along i, contiguous in memory; the i faces' along k, a plane apart.
#include <gtest/gtest.h>

#include <cmath>

#include "flow/boundaries.hpp"

namespace gustwb::flow {
namespace {

constexpr std::size_t kNi = 5, kNj = 3, kNk = 4;  // cells

// A block of kNi x kNj x kNk cells, sheared and bent so that each face cell has its own normal,
// with a smooth interior state and grid fluxes on every face (a moving grid).
FlowBlock skewedMovingBlock() {
  mesh::StructuredBlock g;
  g.name = "skewed";
  g.resize(kNi + 1, kNj + 1, kNk + 1);
  for (std::size_t k = 0; k <= kNk; ++k)
    for (std::size_t j = 0; j <= kNj; ++j)
      for (std::size_t i = 0; i <= kNi; ++i) {
        const double x = double(i), y = double(j), z = double(k);
        const std::size_t n = g.index(i, j, k);
        g.x[n] = x + 0.3 * y + 0.05 * z * z;
        g.y[n] = y + 0.1 * std::sin(x + z);
        g.z[n] = z + 0.2 * x - 0.04 * y * y;
      }
  FlowBlock b = makeFlowBlock(g);
  for (long k = -kHalo; k < long(kNk) + kHalo; ++k)
    for (long j = -kHalo; j < long(kNj) + kHalo; ++j)
      for (long i = -kHalo; i < long(kNi) + kHalo; ++i) {
        const long m = b.index(i, j, k);
        const double s = 0.1 * double(i) + 0.07 * double(j) - 0.05 * double(k);
        b.W.v[0][std::size_t(m)] = 1.0 + 0.2 * std::sin(s);
        b.W.v[1][std::size_t(m)] = 0.8 + 0.1 * std::cos(3.0 * s);
        b.W.v[2][std::size_t(m)] = -0.2 + 0.3 * std::sin(2.0 * s);
        b.W.v[3][std::size_t(m)] = 0.1 - 0.2 * std::cos(s);
        b.W.v[4][std::size_t(m)] = 0.9 + 0.1 * std::sin(5.0 * s);
      }
  for (int d = 0; d < 3; ++d) {
    b.grid_flux[std::size_t(d)].resize(b.metrics.faces[std::size_t(d)].x.size());
    for (std::size_t f = 0; f < b.grid_flux[std::size_t(d)].size(); ++f)
      b.grid_flux[std::size_t(d)][f] = 0.3 * std::sin(0.7 * double(f) + double(d));
  }
  return b;
}

// Each face's halo layers against the formula; the largest difference over every halo value.
double largestMirrorError(const FlowBlock& b) {
  double error = 0.0;
  for (int face = 0; face < 6; ++face) {
    const int d = face / 2;
    const bool lower = face % 2 == 0;
    const auto t = tangential(d);
    for (long c = 0; c < b.cells[t[1]]; ++c)
      for (long a = 0; a < b.cells[t[0]]; ++a) {
        const Eigen::Vector3d S = outwardArea(b, face, a, c);
        const Eigen::Vector3d n = S / S.norm();
        const auto at = faceIndex(b, face, a, c);
        const double G =
            b.grid_flux[std::size_t(d)][b.metrics.faces[std::size_t(d)].index(at[0], at[1], at[2])];
        const double v_f = (lower ? -G : G) / S.norm();
        for (int layer = 1; layer <= kHalo; ++layer) {
          const auto in = faceCell(b, face, a, c, layer), out = faceCell(b, face, a, c, -layer);
          const std::size_t m = std::size_t(b.index(in[0], in[1], in[2]));
          const std::size_t h = std::size_t(b.index(out[0], out[1], out[2]));
          const Eigen::Vector3d u(b.W.v[1][m], b.W.v[2][m], b.W.v[3][m]);
          const Eigen::Vector3d u_halo = u - 2.0 * (u.dot(n) - v_f) * n;
          const double expected[5] = {b.W.v[0][m], u_halo.x(), u_halo.y(), u_halo.z(), b.W.v[4][m]};
          for (int v = 0; v < kVars; ++v)
            error = std::max(error, std::abs(b.W.v[v][h] - expected[v]));
        }
      }
  }
  return error;
}

FaceKinds allFaces(BoundaryKind kind) {
  return {{"imin", kind}, {"imax", kind}, {"jmin", kind},
          {"jmax", kind}, {"kmin", kind}, {"kmax", kind}};
}

// The halo values are of order 1, and each is a handful of operations from its interior cell:
// the formula's other order of the same operations differs by a few ulps.
constexpr double kTolerance = 1e-14;

TEST(MirrorBoundary, SymmetryPlanesReflectTheVelocityRelativeToEachMovingFace) {
  std::vector<FlowBlock> blocks{skewedMovingBlock()};
  const Boundaries bc(blocks, {allFaces(BoundaryKind::Symmetry)});
  bc.apply(blocks, freestream(0.8, 0.0));
  EXPECT_LT(largestMirrorError(blocks[0]), kTolerance);
}

TEST(MirrorBoundary, SlipWallsAreMirroredAsSymmetryPlanes) {
  std::vector<FlowBlock> blocks{skewedMovingBlock()};
  const Boundaries bc(blocks, {allFaces(BoundaryKind::SlipWall)});
  bc.apply(blocks, freestream(0.8, 0.0));
  EXPECT_LT(largestMirrorError(blocks[0]), kTolerance);
}

TEST(MirrorBoundary, APatchOfAnotherKindSplitsTheRunsOfAFace) {
  // The kmin face's cells i = 1..2 at j = 1 extrapolate: those runs end and resume around them.
  std::vector<FlowBlock> blocks{skewedMovingBlock()};
  FaceKinds kinds = allFaces(BoundaryKind::Symmetry);
  kinds.patches.push_back({4, {1, 1}, {3, 2}, BoundaryKind::Extrapolate});
  const Boundaries bc(blocks, {kinds});
  bc.apply(blocks, freestream(0.8, 0.0));
  const FlowBlock& b = blocks[0];
  for (long j = 0; j < long(kNj); ++j)
    for (long i = 0; i < long(kNi); ++i) {
      const bool patch = j == 1 && (i == 1 || i == 2);
      const std::size_t m = std::size_t(b.index(i, j, 0));
      for (int layer = 1; layer <= kHalo; ++layer) {
        const std::size_t h = std::size_t(b.index(i, j, -layer));
        SCOPED_TRACE(testing::Message() << "face cell (" << i << ", " << j << ") layer " << layer);
        if (patch) {
          for (int v = 0; v < kVars; ++v) EXPECT_EQ(b.W.v[v][h], b.W.v[v][m]);
        } else {
          // Mirrored: the density of its own layer's cell, the velocity not the interior's.
          const std::size_t in = std::size_t(b.index(i, j, layer - 1));
          EXPECT_EQ(b.W.v[0][h], b.W.v[0][in]);
          EXPECT_NE(b.W.v[3][h], b.W.v[3][in]);
        }
      }
    }
}

}  // namespace
}  // namespace gustwb::flow
