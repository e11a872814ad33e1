#include "dynamics/pratt_walker.hpp"

namespace gustwb::dynamics {

PrattWalker prattWalker(double mass, double rho, double chord, double area, double cl_alpha,
                        double U, double V, double g) {
  PrattWalker p;
  p.mu_g = 2.0 * mass / (rho * chord * cl_alpha * area);
  p.K_g = 0.88 * p.mu_g / (5.3 + p.mu_g);
  p.dn = p.K_g * rho * U * V * cl_alpha * area / (2.0 * mass * g);
  return p;
}

}  // namespace gustwb::dynamics
