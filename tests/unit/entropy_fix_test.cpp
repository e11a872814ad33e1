// The two halves of Harten's entropy fix in Roe's flux (gustwb/euler_flux.hpp): on the acoustic
// waves always, on the entropy and shear waves in inviscid flow only.
#include <array>
#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>

#include "gustwb/euler_flux.hpp"

namespace gustwb::euler {
namespace {

constexpr double kGamma = 1.4;

// A shear layer along a face at rest: the same density and pressure on both sides, no normal
// velocity, tangential velocities 0.3 and 0.5. Roe's dissipation is then the shear wave's alone,
// |lambda| rho du / 2 in the tangential momentum, with lambda = U = 0.
Conserved shearFlux(const EntropyFix& fix) {
  const Primitive l{1.0, 0.3, 0.0, 0.0, 1.0 / kGamma}, r{1.0, 0.5, 0.0, 0.0, 1.0 / kGamma};
  const Face f{0.0, 0.0, 1.0, 0.0};  // normal along z
  return roeFlux(l, r, f, kGamma, fix);
}

TEST(EntropyFix, InviscidFlowDampsTheShearWaveAtRestByDelta) {
  const Conserved F = shearFlux(EntropyFix{0.1, 0.1}.in(GasModel{kGamma, false}));
  // Roe's average: u = 0.4, H = 1 / (gamma - 1) + (0.3^2 + 0.5^2) / 4, so a^2 = (gamma - 1)
  // (H - u^2 / 2) = 1.002; U = 0: delta = 0.1 a and the fixed |lambda| = delta / 2.
  const double a = std::sqrt(0.4 * (2.5 + 0.085 - 0.08));
  const double dissipation = 0.5 * (0.05 * a) * 1.0 * (0.5 - 0.3);
  EXPECT_NEAR(F[1], -dissipation, 1e-15);  // the average flux of x momentum through z is 0
  EXPECT_NEAR(F[0], 0.0, 1e-15);
  EXPECT_NEAR(F[3], 1.0 / kGamma, 1e-15);  // the pressure
}

TEST(EntropyFix, ViscousFlowLeavesTheShearWaveAtRestUndamped) {
  const Conserved F = shearFlux(EntropyFix{0.1, 0.1}.in(GasModel{kGamma, true}));
  EXPECT_EQ(F[1], 0.0);  // no numerical viscosity on the layer: the physical one acts alone
  EXPECT_NEAR(F[3], 1.0 / kGamma, 1e-15);
}

TEST(EntropyFix, TheAcousticFixActsInViscousFlowToo) {
  // A sonic point: U - a = 0 between a left state at M 0.9 and a right state at M 1.1 of the
  // same sound speed. The acoustic wave's |lambda| is then fixed to about delta / 2, the same
  // with and without viscous terms.
  const Primitive l{1.0, 0.0, 0.0, 0.9, 1.0 / kGamma}, r{1.0, 0.0, 0.0, 1.1, 1.0 / kGamma};
  const Face f{0.0, 0.0, 1.0, 0.0};
  const Conserved inviscid = roeFlux(l, r, f, kGamma, EntropyFix{0.1, 0.0});
  const Conserved viscous = roeFlux(l, r, f, kGamma, EntropyFix{0.1, 0.1}.in({kGamma, true}));
  const Conserved unfixed = roeFlux(l, r, f, kGamma, EntropyFix{0.0, 0.0});
  for (int k = 0; k < 5; ++k) EXPECT_EQ(viscous[k], inviscid[k]) << k;
  EXPECT_GT(std::abs(inviscid[0] - unfixed[0]), 1e-3);  // the fix changed the mass flux
}

// FaceStates::sheet: on a face flagged as a vortex sheet's the shear wave at rest is damped by
// entropy_fix_sheet's delta instead of entropy_fix_linear's, in inviscid flow only.
TEST(EntropyFix, ASheetsFaceDampsTheShearWaveAtRestByTheSheetsDelta) {
  auto batch = [](const EntropyFix& fix, const EntropyFix& on_sheet) {
    const double rho[] = {1.0, 1.0}, u_l[] = {0.3, 0.3}, u_r[] = {0.5, 0.5}, zero[] = {0.0, 0.0},
                 p[] = {1.0 / kGamma, 1.0 / kGamma}, nz[] = {1.0, 1.0}, area[] = {1.0, 1.0};
    const std::uint8_t sheet[] = {0, 1};
    FaceStates in{2, rho, u_l, zero, zero, p, rho, u_r, zero, zero, p, zero, zero, nz, area, zero};
    in.sheet = sheet;
    std::array<std::array<double, 2>, 5> F{};
    roeFluxes(in, FaceFluxes{F[0].data(), F[1].data(), F[2].data(), F[3].data(), F[4].data()},
              kGamma, fix, on_sheet, "test");
    return F;
  };
  const double a = std::sqrt(0.4 * (2.5 + 0.085 - 0.08));  // as above
  const GasModel inviscid_gas{kGamma, false}, viscous_gas{kGamma, true};
  const auto inviscid =
      batch(EntropyFix{0.1, 0.1}.in(inviscid_gas), EntropyFix{0.1, 0.3}.in(inviscid_gas));
  EXPECT_NEAR(inviscid[1][0], -0.5 * (0.05 * a) * 0.2, 1e-15);  // delta = 0.1 a
  EXPECT_NEAR(inviscid[1][1], -0.5 * (0.15 * a) * 0.2, 1e-15);  // delta = 0.3 a
  const auto viscous =
      batch(EntropyFix{0.1, 0.1}.in(viscous_gas), EntropyFix{0.1, 0.3}.in(viscous_gas));
  EXPECT_EQ(viscous[1][0], 0.0);
  EXPECT_EQ(viscous[1][1], 0.0);
}

}  // namespace
}  // namespace gustwb::euler
