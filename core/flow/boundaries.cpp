#include "flow/boundaries.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "gustwb/error.hpp"
#include "gustwb/vector_kernel.hpp"

namespace gustwb::flow {

namespace {

using mesh::kFaceNames;

struct FaceCentre {
  Eigen::Vector3d x;
  int block, face;
  long a, c;
  double h;           // the face's shortest edge [c]
  Eigen::Vector3d n;  // its outward unit normal
};

// The shortest edge of a block's boundary face at face cell (a, c) (its four corner points).
double shortestEdge(const FlowBlock& b, int face, long a, long c) {
  const auto f = faceIndex(b, face, a, c);
  const auto t = tangential(face / 2);
  std::array<Eigen::Vector3d, 4> corner;
  for (int m = 0; m < 4; ++m) {
    std::array<std::size_t, 3> p = f;
    p[std::size_t(t[0])] += std::size_t(m == 1 || m == 2);
    p[std::size_t(t[1])] += std::size_t(m >= 2);
    corner[std::size_t(m)] = b.grid.point(p[0], p[1], p[2]);
  }
  double h = 1e300;
  for (int m = 0; m < 4; ++m)
    h = std::min(h, (corner[std::size_t(m)] - corner[std::size_t((m + 1) % 4)]).norm());
  return h;
}

std::array<double, 5> primitive(const FlowBlock& b, long n) {
  return {b.W.v[0][n], b.W.v[1][n], b.W.v[2][n], b.W.v[3][n], b.W.v[4][n]};
}

void setPrimitive(FlowBlock& b, long n, const std::array<double, 5>& w) {
  for (int v = 0; v < kVars; ++v) b.W.v[v][n] = w[v];
}

// The boundary state of the characteristic far field for interior state w, outward unit
// normal n: Riemann invariants R+ = vn + 2a/(g-1) from inside, R- = vn - 2a/(g-1) from outside
// (for subsonic normal flow), entropy and tangential velocity from the side the flow comes from.
//
// On a moving face (normal speed v_f, grid motion less gust) the invariants are those of the
// velocity relative to the face, so a uniform flow stays uniform whatever the face does.
//
// The density from the entropy of the side the flow comes from, rho = (a^2 / (g s))^(1/(g-1)) with
// s = p_side / rho_side^g, is rho = rho_side (a^2 / a_side^2)^(1/(g-1)): one power a face, and for
// air (g = 1.4, 1/(g-1) = 5/2) x^(5/2) = x^2 sqrt(x), none.
double isentropicDensityRatio(double a2_ratio, double g) {
  if (g == 1.4) return a2_ratio * a2_ratio * std::sqrt(a2_ratio);
  return std::pow(a2_ratio, 1.0 / (g - 1.0));
}

std::array<double, 5> farField(const std::array<double, 5>& w, const Eigen::Vector3d& n, double v_f,
                               const Freestream& inf) {
  const double g = inf.gamma;
  const double a_i = std::sqrt(g * w[4] / w[0]), a_o = std::sqrt(g * inf.p / inf.rho);
  const double vn_i = w[1] * n.x() + w[2] * n.y() + w[3] * n.z() - v_f;
  const double vn_o = inf.u * n.x() + inf.v * n.y() + inf.w * n.z() - v_f;
  if (vn_o - a_o >= 0.0 && vn_i >= 0.0 && vn_i - a_i >= 0.0) return w;  // supersonic outflow
  if (vn_o + a_o <= 0.0) return {inf.rho, inf.u, inf.v, inf.w, inf.p};  // supersonic inflow
  const double r_plus = vn_i + 2.0 * a_i / (g - 1.0);
  const double r_minus = vn_o - 2.0 * a_o / (g - 1.0);
  const double vn = 0.5 * (r_plus + r_minus);
  const double a = 0.25 * (g - 1.0) * (r_plus - r_minus);
  const bool out = vn > 0.0;
  const double rho = out ? w[0] * isentropicDensityRatio(a * a / (a_i * a_i), g)
                         : inf.rho * isentropicDensityRatio(a * a / (a_o * a_o), g);
  const Eigen::Vector3d u_side =
      out ? Eigen::Vector3d(w[1], w[2], w[3]) : Eigen::Vector3d(inf.u, inf.v, inf.w);
  const double vn_side = u_side.dot(n);
  const Eigen::Vector3d u = u_side + (vn + v_f - vn_side) * n;
  return {rho, u.x(), u.y(), u.z(), rho * a * a / g};
}

// A slip wall's or a symmetry plane's halo layers along a run of face cells: each layer's cell
// mirrored about the face as it moves, the velocity relative to it reflected,
//
//   n = S / |S|,  v_f = G / |S|,  v_n = u . n - v_f,  u_halo = u - 2 v_n n,
//
// rho and p copied (S the outward area vector [c^2], G the grid flux through it [c^3 / t]).
// Face cell q's interior cells are m_1 + q m_step + (l - 1) step, its halos m_1 + q m_step - l
// step, its face f_0 + q f_step. The halos are never read here, so the loop has no recurrence.
struct MirrorRun {
  double* const* W;                // the five primitive fields
  const double *Sx, *Sy, *Sz, *G;  // at the run's first face; G null on a fixed grid
  double sign;                     // -1 on a lower face (S points into the block), +1 upper
  long m_1, m_step, step, f_step, count;
};

template <bool Unit, bool Moving>
[[gnu::always_inline]] inline void mirrorCells(const MirrorRun& r) {
  double *rho = r.W[0], *u = r.W[1], *v = r.W[2], *w = r.W[3], *p = r.W[4];
#pragma GCC ivdep
  for (long q = 0; q < r.count; ++q) {
    const long f = Unit ? q : q * r.f_step, m = r.m_1 + (Unit ? q : q * r.m_step);
    const double sx = r.sign * r.Sx[f], sy = r.sign * r.Sy[f], sz = r.sign * r.Sz[f];
    const double norm = std::sqrt(sx * sx + sy * sy + sz * sz);
    const double nx = sx / norm, ny = sy / norm, nz = sz / norm;
    const double v_f = Moving ? r.sign * r.G[f] / norm : 0.0;
    for (int layer = 1; layer <= kHalo; ++layer) {
      const long from = m + (layer - 1) * r.step, to = m - layer * r.step;
      const double vn = u[from] * nx + v[from] * ny + w[from] * nz - v_f;
      rho[to] = rho[from];
      u[to] = u[from] - 2.0 * vn * nx;
      v[to] = v[from] - 2.0 * vn * ny;
      w[to] = w[from] - 2.0 * vn * nz;
      p[to] = p[from];
    }
  }
}

// The curvature-corrected symmetry technique along a run of slip-wall face cells
// (SlipWallTreatment::CurvatureCorrected, flow/boundaries.hpp), the run laid out as MirrorRun's;
// `wall` points at the first face cell's curvature, `wall_step` apart along the run.
void curvatureCorrectedRun(const MirrorRun& r, const WallFaceCurvature* wall, long wall_step,
                           double gamma) {
  double *rho = r.W[0], *u = r.W[1], *v = r.W[2], *w = r.W[3], *p = r.W[4];
  const double cp_over_R = gamma / (gamma - 1.0);
  for (long q = 0; q < r.count; ++q) {
    const long f = q * r.f_step, m = r.m_1 + q * r.m_step;
    const WallFaceCurvature& k = wall[q * wall_step];
    // The face's normal speed along n (into the flow), from its grid flux.
    double v_f = 0.0;
    if (r.G) {
      const double norm = std::sqrt(r.Sx[f] * r.Sx[f] + r.Sy[f] * r.Sy[f] + r.Sz[f] * r.Sz[f]);
      v_f = -r.sign * r.G[f] / norm;
    }
    for (int layer = 1; layer <= kHalo; ++layer) {
      const long from = m + (layer - 1) * r.step, to = m - layer * r.step;
      const Eigen::Vector3d U(u[from], v[from], w[from]);
      const double u_n = U.dot(k.n);
      const Eigen::Vector3d u_t = U - u_n * k.n;
      const double h = k.h[std::size_t(layer - 1)];
      // Eq. 1 over the 2 h from the interior cell to its halo.
      const double dp = 2.0 * h * rho[from] * k.kappaUt2(u_t);
      const double ratio = std::exp(-dp / p[from]);  // p_h / p
      const double rho_h = rho[from] * std::pow(ratio, 1.0 / gamma);
      const double p_h = p[from] * ratio;
      const double ut2 = u_t.squaredNorm();
      const double ut2_h =
          std::max(ut2 + 2.0 * cp_over_R * (p[from] / rho[from] - p_h / rho_h), 0.0);
      const double scale = ut2 > 0.0 ? std::sqrt(ut2_h / ut2) : 1.0;
      const Eigen::Vector3d U_h = scale * u_t + (2.0 * v_f - u_n) * k.n;
      rho[to] = rho_h;
      u[to] = U_h.x();
      v[to] = U_h.y();
      w[to] = U_h.z();
      p[to] = p_h;
    }
  }
}

GUSTWB_VECTOR_KERNEL void mirrorRun(const MirrorRun& r) {
  const bool unit = r.m_step == 1 && r.f_step == 1;
  if (r.G)
    unit ? mirrorCells<true, true>(r) : mirrorCells<false, true>(r);
  else
    unit ? mirrorCells<true, false>(r) : mirrorCells<false, false>(r);
}

}  // namespace

Freestream freestream(double mach, double alpha_rad, double gamma) {
  Freestream f;
  f.gamma = gamma;
  f.rho = 1.0;
  f.u = std::cos(alpha_rad);
  f.v = 0.0;
  f.w = std::sin(alpha_rad);
  f.p = 1.0 / (gamma * mach * mach);
  return f;
}

Freestream farFieldState(const Freestream& inf, const Eigen::Vector3d& x) {
  const double g = inf.gamma;
  const double a2_inf = g * inf.p / inf.rho;
  const double V2_inf = inf.u * inf.u + inf.v * inf.v + inf.w * inf.w;
  const double M2 = V2_inf / a2_inf;
  if (!inf.vortex.on || inf.vortex.gamma == 0.0 || M2 >= 1.0) return inf;
  const double dx = x.x() - inf.vortex.centre.x(), dz = x.z() - inf.vortex.centre.z();
  const double r = std::hypot(dx, dz);
  if (r == 0.0) return inf;
  const double theta = std::atan2(dz, dx), alpha = std::atan2(inf.w, inf.u);
  const double beta = std::sqrt(1.0 - M2);
  const double s = std::sin(theta - alpha);
  // Thomas and Salas (1986): the vortex's velocity in the stretched coordinates.
  const double q = inf.vortex.gamma * beta / (2.0 * M_PI * r * (1.0 - M2 * s * s));
  Freestream out = inf;
  out.u = inf.u + q * std::sin(theta);
  out.w = inf.w - q * std::cos(theta);
  // h0 = a^2 / (g - 1) + V^2 / 2 of the freestream; isentropic from it.
  const double V2 = out.u * out.u + out.v * out.v + out.w * out.w;
  const double a2 = a2_inf + 0.5 * (g - 1.0) * (V2_inf - V2);
  out.rho = inf.rho * std::pow(a2 / a2_inf, 1.0 / (g - 1.0));
  out.p = out.rho * a2 / g;
  return out;
}

BoundaryKind boundaryKind(const std::string& name, const std::string& where) {
  if (const auto kind = mesh::boundaryKindNamed(name)) return *kind;
  throw Error(where + ": unknown boundary condition '" + name +
              "' (one of: wall, farfield, symmetry, extrapolate, outflow)");
}

std::array<long, 3> faceCell(const FlowBlock& b, int face, long a, long c, int layer) {
  const int d = face / 2;
  const auto t = tangential(d);
  std::array<long, 3> ijk{0, 0, 0};
  ijk[t[0]] = a;
  ijk[t[1]] = c;
  if (face % 2 == 0)
    ijk[d] = layer > 0 ? layer - 1 : layer;
  else
    ijk[d] = layer > 0 ? b.cells[d] - layer : b.cells[d] - 1 - layer;
  return ijk;
}

std::array<std::size_t, 3> faceIndex(const FlowBlock& b, int face, long a, long c) {
  const int d = face / 2;
  const auto t = tangential(d);
  std::array<std::size_t, 3> f{0, 0, 0};
  f[t[0]] = std::size_t(a);
  f[t[1]] = std::size_t(c);
  f[d] = face % 2 == 0 ? 0 : std::size_t(b.cells[d]);
  return f;
}

Eigen::Vector3d outwardArea(const FlowBlock& b, int face, long a, long c) {
  const auto f = faceIndex(b, face, a, c);
  const Eigen::Vector3d s = b.metrics.faces[face / 2].at(f[0], f[1], f[2]);
  return face % 2 == 0 ? Eigen::Vector3d(-s) : s;
}

Boundaries::Boundaries(const std::vector<FlowBlock>& blocks, const std::vector<FaceKinds>& kinds) {
  // Every boundary face cell that is not thin, with its centre.
  std::vector<FaceCentre> centres;
  double extent = 0.0;
  faces_.resize(blocks.size());
  for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
    const FlowBlock& b = blocks[bi];
    for (std::size_t n = 0; n < b.grid.pointCount(); ++n)
      extent =
          std::max({extent, std::abs(b.grid.x[n]), std::abs(b.grid.y[n]), std::abs(b.grid.z[n])});
    for (int face = 0; face < 6; ++face) {
      const int d = face / 2;
      const auto t = tangential(d);
      FaceBoundary& fb = faces_[bi][face];
      fb.face = face;
      fb.extent = {b.cells[t[0]], b.cells[t[1]]};
      fb.kind.assign(std::size_t(fb.extent[0] * fb.extent[1]), BoundaryKind::Thin);
      if (b.thin[d]) continue;
      for (long c = 0; c < fb.extent[1]; ++c)
        for (long a = 0; a < fb.extent[0]; ++a)
          centres.push_back({boundaryFaceCentre(b, face, a, c), int(bi), face, a, c,
                             shortestEdge(b, face, a, c), outwardArea(b, face, a, c).normalized()});
    }
  }
  std::sort(centres.begin(), centres.end(),
            [](const FaceCentre& p, const FaceCentre& q) { return p.x.x() < q.x.x(); });
  const double tol = 1e-9 * std::max(extent, 1.0);
  std::vector<int> partner(centres.size(), -1), matches(centres.size(), 0);
  for (std::size_t m = 0; m < centres.size(); ++m)
    for (std::size_t n = m + 1; n < centres.size() && centres[n].x.x() - centres[m].x.x() <= tol;
         ++n)
      if ((centres[n].x - centres[m].x).norm() <= tol) {
        partner[m] = int(n);
        partner[n] = int(m);
        ++matches[m];
        ++matches[n];
      }

