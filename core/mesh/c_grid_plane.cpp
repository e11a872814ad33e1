#include "mesh/c_grid_plane.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "gustwb/error.hpp"
#include "mesh/stretching.hpp"

namespace gustwb::mesh {

CGridPlane cGridPlane(const std::vector<Eigen::Vector3d>& section, const CGridPlaneSettings& s,
                      const std::vector<double>& far_field_ends,
                      const std::vector<Eigen::Vector3d>& normals_of) {
  const std::size_t n_section = section.size(), nw = s.points_wake, nk = s.points_normal;
  if (n_section % 2 == 0 || n_section < 9)
    throw Error(fmt::format("a C-grid section needs an odd number of points, at least 9, found {}",
                            n_section));
  const std::size_t nj = n_section + 2 * (nw - 1);
  if (!far_field_ends.empty() && far_field_ends.size() != nj)
    throw Error(fmt::format("far-field line ends for {} points given to a C of {}",
                            far_field_ends.size(), nj));
  if (!normals_of.empty() && normals_of.size() != n_section)
    throw Error(fmt::format("the normals of a section of {} points given to one of {}",
                            normals_of.size(), n_section));
  const std::size_t half = (n_section - 1) / 2;  // intervals on each side
  std::vector<Eigen::Vector3d> inner(nj);
  std::copy(section.begin(), section.end(), inner.begin() + std::ptrdiff_t(nw - 1));
  inner[nw - 1] = inner[nw - 1 + n_section - 1] = Eigen::Vector3d(1.0, 0.0, 0.0);
  // The far field's semicircle and the outflow plane (c_grid_plane.hpp: by default about
  // mid-chord, radius far_field + 1/2, the outflow far_field behind the trailing edge).
  const double R = s.radius > 0.0 ? s.radius : s.far_field + 0.5;
  const double cx = s.radius > 0.0 ? s.centre_x : 0.5;
  const double x_out = s.outflow_x > 0.0 ? s.outflow_x : 1.0 + s.far_field;
  const double wake_length = s.outflow_x > 0.0 ? s.outflow_x - 1.0 : s.far_field;
  // The wake cuts: geometric growth from the section's trailing-edge spacing to the outflow.
  const double ds = (inner[nw] - inner[nw - 1]).norm();
  double ratio = 1.0;
  {
    double lo = 1.0 + 1e-12, hi = 10.0;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      const double length = ds * (std::pow(mid, double(nw - 1)) - 1.0) / (mid - 1.0);
      (length < wake_length ? lo : hi) = mid;
    }
    ratio = 0.5 * (lo + hi);
  }
  double x = 1.0, step = ds;
  for (std::size_t w = 1; w < nw; ++w) {
    x += step;
    step *= ratio;
    const double xw = w + 1 == nw ? x_out : x;
    inner[nw - 1 - w] = Eigen::Vector3d(xw, 0.0, 0.0);
    inner[nw - 1 + n_section - 1 + w] = Eigen::Vector3d(xw, 0.0, 0.0);
  }

  // The wall's outward normal at every point of the C (the wake cuts' and the trailing edges'
  // are vertical: down on the lower side, up on the upper).
  std::vector<Eigen::Vector3d> normal(nj);
  for (std::size_t j = 0; j < nj; ++j) {
    if (j <= nw - 1 || j >= nw - 1 + n_section - 1) {
      normal[j] = Eigen::Vector3d(0.0, 0.0, j <= nw - 1 ? -1.0 : 1.0);
      continue;
    }
    // Along the C, lower TE to upper TE: of this section, or of the one given for its normals.
    const std::size_t m = j - (nw - 1);
    const Eigen::Vector3d t = normals_of.empty()
                                  ? Eigen::Vector3d(inner[j + 1] - inner[j - 1])
                                  : Eigen::Vector3d(normals_of[m + 1] - normals_of[m - 1]);
    // A section of no thickness has no tangent at its leading edge: the normal points forward.
    normal[j] = t.norm() > 0.0 ? Eigen::Vector3d(-t.z(), 0.0, t.x()).normalized()
                               : Eigen::Vector3d(-1.0, 0.0, 0.0);
  }

