// The modified HLLEW flux of Obayashi and Guruswamy (AIAA J. 33(6), 1995), the paper's
// inviscid scheme: Roe's flux-difference splitting where the flow is isentropic, HLLEW where the
// entropy jump across the face is large.
//
// HLLEW (Obayashi and Wada, AIAA J. 32(5), 1994) is HLLE with the linearly degenerate waves
// restored, in the form of Einfeldt's HLLEM (J. Comput. Phys. 92, 1991):
//
//   F_HLLEW = F_HLLE - b+ b- / (b+ - b-) * delta * (alpha_2 r_2 + shear),
//   delta = a~ / (a~ + |U~|),
//
// so that a contact or shear wave at rest is kept sharp, as by Roe, while the acoustic waves
// keep HLLE's positivity. The switch, made per face from the relative jump of the entropy
// function s = p / rho^gamma, j = |ln(s_R / s_L)|,
//
//   theta = clamp((j - j0) / (j1 - j0), 0, 1),  j1 = entropy_switch,  j0 = j1 / 10,
//   F = (1 - theta) F_Roe + theta F_HLLEW,
//
// gives Roe's flux where the flow is isentropic (j <= j0: smooth flow, where j is of the order
// of the reconstruction's truncation error) and HLLEW through shocks (j >= j1). The dead band
// below j0 makes the smooth regions cost Roe alone; there the bound
// j <= |dp| / p_min + gamma |drho| / rho_min (|ln(a/b)| <= |a - b| / min(a, b)) decides without
// a logarithm. The paper gives the idea,
// not the function: this ramp and its defaults are gustwb's choice.
//
//   flux: {plugin: hllew, entropy_switch: 0.01, entropy_fix: 0.1, entropy_fix_linear: 0.1}
#include <algorithm>
#include <cmath>

#include "gustwb/euler_flux.hpp"
#include "gustwb/flux_scheme.hpp"
#include "gustwb/plugin_abi.hpp"
#include "gustwb/vector_kernel.hpp"

namespace {

class Hllew final : public gustwb::FluxScheme {
 public:
  static gustwb::ParamSchema schema() {
    gustwb::ParamSchema s;
    s.real("entropy_switch")
        .unit("-")
        .byDefault(0.01)
        .above(0.0)
        .doc(
            "Relative jump of p / rho^gamma across a face at which the flux is all HLLEW; below it "
            "the flux blends linearly towards Roe's, reached at a tenth of it");
    gustwb::euler::EntropyFix::declare(s);
    return s;
  }

  Hllew(const gustwb::ParamSet& p, const gustwb::PluginContext&)
      : switch_(p.real("entropy_switch")),
        j0_(0.1 * switch_),
        fix_(gustwb::euler::EntropyFix::read(p)) {}

  void flux(const gustwb::GasModel& gas, const gustwb::FaceStates& in,
            const gustwb::FaceFluxes& out) const override {
    hllewFluxes(gas.gamma, fix_.in(gas), switch_, j0_, in, out);
  }

 private:
  // The batch: Roe's flux and the HLLEW blend of the faces with an entropy jump above j0.
  GUSTWB_VECTOR_KERNEL static void hllewFluxes(double gamma, const gustwb::euler::EntropyFix& fix,
                                               double j1, double j0, const gustwb::FaceStates& in,
                                               const gustwb::FaceFluxes& out) {
    using namespace gustwb::euler;
    // Roe's flux on every face first (one vectorised loop), then the faces whose entropy jump
    // may exceed j0 again, blended. The jump's bound, multiplied out:
    // |dp| rho_min + gamma |drho| p_min <= j0 p_min rho_min.
    roeFluxes(in, out, gamma, fix, "hllew");
    for (std::size_t k = 0; k < in.n; ++k) {
      const Primitive l{in.rho_l[k], in.u_l[k], in.v_l[k], in.w_l[k], in.p_l[k]};
      const Primitive r{in.rho_r[k], in.u_r[k], in.v_r[k], in.w_r[k], in.p_r[k]};
      const double p_min = std::min(l.p, r.p), rho_min = std::min(l.rho, r.rho);
      if (std::abs(r.p - l.p) * rho_min + gamma * std::abs(r.rho - l.rho) * p_min <=
          j0 * p_min * rho_min)
        continue;
      const double jump = std::abs(std::log(r.p / l.p) - gamma * std::log(r.rho / l.rho));
      const double theta = std::clamp((jump - j0) / (j1 - j0), 0.0, 1.0);
      if (theta == 0.0) continue;
      const Face f{in.nx[k], in.ny[k], in.nz[k], in.vn_grid[k]};
      const Conserved fl = exactFlux(l, f, gamma), fr = exactFlux(r, f, gamma);
      const RoeWaves w = roeWaves(l, r, f, gamma);
      const Conserved roe = roeFlux(fl, fr, w, fix);
      const SignalSpeeds b = einfeldtSpeeds(l, r, f, gamma, w);
      const Conserved hlle = hlleFlux(fl, fr, conserved(l, gamma), conserved(r, gamma), b);
      const double restore = b.plus * b.minus / (b.plus - b.minus) * w.a / (w.a + std::abs(w.U));
      Conserved blended;
      for (int m = 0; m < 5; ++m) {
        const double hllew = hlle[m] - restore * (w.entropy[m] + w.shear[m]);
        blended[m] = (1.0 - theta) * roe[m] + theta * hllew;
      }
      storeFlux(out, k, blended, in.area[k]);
    }
  }

  double switch_;                  // relative entropy jump for the full HLLEW flux, j1
  double j0_;                      // ... and below which the flux is Roe's
  gustwb::euler::EntropyFix fix_;  // of the Roe part
};

void registerAll(gustwb::PluginRegistrar& r) {
  r.add<Hllew>("hllew",
               "Modified HLLEW (Obayashi-Guruswamy): Roe where isentropic, HLLEW across shocks");
}

}  // namespace

GUSTWB_PLUGIN("gustwb-flux-hllew", "0.1.0", registerAll)
