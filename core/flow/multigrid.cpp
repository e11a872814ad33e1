#include "flow/multigrid.hpp"

#include <algorithm>
#include <bit>
#include <utility>

#include <fmt/format.h>

#include "gustwb/error.hpp"

namespace gustwb::flow {

mesh::StructuredBlock coarsen(const mesh::StructuredBlock& fine, const std::array<bool, 3>& thin) {
  std::array<std::size_t, 3> n = fine.points, step{1, 1, 1};
  for (int d = 0; d < 3; ++d) {
    if (thin[d]) continue;
    const std::size_t cells = fine.points[d] - 1;
    if (cells % 2 != 0 || cells < 2)
      throw Error(
          fmt::format("multigrid: grid block '{}' has {} cells in {}, which cannot be "
                      "halved; use fewer multigrid levels",
                      fine.name, cells, "ijk"[d]));
    n[d] = cells / 2 + 1;
    step[d] = 2;
  }
  mesh::StructuredBlock coarse;
  coarse.name = fine.name;
  coarse.resize(n[0], n[1], n[2]);
  for (std::size_t k = 0; k < n[2]; ++k)
    for (std::size_t j = 0; j < n[1]; ++j)
      for (std::size_t i = 0; i < n[0]; ++i) {
        const std::size_t from = fine.index(i * step[0], j * step[1], k * step[2]);
        const std::size_t to = coarse.index(i, j, k);
        coarse.x[to] = fine.x[from];
        coarse.y[to] = fine.y[from];
        coarse.z[to] = fine.z[from];
      }
  return coarse;
}

namespace {

// Calls visit(coarse cell index, fine cell index, fine volume) for every fine child.
template <class Visit>
void forEachChild(const FlowBlock& coarse, const FlowBlock& fine, Visit&& visit) {
  const std::array<long, 3> r = {fine.cells[0] / coarse.cells[0], fine.cells[1] / coarse.cells[1],
                                 fine.cells[2] / coarse.cells[2]};
  for (long k = 0; k < coarse.cells[2]; ++k)
    for (long j = 0; j < coarse.cells[1]; ++j)
      for (long i = 0; i < coarse.cells[0]; ++i) {
        const std::size_t mc = std::size_t(coarse.index(i, j, k));
        for (long c = 0; c < r[2]; ++c)
          for (long b = 0; b < r[1]; ++b)
            for (long a = 0; a < r[0]; ++a) {
              const long fi = r[0] * i + a, fj = r[1] * j + b, fk = r[2] * k + c;
              visit(mc, std::size_t(fine.index(fi, fj, fk)), fine.volume(fi, fj, fk));
            }
      }
}

// The first halo layer of a coarse correction dQ (interior cells set, interface halos exchanged,
// `interface` marking the latter; empty: none): every other halo cell takes the value of the
// nearest cell that has one, found by pulling the fewest of its out-of-block indices back onto
// the block's edge (a physical boundary's halo takes its edge cell's; an edge between an interface
// and a wall takes the neighbour block's wall cell).
void fillCorrectionHalo(const FlowBlock& c, const std::vector<char>& interface, Field& dQ) {
  std::array<long, 3> lo{0, 0, 0}, hi{0, 0, 0};
  for (int d = 0; d < 3; ++d) {
    const long layer = c.halo[std::size_t(d)] > 0 ? 1 : 0;
    lo[std::size_t(d)] = -layer;
    hi[std::size_t(d)] = c.cells[std::size_t(d)] - 1 + layer;
  }
  const auto has_value = [&](const std::array<long, 3>& x) {
    bool inside = true;
    for (int d = 0; d < 3; ++d)
      inside = inside && x[std::size_t(d)] >= 0 && x[std::size_t(d)] < c.cells[std::size_t(d)];
    return inside || (!interface.empty() && interface[std::size_t(c.index(x[0], x[1], x[2]))]);
  };
  for (long k = lo[2]; k <= hi[2]; ++k)
    for (long j = lo[1]; j <= hi[1]; ++j)
      for (long i = lo[0]; i <= hi[0]; ++i) {
        const std::array<long, 3> x{i, j, k};
        if (has_value(x)) continue;
        int out[3], n_out = 0;
        for (int d = 0; d < 3; ++d)
          if (x[std::size_t(d)] < 0 || x[std::size_t(d)] >= c.cells[std::size_t(d)])
            out[n_out++] = d;
        // Subsets of the out-of-block directions to pull back, by size, then in index order; the
        // full set gives an interior cell.
        std::array<long, 3> from = x;
        for (int size = 1; size <= n_out; ++size) {
          bool found = false;
          for (int subset = 1; subset < (1 << n_out) && !found; ++subset) {
            if (std::popcount(unsigned(subset)) != size) continue;
            std::array<long, 3> y = x;
            for (int e = 0; e < n_out; ++e)
              if ((subset >> e) & 1)
                y[std::size_t(out[e])] =
                    std::clamp(y[std::size_t(out[e])], 0L, c.cells[std::size_t(out[e])] - 1);
            if (has_value(y)) {
              from = y;
              found = true;
            }
          }
          if (found) break;
        }
        const std::size_t to = std::size_t(c.index(i, j, k)),
                          m = std::size_t(c.index(from[0], from[1], from[2]));
        for (int v = 0; v < kVars; ++v) dQ.v[std::size_t(v)][to] = dQ.v[std::size_t(v)][m];
      }
}

}  // namespace

Multigrid::Multigrid(FlowSolver& finest, int levels, double damping, int cycle_index)
    : finest_(finest), damping_(damping), cycle_index_(cycle_index) {
  const FlowSolver* above = &finest_;
  Reconstruction first_order = finest.reconstruction();
  first_order.first_order = true;
  for (int l = 1; l < levels; ++l) {
    std::vector<FlowBlock> blocks;
    for (std::size_t bi = 0; bi < above->blocks().size(); ++bi) {
      const FlowBlock& b = above->blocks()[bi];
      // Another rank's block: no flow arrays (flow/flow_block.hpp, BlockStorage); its metrics
      // too go once the level's interfaces are matched (below).
      const bool mine = finest.threads().owns(bi);
      FlowBlock c = makeFlowBlock(coarsen(b.grid, b.thin),
                                  mine ? BlockStorage::Full : BlockStorage::Geometry);
      // A coarse level's errors (a diverged cell) name the level (the finest is level 1).
      c.name = fmt::format("{} (multigrid level {})", finest.blocks()[bi].name, l + 1);
      if (mine) c.P.resize(c.size());
      blocks.push_back(std::move(c));
    }
    std::vector<FaceKinds> kinds;
    for (const auto& k : above->faceKinds()) kinds.push_back(k.coarsened());
    coarse_.push_back(std::make_unique<FlowSolver>(std::move(blocks), kinds, above->flux(),
                                                   above->freestream(), first_order));
    if (finest.viscous()) coarse_.back()->setViscous(*finest.viscous());
    // No turbulence model on the coarse levels: they take the finest level's eddy viscosity,
    // restricted at every descent (below). Baldwin-Lomax on a coarse grid's own wall lines gave
    // each level a different mu_t, and with the finest level's held the coarse corrections drove
    // the RAE 2822's far wake to negative pressures.
    coarse_.back()->setImplicitLines(finest.implicitLines());
    coarse_.back()->setSlipWall(finest.boundaries().slipWall());
    coarse_.back()->setParallel(finest.threads().threads(), finest.threads().ranks(),
                                finest.threads().owner());
    // Nothing reads another rank's coarse blocks but for their grids (rank 0 writes the finest).
    for (std::size_t bi = 0; bi < coarse_.back()->blocks().size(); ++bi)
      if (!finest.threads().owns(bi)) setStorage(coarse_.back()->blocks()[bi], BlockStorage::Grid);
    restricted_.emplace_back(coarse_.back()->blocks().size());
    std::vector<std::vector<char>> marks(coarse_.back()->blocks().size());
    for (const HaloCopy& copy : coarse_.back()->boundaries().copies()) {
      std::vector<char>& m = marks[std::size_t(copy.target_block)];
      if (m.empty()) m.assign(coarse_.back()->blocks()[std::size_t(copy.target_block)].size(), 0);
      m[std::size_t(copy.target)] = 1;
    }
    interface_halo_.push_back(std::move(marks));
    above = coarse_.back().get();
  }
}

Multigrid::~Multigrid() = default;

void Multigrid::followFinest() {
  for (std::size_t level = 0; level < coarse_.size(); ++level) {
    const FlowSolver& fine = level == 0 ? finest_ : *coarse_[level - 1];
    FlowSolver& coarse = *coarse_[level];
    coarse.threads().forEach(coarse.blocks().size(), [&](std::size_t bi, int) {
      const FlowBlock& f = fine.blocks()[bi];
      FlowBlock& c = coarse.blocks()[bi];
      const std::array<long, 3> r = {f.cells[0] / c.cells[0], f.cells[1] / c.cells[1],
                                     f.cells[2] / c.cells[2]};
      bool moving = false;
      for (int d = 0; d < 3; ++d) moving |= !f.grid_flux[d].empty();
      if (moving) {
        const mesh::StructuredBlock g = coarsen(f.grid, f.thin);
        c.grid.x = g.x;
        c.grid.y = g.y;
        c.grid.z = g.z;
        c.metrics = mesh::computeMetrics(c.grid);
      }
      c.point_velocity =
          f.point_velocity.x.empty() ? mesh::StructuredBlock{} : coarsen(f.point_velocity, f.thin);
      for (int d = 0; d < 3; ++d) {
        if (f.grid_flux[d].empty()) {
          c.grid_flux[d].clear();
          continue;
        }
        const mesh::FaceVectors &Sf = f.metrics.faces[d], &Sc = c.metrics.faces[d];
        c.grid_flux[d].assign(Sc.x.size(), 0.0);
        const auto t = std::array<int, 2>{(d + 1) % 3, (d + 2) % 3};
        for (std::size_t k = 0; k < Sc.count[2]; ++k)
          for (std::size_t j = 0; j < Sc.count[1]; ++j)
            for (std::size_t i = 0; i < Sc.count[0]; ++i) {
              double sum = 0.0;
              for (long b = 0; b < r[t[1]]; ++b)
                for (long a = 0; a < r[t[0]]; ++a) {
                  std::array<std::size_t, 3> x{i, j, k};
                  x[d] *= std::size_t(r[d]);
                  x[t[0]] = x[t[0]] * std::size_t(r[t[0]]) + std::size_t(a);
                  x[t[1]] = x[t[1]] * std::size_t(r[t[1]]) + std::size_t(b);
                  sum += f.grid_flux[d][Sf.index(x[0], x[1], x[2])];
                }
              c.grid_flux[d][Sc.index(i, j, k)] = sum;
            }
      }
      if (f.time_diagonal.empty()) {
        c.time_diagonal.clear();
      } else {
        c.time_diagonal.assign(c.size(), 0.0);
        if (c.time_source.v[0].size() != c.size()) c.time_source.resize(c.size());
      }
      if (f.gust_flux_sum.empty())
        c.gust_flux_sum.clear();
      else
        c.gust_flux_sum.assign(c.size(), 0.0);
      forEachChild(c, f, [&](std::size_t mc, std::size_t mf, double) {
        if (!c.time_diagonal.empty()) c.time_diagonal[mc] += f.time_diagonal[mf];
        if (!c.gust_flux_sum.empty()) c.gust_flux_sum[mc] += f.gust_flux_sum[mf];
      });
    });
  }
}

double Multigrid::cycle(double cfl, double omega) {
  // The coarse levels' far fields carry the finest level's point vortex.
  for (auto& c : coarse_) c->setCirculation(finest_.freestream().vortex.gamma);
  finest_.evaluateResidual();
  const double norm = finest_.residualNorm();
  finest_.relax(cfl, omega);
  descend(0, cfl, omega);
  return norm;
}

void Multigrid::descend(std::size_t level, double cfl, double omega) {
  if (level >= coarse_.size()) return;
  FlowSolver& fine = level == 0 ? finest_ : *coarse_[level - 1];
  FlowSolver& coarse = *coarse_[level];
  const double g = fine.freestream().gamma;
  // The fine residual at the smoothed state (with its own forcing), summed into the coarse cells.
  fine.evaluateResidual();
  const parallel::BlockThreads& threads = coarse.threads();
  const std::size_t blocks = coarse.blocks().size();
  threads.forEach(blocks, [&](std::size_t bi, int) {
    FlowBlock& c = coarse.blocks()[bi];
    const FlowBlock& f = fine.blocks()[bi];
    Field& iq = restricted_[level][bi];
    iq.resize(c.size());
    std::vector<double> volume(c.size(), 0.0);
    for (int v = 0; v < kVars; ++v) std::fill(c.P.v[v].begin(), c.P.v[v].end(), 0.0);
    // The eddy viscosity is the fine level's, frozen on the coarse ones (a turbulence model's
    // lines and distances belong to the finest grid): the volume-weighted mean of the children.
    // Without it the coarse levels' boundary layers are laminar at the flight Reynolds number,
    // and their corrections drive the fine level's walls to negative pressures.
    if (f.mu_t.empty())
      c.mu_t.clear();
    else
      c.mu_t.assign(c.size(), 0.0);
    forEachChild(c, f, [&](std::size_t mc, std::size_t mf, double vf) {
      volume[mc] += vf;
      for (int v = 0; v < kVars; ++v) {
        iq.v[v][mc] += vf * f.Q.v[v][mf];
        c.P.v[v][mc] += f.R.v[v][mf];
      }
      if (!c.mu_t.empty()) c.mu_t[mc] += vf * f.mu_t[mf];
    });
    for (long k = 0; k < c.cells[2]; ++k)
      for (long j = 0; j < c.cells[1]; ++j)
        for (long i = 0; i < c.cells[0]; ++i) {
          const std::size_t m = std::size_t(c.index(i, j, k));
          for (int v = 0; v < kVars; ++v) {
            iq.v[v][m] /= volume[m];
            c.Q.v[v][m] = iq.v[v][m];
          }
          if (!c.mu_t.empty()) c.mu_t[m] /= volume[m];
        }
    primitiveFromConserved(c, g);
  });
  coarse.boundaries().exchange(coarse.blocks(), &FlowBlock::mu_t);
  // P_H = sum R_h - R_H(I Q_h): evaluate the coarse residual without forcing.
  std::vector<Field> summed(blocks);
  threads.forEach(blocks, [&](std::size_t bi, int) {
    FlowBlock& c = coarse.blocks()[bi];
    summed[bi] = c.P;
    for (auto& v : c.P.v) std::fill(v.begin(), v.end(), 0.0);
  });
  coarse.evaluateResidual();
  // Smooth the coarse level, then go down further. Its residual with the forcing is R_H(I Q_h) +
  // P_H = sum R_h, already at hand: no second evaluation (the halos were filled by the first).
  threads.forEach(blocks, [&](std::size_t bi, int) {
    FlowBlock& c = coarse.blocks()[bi];
    for (int v = 0; v < kVars; ++v)
      for (std::size_t m = 0; m < c.size(); ++m) c.P.v[v][m] = summed[bi].v[v][m] - c.R.v[v][m];
    c.R = std::move(summed[bi]);
  });
  coarse.relax(cfl, omega);
  descend(level + 1, cfl, omega);
  // A W-cycle visits the next level twice, smoothing this one again in between.
  for (int visit = 1; visit < cycle_index_; ++visit) {
    coarse.evaluateResidual();
    coarse.relax(cfl, omega);
    descend(level + 1, cfl, omega);
  }
  // The coarse correction Q_H - I Q_h of every coarse cell, once (not once a child and corner),
  // in the place of I Q_h; then its first halo layer: across an interface the neighbour block's
  // correction (an exchange, as of the state), elsewhere that of the nearest cell that has one.
  threads.forEach(blocks, [&](std::size_t bi, int) {
    const FlowBlock& c = coarse.blocks()[bi];
    Field& iq = restricted_[level][bi];
    for (int v = 0; v < kVars; ++v)
      for (long k = 0; k < c.cells[2]; ++k)
        for (long j = 0; j < c.cells[1]; ++j)
          for (long i = 0; i < c.cells[0]; ++i) {
            const std::size_t m = std::size_t(c.index(i, j, k));
            iq.v[v][m] = c.Q.v[v][m] - iq.v[v][m];
          }
  });
  coarse.boundaries().exchange(restricted_[level]);
  threads.forEach(blocks, [&](std::size_t bi, int) {
    fillCorrectionHalo(coarse.blocks()[bi], interface_halo_[level][bi], restricted_[level][bi]);
  });
  // Carry the coarse correction to the fine cells, interpolated (bi- or trilinearly, weights 3/4
  // and 1/4 per direction from the coarse cell and its neighbour towards the child, in the halo
  // at a block's edge), where it keeps the state admissible.
  threads.forEach(blocks, [&](std::size_t bi, int) {
    const FlowBlock& c = coarse.blocks()[bi];
    FlowBlock& f = fine.blocks()[bi];
    const Field& dQ_H = restricted_[level][bi];
    const std::array<long, 3> r = {f.cells[0] / c.cells[0], f.cells[1] / c.cells[1],
                                   f.cells[2] / c.cells[2]};
    // Per direction and fine index: the offsets of the home coarse cell and of its neighbour
    // towards the child in the coarse arrays; the corners are the combinations over the
    // directions that are coarsened, in the order of their bits (i the lowest).
    std::array<std::vector<long>, 3> home, toward;
    int coarsened[3], n_coarsened = 0;
    for (int d = 0; d < 3; ++d) {
      if (r[d] != 1) coarsened[n_coarsened++] = d;
      home[d].resize(std::size_t(f.cells[d]));
      toward[d].resize(std::size_t(f.cells[d]));
      for (long x = 0; x < f.cells[d]; ++x) {
        const long h = x / r[d];
        const long side = r[d] == 1 ? 0 : (x % 2 == 0 ? -1 : 1);
        home[d][std::size_t(x)] = h * c.stride[d];
        toward[d][std::size_t(x)] = (h + side) * c.stride[d];
      }
    }
    // Each corner's weight: the product over the coarsened directions in their order.
    const int corners = 1 << n_coarsened;
    std::array<double, 8> weight{};
    for (int corner = 0; corner < corners; ++corner) {
      double w = 1.0;
      for (int e = 0; e < n_coarsened; ++e) w *= (corner >> e) & 1 ? 0.25 : 0.75;
      weight[std::size_t(corner)] = w;
    }
    const long base = c.index(0, 0, 0);
    for (long k = 0; k < f.cells[2]; ++k)
      for (long j = 0; j < f.cells[1]; ++j)
        for (long i = 0; i < f.cells[0]; ++i) {
          const std::array<long, 3> x{i, j, k};
          double dq[5] = {0, 0, 0, 0, 0};
          long home_cell = base;
          for (int d = 0; d < 3; ++d) home_cell += home[d][std::size_t(x[d])];
          for (int corner = 0; corner < corners; ++corner) {
            long mc = home_cell;
            for (int e = 0; e < n_coarsened; ++e) {
              const int d = coarsened[e];
              if ((corner >> e) & 1)
                mc += toward[d][std::size_t(x[d])] - home[d][std::size_t(x[d])];
            }
            const double w = weight[std::size_t(corner)];
            for (int v = 0; v < kVars; ++v) dq[v] += w * dQ_H.v[v][std::size_t(mc)];
          }
          const std::size_t mf = std::size_t(f.index(i, j, k));
          double q[5];
          for (int v = 0; v < kVars; ++v) q[v] = f.Q.v[v][mf] + damping_ * dq[v];
          const double kinetic = 0.5 * (q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) / q[0];
          if (!(q[0] > 0.0 && q[4] - kinetic > 0.0)) continue;
          for (int v = 0; v < kVars; ++v) f.Q.v[v][mf] = q[v];
        }
    primitiveFromConserved(f, g);
  });
  // Post-smoothing: one more iteration on the fine level damps what the injected correction
  // left at high frequency (at shocks most of all).
  fine.evaluateResidual();
  fine.relax(cfl, omega);
}

}  // namespace gustwb::flow
