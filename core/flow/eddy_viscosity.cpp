#include "flow/eddy_viscosity.hpp"

#include "mesh/metrics.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace gustwb::flow {

void EddyViscosity::update(std::vector<FlowBlock>& blocks, const Boundaries& boundaries,
                           const parallel::BlockThreads& threads) {
  const double T_of = settings_.gamma * settings_.mach * settings_.mach;
  scratch_.resize(std::size_t(threads.threads()));
  if (geometry_.size() != blocks.size()) geometry_.assign(blocks.size(), Lines{});
  threads.forEach(blocks.size(), [&](std::size_t bi, int slot) {
    FlowBlock& b = blocks[bi];
    b.mu_t.assign(b.size(), 0.0);
    const int d = b.viscous_direction;
    if (d < 0) return;
    std::vector<double>& mu_laminar = scratch_[std::size_t(slot)].mu_laminar;
    std::vector<double>& vorticity = scratch_[std::size_t(slot)].vorticity;
    std::vector<double>& speed = scratch_[std::size_t(slot)].speed;
    const auto& faces = boundaries.faces()[bi];
    auto holdsWalls = [&](int face) {
      for (BoundaryKind k : faces[std::size_t(face)].kind)
        if (k == BoundaryKind::SlipWall) return true;
      return false;
    };
    const bool low = holdsWalls(2 * d), high = holdsWalls(2 * d + 1);
    if (!low && !high) return;
    const std::size_t n = b.size();
    mu_laminar.assign(n, 1.0);
    vorticity.assign(n, 0.0);
    speed.assign(n, 0.0);
    const auto& W = b.W.v;
    // Per cell: laminar viscosity, speed, |curl u| (Green-Gauss: curl u = sum_f S_f x u_f / V).
    for (long k = 0; k < b.cells[2]; ++k)
      for (long j = 0; j < b.cells[1]; ++j)
        for (long i = 0; i < b.cells[0]; ++i) {
          const std::size_t m = std::size_t(b.index(i, j, k));
          mu_laminar[m] = sutherlandViscosity(T_of * W[4][m] / W[0][m], settings_.sutherland);
          speed[m] = std::sqrt(W[1][m] * W[1][m] + W[2][m] * W[2][m] + W[3][m] * W[3][m]);
          Eigen::Vector3d curl = Eigen::Vector3d::Zero();
          const std::array<long, 3> ijk{i, j, k};
          for (int e = 0; e < 3; ++e) {
            if (b.thin[e]) continue;
            for (int side = 0; side < 2; ++side) {
              std::array<std::size_t, 3> f{std::size_t(i), std::size_t(j), std::size_t(k)};
              f[std::size_t(e)] += std::size_t(side);
              const Eigen::Vector3d S =
                  b.metrics.faces[e].at(f[0], f[1], f[2]) * (side ? 1.0 : -1.0);
              const long other = b.index(ijk[0], ijk[1], ijk[2]) + (side ? 1 : -1) * b.stride[e];
              const Eigen::Vector3d u(0.5 * (W[1][m] + W[1][std::size_t(other)]),
                                      0.5 * (W[2][m] + W[2][std::size_t(other)]),
                                      0.5 * (W[3][m] + W[3][std::size_t(other)]));
              curl += S.cross(u);
            }
          }
          vorticity[m] = curl.norm() / b.volume(i, j, k);
        }
    // The lines, and the distance of their cells from where they start (once a grid).
    Lines& g = geometry_[bi];
    const bool build = g.metrics_id != b.metrics.id;
    if (build) {
      g.metrics_id = b.metrics.id;
      g.lines.clear();
      g.distance.assign(n, 1.0);
    }
    for (int face : {2 * d, 2 * d + 1}) {
      if (!build) break;  // already known for this grid
      if (!(face == 2 * d ? low : high)) continue;
      const FaceBoundary& fb = faces[std::size_t(face)];
      const long count = (low && high) ? b.cells[d] / 2 : b.cells[d];
      for (long c = 0; c < fb.extent[1]; ++c)
        for (long a = 0; a < fb.extent[0]; ++a) {
          const BoundaryKind kind = fb.kind[std::size_t(a + fb.extent[0] * c)];
          if (kind != BoundaryKind::SlipWall && kind != BoundaryKind::Interface) continue;
          const auto first = faceCell(b, face, a, c, 1);
          const long start = b.index(first[0], first[1], first[2]);
          const long stride = (face % 2 == 0 ? 1 : -1) * b.stride[d];
          const Eigen::Vector3d wall = boundaryFaceCentre(b, face, a, c);
          for (long s = 0; s < count; ++s) {
            std::array<long, 3> cell = first;
            cell[std::size_t(d)] += (face % 2 == 0 ? s : -s);
            g.distance[std::size_t(start + s * stride)] =
                (mesh::cellCentre(b.grid, std::size_t(cell[0]), std::size_t(cell[1]),
                                  std::size_t(cell[2])) -
                 wall)
                    .norm();
          }
          g.lines.push_back(
              {std::size_t(start), stride, std::size_t(count), kind == BoundaryKind::Interface});
        }
    }
    TurbulenceInput in;
    in.cells = n;
    in.density = W[0].data();
    in.mu_laminar = mu_laminar.data();
    in.vorticity = vorticity.data();
    in.speed = speed.data();
    in.wall_distance = g.distance.data();
    in.lines = g.lines;
    in.reynolds = settings_.reynolds;
    model_.eddyViscosity(in, b.mu_t);
  });
  // Across a wake cut (or any interface) the viscous flux averages the two sides' mu_t: the
  // halo cells carry the neighbour's (zero there, the cut's faces took half the wake's).
  boundaries.exchange(blocks, &FlowBlock::mu_t);
}

}  // namespace gustwb::flow
