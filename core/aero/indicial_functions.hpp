// The indicial lift functions of a thin aerofoil in incompressible flow, as sums of exponentials
// in s, the distance travelled in semichords (s = 2 V t / c):
//
//   Wagner (a step in angle of attack), R. T. Jones's approximation (NACA Report 681, 1940):
//     phi(s) = 1 - 0.165 e^{-0.0455 s} - 0.335 e^{-0.3 s}
//   Kuessner (entry into a sharp-edged gust, from the front at the leading edge), Sears and
//   Sparks's approximation (J. Aeronaut. Sci. 8(2), 1941):
//     psi(s) = 1 - 0.5 e^{-0.13 s} - 0.5 e^{-s}
//
// Both tend to 1 (the steady lift). phi(0) = 1/2, psi(0) = 0; the lag integrals int (1 - f) ds
// are 4.743 and 4.346 semichords. A subsonic compressible flow is taken by Prandtl-Glauert's
// scaling of time, s -> beta^2 s, beta^2 = 1 - M^2 (Leishman, J. Aircraft 25(10), 1988; the
// flow solver's Wagner and Kuessner tests use the same), with the lift slope of the flow.
#pragma once

#include <array>
#include <cmath>
#include <complex>

namespace gustwb::aero {

struct IndicialFunction {
  std::array<double, 2> A;  // weights of the exponentials [-]
  std::array<double, 2> b;  // their rates [1 / semichord]

  double at(double s) const {  // the function at s [semichords]
    return 1.0 - A[0] * std::exp(-b[0] * s) - A[1] * std::exp(-b[1] * s);
  }
  double lag() const { return A[0] / b[0] + A[1] / b[1]; }  // int (1 - f) ds [semichords]
  // The transfer function of the lift for a harmonic input of reduced frequency kappa = omega
  // per semichord travelled: 1 - sum A_j i kappa / (i kappa + b_j).
  std::complex<double> transfer(double kappa) const {
    const std::complex<double> ik(0.0, kappa);
    return 1.0 - A[0] * ik / (ik + b[0]) - A[1] * ik / (ik + b[1]);
  }
};

inline constexpr IndicialFunction kWagner{{0.165, 0.335}, {0.0455, 0.3}};
inline constexpr IndicialFunction kKuessner{{0.5, 0.5}, {0.13, 1.0}};

}  // namespace gustwb::aero