  // An interface that nearly matches is a grid error, not a boundary: a face cell that matches
  // none but has, within half its shortest edge, a cell of another block face lying in the same
  // surface and facing it (the two blocks' points slid against each other along the interface)
  // is refused, both named, rather than given the boundary condition of its face. (The two
  // sides of a thin section near its edge face each other too, but across the thickness.)
  for (std::size_t m = 0; m < centres.size(); ++m) {
    if (matches[m] > 0) continue;
    const FaceCentre& p = centres[m];
    const double reach = 0.5 * p.h;
    auto near = [&](std::size_t n) {
      const FaceCentre& q = centres[n];
      if (q.block == p.block && q.face == p.face) return;
      const Eigen::Vector3d offset = q.x - p.x;
      const double gap = offset.norm();
      if (gap > reach || p.n.dot(q.n) > -0.99 || std::abs(offset.dot(p.n)) > 1e-3 * p.h) return;
      throw Error(fmt::format(
          "grid block '{}' face {} cell ({}, {}) and block '{}' face {} cell ({}, {}) nearly "
          "coincide ({:.3g} c apart, the faces' shortest edge {:.3g} c): the points of a 1-to-1 "
          "interface must coincide (to {:.1g} c), so the grid's blocks do not fit there",
          blocks[std::size_t(p.block)].name, kFaceNames[p.face], p.a + 1, p.c + 1,
          blocks[std::size_t(q.block)].name, kFaceNames[q.face], q.a + 1, q.c + 1, gap, p.h, tol));
    };
    for (std::size_t n = m + 1; n < centres.size() && centres[n].x.x() - p.x.x() <= reach; ++n)
      near(n);
    for (std::size_t n = m; n-- > 0 && p.x.x() - centres[n].x.x() <= reach;) near(n);
  }

