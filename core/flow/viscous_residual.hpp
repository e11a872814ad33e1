// The viscous terms of the thin-layer Navier-Stokes equations (Baldwin and Lomax, AIAA 78-257;
// the paper's solver): in each block only the derivatives along one grid direction, the one
// normal to its walls, are kept, second-order central in finite-volume form. Through a face S
// between cells L and R of that direction, with V_f = (V_L + V_R) / 2 and the gradient of any
// q taken as (q_R - q_L) S / V_f,
//
//   tau . S = (mu / Re) / V_f [ |S|^2 du + (du . S) S / 3 ]           (Stokes, thin layer)
//   q . S   = -(mu / (Pr Re) + mu_t / (Pr_t Re)) gamma / (gamma - 1) d(p / rho) |S|^2 / V_f
//
// and the face's viscous flux [0, tau . S, u_f . tau . S - q . S] leaves R (the net inviscid
// outflow) on the L side and enters it on the R side. mu is Sutherland's law of the face's
// temperature plus the eddy viscosity mu_t of the turbulence model.
//
// Nondimensional as the solver (flow/flow_block.hpp): mu by mu_inf, T by T_inf, so that
// T = gamma M^2 p / rho and Re = rho_inf V_inf c / mu_inf.
//
// The LU-SGS diagonal takes each face's viscous spectral radius,
//   lambda_v = 2 max(4/3, gamma / Pr) mu / (rho Re) |S|^2 / V_f,
// in FlowBlock::viscous_lambda (flow/lusgs.hpp adds it to the inviscid one).
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "flow/boundaries.hpp"
#include "flow/flow_block.hpp"

namespace gustwb::flow {

struct ViscousSettings {
  double reynolds = 0.0;  // rho_inf V_inf c / mu_inf; 0: inviscid
  double mach = 0.0;      // M_inf (for T = gamma M^2 p / rho)
  double gamma = 1.4;
  double prandtl = 0.72;  // laminar
  double prandtl_turbulent = 0.9;
  double sutherland = 110.4 / 288.15;  // S / T_inf (S = 110.4 K)
  bool adiabatic_walls = true;
  double wall_temperature = 1.0;  // isothermal walls [T_inf]
  bool full_terms = false;        // every derivative in every direction instead of the thin layer
};

// Sutherland's law: mu / mu_inf = T^(3/2) (1 + S) / (T + S), T and S in units of T_inf.
inline double sutherlandViscosity(double T, double S) {
  return T * std::sqrt(T) * (1.0 + S) / (T + S);
}

// The viscous force of the flow on one wall face (block face `face`, face cell (a, c)): its
// traction times its area [rho_inf V_inf^2 c^2]; zero on a face across another direction than
// the block's viscous one (thin layer), as the equations have it.
Eigen::Vector3d wallViscousForce(const FlowBlock& b, int face, long a, long c,
                                 const ViscousSettings& settings);

// The full viscous terms' per-cell work arrays (cell gradients of u, v, w and p / rho; cell
// centres), kept between evaluations so that a residual allocates nothing.
struct FullTermsScratch {
  std::array<std::vector<Eigen::Vector3d>, 4> grad;
  std::vector<Eigen::Vector3d> centre;
};

// The full viscous terms (flow/full_viscous_terms.cpp): subtracts their fluxes from R and fills
// b.viscous_lambda of every direction that is not thin.
void addFullViscousTerms(FlowBlock& b, const ViscousSettings& settings, FullTermsScratch& scratch);

class ViscousResidual {
 public:
  explicit ViscousResidual(const ViscousSettings& settings) : s_(settings) {}

  // Subtracts the viscous fluxes from R (halos valid: the walls' no-slip halos included) and
  // fills b.viscous_lambda of the block's viscous direction (of every direction with the full
  // terms).
  void add(FlowBlock& b);

  const ViscousSettings& settings() const { return s_; }

 private:
  ViscousSettings s_;
  FullTermsScratch scratch_;
};

}  // namespace gustwb::flow
