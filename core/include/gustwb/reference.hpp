// The flight condition and the reference quantities, in SI units.
//
// Frames: the body frame has x aft (from the nose), y to port, z up; rotation about +y is
// nose-up pitch. The gust and the motion are small, so the body frame and the flight-path
// frame coincide to first order.
//
// Nondimensionalisation (as the paper's, Eq. 1): density by rho_inf, velocity by V_inf,
// length by the mean aerodynamic chord c, so time by c / V_inf, pressure by rho_inf V_inf^2.
#pragma once

#include <Eigen/Core>

#include "gustwb/export.hpp"

namespace gustwb {

struct GUSTWB_API ReferenceCondition {
  double mach = 0.0;               // M_inf [-]
  double altitude_m = 0.0;         // geopotential altitude [m]
  bool has_altitude = true;        // false for a tunnel's density and temperature (altitude_m is 0)
  double alpha_rad = 0.0;          // cruise angle of attack [rad]
  double density = 0.0;            // rho_inf [kg/m^3]
  double temperature = 0.0;        // T_inf [K]
  double pressure = 0.0;           // p_inf [Pa]
  double speed_of_sound = 0.0;     // a_inf [m/s]
  double velocity = 0.0;           // V_inf = M a [m/s]
  double dynamic_viscosity = 0.0;  // mu_inf, Sutherland [Pa s]
  double gamma = 1.4;              // ratio of specific heats [-]
  double gas_constant = 287.053072;                        // R [J/(kg K)]
  double chord = 1.0;                                      // mean aerodynamic chord c [m]
  double area = 1.0;                                       // reference area S [m^2]
  Eigen::Vector3d moment_point = Eigen::Vector3d::Zero();  // [m], body frame
  double g = 9.80665;                                      // gravity [m/s^2]

  double dynamicPressure() const { return 0.5 * density * velocity * velocity; }  // [Pa]
  double timeScale() const { return chord / velocity; }                           // [s] per c/V
  double reynolds() const { return density * velocity * chord / dynamic_viscosity; }
};

}  // namespace gustwb
