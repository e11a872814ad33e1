#include "mesh/body_outline.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "mesh/stretching.hpp"

namespace gustwb::mesh {

namespace {

std::vector<Eigen::Vector3d> normalLine(const StructuredBlock& b, std::size_t i, std::size_t k) {
  std::vector<Eigen::Vector3d> p(b.points[1]);
  for (std::size_t j = 0; j < b.points[1]; ++j) {
    const std::size_t n = b.index(i, j, k);
    p[j] = {b.x[n], b.y[n], b.z[n]};
  }
  return p;
}

std::vector<double> arcLength(const std::vector<Eigen::Vector3d>& p) {
  std::vector<double> s(p.size(), 0.0);
  for (std::size_t j = 1; j < p.size(); ++j) s[j] = s[j - 1] + (p[j] - p[j - 1]).norm();
  return s;
}

// The point at arc length t along the polyline p (arc lengths s).
Eigen::Vector3d atArc(const std::vector<Eigen::Vector3d>& p, const std::vector<double>& s,
                      double t) {
  const std::size_t j = std::clamp<std::size_t>(
      std::size_t(std::upper_bound(s.begin(), s.end(), t) - s.begin()), 1, s.size() - 1);
  const double f = std::clamp((t - s[j - 1]) / (s[j] - s[j - 1]), 0.0, 1.0);
  return p[j - 1] + f * (p[j] - p[j - 1]);
}

struct Crossing {
  bool found = false;
  double s = 0.0;      // arc length of the edge [m]
  double index = 0.0;  // the same as a fractional natural index
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

// Where the root plane's line p first leaves the body: |z_c - z_axis| = 2 R(x), by bisection on
// the segment that crosses it.
Crossing edgeCrossing(const std::vector<Eigen::Vector3d>& p, const std::vector<double>& s,
                      const BodyWrap& wrap) {
  const double z_axis = wrap.body().axisZ();
  auto g = [&](const Eigen::Vector3d& q) {
    return std::abs(q.z() - z_axis) - 2.0 * wrap.radius(q.x(), 0.0);
  };
  Crossing c;
  if (g(p[0]) >= 0.0) return c;  // the wake behind the body: no body on this line
  for (std::size_t j = 1; j < p.size(); ++j) {
    if (g(p[j]) < 0.0) continue;
    double lo = 0.0, hi = 1.0;
    for (int it = 0; it < 100; ++it) {
      const double mid = 0.5 * (lo + hi);
      (g(p[j - 1] + mid * (p[j] - p[j - 1])) < 0.0 ? lo : hi) = mid;
    }
    const double f = 0.5 * (lo + hi);
    c.found = true;
    c.s = s[j - 1] + f * (s[j] - s[j - 1]);
    c.index = double(j - 1) + f;
    c.point = p[j - 1] + f * (p[j] - p[j - 1]);
    // On the edge exactly, so that the wrap puts it on the crown.
    c.point.z() = z_axis + std::copysign(2.0 * wrap.radius(c.point.x(), 0.0), c.point.z() - z_axis);
    return c;
  }
  return c;
}

}  // namespace

std::size_t fitRootPlaneToBody(StructuredBlock& b, const BodyWrap& wrap) {
  const std::size_t ni = b.points[0], nj = b.points[1], nk = b.points[2], n = nj - 1;
  std::vector<Crossing> edge(ni);
  std::vector<double> indices;
  for (std::size_t i = 0; i < ni; ++i) {
    const std::vector<Eigen::Vector3d> p = normalLine(b, i, 0);
    edge[i] = edgeCrossing(p, arcLength(p), wrap);
    if (edge[i].found) indices.push_back(edge[i].index);
  }
  if (indices.empty()) return 0;
  std::nth_element(indices.begin(), indices.begin() + long(indices.size() / 2), indices.end());
  const std::size_t j_b =
      std::clamp<std::size_t>(std::size_t(std::lround(indices[indices.size() / 2])), 2, n - 2);

  for (std::size_t i = 0; i < ni; ++i) {
    // The root plane's new arc lengths, as fractions of the line.
    const std::vector<Eigen::Vector3d> p0 = normalLine(b, i, 0);
    const std::vector<double> s0 = arcLength(p0);
    const double s_floor = s0[j_b / 2], length = s0[n];
    const bool exact = edge[i].found && edge[i].s > s_floor;
    const double s_star = exact ? edge[i].s : s_floor;
    const std::size_t m = std::clamp<std::size_t>(
        std::size_t(std::upper_bound(s0.begin(), s0.end(), s_star) - s0.begin()), 1, n);
    const double meet = std::min(s_star / double(j_b), s0[m] - s0[m - 1]);
    const TwoSidedStretching inner =
        TwoSidedStretching::withFirstInterval((s0[1] - s0[0]) / s_star, meet / s_star, j_b);
    const TwoSidedStretching outer(meet / (length - s_star),
                                   (s0[n] - s0[n - 1]) / (length - s_star), n - j_b);
    std::vector<double> fraction(nj);
    for (std::size_t j = 0; j <= n; ++j)
      fraction[j] =
          j <= j_b
              ? s_star * inner(double(j) / double(j_b)) / length
              : (s_star + (length - s_star) * outer(double(j - j_b) / double(n - j_b))) / length;
    fraction[0] = 0.0;
    fraction[n] = 1.0;
    for (std::size_t k = 0; k < nk; ++k) {
      const double w = wrap.blend(b.y[b.index(i, 0, k)]);
      if (w == 0.0) continue;
      const std::vector<Eigen::Vector3d> p = k == 0 ? p0 : normalLine(b, i, k);
      const std::vector<double> s = k == 0 ? s0 : arcLength(p);
      for (std::size_t j = 1; j < n; ++j) {
        const Eigen::Vector3d q = exact && k == 0 && j == j_b
                                      ? edge[i].point
                                      : atArc(p, s, (1.0 - w) * s[j] + w * fraction[j] * s[n]);
        const std::size_t id = b.index(i, j, k);
        b.x[id] = q.x();
        b.y[id] = q.y();
        b.z[id] = q.z();
      }
    }
  }
  return j_b;
}

}  // namespace gustwb::mesh