  // The far field: lines z = -+R along the wake cuts, the semicircle of radius R about
  // mid-chord along the section, where a section point's line ends at the angle
  // phi = -pi/2 - pi g, g from 0 (lower trailing edge) to 1 (upper). Evenly by index
  // (far_field_follow = 0) the lines from the front tenth of the chord run to the far field
  // ahead of the section, 56 deg off the wall normal at 10 % chord and 47 deg at mid-chord.
  // With far_field_follow = 1 g follows the direction of the wall normal on each side: its turn
  // from the leading edge's, made non-decreasing (a concave stretch, as the RAE 2822's lower side
  // near its trailing edge, turns its normals back), taken as it is up to 90 % of the quarter
  // circle and the rest of the side's sweep compressed into the last tenth (a trailing edge's
  // normal leans aft of the wake lines' vertical), blended with a twentieth of the even fraction
  // so that no two lines end at one point. In between, a blend of the two.
  const std::size_t j_le = nw - 1 + half;
  std::vector<double> g(nj, 0.0);
  for (int side : {-1, 1}) {
    // Down each side from the leading edge: the normal's angle turned from the leading edge's,
    // non-decreasing.
    std::vector<double> turn(half + 1, 0.0);
    const double phi_le = std::atan2(normal[j_le].z(), normal[j_le].x());
    for (std::size_t q = 1; q <= half; ++q) {
      const std::size_t j = side < 0 ? j_le - q : j_le + q;
      const Eigen::Vector3d& n = normal[j];
      double a = std::atan2(n.z(), n.x()) - phi_le;  // the turn, wrapped into (-pi, pi]
      a = std::remainder(a, 2.0 * std::numbers::pi);
      turn[q] = std::max(turn[q - 1], std::abs(a));
    }
    const double quarter = 0.5 * std::numbers::pi, sweep = std::max(turn[half], 1e-12);
    const double knee = std::min(0.9 * quarter, sweep);
    for (std::size_t q = 0; q <= half; ++q) {
      const std::size_t j = side < 0 ? j_le - q : j_le + q;
      const double A = turn[q];
      const double B = sweep <= quarter ? A * quarter / sweep
                       : A <= knee      ? A
                                        : knee + (A - knee) * (quarter - knee) / (sweep - knee);
      const double uniform = double(q) / double(half);
      const double follow = 0.5 + 0.5 * side * (0.95 * B / quarter + 0.05 * uniform);
      const double even = double(j - (nw - 1)) / double(n_section - 1);
      g[j] = s.far_field_follow * follow + (1.0 - s.far_field_follow) * even;
    }
  }
  if (!far_field_ends.empty()) g = far_field_ends;
  std::vector<Eigen::Vector3d> outer(nj);
  for (std::size_t j = 0; j < nj; ++j) {
    if (j < nw - 1 || j > nw - 1 + n_section - 1) {
      const bool lower = j < nw - 1;
      const double fraction = (inner[j].x() - 1.0) / wake_length;  // 0 at the trailing edge
      outer[j] = Eigen::Vector3d(cx + (x_out - cx) * fraction, 0.0, lower ? -R : R);
    } else {
      const double phi = -0.5 * std::numbers::pi - std::numbers::pi * g[j];
      outer[j] = Eigen::Vector3d(cx + R * std::cos(phi), 0.0, R * std::sin(phi));
    }
  }

  // At the trailing edge the normal turns from the surface's to the wake's, and the cosine
  // spacing puts the lines there 1e-4 c apart: lines that left along the normals would cross.
  // So the orthogonal start fades out over the last tenth of the chord (straight lines there).
  std::vector<double> taper(nj, 0.0);
  for (std::size_t j = nw; j + 1 < nw - 1 + n_section; ++j) {
    const double u = std::clamp((1.0 - inner[j].x()) / 0.1, 0.0, 1.0);
    taper[j] = u * u * (3.0 - 2.0 * u);
  }

  CGridPlane plane;
  plane.nj = nj;
  plane.nk = nk;
  plane.x.resize(nj * nk);
  plane.g = g;
  for (std::size_t j = 0; j < nj; ++j) {
    const double length = (outer[j] - inner[j]).norm();
    const bool wake = j < nw - 1 || j > nw - 1 + n_section - 1;
    double spacing =
        wake ? s.wall_spacing * std::pow(s.wake_spacing_ratio, (inner[j].x() - 1.0) / wake_length)
             : s.wall_spacing;
    if (wake && s.wake_aspect_ratio > 0.0) {
      // The cut's cell length at j: the mean of its intervals along the cut (one at the ends).
      const double before = j > 0 ? (inner[j] - inner[j - 1]).norm() : 0.0;
      const double after = j + 1 < nj ? (inner[j + 1] - inner[j]).norm() : 0.0;
      const double dx = j > 0 && j + 1 < nj ? 0.5 * (before + after) : before + after;
      spacing = std::max(spacing, std::min(dx / s.wake_aspect_ratio, 0.25 * length));
    }
    const double delta = tanhDelta(spacing / length, nk - 1);
    for (std::size_t k = 0; k < nk; ++k) {
      const double xi = k == 0        ? 0.0
                        : k + 1 == nk ? 1.0
                                      : tanhFraction(delta, double(k) / double(nk - 1));
      // Along the normal first, then onto the straight line (a smoothstep blend over the
      // first orthogonal_wall of the line's length).
      const double reach = s.orthogonal_wall * taper[j] / length;
      const double u = reach > 0.0 ? std::min(1.0, xi / reach) : 1.0;
      const double blend = u * u * (3.0 - 2.0 * u);
      const Eigen::Vector3d direction =
          (1.0 - blend) * normal[j] + blend * (outer[j] - inner[j]) / length;
      const Eigen::Vector3d p = inner[j] + xi * length * direction;
      plane.x[j + nj * k] = p;
    }
  }
  return plane;
}

}  // namespace gustwb::mesh