  for (std::size_t m = 0; m < centres.size(); ++m) {
    const FaceCentre& p = centres[m];
    FaceBoundary& fb = faces_[std::size_t(p.block)][p.face];
    BoundaryKind& kind = fb.kind[std::size_t(p.a + fb.extent[0] * p.c)];
    if (matches[m] > 1)
      throw Error(fmt::format(
          "grid block '{}' face {} cell ({}, {}) coincides with {} other "
          "faces: a 1-to-1 interface needs exactly one",
          blocks[std::size_t(p.block)].name, kFaceNames[p.face], p.a + 1, p.c + 1, matches[m]));
    if (matches[m] == 1) {
      kind = BoundaryKind::Interface;
      const FaceCentre& q = centres[std::size_t(partner[m])];
      for (int layer = 1; layer <= kHalo; ++layer) {
        const auto target = faceCell(blocks[std::size_t(p.block)], p.face, p.a, p.c, -layer);
        const auto donor = faceCell(blocks[std::size_t(q.block)], q.face, q.a, q.c, layer);
        copies_.push_back(
            {p.block, blocks[std::size_t(p.block)].index(target[0], target[1], target[2]), q.block,
             blocks[std::size_t(q.block)].index(donor[0], donor[1], donor[2])});
      }
      continue;
    }
    const FaceKinds& given = kinds.at(std::size_t(p.block));
    const mesh::FacePatch* patch = nullptr;  // the last patch over this face cell
    for (const auto& q : given.patches)
      if (q.face == p.face && p.a >= q.lo[0] && p.a < q.hi[0] && p.c >= q.lo[1] && p.c < q.hi[1])
        patch = &q;
    if (patch) {
      kind = patch->kind;
      continue;
    }
    const auto it = given.find(kFaceNames[p.face]);
    if (it == given.end())
      throw Error(
          fmt::format("grid block '{}' face {}: no boundary condition is given for it, "
                      "and its cell ({}, {}) matches no other face",
                      blocks[std::size_t(p.block)].name, kFaceNames[p.face], p.a + 1, p.c + 1));
    kind = it->second;
  }
  // The physical face cells in runs, the face's direction contiguous in memory innermost (a
  // j-face's cells run (k, i), and k innermost strode a plane from one to the next).
  runs_.resize(blocks.size());
  for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
    const FlowBlock& b = blocks[bi];
    for (const FaceBoundary& fb : faces_[bi]) {
      const int d = fb.face / 2;
      const auto t = tangential(d);
      const bool c_inner = t[1] == b.contiguous();
      const int inner = c_inner ? t[1] : t[0];
      const long n_outer = c_inner ? fb.extent[0] : fb.extent[1];
      const long n_inner = c_inner ? fb.extent[1] : fb.extent[0];
      const long f_step = long(b.metrics.faces[std::size_t(d)].step(inner));
      auto kind_at = [&](long o, long q) {
        const long a = c_inner ? o : q, c = c_inner ? q : o;
        return fb.kind[std::size_t(a + fb.extent[0] * c)];
      };
      for (long o = 0; o < n_outer; ++o)
        for (long q = 0; q < n_inner;) {
          const BoundaryKind kind = kind_at(o, q);
          long end = q + 1;
          while (end < n_inner && kind_at(o, end) == kind) ++end;
          if (kind != BoundaryKind::Interface && kind != BoundaryKind::Thin) {
            BoundaryRun r;
            r.face = fb.face;
            r.kind = kind;
            r.a = c_inner ? o : q;
            r.c = c_inner ? q : o;
            r.c_inner = c_inner;
            r.count = end - q;
            const auto first = faceCell(b, fb.face, r.a, r.c, 1);
            r.m_1 = b.index(first[0], first[1], first[2]);
            r.m_step = b.stride[std::size_t(inner)];
            const auto at = faceIndex(b, fb.face, r.a, r.c);
            r.f = b.metrics.faces[std::size_t(d)].index(at[0], at[1], at[2]);
            r.f_step = f_step;
            runs_[bi].push_back(r);
          }
          q = end;
        }
    }
  }

  // Each halo cell is the target of one copy, so their order is free: by target block, for the
  // threads to fill a block's halos each.
  std::stable_sort(copies_.begin(), copies_.end(), [](const HaloCopy& p, const HaloCopy& q) {
    return p.target_block < q.target_block;
  });
  first_copy_.assign(blocks.size() + 1, copies_.size());
  for (std::size_t n = copies_.size(); n-- > 0;)
    first_copy_[std::size_t(copies_[n].target_block)] = n;
  for (std::size_t bi = blocks.size(); bi-- > 0;)
    first_copy_[bi] = std::min(first_copy_[bi], first_copy_[bi + 1]);
}

