// The volume grid of a wing deformed by the plate's modes (the plate plugin's shapes at every
// grid point, tapered into the volume by mesh::GridMotion, as the cfd model does): every cell
// stays valid at a tip deflection of 10 % of the semispan together with 5 deg of tip twist, a
// motion ten times larger is refused with the block and cell named, and a uniform flow stays
// uniform to round-off while the wing bends and twists sinusoidally (the discrete GCL).
#include <cmath>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <Eigen/QR>

#include "flow/surface_loads.hpp"
#include "flow/unsteady_solver.hpp"
#include "gustwb/error.hpp"
#include "gustwb/structural_model.hpp"
#include "mesh/mesh_motion.hpp"
#include "mesh/metrics.hpp"
#include "mesh/wing_c_h_grid.hpp"
#include "support/free_stream_deviation.hpp"
#include "support/plate_wing_case.hpp"
#include "support/test_support.hpp"

namespace gustwb::flow {
namespace {

using test::DeformingWing;
using test::kDeg;

// The smallest ratio of a cell's deformed volume to its undeformed one.
double smallestVolumeRatio(const std::vector<mesh::StructuredBlock>& base,
                           const std::vector<mesh::StructuredBlock>& moved) {
  double worst = 1e300;
  for (std::size_t b = 0; b < base.size(); ++b) {
    const auto v0 = mesh::computeMetrics(base[b]).volume;
    const auto v1 = mesh::computeMetrics(moved[b]).volume;
    for (std::size_t c = 0; c < v0.size(); ++c) worst = std::min(worst, v1[c] / v0[c]);
  }
  return worst;
}

// With the cfd model's default taper (1 to 10 chords) and a tight one (0.5 to 2 chords), the
// wing bent 10 % of its semispan and twisted 5 deg at the tip keeps every cell. The issue asks
// for valid cells (volume > 0); the test asks that none loses a quarter of its volume (measured:
// 4.3 % with the default taper, 18.4 % with the tight one; before the shapes went through the
// spline, the elements' kinks took 29 % beyond the tip's leading edge). Ten times the motion (a
// tip 1.5 semispans up) folds the tight taper's cells, and the metrics name the block and cell.
TEST(PlateDeformation, CellsStayValidAtTenPercentOfTheSemispanAndFiveDegreesOfTwist) {
  for (const auto& [inner, outer] : {std::pair{1.0, 10.0}, std::pair{0.5, 2.0}}) {
    SCOPED_TRACE(::testing::Message() << "taper " << inner << " to " << outer << " chords");
    DeformingWing wing(inner, outer);
    const auto moved = wing.placed(1.0);
    const double ratio = smallestVolumeRatio(wing.grid.blocks, moved);
    std::printf("taper %.1f-%.1f c: smallest volume ratio %.4f at 10 %% b and 5 deg\n", inner,
                outer, ratio);
    EXPECT_GT(ratio, 0.75);
  }
  DeformingWing tight(0.5, 2.0);
  const auto folded = tight.placed(10.0);
  std::string message;
  try {
    for (const auto& b : folded) mesh::computeMetrics(b);
  } catch (const Error& e) {
    message = e.what();
  }
  EXPECT_THAT(message, ::testing::MatchesRegex(".*block.*cell \\([0-9]+, [0-9]+, [0-9]+\\).*"));
}

// The wing bending and twisting sinusoidally (q = q_bt sin(omega t), its peak the case above),
// BDF2 with three subiterations: the free stream on every face stays the free stream to 1e-12.
TEST(PlateDeformation, UniformFlowStaysUniformOnABendingTwistingWingGrid) {
  DeformingWing wing(1.0, 10.0);
  mesh::GridSet grid = wing.grid;
  for (auto& k : grid.kinds) k["jmin"] = BoundaryKind::FarField;  // the grid, not the walls
  std::vector<FlowBlock> blocks;
  for (const auto& b : grid.blocks) blocks.push_back(makeFlowBlock(b));
  FlowSolver solver(std::move(blocks), grid.kinds, test::fluxScheme("hllew"),
                    freestream(0.84, 3.06 * kDeg), Reconstruction{});
  solver.initializeFreestream();
  UnsteadyFlow unsteady(solver, 1);
  const double dt = 0.2, omega = 1.0;
  double worst = 0.0;
  for (int n = 1; n <= 12; ++n) {
    unsteady.beginStep(dt, 0.5);
    for (int p = 0; p < 3; ++p) {
      unsteady.moveGrid(wing.placed(std::sin(omega * n * dt)));
      unsteady.subiterate();
    }
    unsteady.endStep();
    worst = std::max(worst, test::worstFreeStreamDeviation(solver));
  }
  std::printf("worst deviation from the free stream: %.3e\n", worst);
  EXPECT_LT(worst, 1e-12);
}

}  // namespace
}  // namespace gustwb::flow
