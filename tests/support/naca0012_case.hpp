// The NACA 0012 at M 0.8, alpha 1.25 deg (AGARD AR-211 case 1) on the shared 257 x 65 C-grid,
// set up for the flow solver from the free stream: what the verification tests and the
// benchmarks of the steady solver run.
#pragma once

#include <cmath>
#include <memory>
#include <string>

#include "flow/steady_solver.hpp"
#include "flow/surface_loads.hpp"
#include "io/plot3d.hpp"
#include "mesh/naca_c_grid.hpp"
#include "support/test_support.hpp"

namespace gustwb::test {

inline const std::string kSharedNacaGrid =
    std::string(GUSTWB_SOURCE_DIR) + "/share/grids/naca0012_c_257x65.x";
inline constexpr double kNacaAlpha = 1.25 * M_PI / 180.0;

inline std::unique_ptr<flow::FlowSolver> naca0012OnSharedGrid(const std::string& flux = "hllew") {
  const auto grid = io::readPlot3d(kSharedNacaGrid);
  std::vector<flow::FlowBlock> blocks;
  blocks.push_back(flow::makeFlowBlock(grid.blocks[0]));
  const flow::FaceKinds kinds = {{"kmin", flow::BoundaryKind::SlipWall},
                                 {"kmax", flow::BoundaryKind::FarField},
                                 {"jmin", flow::BoundaryKind::FarField},
                                 {"jmax", flow::BoundaryKind::FarField}};
  auto solver = std::make_unique<flow::FlowSolver>(
      std::move(blocks), std::vector<flow::FaceKinds>{kinds}, fluxScheme(flux),
      flow::freestream(0.8, kNacaAlpha), flow::Reconstruction{});
  solver->initializeFreestream();
  return solver;
}

// A solver with the HLLEW flux on a generated NACA C-grid, at the free stream (viscous when
// settings are given).
inline std::unique_ptr<flow::FlowSolver> generatedNaca(
    const mesh::NacaCGridSettings& grid, double mach, double alpha_rad,
    const flow::ViscousSettings* viscous = nullptr) {
  std::vector<flow::FlowBlock> blocks;
  blocks.push_back(flow::makeFlowBlock(mesh::nacaCGrid(grid)));
  auto solver = std::make_unique<flow::FlowSolver>(
      std::move(blocks), std::vector<flow::FaceKinds>{mesh::nacaCGridBoundaries()},
      fluxScheme("hllew"), flow::freestream(mach, alpha_rad), flow::Reconstruction{});
  if (viscous) solver->setViscous(*viscous);
  solver->initializeFreestream();
  return solver;
}

// CL, CD, Cm per unit span (the grid's span is one chord), Cm about the quarter chord.
inline flow::Coefficients naca0012Loads(const flow::FlowSolver& solver) {
  return flow::wallCoefficients(solver.blocks(), solver.boundaries(), solver.freestream(),
                                kNacaAlpha, 1.0, {0.25, 0.0, 0.0});
}

}  // namespace gustwb::test