void Boundaries::setSlipWall(SlipWallTreatment treatment) {
  slip_wall_ = treatment;
  curvature_.assign(runs_.size(), {});
}

const Boundaries::WallCurvatures& Boundaries::curvatures(const FlowBlock& b, std::size_t bi) const {
  WallCurvatures& c = curvature_[bi];
  if (c.metrics_id == b.metrics.id) return c;
  for (const FaceBoundary& fb : faces_[bi]) {
    std::vector<WallFaceCurvature>& out = c.face[std::size_t(fb.face)];
    out.clear();
    if (std::find(fb.kind.begin(), fb.kind.end(), BoundaryKind::SlipWall) == fb.kind.end())
      continue;
    auto is_wall = [&](long a, long c_) {
      return a >= 0 && a < fb.extent[0] && c_ >= 0 && c_ < fb.extent[1] &&
             fb.kind[std::size_t(a + fb.extent[0] * c_)] == BoundaryKind::SlipWall;
    };
    out.resize(fb.kind.size());
    for (long c_ = 0; c_ < fb.extent[1]; ++c_)
      for (long a = 0; a < fb.extent[0]; ++a)
        if (is_wall(a, c_))
          out[std::size_t(a + fb.extent[0] * c_)] = wallFaceCurvature(b, fb.face, a, c_, is_wall);
  }
  c.metrics_id = b.metrics.id;
  return c;
}

