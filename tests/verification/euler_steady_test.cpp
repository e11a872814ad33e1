// The steady Euler solver: free-stream preservation on a curvilinear multiblock grid with
// interfaces: a uniform flow stays uniform to round-off through MUSCL, the flux plugin, the
// boundary conditions, the interfaces and LU-SGS.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "flow/multigrid.hpp"
#include "flow/steady_solver.hpp"
#include "io/plot3d.hpp"
#include "mesh/naca_c_grid.hpp"
#include "support/naca0012_case.hpp"
#include "support/test_support.hpp"

namespace gustwb::flow {
namespace {

const std::string& kSharedGrid = test::kSharedNacaGrid;

// The shared grid split at the leading edge into two blocks: two interfaces between them (the
// cut at j = 129 and the wake cut), no interface inside either.
std::vector<mesh::StructuredBlock> splitAtLeadingEdge(const mesh::StructuredBlock& g) {
  std::vector<mesh::StructuredBlock> out(2);
  for (int part = 0; part < 2; ++part) {
    mesh::StructuredBlock& b = out[std::size_t(part)];
    b.name = part == 0 ? "lower" : "upper";
    const std::size_t j0 = part == 0 ? 0 : 128, nj = 129;
    b.resize(g.points[0], nj, g.points[2]);
    for (std::size_t k = 0; k < g.points[2]; ++k)
      for (std::size_t j = 0; j < nj; ++j)
        for (std::size_t i = 0; i < g.points[0]; ++i) {
          const std::size_t from = g.index(i, j0 + j, k), to = b.index(i, j, k);
          b.x[to] = g.x[from];
          b.y[to] = g.y[from];
          b.z[to] = g.z[from];
        }
  }
  return out;
}

TEST(EulerSteady, FreeStreamIsPreservedOnACurvilinearMultiblockGridWithInterfaces) {
  const auto grid = io::readPlot3d(kSharedGrid);
  std::vector<FlowBlock> blocks;
  for (const auto& g : splitAtLeadingEdge(grid.blocks[0])) blocks.push_back(makeFlowBlock(g));
  // Every face that is not an interface takes the free stream (the wall too: a wall would turn
  // the flow, and the test is of the discretisation, not of the body).
  const FaceKinds kinds = {{"kmin", BoundaryKind::FarField},
                           {"kmax", BoundaryKind::FarField},
                           {"jmin", BoundaryKind::FarField},
                           {"jmax", BoundaryKind::FarField}};
  FlowSolver solver(std::move(blocks), {kinds, kinds}, test::fluxScheme("hllew"),
                    freestream(0.8, 1.25 * M_PI / 180.0), Reconstruction{});
  EXPECT_EQ(solver.boundaries().interfaceCells(), 2u * (64u + 40u));
  solver.initializeFreestream();
  double worst = 0.0;
  for (int it = 0; it < 100; ++it) worst = std::max(worst, solver.iterate(50.0, 1.0));
  EXPECT_LT(worst, 1e-12);
}

TEST(EulerSteady, Naca0012Mach08Alpha125ConvergesTenOrdersOnTheSharedGrid) {
  // The steady-convergence check, and the case's loads to four digits. Single-grid
  // LU-SGS (no multigrid yet) needs about 6500 iterations here.
  auto solver_ptr = test::naca0012OnSharedGrid();
  FlowSolver& solver = *solver_ptr;
  SteadySettings s;
  s.iterations = 8000;
  s.residual_drop = 10;
  const SteadyResult r = solver.solveSteady(s);
  const Coefficients c = test::naca0012Loads(solver);
  RecordProperty("iterations", std::to_string(r.iterations));
  RecordProperty("CL", fmt::format("{:.6f}", c.cl));
  RecordProperty("CD", fmt::format("{:.6f}", c.cd));
  RecordProperty("Cm", fmt::format("{:.6f}", c.cm));
  EXPECT_GE(r.orders, 10.0);
  // A lifting transonic section: a shock on the upper surface gives wave drag, lift is positive
  // and the quarter-chord moment nose down (the coarse-grid values are 0.337, 0.0225, -0.036).
  EXPECT_GT(c.cl, 0.3);
  EXPECT_GT(c.cd, 0.015);
  EXPECT_LT(c.cm, 0.0);
}

TEST(EulerSteady, MultigridConvergesTenOrdersToTheSingleGridSolution) {
  // FAS V(1,1) cycles over four levels (256 x 64 down to 32 x 8 cells), corrections damped to
  // 0.7, on the shared grid: 10 orders in about 750 cycles (half the wall time of single-grid
  // LU-SGS), to the same loads as the single-grid solution (CL 0.336950, CD 0.022478).
  auto solver_ptr = test::naca0012OnSharedGrid();
  FlowSolver& solver = *solver_ptr;
  SteadySettings s;
  s.iterations = 1200;
  s.multigrid_levels = 4;
  const SteadyResult r = solver.solveSteady(s);
  const Coefficients c = test::naca0012Loads(solver);
  RecordProperty("cycles", std::to_string(r.iterations));
  RecordProperty("CL", fmt::format("{:.5f}", c.cl));
  RecordProperty("CD", fmt::format("{:.5f}", c.cd));
  EXPECT_GE(r.orders, 10.0);
  // Both solutions meet the same discrete equations to 10 orders: their loads agree to the
  // digits the single-grid test reports.
  EXPECT_NEAR(c.cl, 0.33695, 1e-5);
  EXPECT_NEAR(c.cd, 0.022478, 1e-5);
}

// Splitting a grid leaves the multigrid cycle as it was: the coarse correction is interpolated
// across an interface from the neighbour block's coarse cells, as within a block. When a block's
// edge cell took its own coarse cell's correction whole, the free plunge's case (the generated
// C-grid as its workflow builds it, M 0.5, alpha 0) split at the leading edge stalled at a residual
// of 3e-2 (2.6 orders) whatever the cycles, the largest residual in the cell next to the cut. The
// workflows' cycle: W, damping 0.7, four levels.
TEST(EulerSteady, MultigridOnTheGridSplitAtItsLeadingEdgeConvergesAsOnTheWholeGrid) {
  mesh::NacaCGridSettings grid;  // the workflow's: lines off the wall along its normals
  grid.wake_aspect_ratio = 200.0;
  grid.orthogonal_wall = 0.1;
  grid.far_field_follow = 1.0;
  SteadySettings s;
  s.iterations = 600;
  s.residual_drop = 6;
  s.multigrid_levels = 4;
  s.multigrid_cycle_index = 2;
  const auto loads = [](const FlowSolver& solver) {
    return wallCoefficients(solver.blocks(), solver.boundaries(), solver.freestream(), 0.0, 1.0,
                            {0.25, 0.0, 0.0});
  };
  auto whole = test::generatedNaca(grid, 0.5, 0.0);
  const SteadyResult r_whole = whole->solveSteady(s);
  const Coefficients c_whole = loads(*whole);

  std::vector<FlowBlock> blocks;
  for (const auto& g : splitAtLeadingEdge(mesh::nacaCGrid(grid)))
    blocks.push_back(makeFlowBlock(g));
  const FaceKinds kinds = mesh::nacaCGridBoundaries();
  FlowSolver split(std::move(blocks), {kinds, kinds}, test::fluxScheme("hllew"),
                   freestream(0.5, 0.0), Reconstruction{});
  split.initializeFreestream();
  EXPECT_EQ(split.boundaries().interfaceCells(), 2u * (64u + 40u));
  const SteadyResult r_split = split.solveSteady(s);
  const Coefficients c_split = loads(split);
  RecordProperty("cycles_whole", std::to_string(r_whole.iterations));
  RecordProperty("cycles_split", std::to_string(r_split.iterations));
  ASSERT_GE(r_whole.orders, 6.0);
  EXPECT_GE(r_split.orders, 6.0);
  // Only the LU-SGS sweeps' order differs between the two (each block is swept alone).
  EXPECT_LE(std::abs(r_split.iterations - r_whole.iterations), r_whole.iterations / 10);
  // Both meet the same discrete equations to 6 orders: a lift of zero and the same drag.
  EXPECT_NEAR(c_split.cl, c_whole.cl, 1e-6);
  EXPECT_NEAR(c_split.cd, c_whole.cd, 1e-6);
}

TEST(EulerSteady, CoarseningHalvesEveryDirectionThatIsNotThin) {
  const auto grid = io::readPlot3d(kSharedGrid);
  const mesh::StructuredBlock c = coarsen(grid.blocks[0], {true, false, false});
  EXPECT_EQ(c.points, (std::array<std::size_t, 3>{2, 129, 33}));
  EXPECT_EQ(c.point(0, 20, 0), grid.blocks[0].point(0, 40, 0));  // the trailing edge stays
  EXPECT_THROW(coarsen(c, {false, false, false}), Error);        // one cell in i cannot halve
}

TEST(EulerSteady, IterationsStoppedAndContinuedGiveTheBitsOfOneSolve) {
  // A stop request (settings.stop) ends the iterations after the 25th, the CFL ramp (50
  // iterations) and the multigrid start (5) still going; continued from that result, the
  // residuals and every cell's state are one solve's, bit for bit.
  SteadySettings s;
  s.iterations = 60;
  s.multigrid_levels = 3;
  s.multigrid_start = 5;
  s.multigrid_cycle_index = 2;
  auto through = test::naca0012OnSharedGrid();
  const SteadyResult one = through->solveSteady(s);
  ASSERT_FALSE(one.stopped);
  ASSERT_EQ(one.iterations, 60);

  auto parted = test::naca0012OnSharedGrid();
  long asked = 0;
  s.stop = [&asked] { return ++asked == 25; };
  const SteadyResult first = parted->solveSteady(s);
  EXPECT_TRUE(first.stopped);
  EXPECT_EQ(first.iterations, 25);
  EXPECT_EQ(first.first, one.first);
  s.stop = {};
  const SteadyResult rest = parted->solveSteady(s, {}, first);
  EXPECT_FALSE(rest.stopped);
  EXPECT_EQ(rest.iterations, 60);
  std::vector<double> residuals = first.residuals;
  residuals.insert(residuals.end(), rest.residuals.begin(), rest.residuals.end());
  EXPECT_EQ(residuals, one.residuals);
  EXPECT_EQ(rest.orders, one.orders);
  for (std::size_t b = 0; b < through->blocks().size(); ++b)
    for (int v = 0; v < kVars; ++v)
      EXPECT_EQ(parted->blocks()[b].Q.v[std::size_t(v)], through->blocks()[b].Q.v[std::size_t(v)])
          << "block " << b << ", variable " << v;
}

}  // namespace
}  // namespace gustwb::flow
