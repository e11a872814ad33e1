// The NACA 4-digit C-grid generator: the section's shape, the grid's topology (wake cut matched
// to itself), its far-field distance and wall spacing, and its errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "flow/boundaries.hpp"
#include "gustwb/error.hpp"
#include "mesh/naca_c_grid.hpp"

namespace gustwb::mesh {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(NacaSection, ThicknessAndCamberOfTheFourDigitFormula) {
  // 0012: half thickness 0.6 (0.2969 sqrt(x) - 0.1260 x - ...) = 0.06000 at x = 0.3 (12 % at
  // 30 % chord); the closed trailing edge ends at z = 0.
  EXPECT_NEAR(nacaSurface("0012", 0.3, 1).z(), 0.0600, 5e-5);
  EXPECT_NEAR(nacaSurface("0012", 0.3, -1).z(), -0.0600, 5e-5);
  EXPECT_NEAR(nacaSurface("0012", 1.0, 1).z(), 0.0, 1e-12);
  // 2412: the camber line reaches m = 0.02 at p = 0.4; the surfaces straddle it.
  const double upper = nacaSurface("2412", 0.4, 1).z(), lower = nacaSurface("2412", 0.4, -1).z();
  EXPECT_NEAR(0.5 * (upper + lower), 0.02, 1e-12);
}

TEST(NacaSection, TheSharpFormEndsWhereTheOriginalThicknessVanishes) {
  // Vassberg and Jameson (2010): the -0.1015 equation, 0.126 % thick at x = 1 (half thickness
  // 0.6 * 0.0021 = 0.00126), closed at x = 1.0089304 with an included angle of 16.15 deg.
  EXPECT_NEAR(nacaSurface("0012", 1.0, 1, NacaTrailingEdge::Sharp).z(), 0.00126, 1e-6);
  EXPECT_NEAR(nacaSurface("0012", kSharpTrailingEdgeX, 1, NacaTrailingEdge::Sharp).z(), 0.0, 1e-7);
  auto z = [](double x) { return nacaSurface("0012", x, 1, NacaTrailingEdge::Sharp).z(); };
  const double h = 1e-6, x = kSharpTrailingEdgeX - 2.0 * h;
  const double slope = (z(x) - z(x + h)) / h;
  EXPECT_NEAR(2.0 * std::atan(slope) * 180.0 / M_PI, 16.15, 0.01);
  // Ahead of the edge the two forms differ by 0.6 * 0.0021 x^4 at most.
  EXPECT_NEAR(
      nacaSurface("0012", 0.5, 1, NacaTrailingEdge::Sharp).z() - nacaSurface("0012", 0.5, 1).z(),
      0.6 * 0.0021 * 0.0625, 1e-12);

  // The grid's trailing edge lies at x = 1.0089304 and the lengths stay in reference chords.
  NacaCGridSettings s;
  s.trailing_edge = NacaTrailingEdge::Sharp;
  const StructuredBlock g = nacaCGrid(s);
  EXPECT_NEAR(g.point(0, 40, 0).x(), kSharpTrailingEdgeX, 1e-12);
  EXPECT_EQ(g.point(0, 40, 0), g.point(0, 216, 0));
  EXPECT_NEAR((g.point(0, 160, 1) - g.point(0, 160, 0)).norm(), 2e-3, 1e-9);
  EXPECT_NEAR(g.point(0, 0, 0).x(), kSharpTrailingEdgeX + 50.0, 1e-9);  // the outflow plane
}

TEST(NacaCGrid, TheLeadingEdgesNormalTurnSaysWhetherLinesCanFollowIt) {
  // 65 points around with 9 on each wake cut leave 24 intervals a side: the normal turns 38 deg
  // from the leading edge's to the next point's; 257 with 25 leave 104 and 9.7 deg (the
  // generator's default lines follow the normals up to 20, grid_sources.cpp).
  NacaCGridSettings s;
  s.points_around = 65;
  s.points_wake = 9;
  EXPECT_NEAR(largestNormalTurn(nacaCGridSection(s)) * 180.0 / M_PI, 37.9, 0.1);
  s.points_around = 257;
  s.points_wake = 25;
  EXPECT_NEAR(largestNormalTurn(nacaCGridSection(s)) * 180.0 / M_PI, 9.7, 0.1);
}

TEST(NacaCGrid, TopologyFarFieldAndWallSpacing) {
  const NacaCGridSettings s;  // 257 x 65, 41 wake points, 50 chords, 2e-3 at the wall
  const StructuredBlock g = nacaCGrid(s);
  EXPECT_EQ(g.points, (std::array<std::size_t, 3>{2, 257, 65}));
  // Trailing edge at j = 40 and 216 (0-based), leading edge at 128, the wake cut matched.
  EXPECT_EQ(g.point(0, 40, 0), Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(g.point(0, 216, 0), Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(g.point(0, 128, 0), Eigen::Vector3d(0, 0, 0));
  for (std::size_t j = 0; j < 40; ++j) EXPECT_EQ(g.point(0, j, 0), g.point(0, 256 - j, 0));
  double nearest = 1e300;
  for (std::size_t j = 0; j < 257; ++j)
    nearest = std::min(nearest, (g.point(0, j, 64) - Eigen::Vector3d(0.5, 0, 0)).norm());
  EXPECT_GE(nearest, 50.0);
  EXPECT_NEAR((g.point(0, 160, 1) - g.point(0, 160, 0)).norm(), 2e-3, 1e-9);
  // A valid, right-handed grid whose wake cut the solver finds as an interface of 2 x 40 cells.
  std::vector<flow::FlowBlock> blocks;
  blocks.push_back(flow::makeFlowBlock(g));
  const flow::Boundaries b(blocks, {nacaCGridBoundaries()});
  EXPECT_EQ(b.interfaceCells(), 80u);
}

TEST(NacaCGrid, BadDesignationsAndCountsAreClearErrors) {
  NacaCGridSettings s;
  s.naca = "00x2";
  EXPECT_THAT([&] { nacaCGrid(s); },
              ThrowsMessage<Error>("NACA designation '00x2' is not four digits (as \"0012\" or "
                                   "\"2412\")"));
  s.naca = "0012";
  s.points_around = 256;
  EXPECT_THAT([&] { nacaCGrid(s); }, ThrowsMessage<Error>(HasSubstr("must be odd")));
}

}  // namespace
}  // namespace gustwb::mesh
