// The discrete geometric conservation law: a uniform flow stays uniform, to round-off, on grids
// that translate, rotate and deform sinusoidally, for BDF2 (phi = 0.5) with subiterations and
// for the first-order scheme; and a uniform gust over the whole field changes nothing without a
// body. The checks are of the state itself (max |W - W_inf| over every interior cell), not only
// of a residual.
#include <cmath>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "flow/unsteady_solver.hpp"
#include "mesh/mesh_motion.hpp"
#include "mesh/naca_c_grid.hpp"
#include "mesh/swept_volume.hpp"
#include "support/free_stream_deviation.hpp"
#include "support/test_support.hpp"

namespace gustwb::flow {
namespace {

double worstDeviation(const FlowSolver& solver) {
  return test::worstFreeStreamDeviation(solver);
}

// A coarse C-grid about a NACA 0012 with the free stream on every face (the wake cut is an
// interface): the test is of the moving discretisation, not of a body.
std::unique_ptr<FlowSolver> freestreamOnCGrid() {
  mesh::NacaCGridSettings n;
  n.points_around = 65;
  n.points_normal = 17;
  n.points_wake = 9;
  n.far_field = 10.0;
  std::vector<FlowBlock> blocks;
  blocks.push_back(makeFlowBlock(mesh::nacaCGrid(n)));
  const FaceKinds kinds = {{"kmin", BoundaryKind::FarField},
                           {"kmax", BoundaryKind::FarField},
                           {"jmin", BoundaryKind::FarField},
                           {"jmax", BoundaryKind::FarField}};
  auto solver = std::make_unique<FlowSolver>(std::move(blocks), std::vector<FaceKinds>{kinds},
                                             test::fluxScheme("hllew"),
                                             freestream(0.6, 2.0 * M_PI / 180.0), Reconstruction{});
  solver->initializeFreestream();
  return solver;
}

// Runs steps of the grid translating, rotating about the quarter chord and bending (a smooth
// camber-like mode), all sinusoidal, and returns the worst deviation from the free stream.
double runMovingGrid(FlowSolver& solver, double phi, int subiterations, int steps,
                     int multigrid_levels = 1) {
  std::vector<mesh::StructuredBlock> base;
  for (const auto& b : solver.blocks()) base.push_back(b.grid);
  // Points at mid-span (the grid spans y from 0 to -1): the taper is then the same on both planes
  // and the grid stays an extrusion, as a 2D grid must.
  std::vector<Eigen::Vector3d> wall = {{0.0, -0.5, 0.0}, {0.5, -0.5, 0.0}, {1.0, -0.5, 0.0}};
  mesh::GridMotion motion(base, wall, 0.5, 4.0);
  std::vector<std::vector<Eigen::Vector3d>> shape(base.size());
  for (std::size_t bi = 0; bi < base.size(); ++bi)
    for (std::size_t p = 0; p < base[bi].pointCount(); ++p)
      shape[bi].push_back({0.0, 0.0, 0.05 * base[bi].x[p] * base[bi].x[p]});
  motion.addMode(shape);
  UnsteadyFlow unsteady(solver, multigrid_levels);
  const double dt = 0.25, omega = 0.8;
  std::vector<mesh::StructuredBlock> grids;
  double worst = 0.0;
  for (int n = 1; n <= steps; ++n) {
    const double t = n * dt, s = std::sin(omega * t);
    mesh::RigidMotion rigid;
    rigid.centre = {0.25, 0.0, 0.0};
    rigid.theta = 0.1 * s;
    rigid.translation = {0.05 * s, 0.0, 0.2 * s};
    const double q[1] = {s};
    unsteady.beginStep(dt, phi);
    for (int p = 0; p < subiterations; ++p) {
      motion.place(rigid, q, grids);
      unsteady.moveGrid(grids);
      unsteady.subiterate();
    }
    unsteady.endStep();
    worst = std::max(worst, worstDeviation(solver));
  }
  return worst;
}

TEST(MovingGrid, UniformFlowStaysUniformOnATranslatingRotatingDeformingGridWithBdf2) {
  auto solver = freestreamOnCGrid();
  EXPECT_LT(runMovingGrid(*solver, 0.5, 3, 30), 1e-12);
}

TEST(MovingGrid, UniformFlowStaysUniformWithMultigridInDualTime) {
  // The coarse levels take the fine faces' grid fluxes summed: they must keep it uniform too.
  auto solver = freestreamOnCGrid();
  EXPECT_LT(runMovingGrid(*solver, 0.5, 3, 20, 3), 1e-12);
}

TEST(MovingGrid, AMotionThatBreaksA2DExtrusionIsRefused) {
  auto solver = freestreamOnCGrid();
  UnsteadyFlow unsteady(*solver);
  std::vector<mesh::StructuredBlock> grids;
  for (const auto& b : solver->blocks()) grids.push_back(b.grid);
  for (std::size_t p = 0; p < grids[0].pointCount(); ++p)
    if (grids[0].y[p] < -0.5) grids[0].z[p] *= 1.01;  // one span plane only
  unsteady.beginStep(0.1, 0.5);
  try {
    unsteady.moveGrid(grids);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("extrusion"));
  }
}

TEST(MovingGrid, UniformFlowStaysUniformWithTheFirstOrderScheme) {
  auto solver = freestreamOnCGrid();
  EXPECT_LT(runMovingGrid(*solver, 0.0, 1, 30), 1e-12);
}

TEST(MovingGrid, SweptVolumesCloseEveryCellOfARandomlyDeformed3DBlock) {
  // Non-planar faces everywhere: the discrete GCL must not rest on planar faces or on 2D.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.08, 0.08);
  mesh::StructuredBlock a, b;
  a.name = "box";
  a.resize(6, 5, 4);
  for (std::size_t k = 0; k < 4; ++k)
    for (std::size_t j = 0; j < 5; ++j)
      for (std::size_t i = 0; i < 6; ++i) {
        const std::size_t n = a.index(i, j, k);
        a.x[n] = 0.3 * double(i) + jitter(rng);
        a.y[n] = 0.25 * double(j) + jitter(rng);
        a.z[n] = 0.35 * double(k) + jitter(rng);
      }
  b = a;
  for (std::size_t n = 0; n < b.pointCount(); ++n) {
    b.x[n] += jitter(rng) + 0.3;
    b.y[n] += jitter(rng);
    b.z[n] += jitter(rng) - 0.2;
  }
  const auto va = mesh::computeMetrics(a), vb = mesh::computeMetrics(b);
  const auto swept = mesh::sweptVolumes(a, b);
  double worst = 0.0;
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t j = 0; j < 4; ++j)
      for (std::size_t i = 0; i < 5; ++i) {
        const auto& f = vb.faces;
        const double out = swept[0][f[0].index(i + 1, j, k)] - swept[0][f[0].index(i, j, k)] +
                           swept[1][f[1].index(i, j + 1, k)] - swept[1][f[1].index(i, j, k)] +
                           swept[2][f[2].index(i, j, k + 1)] - swept[2][f[2].index(i, j, k)];
        const std::size_t c = vb.cell(i, j, k);
        worst = std::max(worst, std::abs(out - (vb.volume[c] - va.volume[c])) / va.volume[c]);
      }
  EXPECT_LT(worst, 1e-13);
  // A face moved along its own normal by h sweeps its area times h, with the sign of S.
  mesh::StructuredBlock c = a;
  for (double& z : c.z) z += 0.01;
  const auto up = mesh::sweptVolumes(a, c);
  const auto& kfaces = va.faces[2];
  const std::size_t f = kfaces.index(2, 2, 1);
  EXPECT_NEAR(up[2][f], 0.01 * kfaces.z[f], 1e-15);
  // A skipped direction (a 2D block's thin one) gets zeros; the others are as without the skip.
  const auto skipped = mesh::sweptVolumes(a, b, {false, true, false});
  ASSERT_EQ(skipped[1].size(), swept[1].size());
  for (double v : skipped[1]) EXPECT_EQ(v, 0.0);
  bool nonzero = false;
  for (double v : swept[1]) nonzero |= v != 0.0;
  EXPECT_TRUE(nonzero);  // so that the zeros above are the skip's
  EXPECT_EQ(skipped[0], swept[0]);
  EXPECT_EQ(skipped[2], swept[2]);
}

TEST(MovingGrid, AUniformGustOverTheWholeFieldLeavesAUniformFlowUniform) {
  // The field-velocity gust with its GCL source: no body, so nothing may happen, for a gust
  // that varies along x (a 1-cos ramp crossing the grid) as well.
  auto solver = freestreamOnCGrid();
  UnsteadyFlow unsteady(*solver);
  auto gust = test::makePlugin<GustProfile>(
      "one_minus_cosine", "amplitude_m_s: 30\ngradient_chords: 3\nstart_chords: -4\n");
  double worst = 0.0;
  for (int n = 1; n <= 20; ++n) {
    unsteady.beginStep(0.5, 0.5);
    for (int p = 0; p < 3; ++p) {
      unsteady.setGust(*gust, 0.5 * n, 0.25);
      unsteady.subiterate();
    }
    unsteady.endStep();
    worst = std::max(worst, worstDeviation(*solver));
  }
  EXPECT_LT(worst, 1e-12);
}

}  // namespace
}  // namespace gustwb::flow
