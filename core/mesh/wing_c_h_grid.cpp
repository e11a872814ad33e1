#include "mesh/wing_c_h_grid.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "geometry/body_surface.hpp"
#include "geometry/wing_surface.hpp"
#include "gustwb/error.hpp"
#include "mesh/body_outline.hpp"
#include "mesh/body_wrap.hpp"
#include "mesh/c_grid_plane.hpp"
#include "mesh/stretching.hpp"

namespace gustwb::mesh {

namespace {

// Span positions of the planes [m]: root to tip clustered at the tip, then on to the far field
// growing from the tip's spacing.
std::vector<double> spanPlanes(double y_root, double y_tip, double far, std::size_t n_wing,
                               std::size_t n_beyond, double tip_fraction) {
  const double span = y_tip - y_root;
  const double tip_spacing = tip_fraction * span / double(n_wing);
  std::vector<double> y;
  const double delta_wing = tanhDelta(tip_spacing / span, n_wing);
  for (std::size_t k = 0; k <= n_wing; ++k) {
    const double eta = double(n_wing - k) / double(n_wing);
    y.push_back(k == n_wing ? y_tip : y_tip - span * tanhFraction(delta_wing, eta));
  }
  const double delta_out = tanhDelta(tip_spacing / far, n_beyond);
  for (std::size_t k = 1; k <= n_beyond; ++k)
    y.push_back(k == n_beyond
                    ? y_tip + far
                    : y_tip + far * tanhFraction(delta_out, double(k) / double(n_beyond)));
  return y;
}

// The computational point (x, y_c, z_c) of the wing's surface at chord fraction xi on a side
// whose wrapped span is y_c (body_wrap.hpp): the physical span y at which Im J = y_c, by
// bisection between the root station (inside the body, where the wing is not) and the tip.
Eigen::Vector3d wrappedWingPoint(const geometry::WingSurface& wing, const BodyWrap& wrap,
                                 double y_c, double xi, int side) {
  const double z_axis = wrap.body().axisZ();
  auto g = [&](double y) {
    const Eigen::Vector3d p = wing.point(y, xi, side);
    const double r = wrap.radius(p.x(), y_c);
    if (std::norm(std::complex<double>(p.z() - z_axis, y)) <= r * r) return -1.0 - y_c;
    return wrap.joukowski(p.x(), y, p.z(), y_c).imag() - y_c;
  };
  double lo = wing.rootY(), hi = wing.tipY();
  for (int n = 0; n < 64; ++n) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) < 0.0 ? lo : hi) = mid;
  }
  const double y = 0.5 * (lo + hi);
  const Eigen::Vector3d p = wing.point(y, xi, side);
  return {p.x(), y_c, wrap.joukowski(p.x(), y, p.z(), y_c).real() + z_axis};
}

// The chord line through a section's leading and trailing edges [m], and a point in its local
// chords (xi, 0, zeta): WingSurface::place undone.
geometry::LocalChord chordThrough(const Eigen::Vector3d& le, const Eigen::Vector3d& te) {
  geometry::LocalChord c;
  c.leading_edge = le;
  c.chord = std::hypot(te.x() - le.x(), te.z() - le.z());
  c.twist = std::atan2(-(te.z() - le.z()), te.x() - le.x());
  return c;
}
Eigen::Vector3d localChords(const geometry::LocalChord& c, const Eigen::Vector3d& p) {
  const double dx = (p.x() - c.leading_edge.x()) / c.chord,
               dz = (p.z() - c.leading_edge.z()) / c.chord;
  const double cs = std::cos(c.twist), sn = std::sin(c.twist);
  return {dx * cs - dz * sn, 0.0, dx * sn + dz * cs};
}

}  // namespace

