// Inline building blocks of the inviscid flux schemes through a moving face: the exact flux,
// Roe's average and wave decomposition. Flux plugins share them through this header.
//
// Nondimensional (rho_inf, V_inf, c): p by rho_inf V_inf^2, E = p / (gamma - 1) + rho |u|^2 / 2.
// The face has unit normal n and normal speed v_g (grid velocity minus gust, field-velocity
// method); the relative normal velocity is U = u . n - v_g. The flux per unit area is
//
//   F = [rho U,  rho u U + p n,  E U + p (u . n)].
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "gustwb/error.hpp"
#include "gustwb/flux_scheme.hpp"
#include "gustwb/params.hpp"

namespace gustwb::euler {

using Conserved = std::array<double, 5>;  // rho, rho u, rho v, rho w, E

struct Primitive {
  double rho, u, v, w, p;
};

struct Face {
  double nx, ny, nz;  // unit normal, left to right
  double v_g;         // normal speed of the face [V_inf]
};

inline double normalVelocity(const Primitive& q, const Face& f) {
  return q.u * f.nx + q.v * f.ny + q.w * f.nz;
}

inline double totalEnergy(const Primitive& q, double gamma) {
  return q.p / (gamma - 1.0) + 0.5 * q.rho * (q.u * q.u + q.v * q.v + q.w * q.w);
}

inline double soundSpeed(const Primitive& q, double gamma) {
  return std::sqrt(gamma * q.p / q.rho);
}

inline Conserved conserved(const Primitive& q, double gamma) {
  return {q.rho, q.rho * q.u, q.rho * q.v, q.rho * q.w, totalEnergy(q, gamma)};
}

// The exact flux through the moving face, per unit area.
inline Conserved exactFlux(const Primitive& q, const Face& f, double gamma) {
  const double vn = normalVelocity(q, f);
  const double U = vn - f.v_g;
  const double E = totalEnergy(q, gamma);
  return {q.rho * U, q.rho * q.u * U + q.p * f.nx, q.rho * q.v * U + q.p * f.ny,
          q.rho * q.w * U + q.p * f.nz, E * U + q.p * vn};
}

// Roe's average state and its waves across the face (Roe 1981; Blazek, Computational Fluid
// Dynamics, 2nd ed., Sec. 4.3.3): eigenvalues U - a, U (entropy and shear), U + a of the
// flux Jacobian relative to the moving face, and the waves' contributions.
struct RoeWaves {
  double U;                  // relative normal velocity of the average state
  double a;                  // its speed of sound
  double rho;                // its density
  Conserved acoustic_minus;  // alpha_1 r_1 (lambda = U - a)
  Conserved acoustic_plus;   // alpha_5 r_5 (lambda = U + a)
  Conserved entropy;         // alpha_2 r_2 (lambda = U)
  Conserved shear;           // the two shear waves together (lambda = U)
};

inline RoeWaves roeWaves(const Primitive& l, const Primitive& r, const Face& f, double gamma) {
  const double sl = std::sqrt(l.rho), sr = std::sqrt(r.rho), inv = 1.0 / (sl + sr);
  const double wl = sl * inv, wr = sr * inv;
  const double u = wl * l.u + wr * r.u, v = wl * l.v + wr * r.v, w = wl * l.w + wr * r.w;
  // H = (E + p) / rho averaged with sqrt(rho) weights: sqrt(rho) H = (E + p) / sqrt(rho).
  const double H = ((totalEnergy(l, gamma) + l.p) / sl + (totalEnergy(r, gamma) + r.p) / sr) * inv;
  const double q2 = u * u + v * v + w * w;
  const double a2 = std::max((gamma - 1.0) * (H - 0.5 * q2), 1e-300);
  const double a = std::sqrt(a2);
  const double vn = u * f.nx + v * f.ny + w * f.nz;
  const double rho = sl * sr;

  const double dp = r.p - l.p, drho = r.rho - l.rho;
  const double du = r.u - l.u, dv = r.v - l.v, dw = r.w - l.w;
  const double dvn = du * f.nx + dv * f.ny + dw * f.nz;

  RoeWaves waves{};
  waves.U = vn - f.v_g;
  waves.a = a;
  waves.rho = rho;
  const double inv_a2 = 1.0 / a2;
  const double a1 = 0.5 * (dp - rho * a * dvn) * inv_a2;
  const double a5 = 0.5 * (dp + rho * a * dvn) * inv_a2;
  const double a2s = drho - dp * inv_a2;
  waves.acoustic_minus = {a1, a1 * (u - a * f.nx), a1 * (v - a * f.ny), a1 * (w - a * f.nz),
                          a1 * (H - a * vn)};
  waves.acoustic_plus = {a5, a5 * (u + a * f.nx), a5 * (v + a * f.ny), a5 * (w + a * f.nz),
                         a5 * (H + a * vn)};
  waves.entropy = {a2s, a2s * u, a2s * v, a2s * w, a2s * 0.5 * q2};
  const double sx = du - dvn * f.nx, sy = dv - dvn * f.ny, sz = dw - dvn * f.nz;
  waves.shear = {0.0, rho * sx, rho * sy, rho * sz, rho * (u * du + v * dv + w * dw - vn * dvn)};
  return waves;
}

// Harten's entropy fix: |lambda| below delta is replaced by (lambda^2 + delta^2) / (2 delta).
// Branch-free (a select), so that the batch loops below vectorise; 1 / delta is the caller's.
inline double fixedAbs(double lambda, double delta, double inv_delta) {
  const double m = std::abs(lambda);
  const double smooth = 0.5 * (lambda * lambda + delta * delta) * inv_delta;
  return m >= delta ? m : smooth;
}

// Harten's entropy fix, the two halves of it. On the acoustic waves U -+ a, the genuinely
// nonlinear fields, it keeps an expansion from becoming an expansion shock at a sonic point
// (Harten and Hyman, J. Comput. Phys. 50, 1983): delta = acoustic (|U| + a). On the entropy and
// shear waves (lambda = U) it keeps |lambda| differentiable where U changes sign, which the
// steady Euler solution needs to converge (without it the M 0.5 NACA 0012 cruise on 129 x 33
// stalls near 3 orders): delta = linear (|U| + a), in inviscid flow only. In a boundary layer
// the faces along the wall have U near 0, and delta there would be a numerical viscosity of
// about 0.1 a against the physical 1 / (Re h): skin friction at M 0.2 came out 9-18 % high
// with it (tests/verification/flat_plate), so with viscous terms the linear waves keep |U|.
// A wing's trailing vortex sheet, captured on a few cells of its wake, wants more: the faces of
// the cells where the grid expects it (FaceStates::sheet) take delta = sheet (|U| + a). With 0.1
// there the ONERA M6's medium grid stalls near 5.5 orders, its largest residual in the sheet's
// cells; with 0.3 there it falls 8 (docs/onera_m6_results.md), its loads unchanged to 4 digits.
struct EntropyFix {
  double acoustic = 0.1, linear = 0.1;

