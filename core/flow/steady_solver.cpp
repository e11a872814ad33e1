#include "flow/steady_solver.hpp"

#include "mesh/metrics.hpp"

#include "flow/multigrid.hpp"
#include "gustwb/error.hpp"

#include <cmath>
#include <limits>
#include <type_traits>
#include <unordered_map>

namespace gustwb::flow {

FlowSolver::FlowSolver(std::vector<FlowBlock> blocks, const std::vector<FaceKinds>& kinds,
                       const FluxScheme& flux, Freestream freestream, Reconstruction reconstruction)
    : blocks_(std::move(blocks)),
      kinds_(kinds),
      flux_(flux),
      reconstruction_(reconstruction),
      boundaries_(blocks_, kinds),
      freestream_(freestream),
      residual_(1, InviscidResidual(flux, GasModel{freestream.gamma}, reconstruction)),
      lusgs_(1, LuSgs(freestream.gamma)) {
  for (std::size_t bi = 0; bi < blocks_.size() && bi < kinds.size(); ++bi)
    markSheetFaces(blocks_[bi], kinds[bi].sheets);
}

void FlowSolver::setParallel(int threads, const parallel::Ranks& ranks, std::vector<int> owner) {
  threads_ = parallel::BlockThreads(blockWork(), threads, ranks, std::move(owner));
  // A rank holds the flow arrays of its own blocks only, and rank 0 alone the others' metrics
  // (flow/flow_block.hpp, BlockStorage): the interfaces are matched by now.
  const BlockStorage others = ranks.rank() == 0 ? BlockStorage::Geometry : BlockStorage::Grid;
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi)
    setStorage(blocks_[bi], threads_.owns(bi) ? BlockStorage::Full : others);
  boundaries_.distribute(threads_);
  const auto slots = std::size_t(threads_.threads());
  auto perSlot = [slots](auto& scratch) {
    if (scratch.empty()) return;
    std::remove_reference_t<decltype(scratch)> filled(slots, scratch.front());
    scratch.swap(filled);
  };
  perSlot(residual_);
  perSlot(lusgs_);
  perSlot(viscous_);
}

void FlowSolver::setViscous(const ViscousSettings& settings) {
  viscous_ = std::vector<ViscousResidual>(residual_.size(), ViscousResidual(settings));
  for (InviscidResidual& r : residual_) r.setViscous(true);
  boundaries_.setNoSlip(
      settings.adiabatic_walls,
      settings.wall_temperature / (settings.gamma * settings.mach * settings.mach));
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi)
    blocks_[bi].viscous_direction = wallNormalDirection(bi);
}

int FlowSolver::wallNormalDirection(std::size_t bi) const {
  const FlowBlock& b = blocks_[bi];
  if (!b.holdsMetrics()) return -1;  // another rank's block: nothing here runs along its lines
  int symmetry = -1, last = -1;
  for (int d = 0; d < 3; ++d)
    if (!b.thin[d]) last = d;
  // The mean height V / |S| [c] of the cells on each direction's wall faces.
  std::array<double, 3> height{0.0, 0.0, 0.0};
  std::array<long, 3> walls{0, 0, 0};
  for (const FaceBoundary& fb : boundaries_.faces()[bi])
    for (long c = 0; c < fb.extent[1]; ++c)
      for (long a = 0; a < fb.extent[0]; ++a) {
        const BoundaryKind kind = fb.kind[std::size_t(a + fb.extent[0] * c)];
        if (kind == BoundaryKind::Symmetry) symmetry = fb.face / 2;
        if (kind != BoundaryKind::SlipWall) continue;
        const double area = outwardArea(b, fb.face, a, c).norm();
        if (!(area > 0.0)) continue;
        const auto cell = faceCell(b, fb.face, a, c, 1);
        height[std::size_t(fb.face / 2)] += b.volume(cell[0], cell[1], cell[2]) / area;
        ++walls[std::size_t(fb.face / 2)];
      }
  // Walls in two directions (a wing on the k-min face and a body wrapped into the root plane,
  // j-min): the thin layer is the one the grid resolves, where the wall cells are thinnest.
  int wall = -1;
  double thinnest = std::numeric_limits<double>::infinity();
  for (int d = 0; d < 3; ++d)
    if (walls[std::size_t(d)] > 0 &&
        height[std::size_t(d)] / double(walls[std::size_t(d)]) < thinnest) {
      thinnest = height[std::size_t(d)] / double(walls[std::size_t(d)]);
      wall = d;
    }
  return wall >= 0 ? wall : symmetry >= 0 ? symmetry : last;
}

