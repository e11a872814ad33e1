#include "mesh/stretching.hpp"

#include <cmath>
#include <numbers>

namespace gustwb::mesh {

double tanhDelta(double first, std::size_t n) {
  const double eta1 = 1.0 / double(n);
  if (first >= eta1) return 1e-6;  // uniform is fine enough
  double lo = 1e-6, hi = 50.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double xi1 = 1.0 + std::tanh(mid * (eta1 - 1.0)) / std::tanh(mid);
    (xi1 > first ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double tanhFraction(double delta, double eta) {
  return 1.0 + std::tanh(delta * (eta - 1.0)) / std::tanh(delta);
}

TwoSidedStretching::TwoSidedStretching(double first, double last, std::size_t n) {
  const double slope0 = first * double(n), slope1 = last * double(n);  // xi'(0), xi'(1)
  a_ = std::sqrt(slope1 / slope0);
  const double b = 1.0 / std::sqrt(slope0 * slope1);
  if (std::abs(b - 1.0) < 1e-6) return;
  form_ = b > 1.0 ? 1 : -1;
  // sinh(delta) / delta = B on (0, 50] or sin(delta) / delta = B on (0, pi): both monotone.
  double lo = 1e-9, hi = b > 1.0 ? 50.0 : std::numbers::pi - 1e-9;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double ratio = b > 1.0 ? std::sinh(mid) / mid : std::sin(mid) / mid;
    ((b > 1.0) == (ratio < b) ? lo : hi) = mid;
  }
  delta_ = 0.5 * (lo + hi);
}

TwoSidedStretching TwoSidedStretching::withFirstInterval(double first, double last, std::size_t n) {
  // xi(1 / n) grows with the slope asked for at 0: bisection on its logarithm.
  const double eta1 = 1.0 / double(n);
  double lo = std::log(first) - 7.0, hi = std::log(first) + 2.0;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (TwoSidedStretching(std::exp(mid), last, n)(eta1) < first ? lo : hi) = mid;
  }
  return TwoSidedStretching(std::exp(0.5 * (lo + hi)), last, n);
}

double TwoSidedStretching::operator()(double eta) const {
  double u = eta;
  if (form_ > 0)
    u = 0.5 + 0.5 * std::tanh(delta_ * (eta - 0.5)) / std::tanh(0.5 * delta_);
  else if (form_ < 0)
    u = 0.5 + 0.5 * std::tan(delta_ * (eta - 0.5)) / std::tan(0.5 * delta_);
  return u / (a_ + (1.0 - a_) * u);
}

}  // namespace gustwb::mesh
