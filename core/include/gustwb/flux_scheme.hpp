// Plugin kind "flux": the numerical inviscid flux through cell faces.
//
// Batched: one call computes a batch of faces, structure-of-arrays in and out, so the virtual
// call costs nothing next to the arithmetic: a grid line of faces along the direction contiguous
// in memory, or up to 64 faces of a row along it for the other directions (the residual's
// choice, flow/inviscid_residual.hpp; a scheme sees only n faces). Mark the batch loop
// GUSTWB_VECTOR_KERNEL (gustwb/vector_kernel.hpp) for its AVX2 clone. Everything is
// nondimensional (rho_inf, V_inf, c): states are primitive (rho, u, v, w, p), p by
// rho_inf V_inf^2.
#pragma once

#include <cstddef>
#include <cstdint>

#include "gustwb/export.hpp"
#include "gustwb/plugin.hpp"

namespace gustwb {

struct GasModel {
  double gamma = 1.4;
  // The flow has physical viscosity (thin-layer Navier-Stokes terms): a scheme may then leave
  // out dissipation that only the Euler equations need, as the Roe-type schemes' entropy fix
  // on the linear waves (gustwb/euler_flux.hpp).
  bool viscous = false;
};

struct FaceStates {
  std::size_t n = 0;                            // faces in the batch
  const double *rho_l, *u_l, *v_l, *w_l, *p_l;  // reconstructed left states
  const double *rho_r, *u_r, *v_r, *w_r, *p_r;  // reconstructed right states
  const double *nx, *ny, *nz;                   // unit normal, pointing from left to right
  const double* area;                           // face area [c^2]
  const double* vn_grid;  // normal velocity of the face, grid motion minus gust [V_inf]
  // 1 where the face is a cell's of a region where the grid source expects a captured vortex
  // sheet (a wing's wake, mesh::SheetRegion), else 0; null when the batch has none. A scheme
  // may give those faces the dissipation the sheet needs to converge (the Roe-type schemes'
  // entropy_fix_sheet, gustwb/euler_flux.hpp) or ignore it.
  const std::uint8_t* sheet = nullptr;
};

struct FaceFluxes {
  double *mass, *momentum_x, *momentum_y, *momentum_z, *energy;  // flux times area
};

class GUSTWB_API FluxScheme : public PluginObject {
 public:
  static constexpr PluginKind kind = PluginKind::Flux;
  ~FluxScheme() override;

  // Called on one object from several threads at once (a block a thread, the workflow's
  // parallel.threads): it must keep no state between calls.
  virtual void flux(const GasModel& gas, const FaceStates& faces, const FaceFluxes& out) const = 0;
};

}  // namespace gustwb
