// Threads over blocks (parallel/block_threads.hpp): the blocks balanced over the threads, errors
// named by the first failing block at any thread count, and the flow solver's results the same
// bits with 1, 2 and 3 threads (DESIGN.md, Parallel) on a 3D wing grid split into blocks:
// steady multigrid cycles, Euler and thin-layer Navier-Stokes with Baldwin-Lomax and implicit
// lines, and time steps of a pitching grid.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "flow/steady_solver.hpp"
#include "flow/unsteady_solver.hpp"
#include "gustwb/turbulence_model.hpp"
#include "mesh/block_split.hpp"
#include "mesh/mesh_motion.hpp"
#include "mesh/wing_c_h_grid.hpp"
#include "parallel/block_threads.hpp"
#include "support/test_support.hpp"

namespace gustwb::parallel {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(BlockThreads, EveryBlockOnceTheLargestFirstToTheLeastLoadedThread) {
  // Cells 10, 70, 30, 40, 50 over 2 threads, largest first, each to the lighter thread: 70 -> 0,
  // 50 -> 1, 40 -> 1 (50 < 70), 30 -> 0 (70 < 90), 10 -> 1 (90 < 100).
  const BlockThreads t({10, 70, 30, 40, 50}, 2);
  ASSERT_EQ(t.threads(), 2);
  EXPECT_EQ(t.blocksOfSlot()[0], (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(t.blocksOfSlot()[1], (std::vector<std::size_t>{0, 3, 4}));
  std::vector<int> seen(5, 0), slot_of(5, -1);
  t.forEach(5, [&](std::size_t bi, int slot) {
    ++seen[bi];
    slot_of[bi] = slot;
  });
  EXPECT_EQ(seen, (std::vector<int>{1, 1, 1, 1, 1}));
  EXPECT_EQ(slot_of, (std::vector<int>{1, 0, 0, 1, 1}));
}

TEST(BlockThreads, MoreThreadsThanBlocksLeaveTheRestIdle) {
  const BlockThreads t({5, 5}, 4);
  std::vector<int> seen(2, 0);
  t.forEach(2, [&](std::size_t bi, int) { ++seen[bi]; });
  EXPECT_EQ(seen, (std::vector<int>{1, 1}));
}

TEST(BlockThreads, TheFirstFailingBlockInBlockOrderIsReportedAtAnyThreadCount) {
  for (int threads : {1, 2, 3}) {
    SCOPED_TRACE(threads);
    const BlockThreads t({1, 1, 1, 1, 1, 1}, threads);
    std::atomic<int> done = 0;
    try {
      t.forEach(6, [&](std::size_t bi, int) {
        if (bi == 4 || bi == 2) throw std::runtime_error("block " + std::to_string(bi));
        ++done;
      });
      ADD_FAILURE() << "no error";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "block 2");
    }
    EXPECT_EQ(done, 4);  // every other block still ran
  }
}

TEST(BlockThreads, SumsAreAddedInBlockOrder) {
  // 1 + 1e16 - 1e16 + ... : a sum in any other order gives another value.
  const std::vector<double> part{1.0, 1e16, -1e16, 1.0, 3.0};
  double serial = 0.0;
  for (double p : part) serial += p;
  for (int threads : {1, 2, 3}) {
    const BlockThreads t({1, 2, 3, 4, 5}, threads);
    EXPECT_EQ(sumOverBlocks(t, 5, [&](std::size_t bi) { return part[bi]; }), serial);
  }
}

const TurbulenceModel& baldwinLomax() {
  static std::unique_ptr<TurbulenceModel> made;
  if (!made) {
    const PluginEntry& e = test::registry().find(PluginKind::Turbulence, "baldwin_lomax");
    Diagnostics d;
    io::YamlNode empty;
    empty.kind = io::YamlNode::Kind::Map;
    made = test::registry().create<TurbulenceModel>(e, test::validate(e, empty, ".", d),
                                                    test::quietContext());
  }
  return *made;
}

// The swept wing of the 3D verification tests on its coarse C-H grid, split into blocks of at
// most 3000 cells (cell counts kept a multiple of 4: three multigrid levels).
flow::FlowSolver splitWing(bool viscous) {
  AircraftGeometry g;
  g.half_model = true;
  WingStation root, tip;
  root.chord = 1.0;
  root.thickness = tip.thickness = 0.12;
  tip.leading_edge = Eigen::Vector3d(1.5 * std::tan(40.0 * kDeg), 1.5, 0.0);
  tip.chord = 0.4;
  g.wing.stations = {root, tip};
  mesh::WingGridSettings s;
  s.level = 0;
  s.cells_section = 32;
  s.wall_spacing_fine = 5e-4;
  const mesh::GridSet whole = mesh::wingCHGrid(g, s);
  std::vector<flow::FlowBlock> blocks;
  std::vector<flow::FaceKinds> kinds;
  for (auto& p : mesh::splitBlocks(whole.blocks, 3000, 4, {true, false, true})) {
    kinds.push_back(whole.kinds[p.parent]);
    blocks.push_back(flow::makeFlowBlock(p.block));
  }
  flow::FlowSolver solver(std::move(blocks), kinds, test::fluxScheme("roe"),
                          flow::freestream(0.84, 3.06 * kDeg), flow::Reconstruction{});
  if (viscous) {
    flow::ViscousSettings v;
    v.reynolds = 1e6;
    v.mach = 0.84;
    solver.setViscous(v);
    solver.setTurbulence(baldwinLomax());
    solver.setImplicitLines(true);
  }
  solver.initializeFreestream();
  return solver;
}

// Every interior and halo value of Q of every block.
std::vector<double> state(const flow::FlowSolver& solver) {
  std::vector<double> out;
  for (const auto& b : solver.blocks())
    for (const auto& v : b.Q.v) out.insert(out.end(), v.begin(), v.end());
  return out;
}

std::vector<double> steadyRun(int threads, bool viscous, std::vector<double>& residuals) {
  flow::FlowSolver solver = splitWing(viscous);
  solver.setThreads(threads);
  flow::SteadySettings s;
  s.iterations = 6;
  s.multigrid_levels = 3;
  s.multigrid_cycle_index = 2;
  s.residual_drop = 20;
  residuals = solver.solveSteady(s).residuals;
  return state(solver);
}

TEST(BlockThreads, SteadyMultigridCyclesGiveTheSameBitsAtAnyThreadCount) {
  for (bool viscous : {false, true}) {
    SCOPED_TRACE(viscous ? "Baldwin-Lomax, implicit lines" : "Euler");
    std::vector<double> r1, r;
    const std::vector<double> one = steadyRun(1, viscous, r1);
    ASSERT_GT(splitWing(viscous).blocks().size(), 6u);
    ASSERT_GT(r1.front(), r1.back());  // the cycles did converge the flow
    for (int threads : {2, 3}) {
      SCOPED_TRACE(threads);
      EXPECT_EQ(steadyRun(threads, viscous, r), one);
      EXPECT_EQ(r, r1);
    }
  }
}

std::vector<double> pitchingSteps(int threads) {
  flow::FlowSolver solver = splitWing(false);
  solver.setThreads(threads);
  flow::SteadySettings s;
  s.iterations = 3;
  s.multigrid_levels = 2;
  solver.solveSteady(s);
  flow::UnsteadyFlow unsteady(solver, 2, 1.0);
  std::vector<mesh::StructuredBlock> base, grids;
  for (const auto& blk : solver.blocks()) base.push_back(blk.grid);
  mesh::GridMotion motion(base, {}, 0.0, 1.0);
  std::vector<double> residuals;
  for (int n = 1; n <= 2; ++n) {
    mesh::RigidMotion rigid;
    rigid.centre = {0.25, 0.0, 0.0};
    rigid.theta = 0.5 * kDeg * n;
    motion.place(rigid, {}, grids);
    unsteady.beginStep(0.05, 0.5);
    unsteady.moveGrid(grids);
    for (int p = 0; p < 2; ++p) residuals.push_back(unsteady.subiterate());
    unsteady.endStep();
  }
  std::vector<double> out = state(solver);
  out.insert(out.end(), residuals.begin(), residuals.end());
  return out;
}

TEST(BlockThreads, TimeStepsOfAPitchingGridGiveTheSameBitsAtAnyThreadCount) {
  const std::vector<double> one = pitchingSteps(1);
  EXPECT_EQ(pitchingSteps(2), one);
  EXPECT_EQ(pitchingSteps(3), one);
}

}  // namespace
}  // namespace gustwb::parallel
