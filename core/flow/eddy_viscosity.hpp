// The eddy viscosity of every block from the turbulence plugin (gustwb/turbulence_model.hpp):
// what the plugin is handed, cell by cell, and the wall-normal lines it searches along.
//
//   lines       one a face cell of the block's viscous-direction face that holds walls: from
//               the wall (or from a wake cut: a face cell there that is an interface) outwards,
//               all the way across, or half-way when the opposite face holds walls too (the
//               documented choice for lines that meet two walls: each wall owns its half)
//   distance    from the line's wall face centre to the cell centre [c]
//   vorticity   |curl u| by Green-Gauss over the cell's faces, face velocities the mean of the
//               two cells' [V_inf / c]
//   density, laminar viscosity (Sutherland), speed
//
// Blocks without walls in their viscous direction get no eddy viscosity. Nondimensional as
// the solver.
#pragma once

#include <vector>

#include "flow/boundaries.hpp"
#include "flow/viscous_residual.hpp"
#include "gustwb/turbulence_model.hpp"
#include "parallel/block_threads.hpp"

namespace gustwb::flow {

class EddyViscosity {
 public:
  EddyViscosity(const TurbulenceModel& model, const ViscousSettings& settings)
      : model_(model), settings_(settings) {}

  // b.mu_t of every block (halo cells zero), a block a thread.
  void update(std::vector<FlowBlock>& blocks, const Boundaries& boundaries,
              const parallel::BlockThreads& threads = {});

 private:
  const TurbulenceModel& model_;
  ViscousSettings settings_;
  // Per thread slot: the cells' laminar viscosity, vorticity and speed of the block at hand.
  struct Scratch {
    std::vector<double> mu_laminar, vorticity, speed;
  };
  std::vector<Scratch> scratch_;
  // The geometry of each block's lines, kept until its metrics change (a moving grid).
  struct Lines {
    std::uint64_t metrics_id = 0;
    std::vector<WallNormalLine> lines;
    std::vector<double> distance;  // per cell [c]
  };
  std::vector<Lines> geometry_;  // per block
};

}  // namespace gustwb::flow
