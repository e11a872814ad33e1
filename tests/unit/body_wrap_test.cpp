// The body's radius and the Joukowski wrap that puts a C-H grid's root plane on the body: the
// half circle onto the segment |z_c| <= 2 r, the symmetry plane onto the rest, the forward map
// undone by the inverse everywhere in the flow, the fading to the identity by y_blend.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/body_surface.hpp"
#include "mesh/body_wrap.hpp"

namespace gustwb::mesh {
namespace {

BodyGeometry searsHaack() {
  BodyGeometry b;
  b.shape = BodyShape::SearsHaack;
  b.nose = Eigen::Vector3d(1.0, 0.0, -0.2);
  b.length = 10.0;
  b.max_radius = 0.5;
  return b;
}

TEST(BodySurface, SearsHaackAndTableRadii) {
  const geometry::BodySurface sh(searsHaack());
  EXPECT_DOUBLE_EQ(sh.radius(6.0), 0.5);  // the largest at mid-length
  // xi = 1/4: R_max (4 * 3/16)^(3/4) = R_max 0.75^0.75.
  EXPECT_NEAR(sh.radius(3.5), 0.5 * std::pow(0.75, 0.75), 1e-15);
  EXPECT_EQ(sh.radius(0.9), 0.0);
  EXPECT_EQ(sh.radius(11.1), 0.0);
  BodyGeometry t;
  t.shape = BodyShape::Table;
  t.length = 4.0;
  t.table_x = {0.0, 1.0, 4.0};
  t.table_r = {0.0, 0.3, 0.0};
  const geometry::BodySurface table(t);
  EXPECT_NEAR(table.radius(0.5), 0.15, 1e-15);
  EXPECT_NEAR(table.radius(2.5), 0.15, 1e-15);
  EXPECT_DOUBLE_EQ(table.maxRadius(), 0.3);
}

TEST(BodyWrap, TheRootPlaneGoesOntoTheBodyAndTheSymmetryPlane) {
  const geometry::BodySurface body(searsHaack());
  const BodyWrap wrap(body, 2.0);
  const double x = 6.0, r = 0.5, z_axis = -0.2;
  for (double u = -0.999; u <= 0.999; u += 0.111) {
    // On the segment: the half circle, 2 r cos(theta) = w~, the crowns' band drawn in; away
    // from the crowns (|z_c - z_axis| <= r) the Joukowski map's own z_c / 2.
    const Eigen::Vector3d p = wrap.physical({x, 0.0, z_axis + 2.0 * r * u});
    EXPECT_NEAR(std::hypot(p.y(), p.z() - z_axis), r, 1e-12) << u;
    const double drawn = std::copysign(wrap.crownDrawnIn(x, 0.0, 2.0 * r * std::abs(u)), u);
    EXPECT_NEAR(p.z() - z_axis, 0.5 * drawn, 1e-12) << u;
    if (std::abs(u) <= 0.5) {
      EXPECT_EQ(drawn, 2.0 * r * u) << u;
    }
    EXPECT_GE(p.y(), 0.0);
  }
  for (double d : {1.001, 1.5, 4.0, 40.0})
    for (int s : {-1, 1}) {
      // Off the segment: the symmetry plane, outside the circle.
      const Eigen::Vector3d p = wrap.physical({x, 0.0, z_axis + s * 2.0 * r * d});
      EXPECT_EQ(p.y(), 0.0);
      EXPECT_GE(std::abs(p.z() - z_axis), r * (1.0 - 1e-12));
    }
}

TEST(BodyWrap, PointsNearACrownLandAtDistancesInProportionToTheirs) {
  // The Joukowski map alone puts a point d from the crown's image sqrt(r d) from the crown:
  // twice the distance, 1.41 times as far. With the band drawn in (h's double zero), twice as
  // far, on the body and on the symmetry plane alike, and no point closer than d / 4 nor
  // farther than 2 d.
  const geometry::BodySurface body(searsHaack());
  const BodyWrap wrap(body, 2.0);
  const double x = 6.0, r = 0.5, z_axis = -0.2;
  const Eigen::Vector3d crown(x, 0.0, z_axis + r);
  EXPECT_NEAR((wrap.physical({x, 0.0, z_axis + 2.0 * r}) - crown).norm(), 0.0, 1e-12);
  for (double side : {-1.0, 1.0})
    for (double d : {1e-4, 1e-3, 1e-2}) {
      const double near = (wrap.physical({x, 0.0, z_axis + 2.0 * r + side * d * r}) - crown).norm();
      const double far =
          (wrap.physical({x, 0.0, z_axis + 2.0 * r + side * 2.0 * d * r}) - crown).norm();
      EXPECT_NEAR(far / near, 2.0, 0.05) << side << " " << d;
      EXPECT_GT(near, 0.25 * d * r) << side << " " << d;
      EXPECT_LT(near, 2.0 * d * r) << side << " " << d;
    }
  // The band ends where the plain map takes over: at |z_c - z_axis| = r and 3 r, unchanged.
  for (double a : {1.0, 3.0}) EXPECT_DOUBLE_EQ(wrap.crownDrawnIn(x, 0.0, a * r), a * r);
  // And off the root plane it fades out by y_c = R(x).
  EXPECT_DOUBLE_EQ(wrap.crownDrawnIn(x, r, 2.1 * r), 2.1 * r);
}

TEST(BodyWrap, TheInverseUndoesTheForwardMapAndFadesToTheIdentity) {
  const geometry::BodySurface body(searsHaack());
  const BodyWrap wrap(body, 2.0);
  for (double x : {2.0, 6.0, 10.5})
    for (double y_c : {0.0, 0.01, 0.3, 1.0, 1.9})
      for (double z_c : {-3.0, -1.3, -0.4, -0.2, 0.1, 0.5, 0.65, 0.81, 2.0}) {
        const Eigen::Vector3d c(x, y_c, z_c);
        const Eigen::Vector3d p = wrap.physical(c);
        // Outside the body (on it at y_c = 0), and mapped back onto c.
        EXPECT_GE(std::hypot(p.y(), p.z() + 0.2), wrap.radius(x, y_c) * (1.0 - 1e-12));
        const std::complex<double> w = wrap.joukowski(x, p.y(), p.z(), y_c);
        EXPECT_NEAR(w.real() - 0.2, z_c, 1e-12) << x << " " << y_c << " " << z_c;
        EXPECT_NEAR(w.imag(), y_c, 1e-12) << x << " " << y_c << " " << z_c;
      }
  // The radius fades smoothly: R at the root plane, R / 2 half way, none from y_blend on.
  EXPECT_DOUBLE_EQ(wrap.radius(6.0, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(wrap.radius(6.0, 1.0), 0.25);
  EXPECT_EQ(wrap.radius(6.0, 2.0), 0.0);
  const Eigen::Vector3d far(6.0, 2.5, 0.3);
  EXPECT_EQ(wrap.physical(far), far);
}

}  // namespace
}  // namespace gustwb::mesh
