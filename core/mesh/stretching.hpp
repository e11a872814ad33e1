// Point distributions along a grid line (Vinokur, J. Comput. Phys. 50, 1983). One-sided:
// xi(eta) = 1 + tanh(delta (eta - 1)) / tanh(delta) for eta in [0, 1], clustered at eta = 0.
// Two-sided, both end intervals given: u(eta) = 1/2 + tanh(delta (eta - 1/2)) / (2 tanh(delta / 2))
// (tan for tan when the ends are coarser than uniform), xi = u / (A + (1 - A) u), with
// A = sqrt(xi'(1) / xi'(0)) and sinh(delta) / delta = B = 1 / sqrt(xi'(0) xi'(1)).
#pragma once

#include <cstddef>

namespace gustwb::mesh {

// The delta whose first of n intervals is `first` (a fraction of the whole line); a small delta
// (nearly uniform) when `first` is not below 1/n.
double tanhDelta(double first, std::size_t n);

// xi(eta) for that delta.
double tanhFraction(double delta, double eta);

class TwoSidedStretching {
 public:
  // first, last: the first and last of n intervals, as fractions of the whole line (> 0).
  TwoSidedStretching(double first, double last, std::size_t n);
  double operator()(double eta) const;  // xi(eta), eta and xi in [0, 1]
  // The same with the first interval itself, xi(1 / n) - xi(0), equal to `first` (the slope
  // condition alone gives it up to a quarter larger when the line is strongly stretched).
  static TwoSidedStretching withFirstInterval(double first, double last, std::size_t n);

 private:
  double a_ = 1.0, delta_ = 0.0;
  int form_ = 0;  // 1: tanh, -1: tan, 0: u = eta
};

}  // namespace gustwb::mesh