  // A scheme's three parameters for it, entropy_fix, entropy_fix_linear and entropy_fix_sheet,
  // and their values.
  static void declare(ParamSchema& s) {
    s.real("entropy_fix")
        .unit("-")
        .byDefault(0.1)
        .atLeast(0.0)
        .atMost(1.0)
        .doc(
            "Harten's entropy fix of the acoustic waves: delta = entropy_fix (|U| + a) of Roe's "
            "average state");
    s.real("entropy_fix_linear")
        .unit("-")
        .byDefault(0.1)
        .atLeast(0.0)
        .atMost(1.0)
        .doc(
            "The same on the entropy and shear waves, in inviscid flow only (with viscous "
            "terms they keep |U|, as a boundary layer needs)");
    s.real("entropy_fix_sheet")
        .unit("-")
        .byDefault(0.3)
        .atLeast(0.0)
        .atMost(1.0)
        .doc(
            "entropy_fix_linear on the faces of the cells where the grid expects a captured "
            "vortex sheet (wing_c_h's wake_sheet_rows), in inviscid flow only: the ONERA M6 "
            "Euler medium level, stalled near 5.5 orders with 0.1 there, falls 8 with 0.3");
  }
  static EntropyFix read(const ParamSet& p) {
    return {p.real("entropy_fix"), p.real("entropy_fix_linear")};
  }
  // The fix on the faces of a vortex sheet (FaceStates::sheet): entropy_fix_sheet on the linear
  // waves. (A fix of its own, not a third member: a third member, with the flags in HLLEW's
  // blended batch, made the M6 wing's iteration 3-5 % dearer, flags or none.)
  static EntropyFix readSheet(const ParamSet& p) {
    return {p.real("entropy_fix"), p.real("entropy_fix_sheet")};
  }
  // The fix in this gas: no linear fix in a viscous flow.
  EntropyFix in(const GasModel& gas) const { return {acoustic, gas.viscous ? 0.0 : linear}; }
};

// Roe's flux, F = (F_L + F_R) / 2 - sum |lambda_k| alpha_k r_k / 2, with the entropy fix.
inline Conserved roeFlux(const Conserved& fl, const Conserved& fr, const RoeWaves& w,
                         const EntropyFix& fix) {
  const double speed = std::abs(w.U) + w.a;
  const double delta = fix.acoustic * speed, inv_delta = 1.0 / delta;
  const double delta0 = fix.linear * speed, inv_delta0 = 1.0 / delta0;
  const double lm = fixedAbs(w.U - w.a, delta, inv_delta), l0 = fixedAbs(w.U, delta0, inv_delta0),
               lp = fixedAbs(w.U + w.a, delta, inv_delta);
  Conserved out;
  for (int k = 0; k < 5; ++k)
    out[k] =
        0.5 * (fl[k] + fr[k]) - 0.5 * (lm * w.acoustic_minus[k] + l0 * (w.entropy[k] + w.shear[k]) +
                                       lp * w.acoustic_plus[k]);
  return out;
}

inline Conserved roeFlux(const Primitive& l, const Primitive& r, const Face& f, double gamma,
                         const EntropyFix& fix) {
  return roeFlux(exactFlux(l, f, gamma), exactFlux(r, f, gamma), roeWaves(l, r, f, gamma), fix);
}

// Einfeldt's HLLE signal speeds relative to the face: b- <= 0 <= b+.
struct SignalSpeeds {
  double minus, plus;
};

inline SignalSpeeds einfeldtSpeeds(const Primitive& l, const Primitive& r, const Face& f,
                                   double gamma, const RoeWaves& w) {
  const double ul = normalVelocity(l, f) - f.v_g, ur = normalVelocity(r, f) - f.v_g;
  return {std::min({0.0, w.U - w.a, ul - soundSpeed(l, gamma)}),
          std::max({0.0, w.U + w.a, ur + soundSpeed(r, gamma)})};
}

// HLLE (Harten, Lax, van Leer 1983; Einfeldt 1988):
//   F = (b+ F_L - b- F_R + b+ b- (Q_R - Q_L)) / (b+ - b-).
inline Conserved hlleFlux(const Conserved& fl, const Conserved& fr, const Conserved& ql,
                          const Conserved& qr, const SignalSpeeds& b) {
  const double inv = 1.0 / (b.plus - b.minus);
  Conserved out;
  for (int k = 0; k < 5; ++k)
    out[k] = (b.plus * fl[k] - b.minus * fr[k] + b.plus * b.minus * (qr[k] - ql[k])) * inv;
  return out;
}

inline Conserved hlleFlux(const Primitive& l, const Primitive& r, const Face& f, double gamma,
                          const SignalSpeeds& b) {
  return hlleFlux(exactFlux(l, f, gamma), exactFlux(r, f, gamma), conserved(l, gamma),
                  conserved(r, gamma), b);
}

// Stores face k's flux per unit area F times the face's area.
inline void storeFlux(const FaceFluxes& out, std::size_t k, const Conserved& F, double area) {
  out.mass[k] = F[0] * area;
  out.momentum_x[k] = F[1] * area;
  out.momentum_y[k] = F[2] * area;
  out.momentum_z[k] = F[3] * area;
  out.energy[k] = F[4] * area;
}

// Throws the error of forEachFace for the first face of a batch with an inadmissible state.
[[noreturn]] void GUSTWB_API throwInadmissibleFace(const FaceStates& in, const char* scheme);

// Runs a per-face kernel (l, r, face) -> flux per unit area over a batch, after checking that
// both states are admissible, and stores flux times area. scheme names the plugin in errors.
template <class Kernel>
inline void forEachFace(const FaceStates& in, const FaceFluxes& out, const char* scheme,
                        Kernel&& kernel) {
  for (std::size_t k = 0; k < in.n; ++k) {
    const Primitive l{in.rho_l[k], in.u_l[k], in.v_l[k], in.w_l[k], in.p_l[k]};
    const Primitive r{in.rho_r[k], in.u_r[k], in.v_r[k], in.w_r[k], in.p_r[k]};
    if (!(l.rho > 0.0 && l.p > 0.0 && r.rho > 0.0 && r.p > 0.0)) throwInadmissibleFace(in, scheme);
    const Face f{in.nx[k], in.ny[k], in.nz[k], in.vn_grid[k]};
    storeFlux(out, k, kernel(l, r, f), in.area[k]);
  }
}

// The batch loop of roeFluxes; with sheet flags (FaceStates::sheet) each face's fix is
// selected from them (fix or on_sheet), without (the common case) the loop reads none.
template <bool with_sheets>
[[gnu::always_inline]] inline void roeFluxLoop(const FaceStates& in, const FaceFluxes& out,
                                               double gamma, const EntropyFix& fix,
                                               const EntropyFix& on_sheet, const char* scheme) {
  const double *rho_l = in.rho_l, *u_l = in.u_l, *v_l = in.v_l, *w_l = in.w_l, *p_l = in.p_l;
  const double *rho_r = in.rho_r, *u_r = in.u_r, *v_r = in.v_r, *w_r = in.w_r, *p_r = in.p_r;
  const double *nx = in.nx, *ny = in.ny, *nz = in.nz, *area = in.area, *vn_grid = in.vn_grid;
  const std::uint8_t* sheet = in.sheet;
  // The outputs through locals too: read through `out` the loop runs 5 % slower.
  double *mass = out.mass, *momentum_x = out.momentum_x, *momentum_y = out.momentum_y,
         *momentum_z = out.momentum_z, *energy = out.energy;
  const std::size_t n = in.n;
  double inadmissible = 0.0;  // a double, not a bool: a mask of the loop's own width
  // No face's output is another face's input (GCC does not take __restrict on locals).
#pragma GCC ivdep
  for (std::size_t k = 0; k < n; ++k) {
    const Primitive l{rho_l[k], u_l[k], v_l[k], w_l[k], p_l[k]};
    const Primitive r{rho_r[k], u_r[k], v_r[k], w_r[k], p_r[k]};
    inadmissible += (l.rho > 0.0 && l.p > 0.0 && r.rho > 0.0 && r.p > 0.0) ? 0.0 : 1.0;
    const Face f{nx[k], ny[k], nz[k], vn_grid[k]};
    Conserved F;
    if constexpr (with_sheets) {
      // The selected value, not a selected struct: a load from one of two addresses would keep
      // the loop scalar.
      const EntropyFix face{fix.acoustic, sheet[k] != 0 ? on_sheet.linear : fix.linear};
      F = roeFlux(l, r, f, gamma, face);
    } else {
      F = roeFlux(l, r, f, gamma, fix);  // the loop as it was before the flags
    }
    mass[k] = F[0] * area[k];
    momentum_x[k] = F[1] * area[k];
    momentum_y[k] = F[2] * area[k];
    momentum_z[k] = F[3] * area[k];
    energy[k] = F[4] * area[k];
  }
  if (inadmissible != 0.0) throwInadmissibleFace(in, scheme);
}

// Roe's flux over a whole batch, as forEachFace with roeFlux but in one loop without branches
// (selects only) that the compiler vectorises: the admissibility of the states is gathered
// over the batch and checked once after it. The common path of the Roe and HLLEW plugins.
// Always inlined, so that a plugin's GUSTWB_VECTOR_KERNEL clones (gustwb/vector_kernel.hpp)
// compile it for their own instruction set: called, it is the baseline one's in every clone.
// on_sheet is the fix of the faces FaceStates::sheet flags.
[[gnu::always_inline]] inline void roeFluxes(const FaceStates& in, const FaceFluxes& out,
                                             double gamma, const EntropyFix& fix,
                                             const EntropyFix& on_sheet, const char* scheme) {
  if (in.sheet)
    roeFluxLoop<true>(in, out, gamma, fix, on_sheet, scheme);
  else
    roeFluxLoop<false>(in, out, gamma, fix, on_sheet, scheme);
}

}  // namespace gustwb::euler
