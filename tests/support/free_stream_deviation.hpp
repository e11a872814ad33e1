// The discrete GCL tests' measure: the largest |W - W_inf| over every interior cell of every
// block, each primitive variable in the solver's nondimensional units.
#pragma once

#include <algorithm>
#include <cmath>

#include "flow/steady_solver.hpp"

namespace gustwb::test {

inline double worstFreeStreamDeviation(const flow::FlowSolver& solver) {
  const flow::Freestream& f = solver.freestream();
  const double ref[5] = {f.rho, f.u, f.v, f.w, f.p};
  double worst = 0.0;
  for (const flow::FlowBlock& b : solver.blocks())
    for (long k = 0; k < b.cells[2]; ++k)
      for (long j = 0; j < b.cells[1]; ++j)
        for (long i = 0; i < b.cells[0]; ++i)
          for (int v = 0; v < flow::kVars; ++v)
            worst = std::max(worst, std::abs(b.W.v[v][std::size_t(b.index(i, j, k))] - ref[v]));
  return worst;
}

}  // namespace gustwb::test
