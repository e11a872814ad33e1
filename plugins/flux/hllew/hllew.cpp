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
// below j0 makes the smooth regions cost Roe alone; there a bound of j by the series of the
// logarithms (hllewFluxes) decides without one. The paper gives the idea,
// not the function: this ramp and its defaults are gustwb's choice.
//
// HLLEW restores the linear waves fully where U = 0 (delta = 1): a blended face along a wall or
// an attachment line, where the face-normal velocity vanishes, keeps no dissipation of its
// entropy and shear waves at all, less than the Roe part's entropy_fix_linear gives the faces
// beside it. entropy_fix_blend > 0 keeps at least the dissipation of Roe's with that fix on the
// blended faces' linear waves, in inviscid flow only (a boundary layer's faces keep HLLEW's):
//
//   restore = max(restore, |lambda_0|_fixed / 2 - |b+ b-| / (b+ - b-)),
//
// |lambda_0|_fixed Harten's |U| with delta = entropy_fix_blend (|U| + a). 0, the default, is
// Obayashi's HLLEW. (The SST stand-in's Euler cruise stalls 3-4 orders down without it, and the
// ONERA M6's stalls with it, in its wake cut's cells: docs/sst_results.md, "What stalls".)
//
// On the faces of a region where the grid expects a captured vortex sheet (FaceStates::sheet)
// Roe's flux takes entropy_fix_sheet instead of entropy_fix_linear on its linear waves; the
// blended faces (a shock's) keep entropy_fix_linear in their Roe part. (The M6's sheet converges
// so; giving the blend the sheet's fix too, a field of the gathered batch, made the M6 wing's
// iteration 3-5 % dearer, with no flags at all.)
//
//   flux: {plugin: hllew, entropy_switch: 0.01, entropy_fix: 0.1, entropy_fix_linear: 0.1,
//          entropy_fix_sheet: 0.3, entropy_fix_blend: 0}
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
    s.real("entropy_fix_blend")
        .unit("-")
        .byDefault(0.0)
        .atLeast(0.0)
        .atMost(1.0)
        .doc(
            "On the faces blended towards HLLEW, in inviscid flow only: their entropy and shear "
            "waves keep at least the dissipation of Roe's with Harten's fix delta = "
            "entropy_fix_blend (|U| + a); 0: HLLEW's own, none where U = 0");
    return s;
  }

  Hllew(const gustwb::ParamSet& p, const gustwb::PluginContext&)
      : switch_(p.real("entropy_switch")),
        j0_(0.1 * switch_),
        fix_(gustwb::euler::EntropyFix::read(p)),
        sheet_fix_(gustwb::euler::EntropyFix::readSheet(p)),
        blend_fix_(p.real("entropy_fix_blend")) {}

  void flux(const gustwb::GasModel& gas, const gustwb::FaceStates& in,
            const gustwb::FaceFluxes& out) const override {
    hllewFluxes(gas.gamma, fix_.in(gas), sheet_fix_.in(gas), gas.viscous ? 0.0 : blend_fix_,
                switch_, j0_, in, out);
  }

 private:
  // The batch: Roe's flux and the HLLEW blend of the faces with an entropy jump above j0.
  GUSTWB_VECTOR_KERNEL static void hllewFluxes(double gamma, const gustwb::euler::EntropyFix& fix,
                                               const gustwb::euler::EntropyFix& sheet_fix,
                                               double blend_fix, double j1, double j0,
                                               const gustwb::FaceStates& in,
                                               const gustwb::FaceFluxes& out) {
    using namespace gustwb::euler;
    // Roe's flux on every face first (one vectorised loop), then the faces whose entropy jump
    // may exceed j0 again, blended. Which may: ln(b / a) = 2 atanh(x) = 2 (x + x^3 / 3 + ...),
    // x = (b - a) / (b + a), so that
    //
    //   j = |ln(p_R / p_L) - gamma ln(rho_R / rho_L)|
    //     <= 2 |x_p - gamma x_rho| + (2/3) (|x_p|^3 + gamma |x_rho|^3)
    //        + (2/5) (|x_p|^5 / (1 - x_p^2) + gamma |x_rho|^5 / (1 - x_rho^2)),
    //
    // a bound that keeps the cancellation of the two logarithms where the flow is isentropic
    // (a bound of each term alone, |dp| / p_min + gamma |drho| / rho_min, sent 29 % of the
    // faces of the ONERA M6 wing's to the logarithms, of which one in eight was blended). A
    // face below j0 by more than the bound's rounding (1e-12) is Roe's as before, bit for bit.
    roeFluxes(in, out, gamma, fix, sheet_fix, "hllew");
    for (std::size_t k0 = 0; k0 < in.n; k0 += kChunk) {
      const std::size_t n = std::min(kChunk, in.n - k0);
      // The bound of every face of the chunk (one vectorised loop).
      double bound[kChunk];
      for (std::size_t c = 0; c < n; ++c) {
        const std::size_t k = k0 + c;
        const double x_p = (in.p_r[k] - in.p_l[k]) / (in.p_r[k] + in.p_l[k]);
        const double x_rho = (in.rho_r[k] - in.rho_l[k]) / (in.rho_r[k] + in.rho_l[k]);
        const double a_p = std::abs(x_p), a_rho = std::abs(x_rho);
        const double p3 = a_p * a_p * a_p, rho3 = a_rho * a_rho * a_rho;
        bound[c] = 2.0 * std::abs(x_p - gamma * x_rho) + (2.0 / 3.0) * (p3 + gamma * rho3) +
                   0.4 * (p3 * a_p * a_p / (1.0 - a_p * a_p) +
                          gamma * rho3 * a_rho * a_rho / (1.0 - a_rho * a_rho));
      }
      // The faces above j0, their theta from the logarithms, gathered (few: a shock's).
      Batch b;
      for (std::size_t c = 0; c < n; ++c) {
        if (bound[c] + 1e-12 <= j0) continue;
        const std::size_t k = k0 + c;
        const double jump =
            std::abs(std::log(in.p_r[k] / in.p_l[k]) - gamma * std::log(in.rho_r[k] / in.rho_l[k]));
        const double theta = std::clamp((jump - j0) / (j1 - j0), 0.0, 1.0);
        if (theta == 0.0) continue;
        b.add(in, k, theta);
      }
      // Their blend (one vectorised loop over the gathered faces), written back.
      for (std::size_t m = 0; m < b.n; ++m) {
        const Primitive l{b.rho_l[m], b.u_l[m], b.v_l[m], b.w_l[m], b.p_l[m]};
        const Primitive r{b.rho_r[m], b.u_r[m], b.v_r[m], b.w_r[m], b.p_r[m]};
        const Face f{b.nx[m], b.ny[m], b.nz[m], b.vn_grid[m]};
        const Conserved fl = exactFlux(l, f, gamma), fr = exactFlux(r, f, gamma);
        const RoeWaves w = roeWaves(l, r, f, gamma);
        const Conserved roe = roeFlux(fl, fr, w, fix);
        const SignalSpeeds s = einfeldtSpeeds(l, r, f, gamma, w);
        const Conserved hlle = hlleFlux(fl, fr, conserved(l, gamma), conserved(r, gamma), s);
        const double hlle_linear = s.plus * s.minus / (s.plus - s.minus);  // -|b+ b-| / (b+ - b-)
        double restore = hlle_linear * w.a / (w.a + std::abs(w.U));
        if (blend_fix > 0.0) {
          const double delta0 = blend_fix * (std::abs(w.U) + w.a);
          restore = std::max(restore, 0.5 * fixedAbs(w.U, delta0, 1.0 / delta0) + hlle_linear);
        }
        const double theta = b.theta[m];
        for (int q = 0; q < 5; ++q) {
          const double hllew = hlle[q] - restore * (w.entropy[q] + w.shear[q]);
          b.flux[q][m] = ((1.0 - theta) * roe[q] + theta * hllew) * b.area[m];
        }
      }
      for (std::size_t m = 0; m < b.n; ++m) {
        const std::size_t k = b.face[m];
        out.mass[k] = b.flux[0][m];
        out.momentum_x[k] = b.flux[1][m];
        out.momentum_y[k] = b.flux[2][m];
        out.momentum_z[k] = b.flux[3][m];
        out.energy[k] = b.flux[4][m];
      }
    }
  }

  // The faces of a chunk that are blended, their states gathered into arrays of their own.
  static constexpr std::size_t kChunk = 64;
  struct Batch {
    std::size_t n = 0;
    std::size_t face[kChunk];
    double rho_l[kChunk], u_l[kChunk], v_l[kChunk], w_l[kChunk], p_l[kChunk];
    double rho_r[kChunk], u_r[kChunk], v_r[kChunk], w_r[kChunk], p_r[kChunk];
    double nx[kChunk], ny[kChunk], nz[kChunk], vn_grid[kChunk], area[kChunk], theta[kChunk];
    double flux[5][kChunk];
    void add(const gustwb::FaceStates& in, std::size_t k, double t) {
      face[n] = k;
      rho_l[n] = in.rho_l[k], u_l[n] = in.u_l[k], v_l[n] = in.v_l[k], w_l[n] = in.w_l[k];
      p_l[n] = in.p_l[k];
      rho_r[n] = in.rho_r[k], u_r[n] = in.u_r[k], v_r[n] = in.v_r[k], w_r[n] = in.w_r[k];
      p_r[n] = in.p_r[k];
      nx[n] = in.nx[k], ny[n] = in.ny[k], nz[n] = in.nz[k], vn_grid[n] = in.vn_grid[k];
      area[n] = in.area[k], theta[n] = t;
      ++n;
    }
  };

  double switch_;                        // relative entropy jump for the full HLLEW flux, j1
  double j0_;                            // ... and below which the flux is Roe's
  gustwb::euler::EntropyFix fix_;        // of the Roe part
  gustwb::euler::EntropyFix sheet_fix_;  // ... on a vortex sheet's faces
  double blend_fix_;                     // the linear waves' fix on the blended faces
};

void registerAll(gustwb::PluginRegistrar& r) {
  r.add<Hllew>("hllew",
               "Modified HLLEW (Obayashi-Guruswamy): Roe where isentropic, HLLEW across shocks");
}

}  // namespace

GUSTWB_PLUGIN("gustwb-flux-hllew", "0.1.0", registerAll)
