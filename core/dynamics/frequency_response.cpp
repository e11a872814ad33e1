#include "dynamics/frequency_response.hpp"

#include <Eigen/LU>

namespace gustwb::dynamics {

HarmonicLoads atFrequency(const LinearLoads& L, double omega) {
  using C = std::complex<double>;
  const C i_omega(0.0, omega);
  HarmonicLoads h;
  h.A = L.A_q.cast<C>() + i_omega * L.A_qdot.cast<C>();
  h.b = L.b.cast<C>();
  h.cl_q = L.cl_q.cast<C>() + i_omega * L.cl_qdot.cast<C>();
  h.cm_q = L.cm_q.cast<C>() + i_omega * L.cm_qdot.cast<C>();
  h.cl_w = L.cl_w;
  h.cm_w = L.cm_w;
  return h;
}

HarmonicResponse harmonicResponse(const std::vector<Mode>& modes, const HarmonicLoads& loads,
                                  double V, double g, int plunge, double omega) {
  using C = std::complex<double>;
  const auto n = Eigen::Index(modes.size());
  const C i_omega(0.0, omega);
  Eigen::MatrixXcd Z = -loads.A;
  for (Eigen::Index k = 0; k < n; ++k) {
    const Mode& m = modes[std::size_t(k)];
    Z(k, k) +=
        m.generalized_mass * (m.omega * m.omega - omega * omega + 2.0 * m.zeta * m.omega * i_omega);
  }
  HarmonicResponse r;
  r.q = Z.partialPivLu().solve(loads.b / V);  // per unit W
  r.dn = plunge >= 0 ? -omega * omega * r.q(plunge) / g : C(0.0);
  // Row times column, no conjugation.
  r.cl = (loads.cl_q * r.q).value() + loads.cl_w / V;
  r.cm = (loads.cm_q * r.q).value() + loads.cm_w / V;
  return r;
}

}  // namespace gustwb::dynamics
