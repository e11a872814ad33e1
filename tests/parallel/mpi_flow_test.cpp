// The flow solver over MPI ranks (issue 18; DESIGN.md, Parallel), run by ctest under
// `mpirun -np N` for N = 1 .. 4: every rank computes the case alone (one rank, one thread) and
// distributed over the run's ranks (and, again, with two threads a rank), and the blocks it owns
// must hold the same bits as its serial copy, the norms every rank sees the serial norms. A rank
// whose check fails fails mpirun.
#include <gtest/gtest.h>

#include "parallel/ranks.hpp"
#include "support/split_wing_case.hpp"

namespace gustwb::parallel {
namespace {

void expectOwnedBlocksEqual(const test::ParallelRun& distributed, const test::ParallelRun& alone) {
  ASSERT_EQ(distributed.q.size(), alone.q.size());
  std::size_t owned = 0;
  for (std::size_t bi = 0; bi < alone.q.size(); ++bi) {
    if (distributed.q[bi].empty()) continue;
    ++owned;
    EXPECT_EQ(distributed.q[bi], alone.q[bi])
        << "block " << bi << " on rank " << Ranks::world().rank();
  }
  EXPECT_GT(owned, 0u);  // every rank owns some of the blocks
  EXPECT_EQ(distributed.norms, alone.norms);
}

// The collectives a sweep steers by: rank 0's values everywhere; every rank's in rank order.
TEST(MpiRanks, BroadcastGivesRankZerosValuesAndGatherEachRanksInOrder) {
  const Ranks& ranks = Ranks::world();
  std::vector<double> v{10.0 + ranks.rank(), -0.5 * ranks.rank(), 3.25};
  ranks.broadcast(v);
  EXPECT_EQ(v, (std::vector<double>{10.0, 0.0, 3.25})) << "rank " << ranks.rank();
  const std::vector<double> each = ranks.gather(1.5 * ranks.rank());
  ASSERT_EQ(each.size(), std::size_t(ranks.size()));
  for (int r = 0; r < ranks.size(); ++r) EXPECT_EQ(each[std::size_t(r)], 1.5 * r);
}

// What rank 0 writes (checkpoints, the wall of a field output): every block's data from its
// owner to rank 0, in block order whatever the owners; the others receive nothing (and free
// their own as they send it). Blocks of different sizes, owned out of order (block 0 by the last
// rank).
TEST(MpiRanks, GatherBlocksBringsEachBlockFromItsOwnerToRankZeroAlone) {
  const Ranks& ranks = Ranks::world();
  const std::size_t blocks = 7;
  std::vector<int> owner(blocks);
  for (std::size_t b = 0; b < blocks; ++b) owner[b] = int(blocks - 1 - b) % ranks.size();
  auto value = [](std::size_t b, std::size_t n) { return 100.0 * double(b) + double(n) + 0.25; };
  std::vector<std::vector<double>> data(blocks);
  for (std::size_t b = 0; b < blocks; ++b) {
    const bool mine = owner[b] == ranks.rank();
    if (!mine && ranks.rank() != 0) continue;  // a block not here is not sized here
    data[b].assign(b + 1, -1.0);
    if (mine)
      for (std::size_t n = 0; n <= b; ++n) data[b][n] = value(b, n);
  }
  ranks.gatherBlocks(owner, data);
  for (std::size_t b = 0; b < blocks; ++b) {
    if (ranks.rank() != 0) {
      EXPECT_TRUE(data[b].empty()) << "block " << b << " on rank " << ranks.rank();
      continue;
    }
    ASSERT_EQ(data[b].size(), b + 1);
    for (std::size_t n = 0; n <= b; ++n)
      EXPECT_EQ(data[b][n], value(b, n)) << "block " << b << " on rank " << ranks.rank();
  }
  std::string text = ranks.rank() == 0 ? std::string("/runs/case a") : std::string(3, 'x');
  ranks.broadcast(text);
  EXPECT_EQ(text, "/runs/case a") << "rank " << ranks.rank();
}

TEST(MpiFlow, SteadyMultigridCyclesGiveTheSerialBitsOnEveryRank) {
  for (bool viscous : {false, true}) {
    SCOPED_TRACE(viscous ? "Baldwin-Lomax, implicit lines" : "Euler");
    const test::ParallelRun alone = test::steadyRun(viscous, 1, Ranks::single());
    for (int threads : {1, 2}) {
      SCOPED_TRACE(threads);
      expectOwnedBlocksEqual(test::steadyRun(viscous, threads, Ranks::world()), alone);
    }
  }
}

// A rank holds the flow arrays of its own blocks only (flow/flow_block.hpp, BlockStorage): of the
// others it keeps the grids, rank 0 their metrics too, and no state or work arrays. gatherState
// sends rank 0 the others' Q and W, which are then the serial run's bits; the other ranks still
// hold none.
TEST(MpiFlow, ARankHoldsItsOwnBlocksFlowArraysAndRankZeroIsSentTheOthersToWrite) {
  const Ranks& ranks = Ranks::world();
  const test::ParallelRun alone = test::steadyRun(false, 1, Ranks::single());
  flow::FlowSolver solver = test::splitWing(false);
  solver.setParallel(1, ranks);
  for (std::size_t bi = 0; bi < solver.blocks().size(); ++bi) {
    const flow::FlowBlock& b = solver.blocks()[bi];
    SCOPED_TRACE(testing::Message() << "block " << bi << " on rank " << ranks.rank());
    const std::size_t n = solver.threads().owns(bi) ? b.size() : 0;
    EXPECT_EQ(b.holdsState(), n > 0);
    for (const flow::Field* f : {&b.W, &b.Q, &b.R, &b.dQ})
      for (const auto& v : f->v) EXPECT_EQ(v.size(), n);
    EXPECT_EQ(b.diagonal.size(), n);
    // The metrics: the owner's and rank 0's (Geometry); the other ranks keep the grid alone.
    const bool metrics = n > 0 || ranks.rank() == 0;
    EXPECT_EQ(b.holdsMetrics(), metrics);
    EXPECT_EQ(b.metrics.volume.size(),
              metrics ? std::size_t(b.cells[0] * b.cells[1] * b.cells[2]) : 0u);
    EXPECT_EQ(b.grid.pointCount(),
              std::size_t((b.cells[0] + 1) * (b.cells[1] + 1) * (b.cells[2] + 1)));
  }
  flow::SteadySettings s;
  s.iterations = 6;
  s.multigrid_levels = 3;
  s.multigrid_cycle_index = 2;
  s.residual_drop = 20;
  solver.solveSteady(s);
  solver.gatherState();
  for (std::size_t bi = 0; bi < solver.blocks().size(); ++bi) {
    const flow::FlowBlock& b = solver.blocks()[bi];
    SCOPED_TRACE(testing::Message() << "block " << bi << " on rank " << ranks.rank());
    if (ranks.rank() != 0 && !solver.threads().owns(bi)) {
      EXPECT_FALSE(b.holdsState());
      continue;
    }
    std::vector<double> q;
    for (const auto& v : b.Q.v) q.insert(q.end(), v.begin(), v.end());
    EXPECT_EQ(q, alone.q[bi]);
    EXPECT_EQ(b.W.v[4].size(), b.size());
  }
}

TEST(MpiFlow, TimeStepsOfAPitchingGridGiveTheSerialBitsOnEveryRank) {
  const test::ParallelRun alone = test::pitchingRun(1, Ranks::single());
  expectOwnedBlocksEqual(test::pitchingRun(1, Ranks::world()), alone);
}

}  // namespace
}  // namespace gustwb::parallel

int main(int argc, char** argv) {
  gustwb::parallel::MpiSession mpi(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  // Only rank 0 prints the progress; every rank prints its failures.
  if (gustwb::parallel::Ranks::world().rank() != 0) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  return RUN_ALL_TESTS();
}
