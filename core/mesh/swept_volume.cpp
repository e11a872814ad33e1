#include "mesh/swept_volume.hpp"

#include <Eigen/Geometry>

namespace gustwb::mesh {

namespace {

using Vec = Eigen::Vector3d;

// xbar . S of the quadrilateral p1 p2 p3 p4, relative to the origin o (the same o for every face
// of one closed surface: the sum is then independent of o, and o near the face keeps round-off
// small).
// (Forced inline into swept, it spilled to the stack: the grid's swept volumes took 1.8 times
// as long. Left to the compiler.)
double fluxOfPosition(const Vec& o, const Vec& p1, const Vec& p2, const Vec& p3, const Vec& p4) {
  const Vec s = 0.5 * (p3 - p1).cross(p4 - p2);
  return (0.25 * (p1 + p2 + p3 + p4) - o).dot(s);
}

// The volume swept by the face a1 a2 a3 a4 (ordered so that its area vector is the face's)
// moving to b1 b2 b3 b4.
double swept(const std::array<Vec, 4>& a, const std::array<Vec, 4>& b) {
  const Vec& o = a[0];
  double v = fluxOfPosition(o, b[0], b[1], b[2], b[3]) - fluxOfPosition(o, a[0], a[1], a[2], a[3]);
  for (int m = 0; m < 4; ++m) {
    const int n = (m + 1) % 4;
    v += fluxOfPosition(o, a[m], a[n], b[n], b[m]);  // the side swept by edge m -> n, outward
  }
  return v / 3.0;
}

}  // namespace

std::array<std::vector<double>, 3> sweptVolumes(const StructuredBlock& from,
                                                const StructuredBlock& to,
                                                std::array<bool, 3> skip) {
  const auto [ni, nj, nk] = from.points;
  std::array<std::vector<double>, 3> out;
  out[0].resize(ni * (nj - 1) * (nk - 1));
  out[1].resize((ni - 1) * nj * (nk - 1));
  out[2].resize((ni - 1) * (nj - 1) * nk);
  // A skipped direction's loop runs over no faces (its zeros are resize's).
  const std::size_t ni0 = skip[0] ? 0 : ni, nj1 = skip[1] ? 0 : nj, nk2 = skip[2] ? 0 : nk;
  auto corners = [](const StructuredBlock& g, std::array<std::array<std::size_t, 3>, 4> c) {
    std::array<Vec, 4> p;
    for (int m = 0; m < 4; ++m) p[m] = g.point(c[m][0], c[m][1], c[m][2]);
    return p;
  };
  auto face = [&](const std::array<std::array<std::size_t, 3>, 4>& c) {
    return swept(corners(from, c), corners(to, c));
  };
  // Corner orders as in computeMetrics, so that each swept volume is signed along that face's S.
  for (std::size_t k = 0; k < nk - 1; ++k)
    for (std::size_t j = 0; j < nj - 1; ++j)
      for (std::size_t i = 0; i < ni0; ++i)
        out[0][i + ni * (j + (nj - 1) * k)] =
            face({{{i, j, k}, {i, j + 1, k}, {i, j + 1, k + 1}, {i, j, k + 1}}});
  for (std::size_t k = 0; k < nk - 1; ++k)
    for (std::size_t j = 0; j < nj1; ++j)
      for (std::size_t i = 0; i < ni - 1; ++i)
        out[1][i + (ni - 1) * (j + nj * k)] =
            face({{{i, j, k}, {i, j, k + 1}, {i + 1, j, k + 1}, {i + 1, j, k}}});
  for (std::size_t k = 0; k < nk2; ++k)
    for (std::size_t j = 0; j < nj - 1; ++j)
      for (std::size_t i = 0; i < ni - 1; ++i)
        out[2][i + (ni - 1) * (j + (nj - 1) * k)] =
            face({{{i, j, k}, {i + 1, j, k}, {i + 1, j + 1, k}, {i, j + 1, k}}});
  return out;
}

}  // namespace gustwb::mesh
