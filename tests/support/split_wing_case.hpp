// The case the parallel tests run at every rank and thread count: the swept wing of the 3D
// verification tests on its coarse C-H grid (M 0.84, alpha 3.06 deg), split into blocks of at most
// 3000 cells (cell counts a multiple of 4: three multigrid levels), Euler or thin-layer
// Navier-Stokes with Baldwin-Lomax and implicit lines; a few steady W-cycles, and two time steps
// of the grid pitching about the quarter chord. Each run returns what it computed on the blocks
// this rank owns (Q of every cell, halos included) and the norms every rank sees.
#pragma once

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "flow/steady_solver.hpp"
#include "flow/unsteady_solver.hpp"
#include "gustwb/turbulence_model.hpp"
#include "mesh/block_split.hpp"
#include "mesh/mesh_motion.hpp"
#include "mesh/wing_c_h_grid.hpp"
#include "support/test_support.hpp"

namespace gustwb::test {

inline const TurbulenceModel& baldwinLomax() {
  static std::unique_ptr<TurbulenceModel> made;
  if (!made) {
    const PluginEntry& e = registry().find(PluginKind::Turbulence, "baldwin_lomax");
    Diagnostics d;
    io::YamlNode empty;
    empty.kind = io::YamlNode::Kind::Map;
    made = registry().create<TurbulenceModel>(e, validate(e, empty, ".", d), quietContext());
  }
  return *made;
}

// A swept, tapered wing of NACA 4-digit thickness, 12 %, root chord 1 m, semispan 1.5 m, the
// tip twisted 3 deg nose down (the 3D verification tests' too).
inline AircraftGeometry sweptWing(bool half) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  AircraftGeometry g;
  g.half_model = half;
  WingStation root, tip;
  root.chord = 1.0;
  root.thickness = tip.thickness = 0.12;
  tip.leading_edge = Eigen::Vector3d(1.5 * std::tan(40.0 * kDeg), 1.5, 0.0);
  tip.chord = 0.4;
  tip.twist = -3.0 * kDeg;
  g.wing.stations = {root, tip};
  return g;
}

inline flow::FlowSolver splitWing(bool viscous) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  const AircraftGeometry g = sweptWing(true);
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
  flow::FlowSolver solver(std::move(blocks), kinds, fluxScheme("roe"),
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

struct ParallelRun {
  std::vector<std::vector<double>> q;  // per block: Q of every cell (empty: another rank's)
  std::vector<double> norms;           // the residual norms, as every rank has them
};

inline ParallelRun result(const flow::FlowSolver& solver, std::vector<double> norms) {
  ParallelRun out;
  out.norms = std::move(norms);
  for (std::size_t bi = 0; bi < solver.blocks().size(); ++bi) {
    out.q.emplace_back();
    if (!solver.threads().owns(bi)) continue;
    for (const auto& v : solver.blocks()[bi].Q.v)
      out.q.back().insert(out.q.back().end(), v.begin(), v.end());
  }
  return out;
}

inline ParallelRun steadyRun(bool viscous, int threads, const parallel::Ranks& ranks) {
  flow::FlowSolver solver = splitWing(viscous);
  solver.setParallel(threads, ranks);
  flow::SteadySettings s;
  s.iterations = 6;
  s.multigrid_levels = 3;
  s.multigrid_cycle_index = 2;
  s.residual_drop = 20;
  std::vector<double> norms = solver.solveSteady(s).residuals;
  return result(solver, std::move(norms));
}

inline ParallelRun pitchingRun(int threads, const parallel::Ranks& ranks) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  flow::FlowSolver solver = splitWing(false);
  solver.setParallel(threads, ranks);
  flow::SteadySettings s;
  s.iterations = 3;
  s.multigrid_levels = 2;
  std::vector<double> norms = solver.solveSteady(s).residuals;
  flow::UnsteadyFlow unsteady(solver, 2, 1.0);
  std::vector<mesh::StructuredBlock> base, grids;
  for (const auto& blk : solver.blocks()) base.push_back(blk.grid);
  mesh::GridMotion motion(base, {}, 0.0, 1.0);
  for (int n = 1; n <= 2; ++n) {
    mesh::RigidMotion rigid;
    rigid.centre = {0.25, 0.0, 0.0};
    rigid.theta = 0.5 * kDeg * n;
    motion.place(rigid, {}, grids);
    unsteady.beginStep(0.05, 0.5);
    unsteady.moveGrid(grids);
    for (int p = 0; p < 2; ++p) norms.push_back(unsteady.subiterate());
    unsteady.endStep();
  }
  return result(solver, std::move(norms));
}

}  // namespace gustwb::test
