#include "flow/unsteady_solver.hpp"

#include <cmath>

#include <fmt/format.h>

#include "gustwb/error.hpp"
#include "mesh/swept_volume.hpp"

namespace gustwb::flow {

UnsteadyFlow::UnsteadyFlow(FlowSolver& solver, int multigrid_levels, double damping,
                           int cycle_index)
    : solver_(solver) {
  if (multigrid_levels > 1)
    multigrid_ = std::make_unique<Multigrid>(solver_, multigrid_levels, damping, cycle_index);
  // The time levels of this rank's blocks only (under mpirun the others' are their owners'; a
  // checkpoint gathers them there: save).
  for (std::size_t bi = 0; bi < solver_.blocks().size(); ++bi) {
    const FlowBlock& b = solver_.blocks()[bi];
    Level level;
    if (!solver_.threads().owns(bi)) {
      now_.push_back(level);
      continue;
    }
    level.Q = b.Q;
    level.V = b.metrics.volume;
    level.grid = b.grid;
    for (int d = 0; d < 3; ++d) level.swept[d].assign(b.metrics.faces[d].x.size(), 0.0);
    now_.push_back(level);
  }
  before_ = now_;
  swept_next_.resize(now_.size());
  mesh_flux_.resize(now_.size());
  gust_flux_.resize(now_.size());
}

void UnsteadyFlow::beginStep(double dt, double phi) {
  coarse_stale_ = true;
  if (!(dt > 0.0))
    throw Error(fmt::format("unsteady flow: the time step must be positive, not {}", dt));
  dt_ = dt;
  phi_ = phi;
  gust_ = false;
  auto& blocks = solver_.blocks();
  solver_.threads().forEach(blocks.size(), [&](std::size_t bi, int) {
    FlowBlock& b = blocks[bi];
    const Level &n = now_[bi], &m = before_[bi];
    b.time_source.resize(b.size());
    b.time_diagonal.assign(b.size(), 0.0);
    for (long k = 0; k < b.cells[2]; ++k)
      for (long j = 0; j < b.cells[1]; ++j)
        for (long i = 0; i < b.cells[0]; ++i) {
          const std::size_t c = b.metrics.cell(std::size_t(i), std::size_t(j), std::size_t(k));
          const std::size_t w = std::size_t(b.index(i, j, k));
          for (int v = 0; v < kVars; ++v)
            b.time_source.v[v][w] =
                (-(1.0 + 2.0 * phi) * n.V[c] * n.Q.v[v][w] + phi * m.V[c] * m.Q.v[v][w]) / dt;
        }
    // The first iterate is Q^n, the state as the last step left it. (2 Q^n - Q^(n-1) would be
    // second-order accurate, but it amplifies what the subiterations leave unconverged by up to
    // 3x a step: on the pitching NACA 0012 at 100 steps a cycle, with single-grid subiterations
    // reducing the residual 0.3-0.4 orders a step, it diverged within 60 steps.)
    // The grid stands where level n left it until moveGrid says otherwise.
    for (int d = 0; d < 3; ++d) swept_next_[bi][d].assign(n.swept[d].size(), 0.0);
    updateGridFlux(bi);
    for (auto& g : gust_flux_[bi]) g.clear();
    compose(bi);
  });
}

void UnsteadyFlow::moveGrid(const std::vector<mesh::StructuredBlock>& grids) {
  coarse_stale_ = true;
  auto& blocks = solver_.blocks();
  if (grids.size() != blocks.size())
    throw Error(
        fmt::format("unsteady flow: {} moved grids for {} blocks", grids.size(), blocks.size()));
  moving_ = true;
  solver_.threads().forEach(blocks.size(), [&](std::size_t bi, int) {
    FlowBlock& b = blocks[bi];
    if (grids[bi].points != b.grid.points)
      throw Error(
          fmt::format("unsteady flow: the moved grid of block '{}' has other dimensions", b.name));
    b.grid.x = grids[bi].x;
    b.grid.y = grids[bi].y;
    b.grid.z = grids[bi].z;
    try {
      b.metrics = mesh::computeMetrics(b.grid);
    } catch (const Error& e) {
      throw Error(std::string("the moving grid has inverted a cell: ") + e.what() +
                  " (smaller motion per step, or a deformation that decays further from the "
                  "wall)");
    }
    swept_next_[bi] = mesh::sweptVolumes(now_[bi].grid, b.grid, b.thin);
    // A 2D block carries no flux in its thin direction, so it must stay an extrusion.
    for (int d = 0; d < 3; ++d)
      if (b.thin[d] && !isExtrusion(b.metrics, d))
        throw Error(fmt::format(
            "the moving grid of block '{}' is no longer an extrusion in {} (its two {}-planes "
            "moved differently): a 2D grid may only move and deform within its plane",
            b.name, "ijk"[d], "ijk"[d]));
    updateGridFlux(bi);
    compose(bi);
  });
}

void UnsteadyFlow::updateGridFlux(std::size_t bi) {
  FlowBlock& b = solver_.blocks()[bi];
  const Level& n = now_[bi];
  for (long k = 0; k < b.cells[2]; ++k)
    for (long j = 0; j < b.cells[1]; ++j)
      for (long i = 0; i < b.cells[0]; ++i)
        b.time_diagonal[std::size_t(b.index(i, j, k))] = (1.0 + phi_) * b.volume(i, j, k) / dt_;
  // The points' velocity, for walls without slip (so only in a viscous flow): the same BDF2
  // difference as the swept volumes.
  if (moving_ && solver_.viscous()) {
    const mesh::StructuredBlock &x0 = n.grid, &xm = before_[bi].grid;
    mesh::StructuredBlock& v = b.point_velocity;
    v.resize(b.grid.points[0], b.grid.points[1], b.grid.points[2]);
    auto rate = [&](double next, double now, double past) {
      return ((1.0 + phi_) * (next - now) - phi_ * (now - past)) / dt_;
    };
    for (std::size_t p = 0; p < v.x.size(); ++p) {
      v.x[p] = rate(b.grid.x[p], x0.x[p], xm.x[p]);
      v.y[p] = rate(b.grid.y[p], x0.y[p], xm.y[p]);
      v.z[p] = rate(b.grid.z[p], x0.z[p], xm.z[p]);
    }
  } else {
    b.point_velocity = mesh::StructuredBlock{};
  }
  for (int d = 0; d < 3; ++d) {
    auto& G = mesh_flux_[bi][d];
    if (!moving_ || b.thin[d]) {
      G.clear();
      continue;
    }
    G.resize(n.swept[d].size());
    for (std::size_t f = 0; f < G.size(); ++f)
      G[f] = ((1.0 + phi_) * swept_next_[bi][d][f] - phi_ * n.swept[d][f]) / dt_;
  }
}

void UnsteadyFlow::setGust(const GustProfile& gust, double t_next, double x_ref) {
  coarse_stale_ = true;
  gust_ = true;
  auto& blocks = solver_.blocks();
  // The gust at this rank's blocks' faces, a block a thread (the gust plugin serves all threads).
  struct Query {
    std::vector<double> s, y, u, v, w;
  };
  std::vector<Query> scratch(std::size_t(solver_.threads().threads()));
  solver_.threads().forEach(blocks.size(), [&](std::size_t bi, int slot) {
    FlowBlock& b = blocks[bi];
    auto& [s, y, u, v, w] = scratch[std::size_t(slot)];
    for (int d = 0; d < 3; ++d) {
      auto& Gg = gust_flux_[bi][d];
      if (b.thin[d]) {
        Gg.clear();
        continue;
      }
      const mesh::FaceVectors& S = b.metrics.faces[d];
      const std::size_t count = S.x.size();
      s.resize(count);
      y.resize(count);
      u.resize(count);
      v.resize(count);
      w.resize(count);
      for (std::size_t kk = 0; kk < S.count[2]; ++kk)
        for (std::size_t jj = 0; jj < S.count[1]; ++jj)
          for (std::size_t ii = 0; ii < S.count[0]; ++ii) {
            const Eigen::Vector3d x = mesh::faceCentre(b.grid, d, ii, jj, kk);
            const std::size_t f = S.index(ii, jj, kk);
            s[f] = t_next - (x.x() - x_ref);  // gust_profile.hpp: s = t* - (x - x_ref) / c
            y[f] = x.y();
          }
      gust.velocity(GustQuery{s, y, t_next}, GustVelocity{u, v, w});
      // The gust is subtracted from the face's grid velocity: G_gust = -u_g . S.
      Gg.resize(count);
      for (std::size_t f = 0; f < count; ++f)
        Gg[f] = -(u[f] * S.x[f] + v[f] * S.y[f] + w[f] * S.z[f]);
    }
    compose(bi);
  });
}

void UnsteadyFlow::compose(std::size_t bi) {
  FlowBlock& b = solver_.blocks()[bi];
  bool any_gust = false;
  for (int d = 0; d < 3; ++d) {
    const auto &Gm = mesh_flux_[bi][d], &Gg = gust_flux_[bi][d];
    auto& G = b.grid_flux[d];
    if (Gm.empty() && Gg.empty()) {
      G.clear();
      continue;
    }
    G.assign(b.metrics.faces[d].x.size(), 0.0);
    if (!Gm.empty())
      for (std::size_t f = 0; f < G.size(); ++f) G[f] += Gm[f];
    if (!Gg.empty()) {
      any_gust = true;
      for (std::size_t f = 0; f < G.size(); ++f) G[f] += Gg[f];
    }
  }
  if (!any_gust) {
    b.gust_flux_sum.clear();
    return;
  }
  // The GCL source of the gust: its flux summed over each cell's outward faces.
  b.gust_flux_sum.assign(b.size(), 0.0);
  for (int d = 0; d < 3; ++d) {
    const auto& Gg = gust_flux_[bi][d];
    if (Gg.empty()) continue;
    const mesh::FaceVectors& S = b.metrics.faces[d];
    for (long k = 0; k < b.cells[2]; ++k)
      for (long j = 0; j < b.cells[1]; ++j)
        for (long i = 0; i < b.cells[0]; ++i) {
          std::array<std::size_t, 3> hi{std::size_t(i), std::size_t(j), std::size_t(k)};
          const std::size_t lo = S.index(hi[0], hi[1], hi[2]);
          hi[d] += 1;
          b.gust_flux_sum[std::size_t(b.index(i, j, k))] +=
              Gg[S.index(hi[0], hi[1], hi[2])] - Gg[lo];
        }
  }
}

UnsteadyFlow::~UnsteadyFlow() = default;

double UnsteadyFlow::subiterate(double cfl, double omega) {
  if (multigrid_) {
    // The coarse levels follow the finest only when its grid, gust or time terms changed: a
    // forced motion moves the grid once a step, not at every subiteration.
    if (coarse_stale_) multigrid_->followFinest();
    coarse_stale_ = false;
    return multigrid_->cycle(cfl, omega);
  }
  solver_.evaluateResidual();
  const double norm = solver_.residualNorm();
  solver_.relax(cfl, omega);
  return norm;
}

void UnsteadyFlow::endStep() {
  auto& blocks = solver_.blocks();
  before_.swap(now_);
  solver_.threads().forEach(blocks.size(), [&](std::size_t bi, int) {
    const FlowBlock& b = blocks[bi];
    Level& n = now_[bi];
    n.Q = b.Q;
    n.V = b.metrics.volume;
    if (moving_) n.grid = b.grid;
    n.swept = swept_next_[bi];
  });
}

namespace {

// The arrays of a time level, in the checkpoint's order.
template <class Level>
auto levelArrays(Level& l) {
  return std::array{&l.Q.v[0], &l.Q.v[1], &l.Q.v[2], &l.Q.v[3],   &l.Q.v[4],   &l.V,
                    &l.grid.x, &l.grid.y, &l.grid.z, &l.swept[0], &l.swept[1], &l.swept[2]};
}

// The sizes of those arrays for block b, from its grid alone (the same on every rank, whoever
// holds the levels): cells with halos, cells, points, and each direction's faces.
std::array<std::size_t, 12> levelSizes(const FlowBlock& b) {
  const std::size_t n = b.size(), points = b.grid.pointCount();
  return {n,
          n,
          n,
          n,
          n,
          b.metrics.volume.size(),
          points,
          points,
          points,
          b.metrics.faces[0].x.size(),
          b.metrics.faces[1].x.size(),
          b.metrics.faces[2].x.size()};
}

}  // namespace

void UnsteadyFlow::save(io::ByteWriter& out) const {
  out.put<std::uint8_t>(moving_ ? 1 : 0);
  out.put<std::uint64_t>(now_.size());
  const parallel::BlockThreads& threads = solver_.threads();
  const auto& blocks = solver_.blocks();
  const bool root = threads.ranks().rank() == 0;
  // What follows sized first, so that the writer takes it in one allocation (the levels are the
  // flow's size twice over: growing by doubling would hold up to twice that).
  if (root) {
    std::size_t size = out.bytes().size();
    for (const FlowBlock& b : blocks)
      for (const std::size_t n : levelSizes(b))
        size += 2 * (sizeof(std::uint64_t) + sizeof(double) * n);
    out.reserve(size);
  }
  if (!threads.ranks().distributed()) {
    for (const auto* levels : {&now_, &before_})
      for (const Level& l : *levels)
        for (const auto* a : levelArrays(l)) out.putDoubles(*a);
    return;
  }
  // Each block's two levels from its owner to rank 0 (collective), which writes them as one rank
  // would (the checkpoint is rank 0's: coupled_run.cpp); the others' bytes stop here. Rank 0
  // holds no levels of the others' blocks: it sizes them by their grids.
  std::vector<std::vector<double>> data(now_.size());
  for (std::size_t bi = 0; bi < now_.size(); ++bi) {
    if (threads.owns(bi)) {
      for (const auto* levels : {&now_, &before_})
        for (const auto* a : levelArrays((*levels)[bi]))
          data[bi].insert(data[bi].end(), a->begin(), a->end());
    } else if (root) {
      std::size_t n = 0;
      for (const std::size_t count : levelSizes(blocks[bi])) n += 2 * count;
      data[bi].resize(n);
    }
  }
  threads.ranks().gatherBlocks(threads.owner(), data);
  if (!root) return;
  std::vector<const double*> at(now_.size());
  for (std::size_t bi = 0; bi < now_.size(); ++bi) at[bi] = data[bi].data();
  for (int level = 0; level < 2; ++level)
    for (std::size_t bi = 0; bi < now_.size(); ++bi)
      for (const std::size_t n : levelSizes(blocks[bi])) {
        out.putDoubles(std::span<const double>(at[bi], n));
        at[bi] += n;
      }
}

void UnsteadyFlow::restore(io::ByteReader& in) {
  coarse_stale_ = true;
  moving_ = in.get<std::uint8_t>() != 0;
  if (in.get<std::uint64_t>() != now_.size()) in.fail("the flow has another number of blocks");
  const parallel::BlockThreads& threads = solver_.threads();
  for (auto* levels : {&now_, &before_})
    for (std::size_t bi = 0; bi < levels->size(); ++bi) {
      Level& l = (*levels)[bi];
      // Another rank's block: read past it (its owner keeps it).
      const bool mine = threads.owns(bi);
      auto read = [&](std::vector<double>& v) {
        std::vector<double> x = in.getDoubles();
        if (!mine) return;
        if (x.size() != v.size()) in.fail("a flow array of another size (another grid)");
        v = std::move(x);
      };
      for (auto& v : l.Q.v) read(v);
      read(l.V);
      read(l.grid.x);
      read(l.grid.y);
      read(l.grid.z);
      for (auto& s : l.swept) read(s);
    }
  auto& blocks = solver_.blocks();
  for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
    if (!threads.owns(bi)) continue;
    FlowBlock& b = blocks[bi];
    b.Q = now_[bi].Q;
    if (moving_) {
      b.grid = now_[bi].grid;
      b.metrics = mesh::computeMetrics(b.grid);
    }
    primitiveFromConserved(b, solver_.freestream().gamma);
  }
}

}  // namespace gustwb::flow
