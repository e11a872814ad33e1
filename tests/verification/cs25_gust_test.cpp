// The CS-25.341(a) design gust against a hand calculation: an SST-sized aircraft (MTOW 2000 kg,
// MLW 1950 kg, MZFW 1900 kg, Z_mo 15000 m) at the paper's cruise, M 0.9 and 9000 m geopotential
// (ISA: T 229.65 K, p 30742 Pa, rho 0.466348 kg/m^3, V 273.42 m/s):
//
//   U_ref = 13.41 + (6.36 - 13.41) (9000 - 4572) / 13716 = 11.13405 m/s EAS
//   F_gz = 1 - 15000 / 76200 = 0.803150,  F_gm = sqrt(0.95 tan(0.975 pi / 4)) = 0.955724,
//   F_g(0) = 0.879437, F_g(9000 m) = 0.879437 + 0.120563 x 9000 / 15000 = 0.951775
//   H = 107 m: U_ds = 10.59712 m/s EAS = 10.59712 sqrt(1.225 / 0.466348) = 17.1751 m/s TAS
//
// and its scalings: (9 / 107)^(1/6) = 0.661926 at H = 9 m, half at V_D, the sign for a down gust,
// the peak at s = H and nothing outside 0 <= s <= 2 H. Tolerance 2e-5: the hand calculation's
// six digits.
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gustwb/error.hpp"
#include "gustwb/gust_profile.hpp"
#include "gustwb/plugin.hpp"
#include "support/test_support.hpp"

namespace gustwb {
namespace {

double at(const GustProfile& g, double s) {
  double u = 0, v = 0, w = 0, y = 0;
  g.velocity(GustQuery{{&s, 1}, {&y, 1}, s}, GustVelocity{{&u, 1}, {&v, 1}, {&w, 1}});
  return w;
}

std::unique_ptr<GustProfile> gust(const std::string& extra) {
  return test::makePlugin<GustProfile>(
      "cs25_discrete",
      "z_mo_m: 15000\nmtow_kg: 2000\nmlw_kg: 1950\nmzfw_kg: 1900\nstart_chords: -2\n" + extra);
}

TEST(Cs25DiscreteGust, MatchesTheHandCalculation) {
  const ReferenceCondition& r = test::sstReference();
  ASSERT_NEAR(r.density, 0.466348, 2e-6);
  const double c = r.chord;
  const double peak_107 = 17.1751 / r.velocity;
  const auto g = gust("gradient_m: 107\nspeed: vc\n");
  EXPECT_NEAR(at(*g, 2.0 + 107.0 / c) / peak_107, 1.0, 2e-5);
  EXPECT_NEAR(at(*g, 2.0 + 0.5 * 107.0 / c) / peak_107, 0.5, 2e-5);  // half way up
  EXPECT_EQ(at(*g, 1.999), 0.0);                                     // before the front
  EXPECT_EQ(at(*g, 2.0 + 2.0 * 107.0 / c + 1e-6), 0.0);              // after it
  EXPECT_NEAR(g->extent().peak / peak_107, 1.0, 2e-5);
  const auto short_gust = gust("gradient_m: 9\nspeed: vc\n");
  EXPECT_NEAR(at(*short_gust, 2.0 + 9.0 / c) / peak_107, 0.661926, 2e-5);
  const auto dive = gust("gradient_m: 107\nspeed: vd\nsense: down\n");
  EXPECT_NEAR(at(*dive, 2.0 + 107.0 / c) / peak_107, -0.5, 2e-5);
}

TEST(Cs25DiscreteGust, WeightsAndAltitudeOutsideTheRuleAreNamed) {
  const auto message = [](const std::string& extra) {
    try {
      test::makePlugin<GustProfile>("cs25_discrete", "gradient_m: 50\nspeed: vc\n" + extra);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_THAT(message("z_mo_m: 15000\nmtow_kg: 2000\nmlw_kg: 2100\nmzfw_kg: 1900\n"),
              ::testing::HasSubstr("mlw_kg: must not exceed mtow_kg"));
  EXPECT_THAT(message("z_mo_m: 8000\nmtow_kg: 2000\nmlw_kg: 1950\nmzfw_kg: 1900\n"),
              ::testing::HasSubstr("z_mo_m: the case flies at 9000"));
}

// CS-25.341(b)(3): the limit turbulence intensity U_sigma = U_sigma_ref F_g [m/s TAS] the
// von_karman gust carries with its design condition (the weights and Z_mo above), by hand:
//   9000 m: U_sigma_ref 24.08 (constant above 7315 m), F_g 0.951775: U_sigma 22.91874 (V_D: half)
//   3000 m: U_sigma_ref 27.43 - 3.35 x 3000 / 7315 = 26.05611, F_g 0.903549: 23.54298
//   0 m:    27.43 x 0.879437 = 24.12294
// Tolerance 2e-5 relative: the hand values' digits.
double designSigma(double altitude_m, const std::string& speed) {
  ReferenceCondition r = test::sstReference();
  r.altitude_m = altitude_m;
  PluginContext context = test::quietContext();
  context.reference = &r;
  PluginRegistry& registry = test::registry();
  const PluginEntry& e = registry.find(PluginKind::Gust, "von_karman");
  Diagnostics d;
  const ParamSet p =
      test::validate(e,
                     test::parse("sigma_m_s: 1\nlength_m: 5000\nspeed: " + speed +
                                 "\nz_mo_m: 15000\nmtow_kg: 2000\nmlw_kg: 1950\nmzfw_kg: 1900\n"),
                     ".", d);
  EXPECT_TRUE(d.empty()) << (d.empty() ? "" : d.messages.front());
  const auto g = registry.create<GustProfile>(e, p, context);
  return g->spectrum()->design_sigma * r.velocity;
}

TEST(VonKarmanDesignTurbulence, USigmaMatchesTheHandCalculationAtThreeAltitudes) {
  EXPECT_NEAR(designSigma(9000.0, "vc") / 22.91874, 1.0, 2e-5);
  EXPECT_NEAR(designSigma(9000.0, "vd") / 11.45937, 1.0, 2e-5);
  EXPECT_NEAR(designSigma(3000.0, "vc") / 23.54298, 1.0, 2e-5);
  EXPECT_NEAR(designSigma(0.0, "vc") / 24.12294, 1.0, 2e-5);
  // Without the design condition, none.
  EXPECT_EQ(test::makePlugin<GustProfile>("von_karman", "sigma_m_s: 1\nlength_m: 5000\n")
                ->spectrum()
                ->design_sigma,
            0.0);
}

TEST(VonKarmanDesignTurbulence, APartOfTheDesignConditionIsNamed) {
  try {
    test::makePlugin<GustProfile>("von_karman",
                                  "sigma_m_s: 1\nlength_m: 5000\nspeed: vc\nz_mo_m: 15000\n");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(std::string(e.what()), ::testing::HasSubstr("mtow_kg: the design condition needs"));
  }
}

}  // namespace
}  // namespace gustwb