void FlowSolver::setImplicitLines(bool on) {
  implicit_lines_ = on;
  // The block's own interface cells: halo cell -> donor cell.
  std::vector<std::unordered_map<long, long>> own(blocks_.size());
  for (const HaloCopy& c : boundaries_.copies())
    if (c.target_block == c.donor_block) own[std::size_t(c.target_block)][c.target] = c.donor;
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    FlowBlock& b = blocks_[bi];
    b.line_partner.clear();
    b.implicit_line = on ? wallNormalDirection(bi) : -1;
    if (!on) continue;
    // A line continues in another where its first cell's halo neighbour across the lower face
    // is that line's first cell (both ends on the same cut).
    const int L = b.implicit_line;
    const int o0 = L == 0 ? 1 : 0, o1 = L == 2 ? 1 : 2;
    const long na = b.cells[o0], nb = b.cells[o1];
    std::vector<long> partner(std::size_t(na * nb), -1);
    bool any = false;
    for (long a1 = 0; a1 < nb; ++a1)
      for (long a0 = 0; a0 < na; ++a0) {
        std::array<long, 3> c{};
        c[std::size_t(o0)] = a0;
        c[std::size_t(o1)] = a1;
        c[std::size_t(L)] = -1;
        const auto it = own[bi].find(b.index(c[0], c[1], c[2]));
        if (it == own[bi].end()) continue;
        // The donor's (i, j, k) from its index.
        const long m = it->second;
        const long n1 = b.stride[2] / b.stride[1];
        const std::array<long, 3> d{m % b.stride[1] - b.halo[0], (m / b.stride[1]) % n1 - b.halo[1],
                                    m / b.stride[2] - b.halo[2]};
        if (d[std::size_t(L)] != 0) continue;
        partner[std::size_t(a0 + na * a1)] = d[std::size_t(o0)] + na * d[std::size_t(o1)];
        any = true;
      }
    // Only mutual pairs of two different lines are joined.
    for (std::size_t l = 0; l < partner.size(); ++l) {
      const long p = partner[l];
      if (p >= 0 && (std::size_t(p) == l || partner[std::size_t(p)] != long(l))) partner[l] = -1;
    }
    if (any) b.line_partner = std::move(partner);
  }
}

void FlowSolver::setFarFieldVortex(const Eigen::Vector3d& centre, double span) {
  freestream_.vortex.on = true;
  freestream_.vortex.centre = centre;
  vortex_span_ = span;
}

double FlowSolver::liftCirculation() const {
  if (!freestream_.vortex.on) return 0.0;
  const double alpha = std::atan2(freestream_.w, freestream_.u);
  // The coefficients over an area of span x 1 c are L' / q_inf, q_inf = 1/2: Gamma = CL / 2.
  return 0.5 * wallCoefficients(blocks_, boundaries_, freestream_, alpha, vortex_span_,
                                Eigen::Vector3d::Zero(), viscous())
                   .cl;
}

void FlowSolver::setTurbulence(const TurbulenceModel& model) {
  turbulence_ = &model;
  eddy_.emplace(model, *viscous());
}

std::vector<std::size_t> FlowSolver::blockCells() const {
  std::vector<std::size_t> cells;
  for (const FlowBlock& b : blocks_)
    cells.push_back(std::size_t(b.cells[0] * b.cells[1] * b.cells[2]));
  return cells;
}

std::vector<std::size_t> blockWork(const std::vector<std::size_t>& cells,
                                   const std::vector<bool>& walls, bool turbulent) {
  std::vector<std::size_t> work = cells;
  if (turbulent)
    for (std::size_t bi = 0; bi < work.size(); ++bi)
      if (walls[bi]) work[bi] += cells[bi] * 43 / 100;
  return work;
}

