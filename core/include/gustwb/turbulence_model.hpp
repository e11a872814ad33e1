// Plugin kind "turbulence": the eddy viscosity from the mean flow of one structured block.
//
// The block's cells are handed over as flat arrays with the wall-normal grid lines that start at
// its wall faces, so that algebraic models (Baldwin-Lomax: a search along each line) and field
// models (Spalart-Allmaras: a transport equation over the block) fit one interface.
// Nondimensional (rho_inf, V_inf, c, mu_inf).
#pragma once

#include <cstddef>
#include <span>

#include "gustwb/export.hpp"
#include "gustwb/plugin.hpp"

namespace gustwb {

struct WallNormalLine {
  std::size_t first = 0;      // cell index next to the wall
  std::ptrdiff_t stride = 1;  // index step away from the wall
  std::size_t count = 0;      // cells on the line
  bool wake = false;          // the line starts on a wake cut, not on a wall
};

struct TurbulenceInput {
  std::size_t cells = 0;
  const double* density = nullptr;        // rho [rho_inf]
  const double* mu_laminar = nullptr;     // mu [mu_inf]
  const double* vorticity = nullptr;      // |omega| [V_inf / c]
  const double* speed = nullptr;          // |u| [V_inf]
  const double* wall_distance = nullptr;  // [c]
  std::span<const WallNormalLine> lines;
  double reynolds = 0.0;  // rho_inf V_inf c / mu_inf
};

class GUSTWB_API TurbulenceModel : public PluginObject {
 public:
  static constexpr PluginKind kind = PluginKind::Turbulence;
  ~TurbulenceModel() override;

  // mu_t [mu_inf] for every cell of the block. Called on one object from several threads at once
  // (a block a thread, the workflow's parallel.threads): it must keep no state between calls.
  virtual void eddyViscosity(const TurbulenceInput& input, std::span<double> mu_t) const = 0;
};

}  // namespace gustwb
