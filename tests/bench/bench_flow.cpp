// The cost of one steady iteration of the Euler solver on the shared 257 x 65 NACA 0012 C-grid
// (16384 cells, 2D): the residual (MUSCL + flux plugin), the LU-SGS sweep pair, and a whole
// iteration. Items are cells, so items_per_second inverts to seconds per cell per iteration.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <ctime>
#include <fstream>

#include "flow/multigrid.hpp"
#include "flow/steady_solver.hpp"
#include "io/plot3d.hpp"
#include "mesh/block_split.hpp"
#include "mesh/wing_c_h_grid.hpp"
#include "support/naca0012_case.hpp"
#include "support/test_support.hpp"

namespace gustwb::flow {
namespace {

std::unique_ptr<FlowSolver> naca0012() {
  auto solver = test::naca0012OnSharedGrid();
  for (int it = 0; it < 200; ++it) solver->iterate(20.0, 1.0);  // a developed flow
  return solver;
}

void BM_EulerIteration(benchmark::State& state) {
  auto solver = naca0012();
  for (auto _ : state) benchmark::DoNotOptimize(solver->iterate(100.0, 1.0));
  state.SetItemsProcessed(state.iterations() * std::int64_t(solver->cells()));
}
BENCHMARK(BM_EulerIteration)->Unit(benchmark::kMillisecond);

void BM_EulerResidual(benchmark::State& state) {
  auto solver = naca0012();
  InviscidResidual residual(test::fluxScheme("hllew"), GasModel{1.4}, Reconstruction{});
  for (auto _ : state) residual.compute(solver->blocks()[0]);
  state.SetItemsProcessed(state.iterations() * std::int64_t(solver->cells()));
}
BENCHMARK(BM_EulerResidual)->Unit(benchmark::kMillisecond);

void BM_LuSgsSweepPair(benchmark::State& state) {
  auto solver = naca0012();
  LuSgs lusgs(1.4);
  for (auto _ : state) lusgs.solve(solver->blocks()[0], 100.0, 1.0);
  state.SetItemsProcessed(state.iterations() * std::int64_t(solver->cells()));
}
BENCHMARK(BM_LuSgsSweepPair)->Unit(benchmark::kMillisecond);

// The same sweep pair implicit along the wall-normal lines (k), the wake's lines joined through
// the cut: 5 x 5 block Thomas on every line.
void BM_LuSgsLineSweepPair(benchmark::State& state) {
  auto solver = naca0012();
  solver->setImplicitLines(true);
  LuSgs lusgs(1.4);
  for (auto _ : state) lusgs.solve(solver->blocks()[0], 100.0, 1.0);
  state.SetItemsProcessed(state.iterations() * std::int64_t(solver->cells()));
}
BENCHMARK(BM_LuSgsLineSweepPair)->Unit(benchmark::kMillisecond);

// 3D: a 48 x 48 x 48 box (110592 cells) with a bump-free sheared grid, far field all round,
// a developed free stream: the cost of a 3D iteration per cell.
std::unique_ptr<FlowSolver> box3d() {
  mesh::StructuredBlock g;
  g.name = "box";
  const std::size_t n = 49;
  g.resize(n, n, n);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t m = g.index(i, j, k);
        g.x[m] = double(i) / 48.0 + 0.1 * double(k) / 48.0;
        g.y[m] = double(j) / 48.0;
        g.z[m] = double(k) / 48.0;
      }
  std::vector<FlowBlock> blocks;
  blocks.push_back(makeFlowBlock(g));
  FaceKinds kinds;
  for (const char* f : {"imin", "imax", "jmin", "jmax", "kmin", "kmax"})
    kinds[f] = BoundaryKind::FarField;
  auto solver = std::make_unique<FlowSolver>(std::move(blocks), std::vector<FaceKinds>{kinds},
                                             test::fluxScheme("hllew"), freestream(0.8, 0.05),
                                             Reconstruction{});
  solver->initializeFreestream();
  return solver;
}

void BM_EulerIteration3D(benchmark::State& state) {
  auto solver = box3d();
  for (auto _ : state) benchmark::DoNotOptimize(solver->iterate(100.0, 1.0));
  state.SetItemsProcessed(state.iterations() * std::int64_t(solver->cells()));
}
BENCHMARK(BM_EulerIteration3D)->Unit(benchmark::kMillisecond);

// 3D on the generated ONERA M6 grid (mesh/wing_c_h_grid.hpp, the shipped workflow's wing, one
// block): level 0 coarse (30720 cells), 1 medium (245760), 2 fine (1966080), a flow developed
// by 30 iterations. Per cell per iteration: the residual and the LU-SGS sweep pair.
std::unique_ptr<FlowSolver> onerM6(int level, std::size_t max_block_cells = 0) {
  AircraftGeometry g;
  WingStation root, tip;
  root.chord = 0.810491 / 0.64607;  // in mean chords, as the workflow's grid
  root.shape = tip.shape = SectionShape::Naca4;
  root.thickness = tip.thickness = 0.098;
  tip.leading_edge = Eigen::Vector3d(0.690670, 1.1963, 0.0) / 0.64607;
  tip.chord = 0.455914 / 0.64607;
  g.wing.stations = {root, tip};
  mesh::WingGridSettings s;
  s.level = level;
  s.wall_spacing_fine = 1e-3;
  mesh::GridSet grid = mesh::wingCHGrid(g, s);
  std::vector<FlowBlock> blocks;
  std::vector<FaceKinds> kinds;
  if (max_block_cells == 0) {
    for (const auto& b : grid.blocks) blocks.push_back(makeFlowBlock(b));
    kinds = grid.kinds;
  } else {
    for (auto& p : mesh::splitBlocks(grid.blocks, max_block_cells, 1, {true, false, true})) {
      blocks.push_back(makeFlowBlock(p.block));
      kinds.push_back(grid.kinds[p.parent]);
    }
  }
  auto solver =
      std::make_unique<FlowSolver>(std::move(blocks), kinds, test::fluxScheme("hllew"),
                                   freestream(0.8395, 3.06 * M_PI / 180.0), Reconstruction{});
  solver->initializeFreestream();
  for (int it = 0; it < 30; ++it) solver->iterate(20.0, 1.0);
  return solver;
}

void BM_WingIteration3D(benchmark::State& state) {
  auto solver = onerM6(int(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(solver->iterate(50.0, 1.0));
  state.SetItemsProcessed(state.iterations() * std::int64_t(solver->cells()));
  state.counters["cells"] = double(solver->cells());
}
BENCHMARK(BM_WingIteration3D)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// Threads over blocks (issue 18): the medium and fine wing grids split into 8 blocks, a
// single-grid iteration on 1 and 2 threads, wall-clock time (the threads' work, not the calling
// thread's CPU time). Args: level, threads.
void BM_WingIterationThreads(benchmark::State& state) {
  const int level = int(state.range(0));
  auto solver = onerM6(level, level == 1 ? 245760 / 8 : 1966080 / 8);
  solver->setThreads(int(state.range(1)));
  for (auto _ : state) benchmark::DoNotOptimize(solver->iterate(50.0, 1.0));
  state.SetItemsProcessed(state.iterations() * std::int64_t(solver->cells()));
  state.counters["cells"] = double(solver->cells());
  state.counters["blocks"] = double(solver->blocks().size());
}
BENCHMARK(BM_WingIterationThreads)
    ->Args({1, 1})
    ->Args({1, 2})
    ->Args({2, 1})
    ->Args({2, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// The residual alone (MUSCL + flux, every direction) of the same wing grids, per cell: the part of
// a 3D iteration whose rows across the contiguous direction lie a grid plane apart.
void BM_WingResidual3D(benchmark::State& state) {
  auto solver = onerM6(int(state.range(0)));
  InviscidResidual residual(test::fluxScheme("hllew"), GasModel{1.4}, Reconstruction{});
  for (auto _ : state) residual.compute(solver->blocks()[0]);
  state.SetItemsProcessed(state.iterations() * std::int64_t(solver->cells()));
}
BENCHMARK(BM_WingResidual3D)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The LU-SGS sweep pair alone on the wing grids, per cell.
void BM_WingSweepPair3D(benchmark::State& state) {
  auto solver = onerM6(int(state.range(0)));
  LuSgs lusgs(1.4);
  for (auto _ : state) lusgs.solve(solver->blocks()[0], 50.0, 1.0);
  state.SetItemsProcessed(state.iterations() * std::int64_t(solver->cells()));
}
BENCHMARK(BM_WingSweepPair3D)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_MultigridCycle(benchmark::State& state) {
  auto solver = naca0012();
  Multigrid mg(*solver, 4, 0.7);
  for (auto _ : state) benchmark::DoNotOptimize(mg.cycle(100.0, 1.0));
  state.SetItemsProcessed(state.iterations() * std::int64_t(solver->cells()));
}
BENCHMARK(BM_MultigridCycle)->Unit(benchmark::kMillisecond);

// The ratios issue 22 sets its goals in, measured in one process, the two pieces of work
// interleaved (one of each per benchmark iteration) and timed by the process's CPU clock, so that
// the machine's drift of 1.5-2x within a day falls out of them.
double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// A 4-level multigrid V-cycle in single-grid iterations (counter cycle_in_iterations; goal 2.6).
void BM_MultigridCycleInIterations(benchmark::State& state) {
  auto mg_solver = naca0012();
  auto sg_solver = naca0012();
  Multigrid mg(*mg_solver, 4, 0.7);
  double cycle = 0.0, iteration = 0.0;
  for (auto _ : state) {
    const double t0 = cpuSeconds();
    benchmark::DoNotOptimize(mg.cycle(100.0, 1.0));
    const double t1 = cpuSeconds();
    benchmark::DoNotOptimize(sg_solver->iterate(100.0, 1.0));
    iteration += cpuSeconds() - t1;
    cycle += t1 - t0;
  }
  state.counters["cycle_in_iterations"] = cycle / iteration;
}
BENCHMARK(BM_MultigridCycleInIterations)->Unit(benchmark::kMillisecond);

// A 3D cell per iteration over a 2D cell (the NACA 0012 on the shared grid), the two iterations
// interleaved: counter cell_3d_over_2d. The 2D iteration right after the 3D one finds its fields
// out of the caches the 3D one filled; a second 2D iteration at once finds them in:
// cell_3d_over_warm_2d is the 3D cell over that one.
void reportCell3DOver2D(benchmark::State& state, FlowSolver& solid, double cfl,
                        FlowSolver& section) {
  double t3 = 0.0, t2 = 0.0, t2_warm = 0.0;
  for (auto _ : state) {
    const double t0 = cpuSeconds();
    benchmark::DoNotOptimize(solid.iterate(cfl, 1.0));
    const double t1 = cpuSeconds();
    benchmark::DoNotOptimize(section.iterate(100.0, 1.0));
    const double t2_ = cpuSeconds();
    benchmark::DoNotOptimize(section.iterate(100.0, 1.0));
    t2_warm += cpuSeconds() - t2_;
    t2 += t2_ - t1;
    t3 += t1 - t0;
  }
  const double per_3d = t3 / double(solid.cells());
  state.counters["cells"] = double(solid.cells());
  state.counters["cell_3d_over_2d"] = per_3d / (t2 / double(section.cells()));
  state.counters["cell_3d_over_warm_2d"] = per_3d / (t2_warm / double(section.cells()));
}

// A cell of the 3D ONERA M6 wing (coarse, 30720 cells): goal 1.4.
void BM_Cell3DOver2D(benchmark::State& state) {
  auto wing = onerM6(0);
  auto section = naca0012();
  reportCell3DOver2D(state, *wing, 50.0, *section);
}
BENCHMARK(BM_Cell3DOver2D)->Unit(benchmark::kMillisecond);

// The issue's own 3D cell: the shared 257 x 65 grid extruded straight in span, n_span cells of
// 1/16 chord between two symmetry planes (i around the C, j the span, k from the wall), the same
// flow as the 2D case. Its halo cells per cell are the 2D grid's, so the ratio to the 2D cell is
// what a third direction costs, without the coarse wing's boundary share.
std::unique_ptr<FlowSolver> extrudedNaca0012(std::size_t n_span) {
  const auto plane = io::readPlot3d(test::kSharedNacaGrid).blocks[0];  // (2, 257, 65) points
  mesh::StructuredBlock g;
  g.name = "extruded";
  const std::size_t n_around = plane.points[1], n_normal = plane.points[2];
  g.resize(n_around, n_span + 1, n_normal);
  for (std::size_t k = 0; k < n_normal; ++k)
    for (std::size_t j = 0; j <= n_span; ++j)
      for (std::size_t i = 0; i < n_around; ++i) {
        const std::size_t m = g.index(i, j, k), p = plane.index(0, i, k);
        g.x[m] = plane.x[p];
        g.y[m] = double(j) / 16.0;
        g.z[m] = plane.z[p];
      }
  std::vector<FlowBlock> blocks;
  blocks.push_back(makeFlowBlock(g));
  const FaceKinds kinds = {{"imin", BoundaryKind::FarField}, {"imax", BoundaryKind::FarField},
                           {"jmin", BoundaryKind::Symmetry}, {"jmax", BoundaryKind::Symmetry},
                           {"kmin", BoundaryKind::SlipWall}, {"kmax", BoundaryKind::FarField}};
  auto solver = std::make_unique<FlowSolver>(std::move(blocks), std::vector<FaceKinds>{kinds},
                                             test::fluxScheme("hllew"),
                                             freestream(0.8, test::kNacaAlpha), Reconstruction{});
  solver->initializeFreestream();
  for (int it = 0; it < 200; ++it) solver->iterate(20.0, 1.0);  // as the 2D case
  return solver;
}

// The process's resident memory [bytes] (Linux: /proc/self/statm, in pages).
double residentBytes() {
  std::ifstream statm("/proc/self/statm");
  double pages = 0.0, resident = 0.0;
  statm >> pages >> resident;
  return resident * double(sysconf(_SC_PAGESIZE));
}

// One iteration of the extruded grid alone (range: span cells; 8, 32 and 64 give 131072, 524288
// and 1048576 cells), per cell: what a profile of the 3D cell reads, and the 1e5 and 1e6
// cells. bytes_per_cell is the resident memory the solver added (its fields and work arrays).
void BM_ExtrudedIteration3D(benchmark::State& state) {
  const double before = residentBytes();
  auto solver = extrudedNaca0012(std::size_t(state.range(0)));
  const double added = residentBytes() - before;
  for (auto _ : state) benchmark::DoNotOptimize(solver->iterate(100.0, 1.0));
  state.SetItemsProcessed(state.iterations() * std::int64_t(solver->cells()));
  state.counters["cells"] = double(solver->cells());
  state.counters["bytes_per_cell"] = added / double(solver->cells());
}
BENCHMARK(BM_ExtrudedIteration3D)->Arg(8)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);

// The boundary conditions alone (every halo layer of every face: flow/boundaries.hpp), per
// cell of the block: range 0 the extruded NACA 0012 at 8 span cells (two symmetry planes, a slip
// wall, far field: a face cell for every 1.6 cells), 1 the coarse ONERA M6 wing (wall, symmetry
// plane, far field and its wake cut's interface).
void BM_Boundaries3D(benchmark::State& state) {
  auto solver = state.range(0) == 0 ? extrudedNaca0012(8) : onerM6(0);
  const Freestream inf = state.range(0) == 0 ? freestream(0.8, test::kNacaAlpha)
                                             : freestream(0.8395, 3.06 * M_PI / 180.0);
  for (auto _ : state) solver->boundaries().apply(solver->blocks(), inf);
  state.SetItemsProcessed(state.iterations() * std::int64_t(solver->cells()));
}
BENCHMARK(BM_Boundaries3D)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// A 2D cell out of the cache: the NACA 0012 on a generated 1025 x 257 C-grid (262144 cells, as
// many as the extruded grid at 16 span cells; its fields no longer fit the caches the shared
// grid's 16384 cells fit), the same flow, per cell per iteration. The extruded cell over this
// one is what a third direction costs at the same memory traffic per cell.
void BM_LargeSectionIteration(benchmark::State& state) {
  mesh::NacaCGridSettings g;
  g.points_around = 1025;
  g.points_normal = 257;
  g.points_wake = 161;
  g.wall_spacing = 5e-4;
  auto solver = test::generatedNaca(g, 0.8, test::kNacaAlpha);
  for (int it = 0; it < 100; ++it) solver->iterate(20.0, 1.0);
  for (auto _ : state) benchmark::DoNotOptimize(solver->iterate(100.0, 1.0));
  state.SetItemsProcessed(state.iterations() * std::int64_t(solver->cells()));
  state.counters["cells"] = double(solver->cells());
}
BENCHMARK(BM_LargeSectionIteration)->Unit(benchmark::kMillisecond);

// An extruded cell (range: span cells, 8 -> 131072 cells, 32 -> 524288) over a 2D cell: the
// issue's goal 1.4.
void BM_ExtrudedCell3DOver2D(benchmark::State& state) {
  auto extruded = extrudedNaca0012(std::size_t(state.range(0)));
  auto section = naca0012();
  reportCell3DOver2D(state, *extruded, 100.0, *section);
}
BENCHMARK(BM_ExtrudedCell3DOver2D)->Arg(8)->Arg(32)->Unit(benchmark::kMillisecond);

// The wall time to a 10-order fall of the density residual from the free stream (M 0.8,
// alpha 1.25 deg, the workflow's defaults: 4 levels, CFL 100 after a ramp from 5), V-cycles
// (range 1) or W-cycles (range 2). One solution an iteration; the counter is the cycles it took.
void BM_SteadyTenOrders(benchmark::State& state) {
  double cycles = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    auto solver = test::naca0012OnSharedGrid();
    state.ResumeTiming();
    SteadySettings s;
    s.iterations = 3000;
    s.residual_drop = 10.0;
    s.multigrid_levels = 4;
    s.multigrid_cycle_index = int(state.range(0));
    const SteadyResult r = solver->solveSteady(s);
    if (r.orders < 10.0) state.SkipWithError("did not fall 10 orders");
    cycles = double(r.iterations);
  }
  state.counters["cycles"] = cycles;
}
BENCHMARK(BM_SteadyTenOrders)
    ->ArgName("cycle_index")
    ->Arg(1)
    ->Arg(2)
    ->Iterations(1)
    ->Repetitions(3)
    ->Unit(benchmark::kSecond);

}  // namespace
}  // namespace gustwb::flow
