#include "atmosphere/isa.hpp"

#include <cmath>
#include <string>

#include "gustwb/error.hpp"

namespace gustwb::isa {

double sutherlandViscosity(double temperature) {
  return kSutherlandMu0 * std::pow(temperature, 1.5) / (temperature + kSutherlandS);
}

State at(double altitude_m) {
  if (!(altitude_m >= 0.0 && altitude_m <= kTopAltitude))
    throw Error("ISA: altitude " + std::to_string(altitude_m) +
                " m is outside the modelled layers, 0 to 20000 m");
  State s{};
  // Troposphere: T = T0 + L h, p = p0 (T / T0)^(-g0 / (L R)).
  const double exponent = -kGravity / (kLapseRate * kGasConstant);
  if (altitude_m <= kTropopause) {
    s.temperature = kSeaLevelTemperature + kLapseRate * altitude_m;
    s.pressure = kSeaLevelPressure * std::pow(s.temperature / kSeaLevelTemperature, exponent);
  } else {
    // Isothermal layer: p = p11 exp(-g0 (h - h11) / (R T11)).
    const double t11 = kSeaLevelTemperature + kLapseRate * kTropopause;
    const double p11 = kSeaLevelPressure * std::pow(t11 / kSeaLevelTemperature, exponent);
    s.temperature = t11;
    s.pressure = p11 * std::exp(-kGravity * (altitude_m - kTropopause) / (kGasConstant * t11));
  }
  s.density = s.pressure / (kGasConstant * s.temperature);
  s.speed_of_sound = std::sqrt(kGamma * kGasConstant * s.temperature);
  s.viscosity = sutherlandViscosity(s.temperature);
  return s;
}

State tunnel(double density, double temperature) {
  State s{};
  s.temperature = temperature;
  s.density = density;
  s.pressure = density * kGasConstant * temperature;
  s.speed_of_sound = std::sqrt(kGamma * kGasConstant * temperature);
  s.viscosity = sutherlandViscosity(temperature);
  return s;
}

ReferenceCondition flightCondition(double mach, double altitude_m, double alpha_rad, double chord_m,
                                   double area_m2, const Eigen::Vector3d& moment_point_m) {
  ReferenceCondition r =
      flightCondition(mach, at(altitude_m), alpha_rad, chord_m, area_m2, moment_point_m);
  r.altitude_m = altitude_m;
  return r;
}

ReferenceCondition flightCondition(double mach, const State& s, double alpha_rad, double chord_m,
                                   double area_m2, const Eigen::Vector3d& moment_point_m) {
  ReferenceCondition r;
  r.mach = mach;
  r.alpha_rad = alpha_rad;
  r.density = s.density;
  r.temperature = s.temperature;
  r.pressure = s.pressure;
  r.speed_of_sound = s.speed_of_sound;
  r.velocity = mach * s.speed_of_sound;
  r.dynamic_viscosity = s.viscosity;
  r.gamma = kGamma;
  r.gas_constant = kGasConstant;
  r.chord = chord_m;
  r.area = area_m2;
  r.moment_point = moment_point_m;
  r.g = kGravity;
  return r;
}

}  // namespace gustwb::isa
