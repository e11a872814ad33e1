// A swept wing whose volume grid the plate's modes deform, set up as the cfd model does it (the
// plate plugin's shapes at every grid point, tapered into the volume by mesh::GridMotion): what
// the deformation tests and the deformation benchmarks run.
#pragma once

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/QR>

#include "flow/steady_solver.hpp"
#include "flow/surface_loads.hpp"
#include "gustwb/structural_model.hpp"
#include "mesh/mesh_motion.hpp"
#include "mesh/wing_c_h_grid.hpp"
#include "support/test_support.hpp"

namespace gustwb::test {

inline constexpr double kDeg = std::numbers::pi / 180.0;
inline constexpr double kSemispan = 1.5;  // [m]

// A swept, tapered wing of 12 % NACA thickness, root chord 1 m (the grid's unit: metres are
// chords here), semispan 1.5 m, quarter-chord sweep about 35 deg.
inline AircraftGeometry sweptWing() {
  AircraftGeometry g;
  WingStation root, tip;
  root.chord = 1.0;
  root.thickness = tip.thickness = 0.12;
  tip.leading_edge = Eigen::Vector3d(1.5 * std::tan(40.0 * kDeg), kSemispan, 0.0);
  tip.chord = 0.4;
  g.wing.stations = {root, tip};
  return g;
}

// The plate over the wing, clamped at the root: an aluminium two-skin plate, four modes.
inline std::unique_ptr<StructuralModel> plateOf(const AircraftGeometry& g) {
  const PluginEntry& e = registry().find(PluginKind::Structure, "plate");
  Diagnostics d;
  const ParamSet p = validate(e, parse(R"(
rigid: none
planform: wing
law: two_skin
youngs_modulus_pa: 71e9
poisson_ratio: 0.33
density_kg_m3: 2800
mass_factor: 1.63
skin_thickness_m: 0.002
depth: parabolic
modes: 4
damping_ratio: 0.02
chordwise_elements: 12
spanwise_elements: 24
)"),
                              ".", d);
  EXPECT_TRUE(d.empty());
  PluginContext context = quietContext();
  context.geometry = &g;
  return registry().create<StructuralModel>(e, p, context);
}

struct DeformingWing {
  AircraftGeometry geometry = sweptWing();
  mesh::GridSet grid;
  std::unique_ptr<StructuralModel> plate;
  std::unique_ptr<mesh::GridMotion> motion;
  Eigen::VectorXd q_bend_twist;  // the coordinates of 10 % semispan and 5 deg at the tip

  DeformingWing(double taper_inner, double taper_outer, int level = 0) {
    mesh::WingGridSettings s;
    s.level = level;
    s.cells_section = 32;
    s.wall_spacing_fine = 5e-4;
    grid = mesh::wingCHGrid(geometry, s);
    plate = plateOf(geometry);
    // The wall face centres, from the grid's own walls.
    std::vector<flow::FlowBlock> blocks;
    for (const auto& b : grid.blocks) blocks.push_back(flow::makeFlowBlock(b));
    flow::FlowSolver walls_of(std::move(blocks), grid.kinds, fluxScheme("hllew"),
                              flow::freestream(0.5, 0.0), flow::Reconstruction{});
    std::vector<Eigen::Vector3d> wall;
    for (const auto& w :
         wallForces(walls_of.blocks(), walls_of.boundaries(), walls_of.freestream()))
      wall.push_back(w.centre);
    motion = std::make_unique<mesh::GridMotion>(grid.blocks, wall, taper_inner, taper_outer);
    const std::size_t n = plate->modes().size();
    for (std::size_t m = 0; m < n; ++m) {
      std::vector<std::vector<Eigen::Vector3d>> shape;
      for (const auto& b : grid.blocks) {
        std::vector<Eigen::Vector3d> p(b.pointCount());
        for (std::size_t k = 0; k < p.size(); ++k) p[k] = {b.x[k], b.y[k], b.z[k]};
        std::vector<ModeSample> samples(n * p.size());
        plate->shapes(p, samples);
        shape.emplace_back();
        for (std::size_t k = 0; k < p.size(); ++k)
          shape.back().push_back(samples[m * p.size() + k].displacement);
      }
      motion->addMode(std::move(shape));
    }
    // The tip chord's leading and trailing edges: w_le and w_te of each mode; the combination
    // of least norm with (w_le + w_te)/2 = 0.1 b and (w_le - w_te)/c_tip = tan 5 deg.
    const WingStation& tip = geometry.wing.stations.back();
    const std::vector<Eigen::Vector3d> edge = {tip.leading_edge,
                                               tip.leading_edge + Eigen::Vector3d(tip.chord, 0, 0)};
    std::vector<ModeSample> at(n * 2);
    plate->shapes(edge, at);
    Eigen::MatrixXd A(2, Eigen::Index(n));
    for (std::size_t m = 0; m < n; ++m) {
      const double le = at[m * 2].displacement.z(), te = at[m * 2 + 1].displacement.z();
      A(0, Eigen::Index(m)) = 0.5 * (le + te);
      A(1, Eigen::Index(m)) = (le - te) / tip.chord;
    }
    q_bend_twist = A.completeOrthogonalDecomposition().solve(
        Eigen::Vector2d(0.1 * kSemispan, std::tan(5.0 * kDeg)));
    EXPECT_LT((A * q_bend_twist - Eigen::Vector2d(0.1 * kSemispan, std::tan(5.0 * kDeg))).norm(),
              1e-12);
  }

  std::vector<mesh::StructuredBlock> placed(double scale) {
    std::vector<double> q(std::size_t(q_bend_twist.size()));
    for (std::size_t m = 0; m < q.size(); ++m) q[m] = scale * q_bend_twist[Eigen::Index(m)];
    std::vector<mesh::StructuredBlock> out;
    motion->place(mesh::RigidMotion{}, q, out);
    return out;
  }
};

}  // namespace gustwb::test