double Boundaries::wallPressure(const FlowBlock& b, std::size_t bi, int face, long a, long c,
                                const std::array<double, 5>& w) const {
  if (slip_wall_ != SlipWallTreatment::CurvatureCorrected || no_slip_) return w[4];
  const WallFaceCurvature& k =
      curvatures(b, bi)
          .face[std::size_t(face)][std::size_t(a + faces_[bi][std::size_t(face)].extent[0] * c)];
  const Eigen::Vector3d U(w[1], w[2], w[3]);
  const Eigen::Vector3d u_t = U - U.dot(k.n) * k.n;
  return w[4] * std::exp(-k.h[0] * w[0] * k.kappaUt2(u_t) / w[4]);
}

void Boundaries::distribute(const parallel::BlockThreads& threads) {
  peers_.clear();
  remote_at_.clear();
  remote_from_.clear();
  ranks_ = &threads.ranks();
  owner_ = threads.owner();
  const std::vector<int>& owner = owner_;
  if (owner.empty()) return;
  const int me = ranks_->rank();
  peers_.resize(std::size_t(ranks_->size()));
  remote_at_.assign(copies_.size(), -1);
  remote_from_.assign(copies_.size(), -1);
  for (std::size_t n = 0; n < copies_.size(); ++n) {
    const int from = owner[std::size_t(copies_[n].donor_block)];
    const int to = owner[std::size_t(copies_[n].target_block)];
    if (from == to) continue;
    if (to == me) {
      remote_at_[n] = long(peers_[std::size_t(from)].receive.size());
      remote_from_[n] = from;
      peers_[std::size_t(from)].receive.push_back(n);
    }
    if (from == me) peers_[std::size_t(to)].send.push_back(n);
  }
}

