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
// Lengths in metres; the body's axis lies in the symmetry plane (y_axis = 0).
#pragma once

#include <complex>

#include <Eigen/Core>

#include "geometry/body_surface.hpp"

namespace gustwb::mesh {

class BodyWrap {
 public:
  BodyWrap(const geometry::BodySurface& body, double y_blend) : body_(body), y_blend_(y_blend) {}

  // r at x on the plane y_c [m].
  double radius(double x, double y_c) const;
  // The physical point of a computational one (x unchanged).
  Eigen::Vector3d physical(const Eigen::Vector3d& computational) const;
  // w = J(zeta) of the physical point (x, y, z) with the radius of the plane y_c: (z_c, y_c) as
  // (real, imaginary); the computational point is the physical one's when y_c = Im w.
  std::complex<double> joukowski(double x, double y, double z, double y_c) const;
  double blendSpan() const { return y_blend_; }
  const geometry::BodySurface& body() const { return body_; }

 private:
  geometry::BodySurface body_;
  double y_blend_;
};

}  // namespace gustwb::mesh
