// The von Karman spectra of atmospheric turbulence, one-sided, per unit spatial frequency
// Omega [rad/m], for an rms sigma [m/s] and a scale length L [m] (CS-25 AMC 25.341 and
// MIL-F-8785C; Hoblit, "Gust Loads on Aircraft", AIAA 1988, Eqs. 2.19-2.20):
//
//   vertical and lateral:  Phi(Omega) = sigma^2 (L / pi) [1 + (8/3)(a L Omega)^2]
//                                                       / [1 + (a L Omega)^2]^(11/6)
//   longitudinal:          Phi(Omega) = sigma^2 (2 L / pi) / [1 + (a L Omega)^2]^(5/6)
//
// a = 1.339 makes the integral over (0, inf) sigma^2. CS-25.341(b) takes L = 762 m (2500 ft).
//
// Over the horizontal plane (Omega_1 along the flight path, Omega_2 along the span), the vertical
// component of isotropic von Karman turbulence has the two-sided spectrum (Phi_33 of isotropic
// turbulence, E(k) / (4 pi k^4) (k^2 - k_3^2), integrated over the vertical wavenumber k_3)
//
//   Phi_2(Omega_1, Omega_2) = sigma^2 (4 a^2 L^2 / (9 pi)) (a L Omega)^2
//                                                 / [1 + (a L Omega)^2]^(7/3),
//   Omega^2 = Omega_1^2 + Omega_2^2,
//
// whose integral over Omega_2 is the line's two-sided transverse spectrum, Phi(Omega_1) / 2
// (checked to 1e-9 in tests/verification/continuous_turbulence_test.cpp).
#pragma once

#include <cmath>
#include <numbers>

namespace gustwb::von_karman {

inline constexpr double kA = 1.339;  // a, the constant of the von Karman form [-]

// Vertical (and lateral) component [m^2/s^2 per rad/m].
inline double transversePsd(double Omega, double sigma, double L) {
  const double x2 = (kA * L * Omega) * (kA * L * Omega);
  return sigma * sigma * L / std::numbers::pi * (1.0 + 8.0 / 3.0 * x2) /
         std::pow(1.0 + x2, 11.0 / 6.0);
}

// The vertical component over the plane, two-sided [m^2/s^2 per (rad/m)^2].
inline double verticalPlanePsd(double Omega_1, double Omega_2, double sigma, double L) {
  const double x2 = (kA * L) * (kA * L) * (Omega_1 * Omega_1 + Omega_2 * Omega_2);
  return sigma * sigma * 4.0 * kA * kA * L * L / (9.0 * std::numbers::pi) * x2 /
         std::pow(1.0 + x2, 7.0 / 3.0);
}

// Longitudinal component [m^2/s^2 per rad/m].
inline double longitudinalPsd(double Omega, double sigma, double L) {
  const double x2 = (kA * L * Omega) * (kA * L * Omega);
  return sigma * sigma * 2.0 * L / std::numbers::pi / std::pow(1.0 + x2, 5.0 / 6.0);
}

}  // namespace gustwb::von_karman