std::vector<std::size_t> FlowSolver::blockWork() const {
  std::vector<bool> walls(blocks_.size(), false);
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi)
    for (const FaceBoundary& fb : boundaries_.faces()[bi])
      for (BoundaryKind k : fb.kind) walls[bi] = walls[bi] || k == BoundaryKind::SlipWall;
  return flow::blockWork(blockCells(), walls, turbulence_ != nullptr);
}

std::size_t FlowSolver::cells() const {
  std::size_t n = 0;
  for (std::size_t c : blockCells()) n += c;
  return n;
}

void FlowSolver::initializeFreestream() {
  const Freestream& f = freestream_;
  for (FlowBlock& b : blocks_) {
    if (!b.holdsState()) continue;  // another rank's
    const double w[5] = {f.rho, f.u, f.v, f.w, f.p};
    for (int v = 0; v < kVars; ++v) std::fill(b.W.v[v].begin(), b.W.v[v].end(), w[v]);
    conservedFromPrimitive(b, f.gamma);
  }
}

void FlowSolver::evaluateResidual() {
  boundaries_.apply(blocks_, freestream_, threads_);
  // Q needs no refresh here: every step that changes the interior state (initialisation,
  // relax, the multigrid transfers, the explicit steps) sets Q and W together, and the halo
  // cells' Q is never read.
  if (eddy_ && !eddy_frozen_) eddy_->update(blocks_, boundaries_, threads_);
  threads_.forEach(blocks_.size(), [&](std::size_t bi, int slot) {
    FlowBlock& b = blocks_[bi];
    residual_[std::size_t(slot)].compute(b);
    if (!viscous_.empty()) viscous_[std::size_t(slot)].add(b);
    if (!b.P.v[0].empty())
      for (int v = 0; v < kVars; ++v)
        for (std::size_t m = 0; m < b.size(); ++m) b.R.v[v][m] += b.P.v[v][m];
    // Eq. 2: the BDF2 time derivative [(1 + phi) V Q - (1 + 2 phi) V^n Q^n + phi V^n-1 Q^n-1] / dt
    // and the GCL source of the gust, Q_i sum_f G_gust,f (Eq. 1). Halo entries are zero.
    if (!b.time_diagonal.empty())
      for (int v = 0; v < kVars; ++v)
        for (std::size_t m = 0; m < b.size(); ++m)
          b.R.v[v][m] += b.time_diagonal[m] * b.Q.v[v][m] + b.time_source.v[v][m];
    if (!b.gust_flux_sum.empty())
      for (int v = 0; v < kVars; ++v)
        for (std::size_t m = 0; m < b.size(); ++m) b.R.v[v][m] += b.gust_flux_sum[m] * b.Q.v[v][m];
  });
}

double FlowSolver::residualNorm() const {
  // Each block's sum, added in block order (the same bits at any thread count).
  const double sum = parallel::sumOverBlocks(threads_, blocks_.size(), [&](std::size_t bi) {
    const FlowBlock& b = blocks_[bi];
    double block_sum = 0.0;
    const long cells = b.cells[std::size_t(b.contiguous())];
    forEachLine(b, [&](const std::array<long, 3>& ijk) {
      const double* R = b.R.v[0].data() + b.index(ijk[0], ijk[1], ijk[2]);
      const double* V =
          b.metrics.volume.data() +
          b.metrics.cell(std::size_t(ijk[0]), std::size_t(ijk[1]), std::size_t(ijk[2]));
      for (long i = 0; i < cells; ++i) {
        const double r = R[i] / V[i];
        block_sum += r * r;
      }
    });
    return block_sum;
  });
  return std::sqrt(sum / double(this->cells()));
}

