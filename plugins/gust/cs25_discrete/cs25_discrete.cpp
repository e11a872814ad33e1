// The discrete gust of the certification specification, CS-25.341(a) (the same as 14 CFR
// 25.341(a), Amdt. 25-86, 61 FR 5221, 1996): the one-minus-cosine profile of Eq. 10 with the
// design gust velocity the regulation gives for the gradient, the altitude, the speed and the
// aircraft's weights:
//
//   U = (U_ds / 2) [1 - cos(pi s / H)],  0 <= s <= 2 H,   H = 9 to 107 m (the gust gradient),
//   U_ds = U_ref F_g (H / 107 m)^(1/6)                               [m/s EAS]
//   U_ref = 17.07 m/s EAS at sea level, linear to 13.41 m/s at 4572 m and to 6.36 m/s at
//           18288 m (at V_C); half of it at V_D
//   F_g = 0.5 (F_gz + F_gm) at sea level, rising linearly to 1 at Z_mo:
//         F_gz = 1 - Z_mo / 76200 m,  F_gm = sqrt(R2 tan(pi R1 / 4)),
//         R1 = MLW / MTOW, R2 = MZFW / MTOW
//
// and the equivalent airspeed made true at the case's density, U_tas = U_eas sqrt(rho0 / rho),
// rho0 = 1.225 kg/m^3. Distances in the profile are the case's chords (s and H / c); the
// velocity is made nondimensional by V_inf.
//
//   gust: {plugin: cs25_discrete, gradient_m: 107, speed: vc, z_mo_m: 15000, mtow_kg: 2000,
//          mlw_kg: 1950, mzfw_kg: 1900, start_chords: -2}
#include <cmath>
#include <numbers>

#include "gustwb/gust_profile.hpp"
#include "gustwb/plugin_abi.hpp"
#include "one_minus_cosine_profile.hpp"

namespace {

constexpr double kSeaLevelDensity = 1.225;  // ISA rho0 [kg/m^3]

// U_ref [m/s EAS] at altitude z [m], at V_C (CS-25.341(a)(5)(i)).
double referenceGustVelocity(double z) {
  if (z <= 4572.0) return 17.07 + (13.41 - 17.07) * z / 4572.0;
  return 13.41 + (6.36 - 13.41) * (z - 4572.0) / (18288.0 - 4572.0);
}

class Cs25Discrete final : public gustwb::GustProfile {
 public:
  static gustwb::ParamSchema schema() {
    gustwb::ParamSchema s;
    s.real("gradient_m")
        .unit("m")
        .required()
        .atLeast(9.0)
        .atMost(107.0)
        .doc("Gust gradient H: the distance to the peak (CS-25.341(a)(3): 9 to 107 m)");
    s.choice("speed")
        .oneOf({"vc", "vd"})
        .required()
        .doc(
            "vc: the reference gust velocity of V_B to V_C; vd: half of it (at the design dive "
            "speed)");
    s.real("z_mo_m").unit("m").required().above(0.0).atMost(18288.0).doc(
        "Maximum operating altitude Z_mo (the flight profile alleviation factor)");
    s.real("mtow_kg").unit("kg").required().above(0.0).doc("Maximum take-off weight");
    s.real("mlw_kg").unit("kg").required().above(0.0).doc("Maximum landing weight");
    s.real("mzfw_kg").unit("kg").required().above(0.0).doc("Maximum zero-fuel weight");
    s.real("start_chords")
        .unit("c")
        .byDefault(0.0)
        .doc(
            "Body-x position of the gust front at t = 0 from the reference point (x aft: -2 is two "
            "chords ahead)");
    s.choice("sense")
        .oneOf({"up", "down"})
        .byDefault("up")
        .doc("Direction of the gust velocity (the regulation asks for both)");
    return s;
  }

  Cs25Discrete(const gustwb::ParamSet& p, const gustwb::PluginContext& context) {
    profile_.x_f = p.real("start_chords");
    const gustwb::ReferenceCondition& r = *context.reference;
    const double mtow = p.real("mtow_kg"), z_mo = p.real("z_mo_m");
    for (const char* key : {"mlw_kg", "mzfw_kg"})
      if (p.real(key) > mtow) p.fail(key, "must not exceed mtow_kg");
    if (r.altitude_m > z_mo)
      p.fail("z_mo_m", "the case flies at " + std::to_string(r.altitude_m) +
                           " m, above Z_mo: outside the envelope the gust is defined for");
    const double R1 = p.real("mlw_kg") / mtow, R2 = p.real("mzfw_kg") / mtow;
    const double F_gz = 1.0 - z_mo / 76200.0;
    const double F_gm = std::sqrt(R2 * std::tan(std::numbers::pi * R1 / 4.0));
    const double F_g0 = 0.5 * (F_gz + F_gm);
    const double F_g = F_g0 + (1.0 - F_g0) * std::max(r.altitude_m, 0.0) / z_mo;
    const double H = p.real("gradient_m");
    const double U_ref =
        referenceGustVelocity(r.altitude_m) * (p.string("speed") == "vd" ? 0.5 : 1.0);
    u_eas_ = U_ref * F_g * std::pow(H / 107.0, 1.0 / 6.0);
    u_tas_ = u_eas_ * std::sqrt(kSeaLevelDensity / r.density);
    profile_.w0 = u_tas_ / r.velocity * (p.string("sense") == "down" ? -1.0 : 1.0);
    profile_.h = H / r.chord;
    context.log->info(
        "CS-25.341(a) gust: H = {} m ({:.4g} c), U_ref = {:.4g} m/s EAS, F_g = {:.5g} (F_gz "
        "{:.5g}, F_gm {:.5g}), U_ds = {:.5g} m/s EAS = {:.5g} m/s TAS",
        H, profile_.h, U_ref, F_g, F_gz, F_gm, u_eas_, u_tas_);
  }

  void velocity(const gustwb::GustQuery& query, const gustwb::GustVelocity& out) const override {
    profile_.velocity(query, out);
  }
  gustwb::GustExtent extent() const override { return profile_.extent(); }

 private:
  gustwb::gust::OneMinusCosineProfile profile_;  // w0 = U_ds / V_inf, signed; H [c]
  double u_eas_ = 0.0;                           // U_ds [m/s EAS]
  double u_tas_ = 0.0;                           // U_ds [m/s TAS]
};

void registerAll(gustwb::PluginRegistrar& r) {
  r.add<Cs25Discrete>("cs25_discrete",
                      "CS-25.341(a) discrete 1-cos gust: the design gust velocity of H, altitude, "
                      "speed and weights");
}

}  // namespace

GUSTWB_PLUGIN("gustwb-gust-cs25_discrete", "0.1.0", registerAll)
