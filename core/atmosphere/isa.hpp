// The International Standard Atmosphere (ICAO Doc 7488; identical to the U.S. Standard
// Atmosphere 1976 below 32 km) in its two lowest layers: the troposphere (0 to 11 km, lapse
// rate -6.5 K/km) and the isothermal lower stratosphere (11 to 20 km, 216.65 K). Altitudes are
// geopotential [m]; everything SI.
#pragma once

#include "gustwb/reference.hpp"

namespace gustwb::isa {

inline constexpr double kSeaLevelTemperature = 288.15;  // T0 [K]
inline constexpr double kSeaLevelPressure = 101325.0;   // p0 [Pa]
inline constexpr double kLapseRate = -0.0065;           // dT/dh in the troposphere [K/m]
inline constexpr double kTropopause = 11000.0;          // [m]
inline constexpr double kTopAltitude = 20000.0;         // top of the lower stratosphere [m]
// R = R* / M0 with the U.S. Standard Atmosphere 1976 defining constants R* = 8.31432 J/(mol K)
// and M0 = 28.9644 kg/kmol; it reproduces the tabulated 22632.06 Pa at 11 km, which the often
// quoted rounded value 287.05287 misses in the sixth digit.
inline constexpr double kGasConstant = 8.31432 / 0.0289644;  // [J/(kg K)]
inline constexpr double kGravity = 9.80665;                  // g0 [m/s^2]
inline constexpr double kGamma = 1.4;                        // ratio of specific heats [-]
inline constexpr double kSutherlandMu0 = 1.458e-6;           // beta_s [kg/(m s K^0.5)]
inline constexpr double kSutherlandS = 110.4;                // Sutherland's constant S [K]

struct State {
  double temperature;     // [K]
  double pressure;        // [Pa]
  double density;         // [kg/m^3]
  double speed_of_sound;  // [m/s]
  double viscosity;       // dynamic viscosity, Sutherland's law [Pa s]
};

// Throws gustwb::Error outside 0 <= h <= 20 km.
State at(double altitude_m);

// A wind tunnel's static state from its density [kg/m^3] and temperature [K], air as the
// ISA's (R, gamma, Sutherland's law): p = rho R T, a = sqrt(gamma R T).
State tunnel(double density, double temperature);

// Sutherland's law: mu = beta_s T^1.5 / (T + S) [Pa s].
double sutherlandViscosity(double temperature);

// The flight condition from Mach number and altitude, with the reference geometry.
ReferenceCondition flightCondition(double mach, double altitude_m, double alpha_rad, double chord_m,
                                   double area_m2, const Eigen::Vector3d& moment_point_m);
// The same from the free stream's state (altitude_m is left 0 and has_altitude true: the
// caller sets them).
ReferenceCondition flightCondition(double mach, const State& air, double alpha_rad, double chord_m,
                                   double area_m2, const Eigen::Vector3d& moment_point_m);

}  // namespace gustwb::isa
