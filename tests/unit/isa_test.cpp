// The ISA against the tabulated values of ICAO Doc 7488 / U.S. Standard Atmosphere 1976 at the
// layer boundaries (0, 11 and 20 km geopotential: 101325 Pa, 1.224999 kg/m^3; 22632.1 Pa,
// 0.363918 kg/m^3, 216.65 K; 5474.89 Pa, 0.088035 kg/m^3). The tables give six significant
// digits, so the tolerance is 2e-6 relative.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "atmosphere/isa.hpp"
#include "gustwb/error.hpp"

namespace gustwb {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

void expectRelative(double value, double expected, double tolerance) {
  EXPECT_NEAR(value / expected, 1.0, tolerance) << value << " vs " << expected;
}

TEST(Isa, SeaLevel) {
  const isa::State s = isa::at(0.0);
  EXPECT_DOUBLE_EQ(s.temperature, 288.15);
  EXPECT_DOUBLE_EQ(s.pressure, 101325.0);
  expectRelative(s.density, 1.224999, 2e-6);
  expectRelative(s.speed_of_sound, 340.294, 2e-6);
  expectRelative(s.viscosity, 1.7894e-5, 5e-5);  // tabulated to five digits
}

TEST(Isa, Tropopause) {
  const isa::State s = isa::at(11000.0);
  EXPECT_NEAR(s.temperature, 216.65, 1e-9);
  expectRelative(s.pressure, 22632.1, 2e-6);
  expectRelative(s.density, 0.363918, 2e-6);
}

TEST(Isa, TopOfTheLowerStratosphere) {
  const isa::State s = isa::at(20000.0);
  EXPECT_NEAR(s.temperature, 216.65, 1e-9);
  expectRelative(s.pressure, 5474.89, 2e-6);
  expectRelative(s.density, 0.088035, 6e-6);  // 0.088035 has five significant digits
}

TEST(Isa, PressureIsContinuousAcrossTheTropopause) {
  // 2 um apart the pressure differs by g / (R T) * 2e-6 m = 3e-10 of itself.
  expectRelative(isa::at(11000.0 - 1e-6).pressure, isa::at(11000.0 + 1e-6).pressure, 1e-9);
}

TEST(Isa, OutsideTheModelledLayersIsAnError) {
  EXPECT_THAT([] { isa::at(25000.0); },
              ThrowsMessage<Error>(HasSubstr("outside the modelled layers, 0 to 20000 m")));
  EXPECT_THAT([] { isa::at(-1.0); }, ThrowsMessage<Error>(HasSubstr("outside")));
}

TEST(Isa, FlightConditionOfThePapersTransonicCruise) {
  // M 0.9 at 9000 m: T = 288.15 - 6.5 * 9 = 229.65 K, a = sqrt(1.4 R T).
  const ReferenceCondition r =
      isa::flightCondition(0.9, 9000.0, 0.0, 2.754, 10.12, Eigen::Vector3d::Zero());
  EXPECT_NEAR(r.temperature, 229.65, 1e-9);
  expectRelative(r.speed_of_sound, std::sqrt(1.4 * 8.31432 / 0.0289644 * 229.65), 1e-14);
  expectRelative(r.velocity, 0.9 * r.speed_of_sound, 1e-14);
  expectRelative(r.reynolds(), r.density * r.velocity * 2.754 / r.dynamic_viscosity, 1e-14);
  expectRelative(r.timeScale(), 2.754 / r.velocity, 1e-14);
}

// A wind tunnel's static state: the AGARD 445.6's flutter point at M 0.960 (Yates: 0.000123
// slug/ft^3 = 0.06339 kg/m^3 and 1013.8 ft/s = 309.01 m/s, so a = 321.885 m/s and T = 257.82 K).
TEST(Isa, ATunnelsStateIsThePerfectGasOfItsDensityAndTemperature) {
  const isa::State s = isa::tunnel(0.06339, 257.82);
  const double R = 8.31432 / 0.0289644;
  expectRelative(s.pressure, 0.06339 * R * 257.82, 1e-14);
  expectRelative(s.speed_of_sound, 321.885, 2e-5);  // 309.01 m/s / 0.960, to 5 digits
  expectRelative(s.viscosity, isa::sutherlandViscosity(257.82), 1e-15);
  const ReferenceCondition r =
      isa::flightCondition(0.96, s, 0.0, 0.558698, 0.706294, Eigen::Vector3d::Zero());
  expectRelative(r.velocity, 309.01, 2e-5);
  EXPECT_EQ(r.density, 0.06339);
  EXPECT_EQ(r.altitude_m, 0.0);  // the caller says whether there is one (has_altitude)
}

}  // namespace
}  // namespace gustwb
