// The longest cell along the stream near the body (mesh/gust_resolution.hpp): the cells whose
// centres lie in the box, and of them the one with the largest x extent, with its place.
#include <gtest/gtest.h>

#include "mesh/gust_resolution.hpp"

namespace gustwb::mesh {
namespace {

// A 2D-like block (thin in i): x stretched geometrically along j (cells 0.1, 0.2, 0.4, ... c),
// z uniform along k (0.5 c), y in [0, 1].
StructuredBlock stretchedBlock() {
  StructuredBlock b;
  b.resize(2, 7, 5);
  for (std::size_t k = 0; k < 5; ++k)
    for (std::size_t j = 0; j < 7; ++j)
      for (std::size_t i = 0; i < 2; ++i) {
        const std::size_t n = b.index(i, j, k);
        b.x[n] = 0.1 * (double(1u << j) - 1.0);  // 0, 0.1, 0.3, 0.7, 1.5, 3.1, 6.3
        b.y[n] = double(i);
        b.z[n] = 0.5 * double(k);
      }
  return b;
}

TEST(GustResolution, TheLongestCellInTheBoxAndWhereItIs) {
  const StructuredBlock b = stretchedBlock();
  // Centres at x = 0.05, 0.2, 0.5, 1.1, 2.3, 4.7: a box to x = 1.2 holds the first four columns.
  const Eigen::AlignedBox3d near(Eigen::Vector3d(-1.0, -1.0, -1.0), Eigen::Vector3d(1.2, 2.0, 0.6));
  const StreamwiseCell c = longestStreamwiseCell({&b}, near);
  EXPECT_DOUBLE_EQ(c.dx, 0.8);  // 1.5 - 0.7
  EXPECT_EQ(c.block, 0u);
  EXPECT_EQ(c.cell, (std::array<std::size_t, 3>{0, 3, 0}));
  EXPECT_EQ(c.cells_near, 4u);  // k: only the centre at z = 0.25 lies below 0.6; 0.75 does not
}

TEST(GustResolution, ABoxWithNoCellCentreGivesNothing) {
  const StructuredBlock b = stretchedBlock();
  const Eigen::AlignedBox3d far(Eigen::Vector3d(100.0, 0.0, 0.0), Eigen::Vector3d(101.0, 1.0, 1.0));
  const StreamwiseCell c = longestStreamwiseCell({&b}, far);
  EXPECT_EQ(c.cells_near, 0u);
  EXPECT_EQ(c.dx, 0.0);
}

TEST(GustResolution, TheSecondBlocksCellIsNamedWhenItIsLonger) {
  const StructuredBlock a = stretchedBlock();
  StructuredBlock b = stretchedBlock();
  for (double& x : b.x) x *= 3.0;  // 0, 0.3, 0.9, 2.1, ...: centres 0.15, 0.45, 1.5, ...
  const Eigen::AlignedBox3d near(Eigen::Vector3d(-1.0, -1.0, -1.0), Eigen::Vector3d(1.6, 2.0, 0.6));
  const StreamwiseCell c = longestStreamwiseCell({&a, &b}, near);
  EXPECT_NEAR(c.dx, 1.2, 1e-12);  // b's third cell, 0.9 - 2.1 (a's longest in the box: 0.8)
  EXPECT_EQ(c.block, 1u);
  EXPECT_EQ(c.cell, (std::array<std::size_t, 3>{0, 2, 0}));
  EXPECT_EQ(c.cells_near, 7u);  // a's four columns and b's three
}

}  // namespace
}  // namespace gustwb::mesh
