// The volume grid of a wing deformed by the plate's modes (the plate plugin's shapes at every
// grid point, tapered into the volume by mesh::GridMotion, as the cfd model does): every cell
// stays valid at a tip deflection of 10 % of the semispan together with 5 deg of tip twist, a
// motion ten times larger is refused with the block and cell named, and a uniform flow stays
// uniform to round-off while the wing bends and twists sinusoidally (the discrete GCL).
#include <cmath>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <Eigen/QR>

#include "flow/surface_loads.hpp"
#include "flow/unsteady_solver.hpp"
#include "gustwb/error.hpp"
#include "gustwb/structural_model.hpp"
#include "mesh/mesh_motion.hpp"
#include "mesh/metrics.hpp"
#include "mesh/wing_c_h_grid.hpp"
#include "support/test_support.hpp"

namespace gustwb::flow {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kSemispan = 1.5;  // [m]

// A swept, tapered wing of 12 % NACA thickness, root chord 1 m (the grid's unit: metres are
// chords here), semispan 1.5 m, quarter-chord sweep about 35 deg.
AircraftGeometry sweptWing() {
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
std::unique_ptr<StructuralModel> plateOf(const AircraftGeometry& g) {
  const PluginEntry& e = test::registry().find(PluginKind::Structure, "plate");
  Diagnostics d;
  const ParamSet p = test::validate(e, test::parse(R"(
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
  PluginContext context = test::quietContext();
  context.geometry = &g;
  return test::registry().create<StructuralModel>(e, p, context);
}

struct DeformingWing {
  AircraftGeometry geometry = sweptWing();
  mesh::GridSet grid;
  std::unique_ptr<StructuralModel> plate;
  std::unique_ptr<mesh::GridMotion> motion;
  Eigen::VectorXd q_bend_twist;  // the coordinates of 10 % semispan and 5 deg at the tip

  explicit DeformingWing(double taper_inner, double taper_outer) {
    mesh::WingGridSettings s;
    s.level = 0;
    s.cells_section = 32;
    s.wall_spacing_fine = 5e-4;
    grid = mesh::wingCHGrid(geometry, s);
    plate = plateOf(geometry);
    // The wall face centres, from the grid's own walls.
    std::vector<FlowBlock> blocks;
    for (const auto& b : grid.blocks) blocks.push_back(makeFlowBlock(b));
    FlowSolver walls_of(std::move(blocks), grid.kinds, test::fluxScheme("hllew"),
                        freestream(0.5, 0.0), Reconstruction{});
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

// The smallest ratio of a cell's deformed volume to its undeformed one.
double smallestVolumeRatio(const std::vector<mesh::StructuredBlock>& base,
                           const std::vector<mesh::StructuredBlock>& moved) {
  double worst = 1e300;
  for (std::size_t b = 0; b < base.size(); ++b) {
    const auto v0 = mesh::computeMetrics(base[b]).volume;
    const auto v1 = mesh::computeMetrics(moved[b]).volume;
    for (std::size_t c = 0; c < v0.size(); ++c) worst = std::min(worst, v1[c] / v0[c]);
  }
  return worst;
}

// With the cfd model's default taper (1 to 10 chords) and a tight one (0.5 to 2 chords), the
// wing bent 10 % of its semispan and twisted 5 deg at the tip keeps every cell. The issue asks
// for valid cells (volume > 0); the test asks that none loses a quarter of its volume (measured:
// 4.3 % with the default taper, 18.4 % with the tight one; before the shapes went through the
// spline, the elements' kinks took 29 % beyond the tip's leading edge). Ten times the motion (a
// tip 1.5 semispans up) folds the tight taper's cells, and the metrics name the block and cell.
TEST(PlateDeformation, CellsStayValidAtTenPercentOfTheSemispanAndFiveDegreesOfTwist) {
  for (const auto& [inner, outer] : {std::pair{1.0, 10.0}, std::pair{0.5, 2.0}}) {
    SCOPED_TRACE(::testing::Message() << "taper " << inner << " to " << outer << " chords");
    DeformingWing wing(inner, outer);
    const auto moved = wing.placed(1.0);
    const double ratio = smallestVolumeRatio(wing.grid.blocks, moved);
    std::printf("taper %.1f-%.1f c: smallest volume ratio %.4f at 10 %% b and 5 deg\n", inner,
                outer, ratio);
    EXPECT_GT(ratio, 0.75);
  }
  DeformingWing tight(0.5, 2.0);
  const auto folded = tight.placed(10.0);
  std::string message;
  try {
    for (const auto& b : folded) mesh::computeMetrics(b);
  } catch (const Error& e) {
    message = e.what();
  }
  EXPECT_THAT(message, ::testing::MatchesRegex(".*block.*cell \\([0-9]+, [0-9]+, [0-9]+\\).*"));
}

// The wing bending and twisting sinusoidally (q = q_bt sin(omega t), its peak the case above),
// BDF2 with three subiterations: the free stream on every face stays the free stream to 1e-12.
TEST(PlateDeformation, UniformFlowStaysUniformOnABendingTwistingWingGrid) {
  DeformingWing wing(1.0, 10.0);
  mesh::GridSet grid = wing.grid;
  for (auto& k : grid.kinds) k["jmin"] = BoundaryKind::FarField;  // the grid, not the walls
  std::vector<FlowBlock> blocks;
  for (const auto& b : grid.blocks) blocks.push_back(makeFlowBlock(b));
  FlowSolver solver(std::move(blocks), grid.kinds, test::fluxScheme("hllew"),
                    freestream(0.84, 3.06 * kDeg), Reconstruction{});
  solver.initializeFreestream();
  UnsteadyFlow unsteady(solver, 1);
  const double dt = 0.2, omega = 1.0;
  const Freestream& f = solver.freestream();
  const double ref[5] = {f.rho, f.u, f.v, f.w, f.p};
  double worst = 0.0;
  for (int n = 1; n <= 12; ++n) {
    unsteady.beginStep(dt, 0.5);
    for (int p = 0; p < 3; ++p) {
      unsteady.moveGrid(wing.placed(std::sin(omega * n * dt)));
      unsteady.subiterate();
    }
    unsteady.endStep();
    for (const FlowBlock& b : solver.blocks())
      for (long k = 0; k < b.cells[2]; ++k)
        for (long j = 0; j < b.cells[1]; ++j)
          for (long i = 0; i < b.cells[0]; ++i)
            for (int v = 0; v < kVars; ++v)
              worst = std::max(worst, std::abs(b.W.v[v][std::size_t(b.index(i, j, k))] - ref[v]));
  }
  std::printf("worst deviation from the free stream: %.3e\n", worst);
  EXPECT_LT(worst, 1e-12);
}

}  // namespace
}  // namespace gustwb::flow
