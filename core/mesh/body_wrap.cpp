#include "mesh/body_wrap.hpp"

#include <algorithm>
#include <cmath>

namespace gustwb::mesh {

namespace {

// b(t) = 1 - 3 t^2 + 2 t^3 on [0, 1], 0 beyond.
double fade(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return 1.0 - t * t * (3.0 - 2.0 * t);
}

// h(t) = sign(t) t^2 (2 - |t|) on [-1, 1] (body_wrap.hpp).
double crownH(double t) {
  return std::copysign(t * t * (2.0 - std::abs(t)), t);
}

}  // namespace

double BodyWrap::blend(double y_c) const {
  return fade(y_c / y_blend_);
}

double BodyWrap::radius(double x, double y_c) const {
  return body_.radius(x) * blend(y_c);
}

double BodyWrap::crownDrawnIn(double x, double y_c, double a) const {
  const double r = radius(x, y_c), R = body_.radius(x);
  if (r == 0.0) return a;
  const double s = a - 2.0 * r;
  if (std::abs(s) >= r) return a;
  const double b = fade(y_c / R);
  return a + b * (2.0 + crownH(s / r) - (a / r)) * r;
}

double BodyWrap::crownLetOut(double x, double y_c, double a_drawn) const {
  const double r = radius(x, y_c);
  if (r == 0.0 || std::abs(a_drawn - 2.0 * r) >= r) return a_drawn;
  // The band maps onto itself, increasingly: bisection.
  double lo = r, hi = 3.0 * r;
  for (int n = 0; n < 80; ++n) {
    const double mid = 0.5 * (lo + hi);
    (crownDrawnIn(x, y_c, mid) < a_drawn ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::complex<double> BodyWrap::joukowski(double x, double y, double z, double y_c) const {
  const std::complex<double> zeta(z - body_.axisZ(), y);
  const double r = radius(x, y_c);
  if (r == 0.0) return zeta;
  const std::complex<double> w = zeta + r * r / zeta;
  return {std::copysign(crownLetOut(x, y_c, std::abs(w.real())), w.real()), w.imag()};
}

Eigen::Vector3d BodyWrap::physical(const Eigen::Vector3d& c) const {
  const double r = radius(c.x(), c.y());
  if (r == 0.0) return c;
  const double u = c.z() - body_.axisZ();
  const std::complex<double> w(std::copysign(crownDrawnIn(c.x(), c.y(), std::abs(u)), u), c.y());
  if (c.y() == 0.0 && std::abs(w.real()) >= 2.0 * r * (1.0 - 1e-14)) {
    // The symmetry plane, or a crown to a rounding: the larger real root.
    const double a = std::abs(w.real());
    const double z = 0.5 * (a + std::sqrt(std::max(0.0, a * a - 4.0 * r * r)));
    return {c.x(), 0.0, std::copysign(z, u) + body_.axisZ()};
  }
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
