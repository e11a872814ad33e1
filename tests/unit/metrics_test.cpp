// Block metrics: face vectors and volumes exact on simple cells, volumes exact for warped
// (trilinear) cells against Gauss quadrature of the mapping's Jacobian, every cell closed to
// round-off, and a folded cell refused by name.
#include <random>

#include <Eigen/LU>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gustwb/error.hpp"
#include "io/plot3d.hpp"
#include "mesh/metrics.hpp"

namespace gustwb::mesh {
namespace {

using ::testing::ThrowsMessage;

StructuredBlock box(std::size_t ni, std::size_t nj, std::size_t nk, double h) {
  StructuredBlock b;
  b.name = "box";
  b.resize(ni, nj, nk);
  for (std::size_t k = 0; k < nk; ++k)
    for (std::size_t j = 0; j < nj; ++j)
      for (std::size_t i = 0; i < ni; ++i) {
        const std::size_t n = b.index(i, j, k);
        b.x[n] = h * double(i);
        b.y[n] = h * double(j);
        b.z[n] = h * double(k);
      }
  return b;
}

// The largest |sum of outward face vectors| of any cell, relative to its largest face.
double worstClosure(const BlockMetrics& m) {
  double worst = 0.0;
  for (std::size_t k = 0; k < m.cells[2]; ++k)
    for (std::size_t j = 0; j < m.cells[1]; ++j)
      for (std::size_t i = 0; i < m.cells[0]; ++i) {
        const Eigen::Vector3d s[6] = {m.faces[0].at(i + 1, j, k), -m.faces[0].at(i, j, k),
                                      m.faces[1].at(i, j + 1, k), -m.faces[1].at(i, j, k),
                                      m.faces[2].at(i, j, k + 1), -m.faces[2].at(i, j, k)};
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        double scale = 0.0;
        for (const auto& f : s) {
          sum += f;
          scale = std::max(scale, f.norm());
        }
        worst = std::max(worst, sum.norm() / scale);
      }
  return worst;
}

TEST(Metrics, UnitCellsOfABox) {
  const BlockMetrics m = computeMetrics(box(3, 4, 2, 0.5));
  EXPECT_EQ(m.cells, (std::array<std::size_t, 3>{2, 3, 1}));
  for (double v : m.volume) EXPECT_DOUBLE_EQ(v, 0.125);
  EXPECT_EQ(m.faces[0].at(1, 2, 0), Eigen::Vector3d(0.25, 0, 0));
  EXPECT_EQ(m.faces[1].at(1, 2, 0), Eigen::Vector3d(0, 0.25, 0));
  EXPECT_EQ(m.faces[2].at(1, 2, 1), Eigen::Vector3d(0, 0, 0.25));
}

// The block with every point moved by up to +-amplitude in each coordinate (seeded).
StructuredBlock jittered(StructuredBlock b, unsigned seed, double amplitude) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> jitter(-amplitude, amplitude);
  for (std::size_t n = 0; n < b.pointCount(); ++n) {
    b.x[n] += jitter(g);
    b.y[n] += jitter(g);
    b.z[n] += jitter(g);
  }
  return b;
}

// The face areas the flux and LU-SGS kernels read instead of a square root a face an iteration:
// |S| of every face, on cells warped so that no component is zero.
TEST(Metrics, FaceAreasAreTheLengthsOfTheAreaVectors) {
  const BlockMetrics m = computeMetrics(jittered(box(4, 3, 5, 1.0), 5, 0.2));
  for (const FaceVectors& S : m.faces) {
    ASSERT_EQ(S.area.size(), S.x.size());
    for (std::size_t f = 0; f < S.x.size(); ++f)
      EXPECT_NEAR(S.area[f], Eigen::Vector3d(S.x[f], S.y[f], S.z[f]).norm(), 1e-15);
  }
  EXPECT_DOUBLE_EQ(computeMetrics(box(3, 4, 2, 0.5)).faces[1].area[0], 0.25);
}

TEST(Metrics, WarpedCellsCloseAndTheirVolumesAreExact) {
  const StructuredBlock b = jittered(box(4, 4, 4, 1.0), 11, 0.25);
  const BlockMetrics m = computeMetrics(b);
  EXPECT_LT(worstClosure(m), 1e-15);
  // The trilinear map of a cell has a Jacobian determinant of degree <= 2 in each variable:
  // 2-point Gauss quadrature integrates it exactly.
  const double gp[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t j = 0; j < 3; ++j)
      for (std::size_t i = 0; i < 3; ++i) {
        auto corner = [&](int a, int c, int d) { return b.point(i + a, j + c, k + d); };
        double volume = 0.0;
        for (double s : gp)
          for (double t : gp)
            for (double u : gp) {
              Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
              for (int a = 0; a < 2; ++a)
                for (int c = 0; c < 2; ++c)
                  for (int d = 0; d < 2; ++d) {
                    const double ws = a ? s : 1 - s, wt = c ? t : 1 - t, wu = d ? u : 1 - u;
                    const Eigen::Vector3d p = corner(a, c, d);
                    J.col(0) += (a ? 1.0 : -1.0) * wt * wu * p;
                    J.col(1) += (c ? 1.0 : -1.0) * ws * wu * p;
                    J.col(2) += (d ? 1.0 : -1.0) * ws * wt * p;
                  }
              volume += J.determinant() / 8.0;
            }
        EXPECT_NEAR(m.volume[m.cell(i, j, k)], volume, 1e-14) << i << " " << j << " " << k;
      }
}

TEST(Metrics, AFoldedCellIsRefusedByName) {
  StructuredBlock b = box(3, 3, 3, 1.0);
  b.x[b.index(1, 1, 1)] = 5.0;  // pulls the middle point through its neighbours
  EXPECT_THAT([&] { computeMetrics(b); },
              ThrowsMessage<Error>(::testing::HasSubstr("grid block 'box': cell (")));
}

TEST(Metrics, TheSharedGridIsRightHandedAndClosed) {
  const auto g =
      io::readPlot3d(std::string(GUSTWB_SOURCE_DIR) + "/share/grids/naca0012_c_257x65.x");
  const BlockMetrics m = computeMetrics(g.blocks[0]);
  EXPECT_EQ(m.volume.size(), 256u * 64u);
  EXPECT_LT(worstClosure(m), 1e-13);
}

}  // namespace
}  // namespace gustwb::mesh
