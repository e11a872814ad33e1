#include "mesh/body_wrap.hpp"

#include <algorithm>
#include <cmath>

namespace gustwb::mesh {

double BodyWrap::radius(double x, double y_c) const {
  const double t = std::clamp(y_c / y_blend_, 0.0, 1.0);
  return body_.radius(x) * (1.0 - t * t * (3.0 - 2.0 * t));
}

std::complex<double> BodyWrap::joukowski(double x, double y, double z, double y_c) const {
  const std::complex<double> zeta(z - body_.axisZ(), y);
  const double r = radius(x, y_c);
  if (r == 0.0) return zeta;
  return zeta + r * r / zeta;
}

Eigen::Vector3d BodyWrap::physical(const Eigen::Vector3d& c) const {
  const double r = radius(c.x(), c.y());
  if (r == 0.0) return c;
  const std::complex<double> w(c.z() - body_.axisZ(), c.y());
  const std::complex<double> s = std::sqrt(w * w - 4.0 * r * r);
  const std::complex<double> a = 0.5 * (w + s), b = 0.5 * (w - s);
  // The two roots are r^2 / each other: off the real axis the one outside the circle is the
  // one above it; on the real axis (the symmetry plane), the larger.
  const double tiny = 1e-13 * (std::abs(w) + r);
  std::complex<double> zeta;
  if (std::abs(a.imag() - b.imag()) > tiny)
    zeta = a.imag() > b.imag() ? a : b;
  else
    zeta = std::abs(a) >= std::abs(b) ? a : b;
  return {c.x(), std::max(0.0, zeta.imag()), zeta.real() + body_.axisZ()};
}

}  // namespace gustwb::mesh
