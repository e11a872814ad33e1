// The Pratt-Walker gust load factor (Pratt and Walker, NACA Report 1206, 1954; the discrete gust
// of the airworthiness codes before CS-25 / FAR 25 Amdt. 25-86): a rigid aircraft free in plunge
// in a 1-cos gust of H = 12.5 c, its unsteady lift (Kuessner, Wagner) folded into one
// alleviation factor of the mass ratio:
//
//   mu_g = 2 (W / S) / (rho c a g) = 2 m / (rho c a S),   K_g = 0.88 mu_g / (5.3 + mu_g),
//   dn = K_g rho U V a S / (2 m g)        [g]
//
// with the gust U and the flight speed V true (the codes' EAS form, rho0 U_e V_e, is the same
// product). SI: m [kg], rho [kg/m^3], c [m], S [m^2], a = CL_alpha [1/rad], U and V [m/s].
#pragma once

namespace gustwb::dynamics {

struct PrattWalker {
  double mu_g = 0.0;  // mass ratio [-]
  double K_g = 0.0;   // gust alleviation factor [-]
  double dn = 0.0;    // load factor increment [g]
};

PrattWalker prattWalker(double mass, double rho, double chord, double area, double cl_alpha,
                        double U, double V, double g);

}  // namespace gustwb::dynamics
