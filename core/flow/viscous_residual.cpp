#include "flow/viscous_residual.hpp"

#include <algorithm>
#include <cmath>

namespace gustwb::flow {

void ViscousResidual::add(FlowBlock& b) {
  if (s_.full_terms) {
    addFullViscousTerms(b, s_, scratch_);
    return;
  }
  const int d = b.viscous_direction;
  if (d < 0 || b.thin[d]) return;
  const double g = s_.gamma;
  const double inv_re = 1.0 / s_.reynolds;
  const double T_of = g * s_.mach * s_.mach;  // T = T_of p / rho
  const double heat = g / (g - 1.0);
  const double radius_factor = 2.0 * std::max(4.0 / 3.0, g / s_.prandtl);
  const mesh::FaceVectors& S = b.metrics.faces[d];
  auto& lambda = b.viscous_lambda[d];
  lambda.assign(S.x.size(), 0.0);
  const auto t = std::array<int, 2>{(d + 1) % 3, (d + 2) % 3};
  const long n = b.cells[d];
  const long s = b.stride[d];
  const auto& W = b.W.v;
  for (long c = 0; c < b.cells[t[1]]; ++c)
    for (long a = 0; a < b.cells[t[0]]; ++a) {
      std::array<long, 3> ijk{0, 0, 0};
      ijk[t[0]] = a;
      ijk[t[1]] = c;
      const long base = b.index(ijk[0], ijk[1], ijk[2]);
      // Face f lies between cells f - 1 and f of the line (f = 0 and n: the block's faces, with
      // the halo cell beyond them).
      for (long f = 0; f <= n; ++f) {
        const long L = base + (f - 1) * s, R = base + f * s;
        std::array<std::size_t, 3> fi{std::size_t(ijk[0]), std::size_t(ijk[1]),
                                      std::size_t(ijk[2])};
        fi[std::size_t(d)] = std::size_t(f);
        const std::size_t m = S.index(fi[0], fi[1], fi[2]);
        const double sx = S.x[m], sy = S.y[m], sz = S.z[m];
        const double s2 = sx * sx + sy * sy + sz * sz;
        std::array<long, 3> cl = ijk, cr = ijk;
        cl[std::size_t(d)] = std::max(f - 1, 0L);
        cr[std::size_t(d)] = std::min(f, n - 1);
        const double V = 0.5 * (b.volume(cl[0], cl[1], cl[2]) + b.volume(cr[0], cr[1], cr[2]));
        const double rho_l = W[0][L], rho_r = W[0][R];
        const double th_l = W[4][L] / rho_l, th_r = W[4][R] / rho_r;  // p / rho
        const double T = 0.5 * T_of * (th_l + th_r);
        const double mu = sutherlandViscosity(T, s_.sutherland);
        const double mu_t =
            b.mu_t.empty() ? 0.0 : 0.5 * (b.mu_t[std::size_t(L)] + b.mu_t[std::size_t(R)]);
        const double du = W[1][R] - W[1][L], dv = W[2][R] - W[2][L], dw = W[3][R] - W[3][L];
        const double k = (mu + mu_t) * inv_re / V;
        const double dun = (du * sx + dv * sy + dw * sz) / 3.0;
        const double tx = k * (s2 * du + dun * sx), ty = k * (s2 * dv + dun * sy),
                     tz = k * (s2 * dw + dun * sz);
        const double uf = 0.5 * (W[1][L] + W[1][R]), vf = 0.5 * (W[2][L] + W[2][R]),
                     wf = 0.5 * (W[3][L] + W[3][R]);
        const double conduction = (mu / s_.prandtl + mu_t / s_.prandtl_turbulent) * inv_re * heat *
                                  (th_r - th_l) * s2 / V;
        const double energy = uf * tx + vf * ty + wf * tz + conduction;
        const double fv[5] = {0.0, tx, ty, tz, energy};
        // Out of L, into R (halo cells take nothing).
        if (f > 0)
          for (int v = 1; v < kVars; ++v) b.R.v[v][std::size_t(L)] -= fv[v];
        if (f < n)
          for (int v = 1; v < kVars; ++v) b.R.v[v][std::size_t(R)] += fv[v];
        lambda[m] = radius_factor * (mu + mu_t) / (0.5 * (rho_l + rho_r)) * inv_re * s2 / V;
      }
    }
}

Eigen::Vector3d wallViscousForce(const FlowBlock& b, int face, long a, long c,
                                 const ViscousSettings& s) {
  // The thin layer keeps the derivatives along the block's viscous direction only: a wall
  // across another direction (a body wrapped into a wing grid's root plane) has no stress in
  // the equations, and none in the loads either.
  if (!s.full_terms && face / 2 != b.viscous_direction) return Eigen::Vector3d::Zero();
  const double T_of = s.gamma * s.mach * s.mach;
  const auto in = faceCell(b, face, a, c, 1), halo = faceCell(b, face, a, c, -1);
  const long mi = b.index(in[0], in[1], in[2]), mh = b.index(halo[0], halo[1], halo[2]);
  const Eigen::Vector3d S_in = -outwardArea(b, face, a, c);  // into the flow
  const double s2 = S_in.squaredNorm();
  const auto& W = b.W.v;
  const double T = 0.5 * T_of * (W[4][mi] / W[0][mi] + W[4][mh] / W[0][mh]);
  const double mu = sutherlandViscosity(T, s.sutherland);
  const double mu_t =
      b.mu_t.empty() ? 0.0 : 0.5 * (b.mu_t[std::size_t(mi)] + b.mu_t[std::size_t(mh)]);
  const Eigen::Vector3d du(W[1][mi] - W[1][mh], W[2][mi] - W[2][mh], W[3][mi] - W[3][mh]);
  const double k = (mu + mu_t) / (s.reynolds * b.volume(in[0], in[1], in[2]));
  // tau . S_in: the traction times the area.
  return k * (s2 * du + du.dot(S_in) / 3.0 * S_in);
}

}  // namespace gustwb::flow
