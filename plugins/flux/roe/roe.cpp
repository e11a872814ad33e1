// Roe's flux-difference splitting (Roe, J. Comput. Phys. 43, 1981) through a moving face,
//
//   F = (F_L + F_R) / 2 - sum_k |lambda_k| alpha_k r_k / 2,
//
// with Harten's entropy fix: |lambda| < delta is replaced by (lambda^2 + delta^2) / (2 delta),
// delta = entropy_fix (|U| + a) of Roe's average state on the acoustic waves, and
// entropy_fix_linear (|U| + a) on the entropy and shear waves in inviscid flow only
// (gustwb/euler_flux.hpp says why), entropy_fix_sheet (|U| + a) instead on the faces of a region
// where the grid expects a captured vortex sheet (FaceStates::sheet).
//
//   flux: {plugin: roe, entropy_fix: 0.1, entropy_fix_linear: 0.1, entropy_fix_sheet: 0.3}
#include "gustwb/euler_flux.hpp"
#include "gustwb/flux_scheme.hpp"
#include "gustwb/plugin_abi.hpp"
#include "gustwb/vector_kernel.hpp"

namespace {

class Roe final : public gustwb::FluxScheme {
 public:
  static gustwb::ParamSchema schema() {
    gustwb::ParamSchema s;
    gustwb::euler::EntropyFix::declare(s);
    return s;
  }

  Roe(const gustwb::ParamSet& p, const gustwb::PluginContext&)
      : fix_(gustwb::euler::EntropyFix::read(p)),
        sheet_fix_(gustwb::euler::EntropyFix::readSheet(p)) {}

  void flux(const gustwb::GasModel& gas, const gustwb::FaceStates& in,
            const gustwb::FaceFluxes& out) const override {
    roeBatch(gas.gamma, fix_.in(gas), sheet_fix_.in(gas), in, out);
  }

 private:
  GUSTWB_VECTOR_KERNEL static void roeBatch(double gamma, const gustwb::euler::EntropyFix& fix,
                                            const gustwb::euler::EntropyFix& sheet_fix,
                                            const gustwb::FaceStates& in,
                                            const gustwb::FaceFluxes& out) {
    gustwb::euler::roeFluxes(in, out, gamma, fix, sheet_fix, "roe");
  }
  gustwb::euler::EntropyFix fix_;
  gustwb::euler::EntropyFix sheet_fix_;  // on a vortex sheet's faces
};

void registerAll(gustwb::PluginRegistrar& r) {
  r.add<Roe>("roe", "Roe's flux-difference splitting with Harten's entropy fix");
}

}  // namespace

GUSTWB_PLUGIN("gustwb-flux-roe", "0.1.0", registerAll)