ResidualPeak FlowSolver::residualPeak() const {
  // Each block's peak by its owner (value, cell, centre), shared; the largest in block order.
  std::vector<std::vector<double>> peaks(blocks_.size(), std::vector<double>(7, 0.0));
  threads_.forEach(blocks_.size(), [&](std::size_t bi, int) {
    const FlowBlock& b = blocks_[bi];
    double value = 0.0;
    std::array<long, 3> cell{0, 0, 0};
    for (long k = 0; k < b.cells[2]; ++k)
      for (long j = 0; j < b.cells[1]; ++j)
        for (long i = 0; i < b.cells[0]; ++i) {
          const double r = std::abs(b.R.v[0][std::size_t(b.index(i, j, k))] / b.volume(i, j, k));
          if (!(r > value)) continue;
          value = r;
          cell = {i, j, k};
        }
    const Eigen::Vector3d x =
        mesh::cellCentre(b.grid, std::size_t(cell[0]), std::size_t(cell[1]), std::size_t(cell[2]));
    peaks[bi] = {value, double(cell[0]), double(cell[1]), double(cell[2]), x.x(), x.y(), x.z()};
  });
  threads_.ranks().shareBlocks(threads_.owner(), peaks);
  ResidualPeak peak;
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    const auto& p = peaks[bi];
    if (bi > 0 && !(p[0] > peak.value)) continue;
    peak.value = p[0];
    peak.block = bi;
    peak.cell = {long(p[1]), long(p[2]), long(p[3])};
    peak.centre = Eigen::Vector3d(p[4], p[5], p[6]);
  }
  return peak;
}

void FlowSolver::gatherState() {
  const parallel::Ranks& ranks = threads_.ranks();
  if (!ranks.distributed()) return;
  // Q and W of every cell, mu_t where the flow has a turbulence model.
  const bool mu_t = eddy_.has_value();
  const bool root = ranks.rank() == 0;
  std::vector<std::vector<double>> data(blocks_.size());
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    const FlowBlock& b = blocks_[bi];
    const bool mine = threads_.owns(bi);
    if (!root && !mine) continue;
    data[bi].assign((2 * kVars + (mu_t ? 1 : 0)) * b.size(), 0.0);
    if (!mine) continue;
    double* out = data[bi].data();
    for (const Field* f : {&b.Q, &b.W})
      for (const auto& v : f->v) out = std::copy(v.begin(), v.end(), out);
    if (mu_t) std::copy(b.mu_t.begin(), b.mu_t.end(), out);
  }
  ranks.gatherBlocks(threads_.owner(), data);
  if (!root) return;
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    if (threads_.owns(bi)) continue;
    FlowBlock& b = blocks_[bi];
    const std::size_t n = b.size();
    const double* in = data[bi].data();
    // Rank 0 holds no flow arrays of another rank's block until the first gather (BlockStorage).
    for (Field* f : {&b.Q, &b.W})
      for (auto& v : f->v) {
        v.assign(in, in + n);
        in += n;
      }
    if (mu_t) b.mu_t.assign(in, in + n);
  }
}

void FlowSolver::relax(double cfl, double omega) {
  threads_.forEach(blocks_.size(), [&](std::size_t bi, int slot) {
    FlowBlock& b = blocks_[bi];
    lusgs_[std::size_t(slot)].solve(b, cfl, omega);
    updateConserved(b, freestream_.gamma);
  });
}

double FlowSolver::iterate(double cfl, double omega) {
  evaluateResidual();
  const double norm = residualNorm();
  relax(cfl, omega);
  return norm;
}

void FlowSolver::stepExplicit(double dt) {
  if (threads_.ranks().distributed())
    throw Error("the explicit step is for one process: its blocks are not distributed");
  const double g = freestream_.gamma;
  for (int stage = 0; stage < 2; ++stage) {
    boundaries_.apply(blocks_, freestream_);
    for (FlowBlock& b : blocks_) {
      if (stage == 0) {
        conservedFromPrimitive(b, g);
        b.dQ = b.Q;  // Q^n, kept for the second stage
      }
      residual_.front().compute(b);
      if (!viscous_.empty()) viscous_.front().add(b);
      for (long k = 0; k < b.cells[2]; ++k)
        for (long j = 0; j < b.cells[1]; ++j)
          for (long i = 0; i < b.cells[0]; ++i) {
            const std::size_t m = std::size_t(b.index(i, j, k));
            const double f = dt / b.volume(i, j, k);
            for (int v = 0; v < kVars; ++v) {
              const double q1 = b.Q.v[v][m] - f * b.R.v[v][m];
              b.Q.v[v][m] = stage == 0 ? q1 : 0.5 * (b.dQ.v[v][m] + q1);
            }
          }
      primitiveFromConserved(b, g);
    }
  }
}

