// The response of the modal equations (structural_model.hpp) to a harmonic gust when the loads
// are linear in the motion and the gust and have no lag (the quasi-steady model, Eqs. 7-8):
//
//   M_i (q_i'' + 2 zeta_i omega_i q_i' + omega_i^2 q_i) = F_i,
//   F = A_q q + A_qdot q' + b (w_g / V),
//
// so that with w_g = W e^{i omega t}:  q = [K - omega^2 M + i omega C - A_q - i omega A_qdot]^-1
// b W / V, K = diag(M_i omega_i^2), C = diag(2 M_i zeta_i omega_i). For the frequency-domain
// answer to continuous turbulence: sigma_y^2 = integral of |H_y(omega)|^2 Phi_w(omega) d omega.
// SI throughout: q_i in the modes' units, F_i [N per unit q_i], omega [rad/s], W [m/s].
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Core>

#include "gustwb/structural_model.hpp"

namespace gustwb::dynamics {

// The coefficients of the loads, as above; and of dCL and dCm, the same way
// (dCL = cl_q . q + cl_qdot . q' + cl_w w_g / V).
struct LinearLoads {
  Eigen::MatrixXd A_q, A_qdot;  // [N per unit q_j per unit q_i], [N s ...]
  Eigen::VectorXd b;            // [N per unit q_i per unit w_g / V]
  Eigen::RowVectorXd cl_q, cl_qdot, cm_q, cm_qdot;
  double cl_w = 0.0, cm_w = 0.0;
};

// Transfer functions per unit W [m/s] at one omega [rad/s].
struct HarmonicResponse {
  Eigen::VectorXcd q;       // [q_unit per m/s]
  std::complex<double> dn;  // load factor of the plunge mode, q'' / g [g per m/s]
  std::complex<double> cl;  // [per m/s]
  std::complex<double> cm;  // [per m/s]
};

// plunge: the index of the plunge mode in modes (dn is 0 without one, -1); V [m/s], g [m/s^2].
HarmonicResponse harmonicResponse(const std::vector<Mode>& modes, const LinearLoads& loads,
                                  double V, double g, int plunge, double omega);

}  // namespace gustwb::dynamics