void Boundaries::exchangeRemote(const std::function<void(const HaloCopy&, double*)>& pack,
                                int width, std::vector<std::vector<double>>& received) const {
  std::vector<std::vector<double>> send(peers_.size());
  received.assign(peers_.size(), {});
  for (std::size_t r = 0; r < peers_.size(); ++r) {
    send[r].resize(std::size_t(width) * peers_[r].send.size());
    for (std::size_t k = 0; k < peers_[r].send.size(); ++k)
      pack(copies_[peers_[r].send[k]], send[r].data() + std::size_t(width) * k);
    received[r].resize(std::size_t(width) * peers_[r].receive.size());
  }
  ranks_->exchange(send, received);
}

void Boundaries::apply(std::vector<FlowBlock>& blocks, const Freestream& inf,
                       const parallel::BlockThreads& threads) const {
  // The donors on other ranks first: interior cells, which nothing below writes.
  std::vector<std::vector<double>> received;
  if (!peers_.empty())
    exchangeRemote(
        [&](const HaloCopy& c, double* out) {
          const auto w = primitive(blocks[std::size_t(c.donor_block)], c.donor);
          std::copy(w.begin(), w.end(), out);
        },
        kVars, received);
  threads.forEach(blocks.size(), [&](std::size_t bi, int) {
    FlowBlock& b = blocks[bi];
    double* const W[5] = {b.W.v[0].data(), b.W.v[1].data(), b.W.v[2].data(), b.W.v[3].data(),
                          b.W.v[4].data()};
    for (const BoundaryRun& r : runs_[bi]) {
      const int d = r.face / 2;
      const bool lower = r.face % 2 == 0;
      const mesh::FaceVectors& faces = b.metrics.faces[std::size_t(d)];
      const double* G = b.grid_flux[std::size_t(d)].empty() ? nullptr : b.grid_flux[d].data();
      // Inward from the face: the cells of layer l are m_1 + (l - 1) step, the halos' m_1 - l step.
      const long step = lower ? b.stride[d] : -b.stride[d];
      if (r.kind == BoundaryKind::SlipWall && !no_slip_ &&
          slip_wall_ == SlipWallTreatment::CurvatureCorrected) {
        curvatureCorrectedRun(
            {W, faces.x.data() + r.f, faces.y.data() + r.f, faces.z.data() + r.f,
             G ? G + r.f : nullptr, lower ? -1.0 : 1.0, r.m_1, r.m_step, step, r.f_step, r.count},
            curvatures(b, bi).face[std::size_t(r.face)].data() + r.a +
                faces_[bi][std::size_t(r.face)].extent[0] * r.c,
            r.c_inner ? faces_[bi][std::size_t(r.face)].extent[0] : 1, inf.gamma);
        continue;
      }
      if (r.kind == BoundaryKind::Symmetry || (r.kind == BoundaryKind::SlipWall && !no_slip_)) {
        mirrorRun({W, faces.x.data() + r.f, faces.y.data() + r.f, faces.z.data() + r.f,
                   G ? G + r.f : nullptr, lower ? -1.0 : 1.0, r.m_1, r.m_step, step, r.f_step,
                   r.count});
        continue;
      }
      for (long q = 0; q < r.count; ++q) {
        const long a = r.c_inner ? r.a : r.a + q, c = r.c_inner ? r.c + q : r.c;
        const long m_1 = r.m_1 + q * r.m_step;
        const std::size_t f = r.f + std::size_t(q * r.f_step);
        // The face's outward area vector S, unit normal n and normal speed v_f = +-G / |S|.
        Eigen::Vector3d S = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
        double v_f = 0.0;
        if (r.kind == BoundaryKind::SlipWall || r.kind == BoundaryKind::FarField) {
          S = Eigen::Vector3d(faces.x[f], faces.y[f], faces.z[f]);
          if (lower) S = -S;
          n = S.normalized();
          if (G) v_f = (lower ? -G[f] : G[f]) / S.norm();
        }
        // The kinds other than a wall set every halo layer to one state from the cell next to
        // the face, computed once.
        if (r.kind != BoundaryKind::SlipWall) {
          std::array<double, 5> w = primitive(b, m_1);
          if (r.kind == BoundaryKind::FarField) {
            // The outside state: the freestream, or with the far-field vortex its own state.
            w = farField(
                w, n, v_f,
                inf.vortex.on ? farFieldState(inf, boundaryFaceCentre(b, r.face, a, c)) : inf);
          } else if (r.kind == BoundaryKind::Outflow) {
            const double speed2 = w[1] * w[1] + w[2] * w[2] + w[3] * w[3];
            if (speed2 < inf.gamma * w[4] / w[0]) w[4] = inf.p;  // subsonic: p from outside
          }
          for (int layer = 1; layer <= kHalo; ++layer) setPrimitive(b, m_1 - layer * step, w);
          continue;
        }
        // A wall without slip mirrors each layer's cell about the wall's velocity: normal, the
        // grid flux's (GCL-consistent, less any gust); tangential, the mean of the face's
        // corner points' velocity.
        Eigen::Vector3d wall = v_f * n;
        if (!b.point_velocity.x.empty()) {
          const auto at = faceIndex(b, r.face, a, c);
          const Eigen::Vector3d v = mesh::faceCentre(b.point_velocity, d, at[0], at[1], at[2]);
          wall += v - v.dot(n) * n;
        }
        for (int layer = 1; layer <= kHalo; ++layer) {
          std::array<double, 5> w = primitive(b, m_1 + (layer - 1) * step);
          w[1] = 2.0 * wall.x() - w[1];
          w[2] = 2.0 * wall.y() - w[2];
          w[3] = 2.0 * wall.z() - w[3];
          if (!adiabatic_) {
            const double theta = std::max(2.0 * wall_theta_ - w[4] / w[0], 0.5 * wall_theta_);
            w[0] = w[4] / theta;
          }
          setPrimitive(b, m_1 - layer * step, w);
        }
      }
    }
  });
  // The donors are interior cells, which the boundaries above never write.
  threads.forEach(blocks.size(), [&](std::size_t bi, int) {
    for (std::size_t n = first_copy_[bi]; n < first_copy_[bi + 1]; ++n) {
      const HaloCopy& copy = copies_[n];
      if (!remote_at_.empty() && remote_at_[n] >= 0) {
        const double* w = received[std::size_t(remote_from_[n])].data() + kVars * remote_at_[n];
        setPrimitive(blocks[bi], copy.target, {w[0], w[1], w[2], w[3], w[4]});
        continue;
      }
      setPrimitive(blocks[bi], copy.target,
                   primitive(blocks[std::size_t(copy.donor_block)], copy.donor));
    }
  });
}