GridSet wingCHGrid(const AircraftGeometry& geometry, const WingGridSettings& s) {
  const geometry::WingSurface wing(geometry.wing);
  if (!geometry.hasBody() && std::abs(wing.rootY()) > 1e-12)
    throw Error(fmt::format(
        "the wing grid starts at the symmetry plane: the root station must lie at y = 0 (or "
        "inside a body), found y = {} m",
        wing.rootY()));
  if (s.level < 0 || s.level > 3)
    throw Error(
        fmt::format("grid level must be 0 (coarse), 1, 2 or 3 (extra fine), found {}", s.level));
  const std::size_t f = std::size_t(1) << s.level;  // cells per coarse cell
  const std::size_t n_section = s.cells_section * f, n_wake = s.cells_wake * f,
                    n_normal = s.cells_normal * f, n_wing = s.cells_span * f,
                    n_beyond = s.cells_beyond_tip * f;
  if (n_section % 2 != 0 || n_section < 8)
    throw Error(fmt::format("cells_section must be even and at least 8, found {}", n_section));
  const double c_root = wing.stations().front().chord;
  const double far = s.far_field_root_chords * c_root;        // [m]
  const double wall = s.wall_spacing_fine * 4.0 / double(f);  // this level's [m]
  // One far field for every plane: a semicircle about the middle of the wing's streamwise
  // extent, `far` beyond its ends, and the outflow plane `far` behind the last trailing edge.
  double x_front = 1e300, x_back = -1e300;
  for (const WingStation& st : wing.stations()) {
    x_front = std::min(x_front, st.leading_edge.x());
    x_back = std::max(x_back, st.leading_edge.x() + st.chord);
  }
  const double x_centre = 0.5 * (x_front + x_back), radius = far + 0.5 * (x_back - x_front);
  const double x_outflow = x_back + far;
  const std::vector<double> y =
      spanPlanes(0.0, wing.tipY(), far, n_wing, n_beyond, s.tip_spacing_fraction);

  // The tip: the section's thickness closes by the last station, so that the span ends there
  // (flat: at the tip plane itself, the last row of wall faces bevelled over one span cell;
  // rounded: as a quarter ellipse over the tip section's half thickness, inboard of the tip).
  // Beyond it every plane's section is the tip chord with no thickness: a slit.
  const geometry::LocalChord tip = wing.chordAt(wing.tipY());
  const double tip_half = 0.5 * wing.thicknessRatio(wing.tipY()) * tip.chord;  // [m]
  if (geometry.wing.tip == WingTip::Rounded) {
    // The rounding needs span planes inside it: with fewer than two cells across the tip
    // section's half thickness it would be the flat tip (a thin wing's is a few millimetres).
    auto across = [&](double fraction) {
      const std::vector<double> yf = spanPlanes(0.0, wing.tipY(), far, n_wing, n_beyond, fraction);
      return n_wing < 2 ? wing.tipY() : wing.tipY() - yf[n_wing - 2];
    };
    if (across(s.tip_spacing_fraction) > tip_half) {
      double lo = 0.0, hi = s.tip_spacing_fraction;  // the largest fraction that gives two cells
      for (int n = 0; n < 60; ++n) (across(0.5 * (lo + hi)) > tip_half ? hi : lo) = 0.5 * (lo + hi);
      throw Error(fmt::format(
          "geometry.wing.tip: rounded: the rounding, over the tip section's half thickness ({:.4g} "
          "m), lies within fewer than 2 span cells at this level (the last two are {:.4g} m "
          "together), so the tip would be the flat one: set aerodynamics.grid.tip_spacing to at "
          "most {:.3g} (found {}), or tip: flat",
          tip_half, across(s.tip_spacing_fraction), lo, s.tip_spacing_fraction));
    }
  }
  auto closing = [&](double yk) {
    if (yk >= wing.tipY()) return 0.0;
    if (geometry.wing.tip == WingTip::Flat) return 1.0;
    const double r = (yk - (wing.tipY() - tip_half)) / tip_half;
    return r <= 0.0 ? 1.0 : std::sqrt(std::max(0.0, 1.0 - r * r));
  };

  const std::size_t half = n_section / 2;
  // Chord fraction and side of the section's point m (lower trailing edge, leading edge, upper).
  auto fraction = [&](std::size_t m) {
    const double u = m < half ? double(half - m) / double(half) : double(m - half) / double(half);
    return 0.5 * (1.0 - std::cos(std::numbers::pi * u));
  };
  auto side = [&](std::size_t m) { return m < half ? -1 : 1; };

  // A body: the grid is generated in the wrap's computational space and wrapped onto it
  // (body_wrap.hpp), the fading over y_blend finished well inboard of the tip's closing.
  std::optional<BodyWrap> wrap;
  if (geometry.hasBody()) {
    const geometry::BodySurface body(geometry.body);
    const double r_max = body.maxRadius();
    if (std::abs(body.axisY()) > 1e-12)
      throw Error(fmt::format(
          "geometry.body.nose_m: the body's axis must lie in the symmetry plane (y = 0), found "
          "y = {} m",
          body.axisY()));
    const double y_blend = std::min(4.0 * r_max, 0.75 * (wing.tipY() - tip_half));
    if (!(r_max > 0.0) || y_blend < 2.0 * r_max)
      throw Error(fmt::format(
          "the wing-body grid needs a body radius well inside the span: the largest radius "
          "{} m is more than 3/8 of the span to the tip's closing ({} m)",
          r_max, wing.tipY() - tip_half));
    if (body.noseX() <= x_centre - radius || body.tailX() >= x_outflow)
      throw Error(
          fmt::format("the body (x = {} to {} m) reaches the far field (x = {} to {} m): lengthen "
                      "far_field_root_chords",
                      body.noseX(), body.tailX(), x_centre - radius, x_outflow));
    for (std::size_t m = 0; m <= n_section; ++m) {
      const Eigen::Vector3d p = wing.point(wing.rootY(), fraction(m), side(m));
      if (std::hypot(p.z() - body.axisZ(), p.y()) >= body.radius(p.x()))
        throw Error(fmt::format(
            "the wing's root station (y = {} m) must lie inside the body, so that the wing "
            "meets it: its {} surface at x/c = {:.4g} (x = {:.6g}, z = {:.6g} m) is outside the "
            "body's radius {:.6g} m there",
            wing.rootY(), side(m) > 0 ? "upper" : "lower", fraction(m), p.x(), p.z(),
            body.radius(p.x())));
    }
    wrap.emplace(body, y_blend);
  }

  const std::size_t ni = n_section + 1 + 2 * n_wake, nj = n_normal + 1, nk = y.size();
  StructuredBlock b;
  b.name = "wing";
  b.resize(ni, nj, nk);
  std::vector<double> ends;            // the root plane's far-field line ends, for every plane
  std::vector<Eigen::Vector3d> thick;  // the last plane's section with thickness, for the slit's
                                       // normals
  for (std::size_t k = 0; k < nk; ++k) {
    const double yk = y[k];
    geometry::LocalChord c = yk <= wing.tipY() ? wing.chordAt(yk) : tip;
    const double scale = closing(yk);
    // The section in local chords, lower trailing edge over the leading edge to the upper.
    std::vector<Eigen::Vector3d> section(n_section + 1);
    if (wrap && yk < wrap->blendSpan()) {
      // The wing's points whose wrapped span is yk, and the chord line through them.
      std::vector<Eigen::Vector3d> q(n_section + 1);
      for (std::size_t m = 0; m <= n_section; ++m)
        q[m] = wrappedWingPoint(wing, *wrap, yk, m == half ? 0.0 : fraction(m), side(m));
      c = chordThrough(q[half], 0.5 * (q.front() + q.back()));
      for (std::size_t m = 0; m <= n_section; ++m) section[m] = localChords(c, q[m]);
      section[half] = Eigen::Vector3d::Zero();
      section.front() = section.back() = Eigen::Vector3d(1.0, 0.0, 0.0);
    } else {
      for (std::size_t m = 0; m <= n_section; ++m)
        section[m] = m == half ? Eigen::Vector3d::Zero()
                               : Eigen::Vector3d(fraction(m), 0.0,
                                                 scale * wing.offset(std::min(yk, wing.tipY()),
                                                                     fraction(m), side(m)));
    }
    CGridPlaneSettings p;
    p.points_normal = nj;
    p.points_wake = n_wake + 1;
    p.far_field = far / c.chord;
    p.centre_x = (x_centre - c.leading_edge.x()) / c.chord;
    p.radius = radius / c.chord;
    p.outflow_x = (x_outflow - c.leading_edge.x()) / c.chord;
    p.wall_spacing = wall / c.chord;
    p.wake_spacing_ratio = s.wake_spacing_ratio;
    p.orthogonal_wall = s.orthogonal_wall_root_chords * c_root / c.chord;
    p.far_field_follow = s.far_field_follow;
    CGridPlane plane;
    if (scale > 0.0) thick = section;
    try {
      plane = cGridPlane(section, p, ends, scale > 0.0 ? std::vector<Eigen::Vector3d>{} : thick);
    } catch (const Error& e) {
      throw Error(fmt::format("wing grid plane {} (y = {:.6g} m): {}", k + 1, yk, e.what()));
    }
    if (k == 0) ends = plane.g;
    for (std::size_t j = 0; j < nj; ++j)
      for (std::size_t jc = 0; jc < plane.nj; ++jc) {
        const Eigen::Vector3d& q = plane.at(jc, j);
        Eigen::Vector3d x = geometry::WingSurface::place(c, q.x(), q.z());
        x.y() = yk;
        const std::size_t n = b.index(ni - 1 - jc, j, k);
        b.x[n] = x.x();
        b.y[n] = x.y();
        b.z[n] = x.z();
      }
  }
  FaceKinds kinds{{"imin", BoundaryKind::FarField}, {"imax", BoundaryKind::FarField},
                  {"jmin", BoundaryKind::SlipWall}, {"jmax", BoundaryKind::FarField},
                  {"kmin", BoundaryKind::Symmetry}, {"kmax", BoundaryKind::FarField}};
  if (s.wake_sheet_rows > 0) {
    // The trailing vortex sheet lies across the two wake cuts (jmin's face cells, which run
    // (k, i)), over the whole span.
    const long rows = long(std::min(s.wake_sheet_rows, n_normal));
    kinds.sheets.push_back({2, {0, 0}, {long(nk - 1), long(n_wake)}, rows});
    kinds.sheets.push_back({2, {0, long(n_wake + n_section)}, {long(nk - 1), long(ni - 1)}, rows});
  }
  if (wrap) {
    fitRootPlaneToBody(b, *wrap);
    for (std::size_t n = 0; n < b.x.size(); ++n) {
      const Eigen::Vector3d p = wrap->physical({b.x[n], b.y[n], b.z[n]});
      b.x[n] = p.x();
      b.y[n] = p.y();
      b.z[n] = p.z();
    }
    // The root plane's faces off the symmetry plane are the body's walls, one patch per run of
    // them along each i column: below the outline's grid line (body_outline.hpp), and where
    // the outline is not one (the tail's last centimetres), the faces over the crowns, which
    // cut the corner.
    const double off_plane = 1e-12 * c_root;  // [m]
    for (std::size_t i = 0; i + 1 < ni; ++i) {
      long run = -1;
      for (std::size_t j = 0; j < nj; ++j) {
        bool body = false;
        if (j + 1 < nj)
          for (std::size_t n : {b.index(i, j, 0), b.index(i + 1, j, 0), b.index(i, j + 1, 0),
                                b.index(i + 1, j + 1, 0)})
            body = body || b.y[n] > off_plane;
        if (body && run < 0) run = long(j);
        if (!body && run >= 0) {
          kinds.patches.push_back(
              {4, {long(i), run}, {long(i) + 1, long(j)}, BoundaryKind::SlipWall});
          run = -1;
        }
      }
    }
  }
  GridSet grid;
  grid.add(b, kinds, "wing");
  if (wrap) grid.wall_component[0][4] = "body";
  if (!geometry.half_model) {
    // The starboard side: mirrored in y, k reversed (a mirror alone would be left-handed).
    StructuredBlock m;
    m.name = "wing-starboard";
    m.resize(ni, nj, nk);
    for (std::size_t k = 0; k < nk; ++k)
      for (std::size_t j = 0; j < nj; ++j)
        for (std::size_t i = 0; i < ni; ++i) {
          const std::size_t from = b.index(i, j, nk - 1 - k), to = m.index(i, j, k);
          m.x[to] = b.x[from];
          m.y[to] = -b.y[from];
          m.z[to] = b.z[from];
        }
    FaceKinds mirrored = kinds;
    mirrored["kmin"] = BoundaryKind::FarField;  // y = -far; kmax, the root plane, matches
    mirrored["kmax"] = BoundaryKind::Symmetry;
    for (FacePatch& patch : mirrored.patches) patch.face = 5;  // the body, on the root plane
    grid.add(std::move(m), mirrored, "wing");
    if (wrap) grid.wall_component[1][5] = "body";
  }
  return grid;
}

}  // namespace gustwb::mesh
