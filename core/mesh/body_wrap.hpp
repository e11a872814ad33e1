// The wrap that makes a wing-alone C-H grid a wing-body grid. In each cross-section x = const
// the Joukowski map
//
//   w = zeta + r^2 / zeta,   zeta = (z - z_axis) + i y (physical),  w = (z_c - z_axis) + i y_c
//
// takes the flow outside the body's half circle |zeta| = r, y >= 0, one-to-one onto the half
// plane y_c >= 0, conformally except at the two crowns zeta = +-r, where the body meets the
// symmetry plane at a right angle: the half circle onto the segment |z_c - z_axis| <= 2 r of
// y_c = 0, the symmetry plane onto the rest of it. A grid generated in (x, y_c, z_c) with its
// root plane at y_c = 0 has, once wrapped, that plane on the body and the symmetry plane, and a
// wing root that was placed at y_c = 0 on the body. The radius fades out with the span,
//
//   r = R(x) b(y_c / y_blend),   b(t) = 1 - 3 t^2 + 2 t^3 on [0, 1], 0 beyond,
//
// so that from y_blend on (the outer wing, the tip, the far field) the grid is the wing alone's,
// and b'(0) = 0 keeps the map conformal at the body. On the wing's plane z = z_axis the fading
// gives dy / dy_c = y (y + 2 r dr/dy_c) / (y^2 + r^2), positive while y_blend > sqrt(3) R_max;
// the generator asks for 2 R_max.
//
// The crowns. Near them w - 2 r ~ (zeta - r)^2 / r: evenly spaced points of the root plane land
// on the body and the symmetry plane sqrt(r dz_c) from the crown, so the faces there are many
// times their neighbours' size. On the SST stand-in (M 0.9, Euler, medium) the faces within 30
// deg of the crowns carried 0.0053 of the body's CD of 0.0058 (docs/sst_results.md). So before
// the map a band of half width r about each crown is drawn in, |w| - 2 r = s onto
//
//   s~ = r h(s / r),   h(t) = sign(t) t^2 (2 - |t|)   (h(+-1) = +-1, h'(+-1) = 1, h'(0) = 0),
//
// faded off the root plane as b(y_c / R(x)): the double zero of h undoes the square root, and
// the points near a crown land at distances in proportion to theirs. The map stays one-to-one
// (d|w~| / d|w| = 1 + b (h' - 1) > 0 but at the crown itself). The grid's lines still cross the
// crowns anywhere; body_outline.hpp makes the body's edge a grid line.
//
// Lengths in metres; the body's axis lies in the symmetry plane (y_axis = 0).
#pragma once

#include <complex>

#include <Eigen/Core>

#include "geometry/body_surface.hpp"

namespace gustwb::mesh {

class BodyWrap {
 public:
  BodyWrap(const geometry::BodySurface& body, double y_blend) : body_(body), y_blend_(y_blend) {}

  // r at x on the plane y_c [m]: R(x) b(y_c / y_blend).
  double radius(double x, double y_c) const;
  // b(y_c / y_blend): 1 on the root plane, 0 from y_blend on.
  double blend(double y_c) const;
  // The physical point of a computational one (x unchanged).
  Eigen::Vector3d physical(const Eigen::Vector3d& computational) const;
  // The computational point w of the physical point (x, y, z) with the radius of the plane y_c:
  // J(zeta) with the crowns' band undone, (z_c - z_axis, y_c) as (real, imaginary); the
  // computational point is the physical one's when y_c = Im w.
  std::complex<double> joukowski(double x, double y, double z, double y_c) const;
  double blendSpan() const { return y_blend_; }
  // The crowns' band drawn in: |w~| of |w| = a (>= 0) on the plane y_c at x, and its inverse.
  double crownDrawnIn(double x, double y_c, double a) const;
  double crownLetOut(double x, double y_c, double a_drawn) const;
  const geometry::BodySurface& body() const { return body_; }

 private:
  geometry::BodySurface body_;
  double y_blend_;
};

}  // namespace gustwb::mesh
