// The body's surface from the geometry section (gustwb/geometry.hpp), in the body frame [m]: an
// axisymmetric body about the line through its nose parallel to x, its radius
//
//   Sears-Haack   R(x) = R_max [4 xi (1 - xi)]^(3/4),  xi = (x - x_nose) / L
//                 (the body of least wave drag for a given length and volume; Ashley and
//                 Landahl, Aerodynamics of Wings and Bodies, sec. 9.3)
//   table         linear between the table's points, 0 beyond its ends
//
// and 0 off the body (x before the nose or after x_nose + L).
#pragma once

#include "gustwb/geometry.hpp"

namespace gustwb::geometry {

class BodySurface {
 public:
  explicit BodySurface(const BodyGeometry& body) : body_(body) {}

  double radius(double x) const;  // R(x) [m]
  double maxRadius() const;       // [m]
  double noseX() const { return body_.nose.x(); }
  double tailX() const { return body_.nose.x() + body_.length; }
  double axisY() const { return body_.nose.y(); }
  double axisZ() const { return body_.nose.z(); }

 private:
  BodyGeometry body_;
};

}  // namespace gustwb::geometry
