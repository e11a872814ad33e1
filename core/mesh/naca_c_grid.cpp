#include "mesh/naca_c_grid.hpp"

#include "mesh/c_grid_plane.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "gustwb/error.hpp"

namespace gustwb::mesh {

namespace {

struct Naca4 {
  double m, p, t;  // maximum camber, its position, thickness (fractions of the chord)
};

Naca4 parse(const std::string& naca) {
  if (naca.size() != 4 || naca.find_first_not_of("0123456789") != std::string::npos)
    throw Error("NACA designation '" + naca + "' is not four digits (as \"0012\" or \"2412\")");
  const Naca4 n{(naca[0] - '0') / 100.0, (naca[1] - '0') / 10.0, std::stoi(naca.substr(2)) / 100.0};
  if (n.t <= 0.0) throw Error("NACA designation '" + naca + "' has zero thickness");
  if (n.m > 0.0 && n.p <= 0.0)
    throw Error("NACA designation '" + naca + "' has camber but no position of maximum camber");
  return n;
}

}  // namespace

Eigen::Vector3d nacaSurface(const std::string& naca, double x, int side,
                            NacaTrailingEdge trailing_edge) {
  const Naca4 n = parse(naca);
  const double a4 = trailing_edge == NacaTrailingEdge::Sharp ? -0.1015 : -0.1036;
  // Beyond the sharp edge's x = 1.0089304 the polynomial turns negative (round-off at the edge).
  const double yt = std::max(0.0, 5.0 * n.t *
                                      (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x +
                                       0.2843 * x * x * x + a4 * x * x * x * x));
  double yc = 0.0, slope = 0.0;
  if (n.m > 0.0) {
    if (x < n.p) {
      yc = n.m / (n.p * n.p) * (2.0 * n.p * x - x * x);
      slope = 2.0 * n.m / (n.p * n.p) * (n.p - x);
    } else {
      yc = n.m / ((1 - n.p) * (1 - n.p)) * (1.0 - 2.0 * n.p + 2.0 * n.p * x - x * x);
      slope = 2.0 * n.m / ((1 - n.p) * (1 - n.p)) * (n.p - x);
    }
  }
  const double theta = std::atan(slope);
  return {x - side * yt * std::sin(theta), 0.0, yc + side * yt * std::cos(theta)};
}

namespace {

// The trailing edge's x [c] of the section the settings describe.
double trailingEdgeX(const NacaCGridSettings& s) {
  return !s.section && s.trailing_edge == NacaTrailingEdge::Sharp ? kSharpTrailingEdgeX : 1.0;
}

}  // namespace

std::vector<Eigen::Vector3d> nacaCGridSection(const NacaCGridSettings& s) {
  if (!s.section) parse(s.naca);
  const std::size_t nj = s.points_around, nw = s.points_wake;
  if (nj % 2 == 0)
    throw Error(
        fmt::format("points_around = {} must be odd (the leading edge is a grid point)", nj));
  if (2 * (nw - 1) + 9 > nj)
    throw Error(
        fmt::format("points_around = {} leaves too few points on the section after two "
                    "wake cuts of {} points",
                    nj, nw));
  const std::size_t n_section = nj - 2 * (nw - 1);  // odd: both trailing edges and the leading edge
  const std::size_t half = (n_section - 1) / 2;     // intervals on each side
  const double te = trailingEdgeX(s);
  // Cosine spacing in x, lower side from the trailing edge to the leading edge, then the upper
  // side back.
  std::vector<Eigen::Vector3d> section(n_section);
  for (std::size_t m = 0; m < n_section; ++m) {
    const bool lower = m < half;
    const double u = lower ? double(half - m) / double(half) : double(m - half) / double(half);
    const double x = 0.5 * (1.0 - std::cos(std::numbers::pi * u));
    section[m] =
        m == half ? Eigen::Vector3d::Zero()
        : s.section
            ? s.section->surface(x, lower ? -1 : 1)
            : Eigen::Vector3d(nacaSurface(s.naca, te * x, lower ? -1 : 1, s.trailing_edge) / te);
  }
  section.front() = section.back() = Eigen::Vector3d(1.0, 0.0, 0.0);
  return section;
}

double largestNormalTurn(const std::vector<Eigen::Vector3d>& section) {
  double largest = 0.0, previous = 0.0;
  for (std::size_t m = 1; m + 1 < section.size(); ++m) {
    const Eigen::Vector3d t = section[m + 1] - section[m - 1];
    const double angle = std::atan2(t.x(), -t.z());  // of the normal (-t_z, t_x) in x-z
    if (m > 1) largest = std::max(largest, std::abs(std::remainder(angle - previous, 2 * M_PI)));
    previous = angle;
  }
  return largest;
}

StructuredBlock nacaCGrid(const NacaCGridSettings& settings) {
  // The plane is built in the section's own chord (trailing edge at x = 1) and scaled by its
  // length te [c] at the end; lengths given in reference chords are divided by it here.
  const double te = trailingEdgeX(settings);
  NacaCGridSettings s = settings;
  s.far_field /= te;
  s.wall_spacing /= te;
  if (s.orthogonal_wall > 0.0) s.orthogonal_wall /= te;
  const std::size_t nj = s.points_around, nk = s.points_normal;
  const CGridPlane plane = cGridPlane(nacaCGridSection(s), s);

  StructuredBlock b;
  b.name = s.section ? s.section->name() : "naca" + s.naca;
  b.resize(2, nj, nk);
  for (std::size_t k = 0; k < nk; ++k)
    for (std::size_t j = 0; j < nj; ++j)
      for (std::size_t i = 0; i < 2; ++i) {
        const Eigen::Vector3d& x = plane.at(j, k);
        const std::size_t n = b.index(i, j, k);
        b.x[n] = te * x.x();
        b.y[n] = -double(i);
        b.z[n] = te * x.z();
      }
  return b;
}

FaceKinds nacaCGridBoundaries() {
  return {{"kmin", BoundaryKind::SlipWall},
          {"kmax", BoundaryKind::FarField},
          {"jmin", BoundaryKind::FarField},
          {"jmax", BoundaryKind::FarField}};
}

}  // namespace gustwb::mesh
