// The core's own registry entries: the aerodynamic models. They go through the same descriptor
// checks and registrar as a plugin library, so listing and validation treat them alike.
#include "aero/cfd_model.hpp"
#include "aero/indicial_strip.hpp"
#include "aero/quasi_steady.hpp"
#include "gustwb/plugin.hpp"

namespace gustwb {

void registerCoreBuiltins(PluginRegistrar& registrar) {
  registrar.add<QuasiSteady>("quasi_steady",
                             "Quasi-steady lift from the angle of attack, no lag (Eqs. 7-8)");
  registrar.add<IndicialStrip>(
      "indicial_strip",
      "Strip lift built up by Wagner's and Kuessner's indicial functions (Prandtl-Glauert time)");
  registrar.add<CfdModel>(
      "cfd",
      "The flow solver: Euler or thin-layer Navier-Stokes on structured multiblock grids, 2D and "
      "3D, steady (the cruise) and time-accurate, moving and deforming grids");
}

}  // namespace gustwb
