// The discrete gust of the certification specification, CS-25.341(a) (the same as 14 CFR
// 25.341(a), Amdt. 25-86, 61 FR 5221, 1996): the one-minus-cosine profile of Eq. 10 with the
// design gust velocity the regulation gives for the gradient, the altitude, the speed and the
// aircraft's weights:
//
//   U = (U_ds / 2) [1 - cos(pi s / H)],  0 <= s <= 2 H,   H = 9 to 107 m (the gust gradient),
//   U_ds = U_ref F_g (H / 107 m)^(1/6)                               [m/s EAS]
//   U_ref and F_g from the speed, Z_mo and the weights (../shared/cs25_design_condition.hpp)
//
// and the equivalent airspeed made true at the case's density, U_tas = U_eas sqrt(rho0 / rho),
// rho0 = 1.225 kg/m^3. Distances in the profile are the case's chords (s and H / c); the
// velocity is made nondimensional by V_inf.
//
//   gust: {plugin: cs25_discrete, gradient_m: 107, speed: vc, z_mo_m: 15000, mtow_kg: 2000,
//          mlw_kg: 1950, mzfw_kg: 1900, start_chords: -2}
#include <cmath>

#include "cs25_design_condition.hpp"
#include "gustwb/gust_profile.hpp"
#include "gustwb/plugin_abi.hpp"
#include "one_minus_cosine_profile.hpp"

namespace {

namespace gust = gustwb::gust;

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
    gust::addDesignConditionKeys(s, true);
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
    const gust::DesignCondition d = gust::designCondition(p, r);
    const double H = p.real("gradient_m");
    const double U_ref = gust::referenceGustVelocity(r.altitude_m) * (d.at_vd ? 0.5 : 1.0);
    u_eas_ = U_ref * d.F_g * std::pow(H / 107.0, 1.0 / 6.0);
    u_tas_ = u_eas_ * std::sqrt(gust::kSeaLevelDensity / r.density);
    profile_.w0 = u_tas_ / r.velocity * (p.string("sense") == "down" ? -1.0 : 1.0);
    profile_.h = H / r.chord;
    context.log->info(
        "CS-25.341(a) gust: H = {} m ({:.4g} c), U_ref = {:.4g} m/s EAS, F_g = {:.5g} (F_gz "
        "{:.5g}, F_gm {:.5g}), U_ds = {:.5g} m/s EAS = {:.5g} m/s TAS",
        H, profile_.h, U_ref, d.F_g, d.F_gz, d.F_gm, u_eas_, u_tas_);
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