double FlowSolver::explicitTimeStep(double cfl) {
  if (threads_.ranks().distributed())
    throw Error("the explicit time step is for one process: its blocks are not distributed");
  boundaries_.apply(blocks_, freestream_);
  double dt = std::numeric_limits<double>::infinity();
  const double g = freestream_.gamma;
  for (const FlowBlock& b : blocks_)
    for (long k = 0; k < b.cells[2]; ++k)
      for (long j = 0; j < b.cells[1]; ++j)
        for (long i = 0; i < b.cells[0]; ++i) {
          const std::size_t m = std::size_t(b.index(i, j, k));
          const Eigen::Vector3d u(b.W.v[1][m], b.W.v[2][m], b.W.v[3][m]);
          const double a = std::sqrt(g * b.W.v[4][m] / b.W.v[0][m]);
          double sum = 0.0;
          for (int d = 0; d < 3; ++d) {
            if (b.thin[d]) continue;
            std::array<std::size_t, 3> lo{std::size_t(i), std::size_t(j), std::size_t(k)};
            std::array<std::size_t, 3> hi = lo;
            hi[d] += 1;
            for (const auto& f : {lo, hi}) {
              const Eigen::Vector3d s = b.metrics.faces[d].at(f[0], f[1], f[2]);
              sum += std::abs(u.dot(s)) + a * s.norm();
            }
          }
          dt = std::min(dt, cfl * b.volume(i, j, k) / (0.5 * sum));
        }
  return dt;
}

SteadyResult FlowSolver::solveSteady(const SteadySettings& s,
                                     const std::function<void(long, double)>& progress,
                                     const SteadyResult& from) {
  SteadyResult result;
  result.iterations = from.iterations;
  result.first = from.first;
  result.orders = from.orders;
  std::unique_ptr<Multigrid> multigrid;
  for (long it = from.iterations; it < s.iterations; ++it) {
    if (s.freeze_eddy_viscosity > 0 && it >= s.freeze_eddy_viscosity && !eddy_frozen_)
      freezeEddyViscosity(true);
    if (s.multigrid_levels > 1 && !multigrid && it >= s.multigrid_start)
      multigrid = std::make_unique<Multigrid>(*this, s.multigrid_levels, s.multigrid_damping,
                                              s.multigrid_cycle_index);
    const double ramp =
        s.ramp_iterations > 0 ? std::min(1.0, double(it) / double(s.ramp_iterations)) : 1.0;
    const double cfl = s.cfl_start * std::pow(s.cfl / s.cfl_start, ramp);
    if (freestream_.vortex.on) setCirculation(liftCirculation());
    const double r = multigrid ? multigrid->cycle(cfl, s.omega) : iterate(cfl, s.omega);
    result.residuals.push_back(r);
    result.iterations = it + 1;
    // The drop is counted from the first residual that is not zero: a viscous flow started
    // uniform has none in its density at the first iteration (no-slip acts on momentum).
    if (result.first == 0.0) result.first = r;
    result.orders = r > 0.0 && result.first > 0.0 ? std::log10(result.first / r) : 0.0;
    if (progress) progress(it + 1, r);
    if (result.first > 0.0 && result.orders >= s.residual_drop) break;
    if (result.first == 0.0 && viscous_.empty()) break;  // a uniform flow that stays uniform
    // Every rank ends after the same iteration: a request seen by any of them.
    if (s.stop && threads_.ranks().any(s.stop()) && it + 1 < s.iterations) {
      result.stopped = true;
      break;
    }
  }
  freezeEddyViscosity(false);  // time-accurate steps update it again
  return result;
}

}  // namespace gustwb::flow
