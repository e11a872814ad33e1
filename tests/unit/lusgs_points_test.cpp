// LU-SGS's point sweeps on a 3D block (flow/lusgs.hpp): in whatever order the lines are swept,
// the forward sweep must solve (D + L) dQ* = -R and the backward one (D + U) dQ = D dQ*, L and U
// the couplings to the lower and upper neighbours, K_ij = 1/2 (A_j(S_ij) - lambda_ij I), A the
// flux Jacobian and lambda the face's spectral radius from its two cells' mean, both computed
// here. So with y = dQ + D^-1 U dQ (the forward sweep's dQ*), D y + L y + R must vanish to
// round-off at every cell: a line swept before a line it needs would leave it by the size of R
// (a trial order that swept two lines at once, one of them too early, left 0.79 of max |R|).
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "flow/flux_jacobian.hpp"
#include "flow/lusgs.hpp"

namespace gustwb::flow {
namespace {

constexpr double kGamma = 1.4;

// 7 x 6 x 5 cells, sheared and bent, so that every face has its own area vector.
mesh::StructuredBlock skewedBox() {
  mesh::StructuredBlock g;
  g.name = "box";
  g.resize(8, 7, 6);
  for (std::size_t k = 0; k < 6; ++k)
    for (std::size_t j = 0; j < 7; ++j)
      for (std::size_t i = 0; i < 8; ++i) {
        const double x = double(i), y = double(j), z = double(k);
        const std::size_t p = g.index(i, j, k);
        g.x[p] = x + 0.2 * y + 0.03 * z * z;
        g.y[p] = y + 0.1 * std::sin(x + z);
        g.z[p] = z + 0.15 * x - 0.02 * y * y;
      }
  return g;
}

TEST(LuSgsPoints, TheSweepsSolveTheFactoredSystemIn3D) {
  FlowBlock b = makeFlowBlock(skewedBox());
  ASSERT_FALSE(b.thin[0] || b.thin[1] || b.thin[2]);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  for (long k = -2; k < b.cells[2] + 2; ++k)
    for (long j = -2; j < b.cells[1] + 2; ++j)
      for (long i = -2; i < b.cells[0] + 2; ++i) {
        const std::size_t m = std::size_t(b.index(i, j, k));
        const double s = 0.1 * double(i) - 0.07 * double(j) + 0.05 * double(k);
        b.W.v[0][m] = 1.0 + 0.3 * s;
        b.W.v[1][m] = 0.8 - 0.5 * s;
        b.W.v[2][m] = 0.1 * std::cos(4.0 * s);
        b.W.v[3][m] = 0.2 * std::sin(3.0 * s);
        b.W.v[4][m] = 1.0 / (kGamma * 0.7 * 0.7) * (1.0 + 0.4 * s);
      }
  conservedFromPrimitive(b, kGamma);
  for (auto& v : b.R.v)
    for (double& x : v) x = r(random);
  LuSgs lusgs(kGamma);
  lusgs.solve(b, 20.0, 1.0);

  auto state = [&](std::size_t m) {
    return JacobianState{b.W.v[0][m], b.W.v[1][m], b.W.v[2][m],
                         b.W.v[3][m], b.W.v[4][m], b.Q.v[4][m]};
  };
  // K_ij of cell (i, j, k)'s neighbour one cell along direction d, on the side `side` (-1 below,
  // +1 above).
  auto coupling = [&](const std::array<long, 3>& c, int d, int side) {
    std::array<long, 3> n = c;
    n[std::size_t(d)] += side;
    const std::size_t mi = std::size_t(b.index(c[0], c[1], c[2]));
    const std::size_t mj = std::size_t(b.index(n[0], n[1], n[2]));
    std::array<std::size_t, 3> f{std::size_t(c[0]), std::size_t(c[1]), std::size_t(c[2])};
    if (side > 0) f[std::size_t(d)] += 1;
    const Eigen::Vector3d S = b.metrics.faces[std::size_t(d)].at(f[0], f[1], f[2]);
    const JacobianState si = state(mi), sj = state(mj);
    const double a_f =
        0.5 * (std::sqrt(kGamma * si.p / si.rho) + std::sqrt(kGamma * sj.p / sj.rho));
    const Eigen::Vector3d u_f(0.5 * (si.u + sj.u), 0.5 * (si.v + sj.v), 0.5 * (si.w + sj.w));
    const double lambda = std::abs(u_f.dot(S)) + a_f * S.norm();
    Eigen::Matrix<double, 5, 5> K =
        0.5 * fluxJacobian(sj, side * S.x(), side * S.y(), side * S.z(), kGamma);
    K.diagonal().array() -= 0.5 * lambda;
    return std::pair{K, mj};
  };
  auto vector = [&](const std::array<std::vector<double>, 5>& field, std::size_t m) {
    Eigen::Matrix<double, 5, 1> x;
    for (int v = 0; v < 5; ++v) x(v) = field[std::size_t(v)][m];
    return x;
  };
  auto inside = [&](const std::array<long, 3>& c, int d, int side) {
    const long n = c[std::size_t(d)] + side;
    return n >= 0 && n < b.cells[std::size_t(d)];
  };
  auto forEachCell = [&](auto&& f) {
    for (long k = 0; k < b.cells[2]; ++k)
      for (long j = 0; j < b.cells[1]; ++j)
        for (long i = 0; i < b.cells[0]; ++i) f(std::array<long, 3>{i, j, k});
  };
  // y = dQ + D^-1 U dQ, in a field of its own.
  std::array<std::vector<double>, 5> y;
  for (auto& v : y) v.assign(b.size(), 0.0);
  forEachCell([&](const std::array<long, 3>& c) {
    const std::size_t m = std::size_t(b.index(c[0], c[1], c[2]));
    Eigen::Matrix<double, 5, 1> Ux = Eigen::Matrix<double, 5, 1>::Zero();
    for (int d = 0; d < 3; ++d)
      if (inside(c, d, 1)) {
        const auto [K, mj] = coupling(c, d, 1);
        Ux += K * vector(b.dQ.v, mj);
      }
    const Eigen::Matrix<double, 5, 1> yi = vector(b.dQ.v, m) + Ux / b.diagonal[m];
    for (int v = 0; v < 5; ++v) y[std::size_t(v)][m] = yi(v);
  });
  double worst = 0.0, scale = 0.0;
  forEachCell([&](const std::array<long, 3>& c) {
    const std::size_t m = std::size_t(b.index(c[0], c[1], c[2]));
    Eigen::Matrix<double, 5, 1> sum = b.diagonal[m] * vector(y, m) + vector(b.R.v, m);
    for (int d = 0; d < 3; ++d)
      if (inside(c, d, -1)) {
        const auto [K, mj] = coupling(c, d, -1);
        sum += K * vector(y, mj);
      }
    worst = std::max(worst, sum.cwiseAbs().maxCoeff());
    scale = std::max(scale, vector(b.R.v, m).cwiseAbs().maxCoeff());
  });
  // R is of order 1 and each cell's equation a few dozen terms of it: round-off is 1e-15.
  EXPECT_LT(worst, 1e-12 * scale);
  EXPECT_GT(scale, 0.5);
}

}  // namespace
}  // namespace gustwb::flow
