// The lines the flow kernels run along (flow/flow_block.hpp): the contiguous direction is i, or
// j where i is thin (the 2D blocks gustwb reads and generates are thin in i), its stride 1;
// forEachLine visits every interior cell once, in memory order (reversed: backwards), so that a
// kernel written line by line along it sees the cells in the order of a loop over k, j, i. And
// what a block holds (BlockStorage).
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "flow/flow_block.hpp"
#include "support/unit_box.hpp"

namespace gustwb::flow {
namespace {

// A box of ni x nj x nk cells, unit cells.
FlowBlock box(std::size_t ni, std::size_t nj, std::size_t nk) {
  return makeFlowBlock(test::unitBox(ni, nj, nk));
}

// The interior cells in the order of for k, for j, for i.
std::vector<long> loopOrder(const FlowBlock& b) {
  std::vector<long> m;
  for (long k = 0; k < b.cells[2]; ++k)
    for (long j = 0; j < b.cells[1]; ++j)
      for (long i = 0; i < b.cells[0]; ++i) m.push_back(b.index(i, j, k));
  return m;
}

std::vector<long> lineOrder(const FlowBlock& b, bool reversed) {
  const int a = b.contiguous();
  std::vector<long> m;
  forEachLine(
      b,
      [&](const std::array<long, 3>& ijk) {
        EXPECT_EQ(ijk[std::size_t(a)], 0);
        const long m0 = b.index(ijk[0], ijk[1], ijk[2]);
        std::vector<long> line;
        for (long i = 0; i < b.cells[std::size_t(a)]; ++i) line.push_back(m0 + i);
        if (reversed) std::reverse(line.begin(), line.end());
        m.insert(m.end(), line.begin(), line.end());
      },
      reversed);
  return m;
}

TEST(FlowBlockLines, TheContiguousDirectionHasUnitStride) {
  const FlowBlock cube = box(4, 3, 5), section = box(1, 6, 4), column = box(1, 1, 7);
  EXPECT_EQ(cube.contiguous(), 0);
  EXPECT_EQ(section.contiguous(), 1);
  EXPECT_EQ(column.contiguous(), 2);
  for (const FlowBlock* b : {&cube, &section, &column}) {
    const int a = b->contiguous();
    EXPECT_EQ(b->stride[std::size_t(a)], 1) << "direction " << a;
    std::array<long, 3> next{0, 0, 0};
    next[std::size_t(a)] = 1;
    EXPECT_EQ(b->index(next[0], next[1], next[2]) - b->index(0, 0, 0), 1);
  }
}

TEST(FlowBlockLines, EveryInteriorCellOnceInMemoryOrder) {
  for (const FlowBlock& b : {box(4, 3, 5), box(1, 6, 4), box(5, 1, 3), box(1, 1, 7)}) {
    const std::vector<long> loop = loopOrder(b);
    EXPECT_EQ(lineOrder(b, false), loop);
    EXPECT_EQ(lineOrder(b, true), std::vector<long>(loop.rbegin(), loop.rend()));
  }
}

// A block another rank owns keeps its grid and metrics and none of the flow's cell arrays
// (BlockStorage::Geometry, flow/flow_block.hpp), or its grid alone (Grid); made Full again, it
// has every array of a new block, zero, and the metrics of its grid, and the arrays a run adds
// (the forcing, mu_t, the unsteady terms) stay its own.
TEST(FlowBlockStorage, GeometryReleasesEveryFlowArrayAndFullGivesThemBackAsZeros) {
  FlowBlock b = box(4, 3, 5);
  ASSERT_TRUE(b.holdsState());
  for (Field* f : {&b.W, &b.Q, &b.R, &b.dQ})
    for (const auto& v : f->v) EXPECT_EQ(v.size(), b.size());
  b.Q.v[0].assign(b.size(), 1.5);
  b.P.resize(b.size());
  b.time_source.resize(b.size());
  b.mu_t.assign(b.size(), 3.0);
  b.time_diagonal.assign(b.size(), 2.0);
  b.gust_flux_sum.assign(b.size(), 1.0);
  b.viscous_lambda[1].assign(b.size(), 1.0);
  b.grid_flux[0].assign(b.metrics.faces[0].x.size(), 1.0);
  const std::size_t cells = b.metrics.volume.size();
  setStorage(b, BlockStorage::Geometry);
  EXPECT_FALSE(b.holdsState());
  for (const Field* f : {&b.W, &b.Q, &b.R, &b.dQ, &b.P, &b.time_source})
    for (const auto& v : f->v) EXPECT_EQ(v.capacity(), 0u);
  for (const std::vector<double>* v : {&b.diagonal, &b.mu_t, &b.time_diagonal, &b.gust_flux_sum,
                                       &b.viscous_lambda[1], &b.grid_flux[0]})
    EXPECT_EQ(v->capacity(), 0u);
  EXPECT_EQ(b.metrics.volume.size(), cells);
  EXPECT_EQ(b.grid.pointCount(), std::size_t(5 * 4 * 6));
  setStorage(b, BlockStorage::Full);
  EXPECT_TRUE(b.holdsState());
  for (const Field* f : {&b.W, &b.Q, &b.R, &b.dQ})
    for (const auto& v : f->v) EXPECT_EQ(v, std::vector<double>(b.size(), 0.0));
  EXPECT_EQ(b.diagonal, std::vector<double>(b.size(), 0.0));
  EXPECT_TRUE(b.P.v[0].empty());
  EXPECT_TRUE(b.mu_t.empty());
  // Grid: the metrics go too, and come back the same from the grid.
  const mesh::BlockMetrics before = b.metrics;
  setStorage(b, BlockStorage::Grid);
  EXPECT_FALSE(b.holdsState());
  EXPECT_FALSE(b.holdsMetrics());
  EXPECT_EQ(b.metrics.volume.capacity(), 0u);
  for (const mesh::FaceVectors& S : b.metrics.faces)
    for (const auto* v : {&S.x, &S.y, &S.z, &S.area}) EXPECT_EQ(v->capacity(), 0u);
  EXPECT_EQ(b.grid.pointCount(), std::size_t(5 * 4 * 6));
  setStorage(b, BlockStorage::Full);
  EXPECT_TRUE(b.holdsMetrics());
  EXPECT_EQ(b.metrics.volume, before.volume);
  for (int d = 0; d < 3; ++d) EXPECT_EQ(b.metrics.faces[d].z, before.faces[d].z);
}

}  // namespace
}  // namespace gustwb::flow
