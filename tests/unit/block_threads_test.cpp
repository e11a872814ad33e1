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

#include "parallel/block_threads.hpp"
#include "support/split_wing_case.hpp"

namespace gustwb::parallel {
namespace {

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

// The balance's work (flow::blockWork): with a turbulence model, a block that holds walls counts
// 43 % more than its cells (Baldwin-Lomax over its every cell); otherwise cells alone.
TEST(BlockWork, BaldwinLomaxMakesABlockWithWallsCount43PercentMore) {
  EXPECT_EQ(flow::blockWork({100, 200, 300}, {true, false, true}, true),
            (std::vector<std::size_t>{143, 200, 429}));
  EXPECT_EQ(flow::blockWork({100, 200, 300}, {true, false, true}, false),
            (std::vector<std::size_t>{100, 200, 300}));
  // The split wing's pieces (each holds some of the wall): the solver's walls and turbulence model.
  const flow::FlowSolver turbulent = test::splitWing(true), inviscid = test::splitWing(false);
  const std::vector<std::size_t> cells = turbulent.blockCells(), work = turbulent.blockWork();
  EXPECT_EQ(inviscid.blockWork(), cells);
  std::size_t with = 0;
  for (std::size_t bi = 0; bi < cells.size(); ++bi) {
    bool wall = false;
    for (const auto& fb : turbulent.boundaries().faces()[bi])
      for (auto k : fb.kind) wall = wall || k == flow::BoundaryKind::SlipWall;
    EXPECT_EQ(work[bi], wall ? cells[bi] + cells[bi] * 43 / 100 : cells[bi]) << "block " << bi;
    with += wall;
  }
  EXPECT_GT(with, 0u);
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

TEST(BlockThreads, SteadyMultigridCyclesGiveTheSameBitsAtAnyThreadCount) {
  for (bool viscous : {false, true}) {
    SCOPED_TRACE(viscous ? "Baldwin-Lomax, implicit lines" : "Euler");
    const test::ParallelRun one = test::steadyRun(viscous, 1, Ranks::single());
    ASSERT_GT(one.q.size(), 6u);
    ASSERT_GT(one.norms.front(), one.norms.back());  // the cycles did converge the flow
    for (int threads : {2, 3}) {
      SCOPED_TRACE(threads);
      const test::ParallelRun t = test::steadyRun(viscous, threads, Ranks::single());
      EXPECT_EQ(t.q, one.q);
      EXPECT_EQ(t.norms, one.norms);
    }
  }
}

TEST(BlockThreads, TimeStepsOfAPitchingGridGiveTheSameBitsAtAnyThreadCount) {
  const test::ParallelRun one = test::pitchingRun(1, Ranks::single());
  for (int threads : {2, 3}) {
    const test::ParallelRun t = test::pitchingRun(threads, Ranks::single());
    EXPECT_EQ(t.q, one.q);
    EXPECT_EQ(t.norms, one.norms);
  }
}

}  // namespace
}  // namespace gustwb::parallel