void Boundaries::exchange(std::vector<FlowBlock>& blocks,
                          std::vector<double> FlowBlock::*field) const {
  // From another rank: whether the donor block has the field, and its value.
  std::vector<std::vector<double>> received;
  if (!peers_.empty())
    exchangeRemote(
        [&](const HaloCopy& c, double* out) {
          const std::vector<double>& donor = blocks[std::size_t(c.donor_block)].*field;
          out[0] = donor.empty() ? 0.0 : 1.0;
          out[1] = donor.empty() ? 0.0 : donor[std::size_t(c.donor)];
        },
        2, received);
  for (std::size_t n = 0; n < copies_.size(); ++n) {
    const HaloCopy& copy = copies_[n];
    std::vector<double>& target = blocks[std::size_t(copy.target_block)].*field;
    if (!owner_.empty() && owner_[std::size_t(copy.target_block)] != ranks_->rank()) continue;
    if (!remote_at_.empty() && remote_at_[n] >= 0) {
      const double* v = received[std::size_t(remote_from_[n])].data() + 2 * remote_at_[n];
      if (!target.empty() && v[0] != 0.0) target[std::size_t(copy.target)] = v[1];
      continue;
    }
    const std::vector<double>& donor = blocks[std::size_t(copy.donor_block)].*field;
    if (target.empty() || donor.empty()) continue;
    target[std::size_t(copy.target)] = donor[std::size_t(copy.donor)];
  }
}

