// HLLEW's entropy_fix_blend (plugins/flux/hllew): on a face blended towards HLLEW the entropy
// and shear waves keep at least the dissipation of Roe's with that fix; without it HLLEW
// restores them fully where the face-normal velocity U is 0, and a contact at rest keeps none.
#include <cmath>

#include <gtest/gtest.h>

#include "gustwb/euler_flux.hpp"
#include "gustwb/flux_scheme.hpp"
#include "support/test_support.hpp"

namespace gustwb {
namespace {

using euler::Conserved;
using euler::Face;
using euler::Primitive;

constexpr double kGamma = 1.4;

Conserved flux(const FluxScheme& s, const Primitive& l, const Primitive& r, const Face& f,
               bool viscous = false) {
  return test::faceFlux(s, l, r, f, GasModel{kGamma, viscous});
}

// A contact and a shear layer at rest across a face whose normal is z: density 1 and 1.5 at one
// pressure (an entropy jump of ln 1.5^1.4 = 0.57, far above entropy_switch: the face is HLLEW's
// alone), tangential velocities 0.3 and 0.5 along x and a spanwise 0.8 on both sides, as along a
// swept wing's wall. U = 0.
const Primitive kLeft{1.0, 0.3, 0.8, 0.0, 1.0 / kGamma}, kRight{1.5, 0.5, 0.8, 0.0, 1.0 / kGamma};
const Face kFace{0.0, 0.0, 1.0, 0.0};

TEST(HllewBlend, WithoutItAContactAndAShearLayerAtRestKeepNoDissipation) {
  const auto hllew = test::makePlugin<FluxScheme>("hllew", "{}");
  const Conserved F = flux(*hllew, kLeft, kRight, kFace);
  EXPECT_NEAR(F[0], 0.0, 1e-15);           // no mass through the contact
  EXPECT_NEAR(F[1], 0.0, 1e-15);           // nor x momentum across the shear layer
  EXPECT_NEAR(F[3], 1.0 / kGamma, 1e-15);  // the pressure alone
}

TEST(HllewBlend, WithItTheBlendedFaceDampsThemAsRoesFluxWithThatFix) {
  for (double c : {0.1, 0.3, 1.0}) {
    SCOPED_TRACE(c);
    const auto hllew =
        test::makePlugin<FluxScheme>("hllew", "{entropy_fix_blend: " + std::to_string(c) + "}");
    const Conserved F = flux(*hllew, kLeft, kRight, kFace);
    // Roe's flux with the linear fix c: its acoustic waves vanish here (no jump of p or U), so
    // what is left is |lambda_0|_fixed / 2 = c a~ / 4 times the jumps, less than HLLE's a / 2.
    const Conserved roe = euler::roeFlux(kLeft, kRight, kFace, kGamma, euler::EntropyFix{0.1, c});
    for (int k = 0; k < 5; ++k) EXPECT_NEAR(F[k], roe[k], 1e-14) << k;
    EXPECT_LT(F[0], -0.01 * c);  // dissipation: mass from the denser side
  }
}

TEST(HllewBlend, ViscousFlowAndIsentropicFacesAreAsWithout) {
  const auto plain = test::makePlugin<FluxScheme>("hllew", "{}");
  const auto blended = test::makePlugin<FluxScheme>("hllew", "{entropy_fix_blend: 0.3}");
  // A boundary layer's faces keep HLLEW's own flux, to the bit.
  const Conserved a = flux(*plain, kLeft, kRight, kFace, true);
  const Conserved b = flux(*blended, kLeft, kRight, kFace, true);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(a[k], b[k]) << k;
  // A face of smooth flow (entropy jump below a tenth of entropy_switch) is Roe's, to the bit.
  const Primitive l{1.0, 0.3, 0.8, 0.05, 1.0 / kGamma};
  const Primitive r{1.001, 0.31, 0.8, 0.05, 1.001 * 1.001 / kGamma};  // p / rho^1.4 nearly one
  const Conserved c = flux(*plain, l, r, kFace), d = flux(*blended, l, r, kFace);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(c[k], d[k]) << k;
  const Conserved e = flux(*blended, kLeft, kRight, kFace);  // and the blend acts in Euler flow
  EXPECT_GT(std::abs(e[0] - flux(*plain, kLeft, kRight, kFace)[0]), 1e-3);
}

}  // namespace
}  // namespace gustwb
