// 3D flow on the generated wing grids: a uniform flow stays uniform to round-off on the C-H
// grid with all its cuts (the wake, the slit beyond the tip, the tip's closing cells), split into
// blocks with interfaces between them, and mirrored into a full model; and the 3D loads of a
// solved wing add up (the strips of spanload.csv to the total, the root moments to the strips).
#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

#include "flow/span_loads.hpp"
#include "flow/steady_solver.hpp"
#include "flow/surface_loads.hpp"
#include "mesh/block_split.hpp"
#include "mesh/wing_c_h_grid.hpp"
#include "support/split_wing_case.hpp"
#include "support/test_support.hpp"

namespace gustwb::flow {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

using test::sweptWing;

mesh::GridSet coarseGrid(bool half, std::size_t max_cells) {
  mesh::WingGridSettings s;
  s.level = 0;
  s.cells_section = 32;
  s.wall_spacing_fine = 5e-4;
  mesh::GridSet whole = mesh::wingCHGrid(sweptWing(half), s);
  mesh::GridSet out;
  for (auto& p : mesh::splitBlocks(whole.blocks, max_cells, 4, {true, false, true}))
    out.add(std::move(p.block), whole.kinds[p.parent], "wing");
  return out;
}

TEST(Wing3d, FreeStreamIsPreservedOnTheSplitCHGridWithEveryCut) {
  for (bool half : {true, false}) {
    SCOPED_TRACE(half ? "half model" : "full model");
    mesh::GridSet grid = coarseGrid(half, 5000);
    ASSERT_GE(grid.blocks.size(), 4u);
    // The wing's faces take the free stream too (a wall would turn the flow: the test is of the
    // discretisation, the cuts and the interfaces, not of the body).
    for (auto& k : grid.kinds) k["jmin"] = BoundaryKind::FarField;
    std::vector<FlowBlock> blocks;
    for (const auto& b : grid.blocks) blocks.push_back(makeFlowBlock(b));
    FlowSolver solver(std::move(blocks), grid.kinds, test::fluxScheme("hllew"),
                      freestream(0.84, 3.06 * kDeg), Reconstruction{});
    EXPECT_GT(solver.boundaries().interfaceCells(), 2000u);
    solver.initializeFreestream();
    double worst = 0.0;
    for (int it = 0; it < 100; ++it) worst = std::max(worst, solver.iterate(50.0, 1.0));
    EXPECT_LT(worst, 1e-12);
  }
}

TEST(Wing3d, FreeStreamIsPreservedOnTheWingBodyGrid) {
  // The swept wing on a Sears-Haack body (length 3 m, radius 0.2 m, nose 1 m ahead of the root's
  // leading edge), its root plane wrapped onto the body and the symmetry plane, split into
  // blocks: the body's patches move with their pieces.
  for (bool half : {true, false}) {
    SCOPED_TRACE(half ? "half model" : "full model");
    AircraftGeometry g = sweptWing(half);
    g.body.shape = BodyShape::SearsHaack;
    g.body.nose = Eigen::Vector3d(-1.0, 0.0, 0.0);
    g.body.length = 3.0;
    g.body.max_radius = 0.2;
    mesh::WingGridSettings s;
    s.level = 0;
    s.cells_section = 32;
    s.wall_spacing_fine = 5e-4;
    const mesh::GridSet whole = mesh::wingCHGrid(g, s);
    mesh::GridSet grid;
    for (auto& p : mesh::splitBlocks(whole.blocks, 5000, 4, {true, false, true})) {
      mesh::FaceKinds k = mesh::pieceKinds(whole.kinds[p.parent], whole.blocks[p.parent].points, p);
      grid.add(std::move(p.block), std::move(k), "wing");
    }
    std::size_t body_faces = 0;
    for (auto& k : grid.kinds) {
      k["jmin"] = BoundaryKind::FarField;  // as above: the test is of the grid, not the walls
      for (auto& patch : k.patches) {
        body_faces += std::size_t((patch.hi[0] - patch.lo[0]) * (patch.hi[1] - patch.lo[1]));
        patch.kind = BoundaryKind::FarField;
      }
    }
    EXPECT_GT(body_faces, (half ? 1u : 2u) * 150u);
    std::vector<FlowBlock> blocks;
    for (const auto& b : grid.blocks) blocks.push_back(makeFlowBlock(b));
    FlowSolver solver(std::move(blocks), grid.kinds, test::fluxScheme("hllew"),
                      freestream(0.84, 3.06 * kDeg), Reconstruction{});
    solver.initializeFreestream();
    double worst = 0.0;
    for (int it = 0; it < 100; ++it) worst = std::max(worst, solver.iterate(50.0, 1.0));
    EXPECT_LT(worst, 1e-12);
  }
}

TEST(Wing3d, TheStripsAddUpToTheWingsLoadsAndTheRootMomentsToTheStrips) {
  mesh::GridSet grid = coarseGrid(true, 1u << 30);
  std::vector<FlowBlock> blocks;
  for (const auto& b : grid.blocks) blocks.push_back(makeFlowBlock(b));
  FlowSolver solver(std::move(blocks), grid.kinds, test::fluxScheme("hllew"),
                    freestream(0.5, 4.0 * kDeg), Reconstruction{});
  solver.initializeFreestream();
  for (int it = 0; it < 60; ++it) solver.iterate(20.0, 1.0);
  const auto walls = wallForces(solver.blocks(), solver.boundaries(), solver.freestream());
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  double bending = 0.0;
  for (const auto& w : walls) {
    total += w.force;
    if (w.centre.y() > 0.0) bending += w.centre.y() * w.force.z() - w.centre.z() * w.force.y();
  }
  ASSERT_GT(total.z(), 0.01);  // it lifts
  // Strips from the root to the tip hold every wall face once.
  const std::vector<double> edges{0.0, 0.4, 0.9, 1.2, 1.5};
  std::vector<Eigen::Vector3d> quarter(4, Eigen::Vector3d::Zero());
  const auto strips =
      spanStrips(solver.blocks(), solver.boundaries(), solver.freestream(), edges, quarter);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (const auto& st : strips) {
    sum += st.force;
    moment += st.moment;  // about the origin, every strip's quarter chord placed there
  }
  EXPECT_LT((sum - total).norm(), 1e-12 * total.norm());
  const RootMoments root = rootMoments(solver.blocks(), solver.boundaries(), solver.freestream(),
                                       Eigen::Vector3d::Zero());
  EXPECT_NEAR(root.bending, bending, 1e-12 * std::abs(bending));
  EXPECT_NEAR(moment.x(), root.bending, 1e-12 * std::abs(bending));
  // A monitor station's moments (loads.monitor_eta): the faces outboard of y = 0.75 about an axis
  // through (0.3, 0.75, 0.02), against the faces' own sum; less than the root's.
  const Eigen::Vector3d station(0.3, 0.75, 0.02);
  Eigen::Vector3d outboard = Eigen::Vector3d::Zero();
  for (const auto& w : walls)
    if (w.centre.y() > station.y()) outboard += (w.centre - station).cross(w.force);
  const RootMoments at =
      rootMoments(solver.blocks(), solver.boundaries(), solver.freestream(), station);
  EXPECT_NEAR(at.bending, outboard.x(), 1e-12 * std::abs(outboard.x()));
  EXPECT_NEAR(at.torsion, outboard.y(), 1e-12 * std::abs(outboard.y()));
  EXPECT_GT(at.bending, 0.0);
  EXPECT_LT(at.bending, 0.5 * root.bending);
  // The lift acts outboard of the root (positive bending of the port wing) and the cut at
  // mid-span finds both surfaces, suction above.
  EXPECT_GT(root.bending, 0.0);
  const auto cut = sectionCut(solver.blocks(), solver.boundaries(), solver.freestream(), 0.75);
  std::size_t upper = 0, lower = 0;
  double cp_upper = 0.0, cp_lower = 0.0;
  for (const auto& p : cut) {
    EXPECT_NEAR(p.x.y(), 0.75, 1e-12);
    (p.side > 0 ? upper : lower) += 1;
    (p.side > 0 ? cp_upper : cp_lower) += p.cp;
  }
  EXPECT_EQ(upper, 16u);  // the coarse level's 16 chordwise faces a side
  EXPECT_EQ(lower, 16u);
  EXPECT_LT(cp_upper / double(upper), cp_lower / double(lower));
}

}  // namespace
}  // namespace gustwb::flow
