// The design condition of CS-25.341 shared by its two gusts (the same as 14 CFR 25.341, Amdt.
// 25-86 for (a), Amdt. 25-141 for (b)): the aircraft's speed (V_C or V_D), its maximum operating
// altitude and weights, and from them
//
//   (a)(5)(i)  U_ref [m/s EAS] of the discrete gust: 17.07 at sea level, linear to 13.41 at
//              4572 m and to 6.36 at 18288 m (at V_B to V_C); half of it at V_D
//   (b)(3)(i)  U_sigma_ref [m/s TAS] of continuous turbulence: 27.43 at sea level, linear to
//              24.08 at 7315 m, then constant to 18288 m (at V_B to V_C); half of it at V_D
//   (a)(6)     F_g = 0.5 (F_gz + F_gm) at sea level, rising linearly to 1 at Z_mo:
//              F_gz = 1 - Z_mo / 76200 m,  F_gm = sqrt(R2 tan(pi R1 / 4)),
//              R1 = MLW / MTOW, R2 = MZFW / MTOW
//
// Altitudes [m] and weights [kg] as the workflow gives them; velocities in m/s.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "gustwb/params.hpp"
#include "gustwb/reference.hpp"

namespace gustwb::gust {

inline constexpr double kSeaLevelDensity = 1.225;  // ISA rho0 [kg/m^3], for EAS to TAS

// U_ref [m/s EAS] at altitude z [m], at V_C (CS-25.341(a)(5)(i)).
inline double referenceGustVelocity(double z) {
  if (z <= 4572.0) return 17.07 + (13.41 - 17.07) * z / 4572.0;
  return 13.41 + (6.36 - 13.41) * (z - 4572.0) / (18288.0 - 4572.0);
}

// U_sigma_ref [m/s TAS] at altitude z [m], at V_C (CS-25.341(b)(3)(i)).
inline double referenceTurbulenceIntensity(double z) {
  if (z <= 7315.0) return 27.43 + (24.08 - 27.43) * std::max(z, 0.0) / 7315.0;
  return 24.08;
}

struct DesignCondition {
  bool at_vd = false;                        // V_D: half the reference velocities
  double F_g = 1.0, F_gz = 1.0, F_gm = 1.0;  // the flight profile alleviation factor, its parts
};

// The keys of the design condition; `required` for a plugin that cannot do without them (the
// discrete gust), optional (all or none) otherwise.
inline void addDesignConditionKeys(ParamSchema& s, bool required) {
  auto need = [required](ParamSpec& spec) -> ParamSpec& {
    return required ? spec.required() : spec.optional();
  };
  need(s.choice("speed").oneOf({"vc", "vd"}))
      .doc("vc: the reference velocity of V_B to V_C; vd: half of it (at the design dive speed)");
  need(s.real("z_mo_m").unit("m").above(0.0).atMost(18288.0))
      .doc("Maximum operating altitude Z_mo (the flight profile alleviation factor)");
  need(s.real("mtow_kg").unit("kg").above(0.0)).doc("Maximum take-off weight");
  need(s.real("mlw_kg").unit("kg").above(0.0)).doc("Maximum landing weight");
  need(s.real("mzfw_kg").unit("kg").above(0.0)).doc("Maximum zero-fuel weight");
}

// The condition at the case's altitude; every key checked (p.fail names the key).
inline DesignCondition designCondition(const ParamSet& p, const ReferenceCondition& r) {
  DesignCondition d;
  d.at_vd = p.string("speed") == "vd";
  const double mtow = p.real("mtow_kg"), z_mo = p.real("z_mo_m");
  for (const char* key : {"mlw_kg", "mzfw_kg"})
    if (p.real(key) > mtow) p.fail(key, "must not exceed mtow_kg");
  if (!r.has_altitude)
    p.fail("z_mo_m",
           "the design condition needs the case's flight altitude, and its reference gives a "
           "tunnel's density and temperature: give reference.altitude_m");
  if (r.altitude_m > z_mo)
    p.fail("z_mo_m", "the case flies at " + std::to_string(r.altitude_m) +
                         " m, above Z_mo: outside the envelope the gust is defined for");
  const double R1 = p.real("mlw_kg") / mtow, R2 = p.real("mzfw_kg") / mtow;
  d.F_gz = 1.0 - z_mo / 76200.0;
  d.F_gm = std::sqrt(R2 * std::tan(std::numbers::pi * R1 / 4.0));
  const double F_g0 = 0.5 * (d.F_gz + d.F_gm);
  d.F_g = F_g0 + (1.0 - F_g0) * std::max(r.altitude_m, 0.0) / z_mo;
  return d;
}

}  // namespace gustwb::gust
