// The cost of a deforming wing grid (issue 16): the swept wing of support/plate_wing_case.hpp on
// its C-H grid (coarse, level 0: 18432 cells; medium, level 1: 147456), a subiteration of the
// time-accurate solver (one LU-SGS sweep pair, or a 3-level W-cycle) on the fixed grid, with the
// grid moved rigidly (a plunge: metrics, swept volumes and grid fluxes rebuilt), and deformed
// by the plate's four modes; and the deformation alone (GridMotion::place with four modes, then
// UnsteadyFlow::moveGrid). Items are cells: items_per_second inverts to seconds per cell per
// subiteration.
#include <benchmark/benchmark.h>

#include <cmath>

#include "flow/span_loads.hpp"
#include "flow/surface_loads.hpp"
#include "flow/unsteady_solver.hpp"
#include "support/plate_wing_case.hpp"

namespace gustwb::flow {
namespace {

struct Case {
  explicit Case(int level, int multigrid_levels = 1) : wing(1.0, 10.0, level) {
    std::vector<FlowBlock> blocks;
    for (const auto& b : wing.grid.blocks) blocks.push_back(makeFlowBlock(b));
    solver =
        std::make_unique<FlowSolver>(std::move(blocks), wing.grid.kinds, test::fluxScheme("hllew"),
                                     freestream(0.84, 3.06 * test::kDeg), Reconstruction{});
    solver->initializeFreestream();
    for (int it = 0; it < 20; ++it) solver->iterate(20.0, 1.0);
    unsteady = std::make_unique<UnsteadyFlow>(*solver, multigrid_levels, 1.0);
    unsteady->beginStep(0.2, 0.5);
  }
  // case 1: plunge (q = 0, a translation); 2: the four plate modes.
  const std::vector<mesh::StructuredBlock>& grids(int which, double s) {
    std::vector<double> q(std::size_t(wing.q_bend_twist.size()), 0.0);
    mesh::RigidMotion rigid;
    if (which == 1) rigid.translation = {0.0, 0.0, 0.01 * s};
    if (which == 2)
      for (std::size_t m = 0; m < q.size(); ++m)
        q[m] = 0.1 * s * wing.q_bend_twist[Eigen::Index(m)];
    wing.motion->place(rigid, q, placed);
    return placed;
  }
  test::DeformingWing wing;
  std::unique_ptr<FlowSolver> solver;
  std::unique_ptr<UnsteadyFlow> unsteady;
  std::vector<mesh::StructuredBlock> placed;
};

// range(0): grid level; range(1): 0 fixed grid, 1 moved rigidly, 2 deformed by the modes;
// range(2): multigrid levels (1: one LU-SGS sweep pair; 3: a W-cycle).
void BM_WingSubiteration(benchmark::State& state) {
  Case c(int(state.range(0)), int(state.range(2)));
  double s = 0.0;
  for (auto _ : state) {
    if (state.range(1) > 0) c.unsteady->moveGrid(c.grids(int(state.range(1)), std::sin(s += 0.1)));
    benchmark::DoNotOptimize(c.unsteady->subiterate());
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(c.solver->cells()));
}
BENCHMARK(BM_WingSubiteration)
    ->ArgsProduct({{0, 1}, {0, 1, 2}, {1, 3}})
    ->ArgNames({"level", "case", "mg"})
    ->Unit(benchmark::kMillisecond);

// The deformation alone: placing the grid by the four modes, and moving the solver's grid to it.
void BM_WingDeformation(benchmark::State& state) {
  Case c(int(state.range(0)));
  double s = 0.0;
  for (auto _ : state) c.unsteady->moveGrid(c.grids(2, std::sin(s += 0.1)));
  state.SetItemsProcessed(state.iterations() * std::int64_t(c.solver->cells()));
}
BENCHMARK(BM_WingDeformation)->Arg(0)->Arg(1)->ArgName("level")->Unit(benchmark::kMillisecond);

// Placing alone (GridMotion::place, four modes and the taper).
void BM_WingPlace(benchmark::State& state) {
  Case c(int(state.range(0)));
  double s = 0.0;
  for (auto _ : state) benchmark::DoNotOptimize(c.grids(2, std::sin(s += 0.1)).data());
  state.SetItemsProcessed(state.iterations() * std::int64_t(c.solver->cells()));
}
BENCHMARK(BM_WingPlace)->Arg(0)->Arg(1)->ArgName("level")->Unit(benchmark::kMillisecond);

// The loads a subiteration takes from the walls (issue 18: a block's part at a time): the forces
// and moments, and the root's bending and torsion. Items are wall faces.
void BM_WallLoads(benchmark::State& state) {
  Case c(int(state.range(0)));
  const auto& blocks = c.solver->blocks();
  const Boundaries& boundaries = c.solver->boundaries();
  const std::size_t faces = wallForces(blocks, boundaries, c.solver->freestream()).size();
  for (auto _ : state) {
    const Coefficients k = wallCoefficients(blocks, boundaries, c.solver->freestream(), 0.05, 1.0,
                                            Eigen::Vector3d(0.25, 0.0, 0.0));
    const RootMoments m = rootMoments(blocks, boundaries, c.solver->freestream(),
                                      Eigen::Vector3d::Zero(), nullptr, {});
    benchmark::DoNotOptimize(k.cl + m.bending);
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(faces));
}
BENCHMARK(BM_WallLoads)->Arg(0)->Arg(1)->ArgName("level")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace gustwb::flow
