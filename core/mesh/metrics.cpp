#include "mesh/metrics.hpp"

#include <atomic>
#include <cmath>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include "gustwb/error.hpp"

namespace gustwb::mesh {

namespace {

// (p3 - p1) x (p4 - p2) / 2 for the quadrilateral p1 p2 p3 p4.
Eigen::Vector3d quadArea(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                         const Eigen::Vector3d& p3, const Eigen::Vector3d& p4) {
  return 0.5 * (p3 - p1).cross(p4 - p2);
}

void store(FaceVectors& f, std::size_t n, const Eigen::Vector3d& s) {
  f.x[n] = s.x();
  f.y[n] = s.y();
  f.z[n] = s.z();
}

}  // namespace

BlockMetrics computeMetrics(const StructuredBlock& b) {
  const auto [ni, nj, nk] = b.points;
  if (ni < 2 || nj < 2 || nk < 2)
    throw Error(
        fmt::format("grid block '{}' has {} x {} x {} points: at least 2 in every "
                    "direction are needed to make cells",
                    b.name, ni, nj, nk));
  static std::atomic<std::uint64_t> next_id{1};
  BlockMetrics m;
  m.id = next_id++;
  m.cells = {ni - 1, nj - 1, nk - 1};
  const std::array<std::array<std::size_t, 3>, 3> counts = {
      {{ni, nj - 1, nk - 1}, {ni - 1, nj, nk - 1}, {ni - 1, nj - 1, nk}}};
  for (int d = 0; d < 3; ++d) {
    FaceVectors& f = m.faces[d];
    f.count = counts[d];
    const std::size_t n = f.count[0] * f.count[1] * f.count[2];
    f.x.resize(n);
    f.y.resize(n);
    f.z.resize(n);
  }
  auto p = [&](std::size_t i, std::size_t j, std::size_t k) { return b.point(i, j, k); };
  for (std::size_t k = 0; k < nk - 1; ++k)
    for (std::size_t j = 0; j < nj - 1; ++j)
      for (std::size_t i = 0; i < ni; ++i)
        store(m.faces[0], m.faces[0].index(i, j, k),
              quadArea(p(i, j, k), p(i, j + 1, k), p(i, j + 1, k + 1), p(i, j, k + 1)));
  for (std::size_t k = 0; k < nk - 1; ++k)
    for (std::size_t j = 0; j < nj; ++j)
      for (std::size_t i = 0; i < ni - 1; ++i)
        store(m.faces[1], m.faces[1].index(i, j, k),
              quadArea(p(i, j, k), p(i, j, k + 1), p(i + 1, j, k + 1), p(i + 1, j, k)));
  for (std::size_t k = 0; k < nk; ++k)
    for (std::size_t j = 0; j < nj - 1; ++j)
      for (std::size_t i = 0; i < ni - 1; ++i)
        store(m.faces[2], m.faces[2].index(i, j, k),
              quadArea(p(i, j, k), p(i + 1, j, k), p(i + 1, j + 1, k), p(i, j + 1, k)));

  for (FaceVectors& f : m.faces) {
    f.area.resize(f.x.size());
    for (std::size_t n = 0; n < f.x.size(); ++n)
      f.area[n] = std::sqrt(f.x[n] * f.x[n] + f.y[n] * f.y[n] + f.z[n] * f.z[n]);
  }

  m.volume.resize(m.cells[0] * m.cells[1] * m.cells[2]);
  for (std::size_t k = 0; k < nk - 1; ++k)
    for (std::size_t j = 0; j < nj - 1; ++j)
      for (std::size_t i = 0; i < ni - 1; ++i) {
        // Face centres relative to the cell's first corner: the sum does not depend on the
        // origin (the faces close), and a local one keeps round-off far from (0, 0, 0) small.
        const Eigen::Vector3d o = p(i, j, k);
        auto centre = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b2,
                          const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
          return Eigen::Vector3d(0.25 * (a + b2 + c + d) - o);
        };
        // Outward faces: +i, -i, +j, -j, +k, -k with their corner means.
        double v = 0.0;
        v += centre(p(i + 1, j, k), p(i + 1, j + 1, k), p(i + 1, j + 1, k + 1), p(i + 1, j, k + 1))
                 .dot(m.faces[0].at(i + 1, j, k));
        v -= centre(p(i, j, k), p(i, j + 1, k), p(i, j + 1, k + 1), p(i, j, k + 1))
                 .dot(m.faces[0].at(i, j, k));
        v += centre(p(i, j + 1, k), p(i, j + 1, k + 1), p(i + 1, j + 1, k + 1), p(i + 1, j + 1, k))
                 .dot(m.faces[1].at(i, j + 1, k));
        v -= centre(p(i, j, k), p(i, j, k + 1), p(i + 1, j, k + 1), p(i + 1, j, k))
                 .dot(m.faces[1].at(i, j, k));
        v += centre(p(i, j, k + 1), p(i + 1, j, k + 1), p(i + 1, j + 1, k + 1), p(i, j + 1, k + 1))
                 .dot(m.faces[2].at(i, j, k + 1));
        v -= centre(p(i, j, k), p(i + 1, j, k), p(i + 1, j + 1, k), p(i, j + 1, k))
                 .dot(m.faces[2].at(i, j, k));
        v /= 3.0;
        if (!(v > 0.0))
          throw Error(
              fmt::format("grid block '{}': cell ({}, {}, {}) has volume {:.3e} c^3: the "
                          "grid is folded or left-handed there (i, j, k 1-based)",
                          b.name, i + 1, j + 1, k + 1, v));
        m.volume[m.cell(i, j, k)] = v;
      }
  return m;
}

Eigen::Vector3d faceCentre(const StructuredBlock& block, int d, std::size_t i, std::size_t j,
                           std::size_t k) {
  const std::array<int, 2> t{(d + 1) % 3, (d + 2) % 3};
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t da = 0; da < 2; ++da)
    for (std::size_t dc = 0; dc < 2; ++dc) {
      std::array<std::size_t, 3> p{i, j, k};
      p[t[0]] += da;
      p[t[1]] += dc;
      sum += block.point(p[0], p[1], p[2]);
    }
  return 0.25 * sum;
}

Eigen::Vector3d cellCentre(const StructuredBlock& block, std::size_t i, std::size_t j,
                           std::size_t k) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t a = 0; a < 2; ++a)
    for (std::size_t e = 0; e < 2; ++e)
      for (std::size_t f = 0; f < 2; ++f) sum += block.point(i + a, j + e, k + f);
  return sum / 8.0;
}

}  // namespace gustwb::mesh