void Boundaries::exchange(std::vector<Field>& fields) const {
  // From another rank: whether the donor block has the field, and its five values.
  constexpr int width = 1 + kVars;
  std::vector<std::vector<double>> received;
  if (!peers_.empty())
    exchangeRemote(
        [&](const HaloCopy& c, double* out) {
          const Field& donor = fields[std::size_t(c.donor_block)];
          const bool held = !donor.v[0].empty();
          out[0] = held ? 1.0 : 0.0;
          for (int v = 0; v < kVars; ++v)
            out[1 + v] = held ? donor.v[std::size_t(v)][std::size_t(c.donor)] : 0.0;
        },
        width, received);
  for (std::size_t n = 0; n < copies_.size(); ++n) {
    const HaloCopy& copy = copies_[n];
    Field& target = fields[std::size_t(copy.target_block)];
    if (!owner_.empty() && owner_[std::size_t(copy.target_block)] != ranks_->rank()) continue;
    if (target.v[0].empty()) continue;
    if (!remote_at_.empty() && remote_at_[n] >= 0) {
      const double* v = received[std::size_t(remote_from_[n])].data() + width * remote_at_[n];
      if (v[0] != 0.0)
        for (int w = 0; w < kVars; ++w)
          target.v[std::size_t(w)][std::size_t(copy.target)] = v[1 + w];
      continue;
    }
    const Field& donor = fields[std::size_t(copy.donor_block)];
    if (donor.v[0].empty()) continue;
    for (int w = 0; w < kVars; ++w)
      target.v[std::size_t(w)][std::size_t(copy.target)] =
          donor.v[std::size_t(w)][std::size_t(copy.donor)];
  }
}

}  // namespace gustwb::flow
