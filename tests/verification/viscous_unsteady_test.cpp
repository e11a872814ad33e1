// The viscous solver in time: a wall without slip moves with the grid (tangentially too), and
// the CT5 pitching case with thin-layer terms (laminar, Re 5000, where the flow stays attached
// and steady at rest) keeps BDF2's second order.
#include <cmath>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "flow/unsteady_solver.hpp"
#include "mesh/mesh_motion.hpp"
#include "mesh/naca_c_grid.hpp"
#include "support/naca0012_case.hpp"
#include "support/pitching_case.hpp"
#include "support/test_support.hpp"

namespace gustwb::flow {
namespace {

constexpr int kLevels = 3;
constexpr double kMach = 0.755, kReynolds = 5000.0;

// A viscous C-grid for Re 5000: first cell 2e-3 c (the layer is about 0.07 c thick at
// mid-chord, 5 / sqrt(Re x)), lines normal to the wall over its first 0.3 c.
std::unique_ptr<FlowSolver> viscousNaca(double alpha_rad, bool converge) {
  mesh::NacaCGridSettings n;
  n.points_around = 65;
  n.points_normal = 33;
  n.points_wake = 11;
  n.far_field = 20.0;
  n.wall_spacing = 2e-3;
  n.orthogonal_wall = 0.3;
  n.wake_spacing_ratio = 10.0;
  ViscousSettings viscous;
  viscous.reynolds = kReynolds;
  viscous.mach = kMach;
  auto solver = test::generatedNaca(n, kMach, alpha_rad, &viscous);
  if (converge) {
    SteadySettings s;
    s.iterations = 3000;
    s.residual_drop = 8;
    s.multigrid_levels = kLevels;
    s.multigrid_cycle_index = 2;
    const SteadyResult r = solver->solveSteady(s);
    EXPECT_GE(r.orders, 8.0) << "the steady start is not converged";
  }
  return solver;
}

TEST(ViscousUnsteady, AWallWithoutSlipMovesWithTheGridTangentiallyToo) {
  // The grid pitches about the quarter chord at a steady rate: the wall's velocity is
  // omega x (x - x_c), tangential to the surface almost everywhere. The halo of a wall without
  // slip must mirror the interior cell about that velocity, so that their mean is the wall's.
  auto solver = viscousNaca(0.0, false);
  UnsteadyFlow unsteady(*solver, 1, 1.0);
  std::vector<mesh::StructuredBlock> base, grids;
  for (const auto& blk : solver->blocks()) base.push_back(blk.grid);
  mesh::GridMotion motion(base, {}, 0.0, 1.0);
  const double dt = 0.01, rate = 0.05;  // [c/V], [rad per c/V], nose up
  for (int n = 1; n <= 2; ++n) {        // two steps: BDF2 then sees a uniform rate
    mesh::RigidMotion rigid;
    rigid.centre = {0.25, 0.0, 0.0};
    rigid.theta = rate * dt * n;
    motion.place(rigid, {}, grids);
    unsteady.beginStep(dt, 0.5);
    unsteady.moveGrid(grids);
    unsteady.subiterate();
    if (n == 1) unsteady.endStep();
  }
  const FlowBlock& b = solver->blocks()[0];
  solver->boundaries().apply(solver->blocks(), solver->freestream());
  double worst = 0.0, largest = 0.0;
  int walls = 0;
  for (long j = 10; j < 54; ++j) {  // the section's faces on k = 0 (the wake cut excluded)
    const long in = b.index(0, j, 0), out = b.index(0, j, -1);
    const Eigen::Vector3d mean(0.5 * (b.W.v[1][in] + b.W.v[1][out]),
                               0.5 * (b.W.v[2][in] + b.W.v[2][out]),
                               0.5 * (b.W.v[3][in] + b.W.v[3][out]));
    const Eigen::Vector3d x = boundaryFaceCentre(b, 4, 0, j);
    // Nose up is a rotation about -y (x aft, z up): v = rate (z - z_c, 0, -(x - x_c)).
    const Eigen::Vector3d expected(rate * x.z(), 0.0, -rate * (x.x() - 0.25));
    worst = std::max(worst, (mean - expected).norm());
    largest = std::max(largest, expected.norm());
    ++walls;
  }
  EXPECT_EQ(walls, 44);
  EXPECT_GT(largest, 0.03);  // the trailing edge moves at 0.0375 V
  // The BDF2 rate of a uniform rotation is exact to O(dt^2 theta) in the chord, the normal part
  // comes from the swept volumes: 1e-6 of V.
  EXPECT_LT(worst, 1e-6);
}

// The residual's halo cells are zero from the allocation on, and no pass writes them (the
// inviscid passes write interior cells, the viscous terms skip halo cells, the forcing and the
// time terms add zero halos, a coarse level's R is its forcing's copy): so nothing clears them at
// each residual. Checked after W-cycles of the steady solver and dual-time subiterations on
// a pitching grid, with thin-layer terms, on every level's blocks through the finest's R.
TEST(ViscousUnsteady, TheResidualsHaloCellsStayZero) {
  auto solver = viscousNaca(0.02, false);
  auto haloEntries = [&] {
    long nonzero = 0, halos = 0;
    for (const FlowBlock& b : solver->blocks()) {
      std::vector<bool> interior(b.size(), false);
      for (long k = 0; k < b.cells[2]; ++k)
        for (long j = 0; j < b.cells[1]; ++j)
          for (long i = 0; i < b.cells[0]; ++i) interior[std::size_t(b.index(i, j, k))] = true;
      for (const auto& r : b.R.v)
        for (std::size_t m = 0; m < b.size(); ++m)
          if (!interior[m]) {
            ++halos;
            nonzero += r[m] != 0.0;
          }
    }
    EXPECT_GT(halos, 0);
    return nonzero;
  };
  SteadySettings s;
  s.iterations = 20;
  s.multigrid_levels = kLevels;
  s.multigrid_cycle_index = 2;
  solver->solveSteady(s);
  EXPECT_EQ(haloEntries(), 0) << "after the steady W-cycles";
  UnsteadyFlow unsteady(*solver, kLevels, 1.0, 2);
  std::vector<mesh::StructuredBlock> base, grids;
  for (const auto& blk : solver->blocks()) base.push_back(blk.grid);
  mesh::GridMotion motion(base, {}, 0.0, 1.0);
  for (int n = 1; n <= 2; ++n) {
    mesh::RigidMotion rigid;
    rigid.centre = {0.25, 0.0, 0.0};
    rigid.theta = 0.01 * n;
    motion.place(rigid, {}, grids);
    unsteady.beginStep(0.05, 0.5);
    unsteady.moveGrid(grids);
    for (int p = 0; p < 3; ++p) unsteady.subiterate();
    unsteady.endStep();
  }
  solver->evaluateResidual();
  EXPECT_EQ(haloEntries(), 0) << "after the subiterations on the pitching grid";
}

TEST(ViscousUnsteady, ThePitchingCaseWithThinLayerTermsIsSecondOrderInTime) {
  const auto start = viscousNaca(0.016 * M_PI / 180.0, true);
  const double dt = 0.4;
  const int steps = 24;
  const auto [order, c4] = test::timeRefinement(*start, kLevels, dt, steps, 5.0);
  RecordProperty("observed_order", fmt::format("{:.3f}", order));
  RecordProperty("CL_end", fmt::format("{:.5f}", c4.back()));
  EXPECT_LT(c4.back(), -0.05);  // nose down 2.5 deg at the end, less lift than inviscid
  EXPECT_GE(order, 1.8);
  EXPECT_LE(order, 2.2);
}

}  // namespace
}  // namespace gustwb::flow
