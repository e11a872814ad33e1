// The wing's geometry and its C-H grid: the surface of the stations (thickness forms, straight
// lines between stations, planform area and mean chord), the grid's validity over the sweeps
// and thicknesses the generator must take, its topology (the wake cut and the slit beyond the
// tip matched to themselves, the full model's root plane to its mirror), the levels, the block
// split, and the quality report.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "flow/boundaries.hpp"
#include "flow/surface_loads.hpp"
#include "geometry/body_surface.hpp"
#include "geometry/wing_surface.hpp"
#include "gustwb/error.hpp"
#include "mesh/block_split.hpp"
#include "mesh/grid_quality.hpp"
#include "mesh/metrics.hpp"
#include "mesh/wing_c_h_grid.hpp"
#include "support/unit_box.hpp"

namespace gustwb::mesh {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kDeg = std::numbers::pi / 180.0;

// A straight tapered wing from y = 0 to y = 1 m: root chord 1 m, taper 0.5, leading edge swept.
AircraftGeometry taperedWing(double sweep_deg, double thickness, SectionShape shape) {
  AircraftGeometry g;
  WingStation root, tip;
  root.chord = 1.0;
  root.thickness = tip.thickness = thickness;
  root.shape = tip.shape = shape;
  tip.leading_edge = Eigen::Vector3d(std::tan(sweep_deg * kDeg), 1.0, 0.0);
  tip.chord = 0.5;
  g.wing.stations = {root, tip};
  return g;
}

// The SST stand-in's wing (the 3D issue): cranked arrow, chords 4.245, 1.9865, 0.2987 m.
AircraftGeometry sstWing() {
  AircraftGeometry g;
  WingStation a, b, c;
  a.leading_edge = {4.200, 0.0, 0.0};
  a.chord = 4.245;
  b.leading_edge = {6.895, 1.200, 0.0};
  b.chord = 1.9865;
  c.leading_edge = {9.005, 2.360, 0.0};
  c.chord = 0.2987;
  a.thickness = 0.04;
  b.thickness = c.thickness = 0.03;
  g.wing.stations = {a, b, c};
  return g;
}

TEST(WingSurface, ThicknessFormsAndStraightLinesBetweenStations) {
  const geometry::WingSurface naca(taperedWing(0.0, 0.12, SectionShape::Naca4).wing);
  // NACA 4-digit: the half thickness 0.06 c at 30 % chord for t = 0.12 (to the formula's 5e-5).
  EXPECT_NEAR(naca.offset(0.0, 0.3, 1), 0.0600, 5e-5);
  EXPECT_NEAR(naca.offset(0.0, 0.3, -1), -0.0600, 5e-5);
  EXPECT_NEAR(naca.offset(0.0, 1.0, 1), 0.0, 1e-12);
  // Biconvex: 2 t x (1 - x), t / 2 at mid-chord.
  const geometry::WingSurface arc(taperedWing(0.0, 0.06, SectionShape::Biconvex).wing);
  EXPECT_NEAR(arc.offset(0.5, 0.5, 1), 0.03, 1e-15);
  // Half way out: chord 0.75 m, the leading edge half way along its line.
  const geometry::WingSurface swept(taperedWing(45.0, 0.12, SectionShape::Naca4).wing);
  const geometry::LocalChord mid = swept.chordAt(0.5);
  EXPECT_NEAR(mid.chord, 0.75, 1e-15);
  EXPECT_NEAR(mid.leading_edge.x(), 0.5, 1e-15);
  const Eigen::Vector3d te = swept.point(0.5, 1.0, 1);
  EXPECT_NEAR(te.x(), 1.25, 1e-15);
  EXPECT_NEAR(te.y(), 0.5, 1e-15);
}

TEST(WingSurface, TwistTurnsTheSectionNoseUpAboutItsLeadingEdge) {
  AircraftGeometry g = taperedWing(0.0, 0.12, SectionShape::Naca4);
  for (auto& s : g.wing.stations) s.twist = 5.0 * kDeg;
  const geometry::WingSurface w(g.wing);
  // The trailing edge of a nose-up twisted section drops by c sin(twist).
  const Eigen::Vector3d te = w.point(0.0, 1.0, 1);
  EXPECT_NEAR(te.z(), -std::sin(5.0 * kDeg), 1e-12);
  EXPECT_NEAR(te.x(), std::cos(5.0 * kDeg), 1e-12);
}

TEST(WingSurface, TheSstStandInsAreaAndMeanChordAreTheIssues) {
  // S = 10.129 m^2 and MAC 2.7544 m for both sides (the paper: 10.12 and 2.754).
  const geometry::WingSurface w(sstWing().wing);
  EXPECT_NEAR(2.0 * w.area(), 10.129, 5e-4);
  EXPECT_NEAR(w.meanAerodynamicChord(), 2.7544, 5e-4);
}

// The coarse level with 32 cells round the section, the fine level's first cell given [m].
WingGridSettings coarse32(double wall_spacing_fine) {
  WingGridSettings s;
  s.level = 0;
  s.cells_section = 32;
  s.wall_spacing_fine = wall_spacing_fine;
  return s;
}

// A Sears-Haack body on the x axis [m].
BodyGeometry searsHaack(double nose_x, double length, double max_radius) {
  BodyGeometry b;
  b.shape = BodyShape::SearsHaack;
  b.nose = Eigen::Vector3d(nose_x, 0.0, 0.0);
  b.length = length;
  b.max_radius = max_radius;
  return b;
}

// Builds the flow blocks and boundaries of a grid set (throws what the grid or the matching
// throws).
flow::Boundaries boundariesOf(const GridSet& g, std::vector<flow::FlowBlock>& blocks) {
  blocks.clear();
  for (const auto& b : g.blocks) blocks.push_back(flow::makeFlowBlock(b));
  return flow::Boundaries(blocks, g.kinds);
}

std::size_t wallFaces(const flow::Boundaries& b) {
  std::size_t n = 0;
  for (const auto& block : b.faces())
    for (const auto& f : block)
      for (auto k : f.kind) n += k == flow::BoundaryKind::SlipWall;
  return n;
}

TEST(WingCHGrid, ValidCellsAtSweepsOf0To70DegAndThicknessOf3To12Percent) {
  for (double sweep : {0.0, 35.0, 70.0})
    for (double t : {0.03, 0.12})
      for (WingTip tip : {WingTip::Flat, WingTip::Rounded}) {
        SCOPED_TRACE(::testing::Message() << "sweep " << sweep << " deg, t/c " << t);
        WingGridSettings s = coarse32(2.5e-4);
        // The rounding, over 7.5 mm at 3 %, gets its two span cells (the tip's 1/16 m at 0.04).
        if (tip == WingTip::Rounded) s.tip_spacing_fraction = 0.04;
        AircraftGeometry g = taperedWing(sweep, t, SectionShape::Naca4);
        g.wing.tip = tip;
        const GridSet grid = wingCHGrid(g, s);
        ASSERT_EQ(grid.blocks.size(), 1u);
        const StructuredBlock& b = grid.blocks.front();
        // 32 + 2 x 8 cells round the C, 16 normal, 16 + 8 in span.
        EXPECT_EQ(b.points, (std::array<std::size_t, 3>{49, 17, 25}));
        std::vector<flow::FlowBlock> blocks;
        const flow::Boundaries bc = boundariesOf(grid, blocks);  // every volume > 0
        // The wake cut (8 cells a side) on all 24 span rows and the slit beyond the tip (32
        // chord cells) on its 8 rows match themselves; the wing's 32 x 16 faces are walls, the
        // span ending at the tip.
        EXPECT_EQ(bc.interfaceCells(), 2u * 8u * 24u + 32u * 8u);
        EXPECT_EQ(wallFaces(bc), 32u * 16u);
        double y_max = 0.0;
        for (const auto& w : flow::wallForces(blocks, bc, flow::freestream(0.5, 0.0)))
          y_max = std::max(y_max, w.centre.y());
        EXPECT_LT(y_max, 1.0);
        // The far field at least 20 root chords (1 m) from every point of the wing's surface, to
        // the rounding of y_tip + 20 - y_tip (a few 1e-15 with some tip spacings).
        double nearest = 1e300;
        for (std::size_t k = 0; k < b.points[2]; ++k)
          for (std::size_t i = 0; i < b.points[0]; ++i)
            for (std::size_t kw = 0; kw <= 16; ++kw)
              for (std::size_t iw = 8; iw <= 40; ++iw)
                nearest = std::min(nearest, (b.point(i, 16, k) - b.point(iw, 0, kw)).norm());
        EXPECT_GE(nearest, 20.0 - 1e-12);
      }
}

TEST(WingCHGrid, ARoundedTipNeedsSpanCellsInsideItsRounding) {
  // A 3 % tip 0.5 m long rounds over 7.5 mm; the default tip spacing, a quarter of 1/16 m, puts
  // the rounding inside the last span cell, where it would be the flat tip. Refused, with the
  // tip spacing that gives it two cells.
  AircraftGeometry g = taperedWing(35.0, 0.03, SectionShape::Naca4);
  g.wing.tip = WingTip::Rounded;
  WingGridSettings s = coarse32(2.5e-4);
  EXPECT_THAT([&] { wingCHGrid(g, s); },
              ThrowsMessage<Error>(AllOf(HasSubstr("geometry.wing.tip: rounded"),
                                         HasSubstr("half thickness (0.0075 m)"),
                                         HasSubstr("tip_spacing to at most 0.0497 (found 0.25)"))));
  // With it, the plane before the tip is the quarter ellipse's: its section is the flat tip's
  // scaled by sqrt(1 - r^2), r its distance into the rounding over the 7.5 mm.
  s.tip_spacing_fraction = 0.0497;
  double y_15 = 0.0;
  auto thickness = [&](WingTip tip) {
    g.wing.tip = tip;
    const StructuredBlock b = wingCHGrid(g, s).blocks.front();
    y_15 = b.point(8, 0, 15).y();
    double z_lo = 0.0, z_hi = 0.0;
    for (std::size_t i = 8; i <= 40; ++i) {
      z_lo = std::min(z_lo, b.point(i, 0, 15).z());
      z_hi = std::max(z_hi, b.point(i, 0, 15).z());
    }
    return z_hi - z_lo;
  };
  const double flat = thickness(WingTip::Flat), rounded = thickness(WingTip::Rounded);
  const double r = (y_15 - (1.0 - 0.0075)) / 0.0075;
  ASSERT_GT(r, 0.0);
  ASSERT_LT(r, 1.0);
  EXPECT_GT(flat, 0.95 * 0.03 * 0.5);  // the tip section's thickness, at the cosine's points
  EXPECT_NEAR(rounded / flat, std::sqrt(1.0 - r * r), 1e-9);
}

TEST(WingCHGrid, ViscousGridsWithLinesLeavingTheWallAlongItsNormalAreValidToo) {
  // The ONERA M6's section scaled to each thickness, a first cell of 1e-5 root chords, the lines
  // along the wall normal for 0.05 (beyond the tip along the tip section's normals). The M6
  // workflow's own case, whose tip cells folded before the slit took the tip's normals, is
  // workflow.run.onera_m6_tlns.coarse.
  WingGridSettings s;
  s.level = 0;
  s.wall_spacing_fine = 2.5e-6;
  s.orthogonal_wall_root_chords = 0.05;
  s.wake_spacing_ratio = 1000.0;
  for (double sweep : {0.0, 30.0, 70.0})
    for (double t : {0.03, 0.12}) {
      SCOPED_TRACE(::testing::Message() << "sweep " << sweep << " deg, t/c " << t);
      AircraftGeometry g = taperedWing(sweep, t, SectionShape::Table);
      for (auto& st : g.wing.stations)
        st.section_file = std::string(GUSTWB_SOURCE_DIR) + "/share/airfoils/onera_m6.dat";
      const GridSet grid = wingCHGrid(g, s);
      std::vector<flow::FlowBlock> blocks;
      EXPECT_NO_THROW(boundariesOf(grid, blocks));
    }
}

// With 64 cells wall to far field (the M6 thin-layer workflow's medium count) lines that leave
// the wall along its normals fold the cells near the leading edge when they end evenly on the far
// field (at 0 the 30 deg wing folds; wing_c_h refuses such a grid at the key); ending half-way
// towards where the normals point, every sweep and thickness gives a valid grid.
TEST(WingCHGrid, ManyCellsNormalWithOrthogonalLinesNeedTheirEndsToFollowTheNormals) {
  WingGridSettings s;
  s.level = 0;
  s.cells_normal = 64;
  s.wall_spacing_fine = 2.5e-6;
  s.orthogonal_wall_root_chords = 0.05;
  s.wake_spacing_ratio = 1000.0;
  AircraftGeometry m6 = taperedWing(30.0, 0.1, SectionShape::Naca4);
  EXPECT_THROW(computeMetrics(wingCHGrid(m6, s).blocks.front()), Error);
  s.far_field_follow = 0.5;
  for (double sweep : {0.0, 30.0, 70.0})
    for (double t : {0.03, 0.12}) {
      SCOPED_TRACE(::testing::Message() << "sweep " << sweep << " deg, t/c " << t);
      const GridSet grid = wingCHGrid(taperedWing(sweep, t, SectionShape::Naca4), s);
      std::vector<flow::FlowBlock> blocks;
      EXPECT_NO_THROW(boundariesOf(grid, blocks));
    }
}

TEST(WingCHGrid, TheSstWingAtItsCrankAndTheFullModelsRootPlane) {
  const WingGridSettings s = coarse32(1e-3);
  AircraftGeometry g = sstWing();
  // The cranked wing from the centreline: the stations' y start at 0 (the stand-in's body
  // is left out).
  g.half_model = false;
  const GridSet grid = wingCHGrid(g, s);
  ASSERT_EQ(grid.blocks.size(), 2u);
  std::vector<flow::FlowBlock> blocks;
  const flow::Boundaries bc = boundariesOf(grid, blocks);
  // Each side as the half model, plus the root plane: 48 x 16 cells matched to the mirror's.
  EXPECT_EQ(bc.interfaceCells(), 2u * (2u * 8u * 24u + 32u * 8u) + 2u * 48u * 16u);
  EXPECT_EQ(wallFaces(bc), 2u * 32u * 16u);
}

TEST(WingCHGrid, EachLevelDoublesTheCellsAndHalvesTheFirstCell) {
  const AircraftGeometry g = taperedWing(30.0, 0.1, SectionShape::Naca4);
  WingGridSettings s;
  s.cells_section = 32;
  s.wall_spacing_fine = 1e-3;
  for (int level : {0, 1, 2}) {
    s.level = level;
    const StructuredBlock b = wingCHGrid(g, s).blocks.front();
    const std::size_t f = std::size_t(1) << level;
    EXPECT_EQ(b.points, (std::array<std::size_t, 3>{48 * f + 1, 16 * f + 1, 24 * f + 1}));
    // At mid-chord of the root, lower side (i = 8 f wake cells + 8 f section cells... half way
    // down the upper side): the first cell is the fine level's times 4 / f.
    const std::size_t i = 8 * f + 8 * f;
    EXPECT_NEAR((b.point(i, 1, 0) - b.point(i, 0, 0)).norm(), 1e-3 * 4.0 / double(f), 2e-5 / f);
  }
}

// The extra fine level is the fine end of the family one level up: the fine level of a grid with
// twice the coarse cells in every direction and half the first cell, point for point, so that a
// Richardson study whose coarse is the medium needs no grid key but the level.
TEST(WingCHGrid, TheExtraFineLevelIsTheFineLevelOfTheFamilyOneLevelUp) {
  const AircraftGeometry g = taperedWing(30.0, 0.1, SectionShape::Naca4);
  WingGridSettings s;
  s.cells_section = 8;
  s.cells_wake = 2;
  s.cells_normal = 4;
  s.cells_span = 4;
  s.cells_beyond_tip = 2;
  s.wall_spacing_fine = 1e-3;
  s.wake_sheet_rows = 3;
  s.level = 3;
  const StructuredBlock extra = wingCHGrid(g, s).blocks.front();
  WingGridSettings up = s;
  up.level = 2;
  for (std::size_t* n :
       {&up.cells_section, &up.cells_wake, &up.cells_normal, &up.cells_span, &up.cells_beyond_tip})
    *n *= 2;
  up.wall_spacing_fine = 0.5 * s.wall_spacing_fine;
  const StructuredBlock fine = wingCHGrid(g, up).blocks.front();
  ASSERT_EQ(extra.points, (std::array<std::size_t, 3>{12 * 8 + 1, 4 * 8 + 1, 6 * 8 + 1}));
  ASSERT_EQ(extra.points, fine.points);
  double largest = 0.0;
  for (std::size_t k = 0; k < extra.points[2]; ++k)
    for (std::size_t j = 0; j < extra.points[1]; ++j)
      for (std::size_t i = 0; i < extra.points[0]; ++i)
        largest = std::max(largest, (extra.point(i, j, k) - fine.point(i, j, k)).norm());
  EXPECT_EQ(largest, 0.0);
  // Its first cell is half the fine level's given height (mid-chord of the root's upper side).
  const std::size_t i = 2 * 8 + 8 * 8 / 4;  // past the wake cut's cells, half way down a side
  EXPECT_NEAR((extra.point(i, 1, 0) - extra.point(i, 0, 0)).norm(), 0.5e-3, 2e-5 / 8);
  s.level = 4;
  EXPECT_THAT([&] { wingCHGrid(g, s); },
              ThrowsMessage<Error>(HasSubstr("grid level must be 0 (coarse), 1, 2 or 3 (extra "
                                             "fine), found 4")));
}

TEST(WingCHGrid, ClearErrorsForWhatItCannotGrid) {
  AircraftGeometry g = taperedWing(30.0, 0.1, SectionShape::Naca4);
  g.wing.stations[0].leading_edge.y() = 0.2;
  g.wing.stations[1].leading_edge.y() = 1.2;
  EXPECT_THAT([&] { wingCHGrid(g, WingGridSettings{}); },
              ThrowsMessage<Error>(HasSubstr(
                  "the root station must lie at y = 0 (or inside a body), found y = 0.2")));
  // A body: its axis off the symmetry plane, a radius too large for the span, a root station
  // outside it.
  g = taperedWing(30.0, 0.1, SectionShape::Naca4);
  g.body = searsHaack(-1.0, 3.0, 0.15);
  g.body.nose.y() = 0.1;
  EXPECT_THAT([&] { wingCHGrid(g, WingGridSettings{}); },
              ThrowsMessage<Error>(HasSubstr("the body's axis must lie in the symmetry plane")));
  g.body = searsHaack(-1.0, 3.0, 0.4);
  EXPECT_THAT([&] { wingCHGrid(g, WingGridSettings{}); },
              ThrowsMessage<Error>(HasSubstr("the largest radius 0.4 m is more than 3/8")));
  g.body = searsHaack(-1.0, 3.0, 0.03);
  EXPECT_THAT([&] { wingCHGrid(g, WingGridSettings{}); },
              ThrowsMessage<Error>(HasSubstr("must lie inside the body")));
}

TEST(WingBodyGrid, TheRootPlaneWrapsOntoTheBodyAndTheSymmetryPlaneAndTheWingMeetsTheBody) {
  const WingGridSettings s = coarse32(1e-3);
  AircraftGeometry g = sstWing();
  g.body = searsHaack(0.0, 11.5, 0.33);  // the SST stand-in's
  for (bool half : {true, false}) {
    SCOPED_TRACE(half ? "half model" : "full model");
    g.half_model = half;
    const GridSet grid = wingCHGrid(g, s);
    const StructuredBlock& b = grid.blocks.front();
    const geometry::BodySurface body(g.body);
    const geometry::WingSurface wing(g.wing);
    // Every point of the root plane on the body, or on the symmetry plane outside it.
    std::size_t on_body = 0;
    for (std::size_t j = 0; j < b.points[1]; ++j)
      for (std::size_t i = 0; i < b.points[0]; ++i) {
        const Eigen::Vector3d p = b.point(i, j, 0);
        const double rho = std::hypot(p.y(), p.z()), r = body.radius(p.x());
        const bool body_point = r > 0.0 && std::abs(rho - r) < 1e-9;
        on_body += body_point;
        EXPECT_TRUE(body_point || (std::abs(p.y()) < 1e-12 && rho >= r - 1e-9))
            << "point " << i << ", " << j << " at " << p.transpose();
      }
    EXPECT_GT(on_body, 200u);
    // The wing's root row on both the body and the wing (untwisted, flat: z is the section's).
    for (std::size_t i = 8; i <= 40; ++i) {
      const Eigen::Vector3d p = b.point(i, 0, 0);
      EXPECT_NEAR(std::hypot(p.y(), p.z()), body.radius(p.x()), 1e-9) << i;
      EXPECT_GT(p.y(), 0.25);
      const geometry::LocalChord c = wing.chordAt(p.y());
      const double xi = (p.x() - c.leading_edge.x()) / c.chord;
      EXPECT_NEAR(p.z(), c.chord * wing.offset(p.y(), xi, p.z() >= 0.0 ? 1 : -1), 1e-9) << i;
    }
    // Past the wrap's fading (4 radii) the planes are the wing alone's.
    const GridSet alone = [&] {
      AircraftGeometry w = g;
      w.body = BodyGeometry{};
      return wingCHGrid(w, s);
    }();
    const StructuredBlock& a = alone.blocks.front();
    std::size_t planes_alike = 0;
    for (std::size_t k = 0; k < b.points[2]; ++k) {
      if (a.point(0, 0, k).y() <= 4.0 * 0.33 + 1e-9) continue;
      double largest = 0.0;
      for (std::size_t j = 0; j < b.points[1]; ++j)
        for (std::size_t i = 0; i < b.points[0]; ++i)
          largest = std::max(largest, (b.point(i, j, k) - a.point(i, j, k)).norm());
      EXPECT_LT(largest, 1e-9) << "plane " << k;
      ++planes_alike;
    }
    EXPECT_GT(planes_alike, 10u);
    // The body's walls are the component "body", valid cells throughout, and in the full model
    // the symmetry plane (not the body) matches the mirror's root plane.
    std::vector<flow::FlowBlock> blocks;
    const flow::Boundaries bc = boundariesOf(grid, blocks);
    EXPECT_EQ(grid.wall_component[0][4], "body");
    const std::size_t wing_faces = 32u * 16u * (half ? 1u : 2u);
    EXPECT_GT(wallFaces(bc), wing_faces + (half ? 1u : 2u) * 150u);
    std::size_t body_faces = 0;
    for (const auto& p : grid.kinds.front().patches)
      body_faces += std::size_t((p.hi[0] - p.lo[0]) * (p.hi[1] - p.lo[1]));
    EXPECT_EQ(wallFaces(bc), wing_faces + (half ? 1u : 2u) * body_faces);
    if (!half) {
      EXPECT_EQ(grid.wall_component[1][5], "body");
      EXPECT_EQ(bc.interfaceCells(),
                2u * (2u * 8u * 24u + 32u * 8u) + 2u * (48u * 16u - body_faces));
    }
  }
}

TEST(WingBodyGrid, TheBodysOutlineIsAGridLineSoNoFaceStraddlesTheCrown) {
  // On the root plane a face straddles the crown when one of its lines goes from a point on the
  // body off the crown to one on the symmetry plane off it: such faces stood out of the body
  // as a ridge (body_outline.hpp). With the outline a grid line none is left on the SST body
  // (the outline nowhere comes within the natural point j_b / 2 of the wake cut, where it would
  // not be fitted).
  AircraftGeometry g = sstWing();
  g.body = searsHaack(0.0, 11.5, 0.33);
  const geometry::BodySurface body(g.body);
  for (int level : {0, 1}) {
    SCOPED_TRACE(::testing::Message() << "level " << level);
    WingGridSettings s = coarse32(1e-3);
    s.level = level;
    const GridSet grid = wingCHGrid(g, s);
    const StructuredBlock& b = grid.blocks.front();
    enum { Body, Crown, Symmetry };
    auto where = [&](std::size_t i, std::size_t j) {
      const Eigen::Vector3d p = b.point(i, j, 0);
      const bool on_circle = std::abs(std::hypot(p.y(), p.z()) - body.radius(p.x())) < 1e-9;
      if (p.y() > 1e-12) return Body;
      return on_circle ? Crown : Symmetry;
    };
    std::size_t straddling = 0, body_faces = 0, crowns = 0;
    std::pair<std::size_t, std::size_t> first{0, 0};
    for (std::size_t i = 0; i + 1 < b.points[0]; ++i) {
      for (std::size_t j = 0; j < b.points[1]; ++j) crowns += where(i, j) == Crown;
      for (std::size_t j = 0; j + 1 < b.points[1]; ++j) {
        // Along a line the body's point next to the symmetry plane's: the face cuts the corner.
        // (Between a line that meets the body and one past its tail, the faces close the tail.)
        bool on_body = false, cuts = false;
        for (std::size_t side : {i, i + 1}) {
          const int lo = where(side, j), hi = where(side, j + 1);
          on_body = on_body || lo == Body || hi == Body;
          cuts = cuts || (lo == Body && hi == Symmetry) || (lo == Symmetry && hi == Body);
        }
        body_faces += on_body;
        if (cuts && straddling++ == 0) first = {i, j};
      }
    }
    EXPECT_GT(body_faces, 200u);
    EXPECT_EQ(straddling, 0u) << "the first at face " << first.first << ", " << first.second;
    // Both crowns of every cross-section the root plane's lines cut: a point each.
    EXPECT_GT(crowns, std::size_t(2 * 32 * (1 << level) / 2));
  }
}

TEST(WingBodyGrid, ValidCellsAtSweepsOf0To70DegAndThicknessOf3To12Percent) {
  const WingGridSettings s = coarse32(2.5e-4);
  for (double sweep : {0.0, 35.0, 70.0})
    for (double t : {0.03, 0.12}) {
      SCOPED_TRACE(::testing::Message() << "sweep " << sweep << " deg, t/c " << t);
      AircraftGeometry g = taperedWing(sweep, t, SectionShape::Naca4);
      g.body = searsHaack(-1.0, 3.0, 0.15);
      const GridSet grid = wingCHGrid(g, s);
      std::vector<flow::FlowBlock> blocks;
      EXPECT_NO_THROW(boundariesOf(grid, blocks));  // every volume > 0
      const auto q = gridQuality(grid.blocks, {{false, false, false}});
      EXPECT_GT(q.smallest_volume.value, 0.0);
    }
}

// wake_sheet_rows: the cells of the trailing vortex sheet, the first rows of cells on each side
// of the wake cuts over the whole span; their faces in every direction are flagged for the flux
// (flow::markSheetFaces), on every multigrid level and in every piece of a split grid.
TEST(WingCHGrid, TheVortexSheetsCellsLieAlongTheWakeCutsOnEveryLevelAndPiece) {
  WingGridSettings s;
  s.cells_section = 32;
  s.level = 1;  // 96 x 32 x 48 cells: 16 on each wake cut, 64 round the section
  s.wall_spacing_fine = 1e-3;
  s.wake_sheet_rows = 3;
  const GridSet grid = wingCHGrid(taperedWing(30.0, 0.1, SectionShape::Naca4), s);
  const StructuredBlock& b = grid.blocks.front();
  const auto& sheets = grid.kinds.front().sheets;
  ASSERT_EQ(sheets.size(), 2u);
  // jmin's face cells run (k, i): the lower wake cut's i = 0..15 and the upper's 80..95.
  EXPECT_EQ(sheets[0].face, 2);
  EXPECT_EQ(sheets[0].lo, (std::array<long, 2>{0, 0}));
  EXPECT_EQ(sheets[0].hi, (std::array<long, 2>{48, 16}));
  EXPECT_EQ(sheets[1].lo, (std::array<long, 2>{0, 80}));
  EXPECT_EQ(sheets[1].hi, (std::array<long, 2>{48, 96}));
  EXPECT_EQ(sheets[0].rows, 3);
  // They are the cut's: each lower face point coincides with its upper partner across it.
  for (std::size_t k : {std::size_t(0), std::size_t(24), std::size_t(48)})
    for (std::size_t i = 0; i <= 16; ++i)
      EXPECT_LT((b.point(i, 0, k) - b.point(96 - i, 0, k)).norm(), 1e-12) << i << " " << k;
  EXPECT_GT((b.point(32, 0, 0) - b.point(64, 0, 0)).norm(), 1e-2);  // the wing: no cut

  // The faces of 2 x 16 x 48 x 3 cells: along j four faces a column (the cut and three more),
  // along i 17 a row, along k 49 a column.
  flow::FlowBlock fb = flow::makeFlowBlock(b);
  flow::markSheetFaces(fb, sheets);
  auto flagged = [](const std::vector<std::uint8_t>& v) {
    return std::count(v.begin(), v.end(), std::uint8_t(1));
  };
  EXPECT_EQ(flagged(fb.sheet_face[1]), 2 * 16 * 48 * 4);
  EXPECT_EQ(flagged(fb.sheet_face[0]), 2 * 17 * 3 * 48);
  EXPECT_EQ(flagged(fb.sheet_face[2]), 2 * 16 * 3 * 49);
  EXPECT_EQ(fb.sheet_face[1][fb.metrics.faces[1].index(15, 3, 10)], 1);
  EXPECT_EQ(fb.sheet_face[1][fb.metrics.faces[1].index(15, 4, 10)], 0);  // beyond the rows
  EXPECT_EQ(fb.sheet_face[1][fb.metrics.faces[1].index(16, 0, 10)], 0);  // the wall

  // A multigrid level halves the region and its rows (rounded up); without rows, none.
  const FaceKinds coarse = grid.kinds.front().coarsened();
  EXPECT_EQ(coarse.sheets[1].lo, (std::array<long, 2>{0, 40}));
  EXPECT_EQ(coarse.sheets[1].hi, (std::array<long, 2>{24, 48}));
  EXPECT_EQ(coarse.sheets[1].rows, 2);
  s.wake_sheet_rows = 0;
  EXPECT_TRUE(wingCHGrid(taperedWing(30.0, 0.1, SectionShape::Naca4), s).kinds[0].sheets.empty());

  // Split (never across j): the pieces' regions hold the whole's cells, each inside its piece.
  const auto pieces = splitBlocks(grid.blocks, 30000, 8, {true, false, true});
  ASSERT_GE(pieces.size(), 6u);
  long cells = 0;
  for (const auto& p : pieces) {
    const FaceKinds k = pieceKinds(grid.kinds[p.parent], b.points, p);
    for (const SheetRegion& r : k.sheets) {
      EXPECT_EQ(r.face, 2);
      EXPECT_LE(r.hi[0], long(p.block.points[2]) - 1) << p.block.name;
      EXPECT_LE(r.hi[1], long(p.block.points[0]) - 1) << p.block.name;
      cells += (r.hi[0] - r.lo[0]) * (r.hi[1] - r.lo[1]) * r.rows;
    }
  }
  EXPECT_EQ(cells, 2 * 16 * 48 * 3);
}

TEST(BlockSplit, PiecesAreBoundedWholeForMultigridAndMatchAgain) {
  WingGridSettings s;
  s.cells_section = 32;
  s.level = 1;  // 96 x 32 x 48 cells
  s.wall_spacing_fine = 1e-3;
  const GridSet whole = wingCHGrid(taperedWing(30.0, 0.1, SectionShape::Naca4), s);
  const auto pieces = splitBlocks(whole.blocks, 30000, 8, {true, false, true});
  GridSet split;
  std::size_t cells = 0;
  for (const auto& p : pieces) {
    const auto& n = p.block.points;
    EXPECT_LE((n[0] - 1) * (n[1] - 1) * (n[2] - 1), 30000u) << p.block.name;
    EXPECT_EQ((n[0] - 1) % 8, 0u) << p.block.name;
    EXPECT_EQ((n[2] - 1) % 8, 0u) << p.block.name;
    // Two cells or more along every direction on the coarsest of 4 levels (a direction of one
    // would be taken for a 2D block's thin one).
    EXPECT_GE(n[0] - 1, 16u) << p.block.name;
    EXPECT_GE(n[2] - 1, 16u) << p.block.name;
    EXPECT_EQ(n[1], 33u) << p.block.name;  // the wall-normal lines whole
    cells += (n[0] - 1) * (n[1] - 1) * (n[2] - 1);
    split.add(p.block, whole.kinds[p.parent], "wing");
  }
  EXPECT_EQ(cells, 96u * 32u * 48u);
  EXPECT_GE(pieces.size(), 6u);
  // The same walls, and the cuts between pieces are interfaces besides the wake and the slit.
  std::vector<flow::FlowBlock> a, b;
  const flow::Boundaries one = boundariesOf(whole, a), many = boundariesOf(split, b);
  EXPECT_EQ(wallFaces(many), wallFaces(one));
  EXPECT_GT(many.interfaceCells(), one.interfaceCells());
  EXPECT_THAT(
      [&] {
        splitBlocks(whole.blocks, 100, 8, {true, false, true});
      },
      ThrowsMessage<Error>(HasSubstr("cannot be split to at most 100 cells")));
  // 24 cells along k at a multiple of 8 cannot give two pieces of 16: the cut is refused, not
  // made into a piece of 8 whose coarsest level is one cell thick (the M6 thin-layer grid split
  // to 8000 cells stopped at the first multigrid cycle that way).
  const StructuredBlock box = test::unitBox(16, 4, 24);
  EXPECT_THAT(
      [&] {
        splitBlocks({box}, 1000, 8, {false, false, true});
      },
      ThrowsMessage<Error>(HasSubstr("two pieces of 16 cells or more")));
  const auto halves = splitBlocks({box}, 1000, 4, {false, false, true});  // at a multiple of 4
  ASSERT_EQ(halves.size(), 2u);
  for (const auto& p : halves) EXPECT_EQ(p.block.points[2], 13u) << p.block.name;
}

TEST(GridQuality, NamesTheWorstCellOfEachMeasure) {
  // A box of 4 x 3 x 2 unit cells whose last i-layer is 3 long: aspect ratio 3, stretching 3,
  // every angle 90 deg, smallest volume 1.
  StructuredBlock b;
  b.name = "box";
  b.resize(5, 4, 3);
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t j = 0; j < 4; ++j)
      for (std::size_t i = 0; i < 5; ++i) {
        const std::size_t n = b.index(i, j, k);
        b.x[n] = i < 4 ? double(i) : 6.0;
        b.y[n] = double(j);
        b.z[n] = double(k);
      }
  const GridQuality q = gridQuality({b}, {{false, false, false}});
  EXPECT_EQ(q.cells, 24u);
  EXPECT_NEAR(q.smallest_volume.value, 1.0, 1e-12);
  EXPECT_NEAR(q.largest_aspect_ratio.value, 3.0, 1e-12);
  EXPECT_EQ(q.largest_aspect_ratio.cell[0], 3u);
  EXPECT_NEAR(q.largest_stretching.value, 3.0, 1e-12);
  EXPECT_NEAR(q.smallest_face_angle.value, 90.0, 1e-9);
  EXPECT_THAT(qualityReport(q, {b}), HasSubstr("largest aspect ratio 3 in block 'box' cell (4, "));
}

}  // namespace
}  // namespace gustwb::mesh
