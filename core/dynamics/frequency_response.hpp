// The response of the modal equations (structural_model.hpp) to a harmonic gust when the loads
// are linear in the motion and the gust (the quasi-steady model of Eqs. 7-8, the indicial strip
// model):
//
//   M_i (q_i'' + 2 zeta_i omega_i q_i' + omega_i^2 q_i) = F_i,   F = A(omega) q + b(omega) W / V,
//
// so that with w_g = W e^{i omega t}:  q = [K - omega^2 M + i omega C - A(omega)]^-1 b W / V,
// K = diag(M_i omega_i^2), C = diag(2 M_i zeta_i omega_i). For the frequency-domain answer to
// continuous turbulence: sigma_y^2 = integral of |H_y(omega)|^2 Phi_w(omega) d omega.
// SI throughout: q_i in the modes' units, F_i [N per unit q_i], omega [rad/s], W [m/s].
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Core>

#include "gustwb/structural_model.hpp"

namespace gustwb::dynamics {

// Loads with no lag: F = A_q q + A_qdot q' + b (w_g / V), and dCL = cl_q . q + cl_qdot . q' +
// cl_w w_g / V, dCm the same way.
struct LinearLoads {
  Eigen::MatrixXd A_q, A_qdot;  // [N per unit q_j per unit q_i], [N s ...]
  Eigen::VectorXd b;            // [N per unit q_i per unit w_g / V]
  Eigen::RowVectorXd cl_q, cl_qdot, cm_q, cm_qdot;
  double cl_w = 0.0, cm_w = 0.0;
};

// Loads at one frequency: F = A q + b W / V, dCL = cl_q . q + cl_w W / V, dCm likewise.
struct HarmonicLoads {
  Eigen::MatrixXcd A;
  Eigen::VectorXcd b;
  Eigen::RowVectorXcd cl_q, cm_q;
  std::complex<double> cl_w, cm_w;
};

// Loads with no lag at omega [rad/s]: A = A_q + i omega A_qdot, and so on.
HarmonicLoads atFrequency(const LinearLoads& loads, double omega);

// A model whose loads are linear in the motion and the gust, so that its response can be found
// in the frequency domain (core models only: QuasiSteady, IndicialStrip).
class LinearAerodynamics {
 public:
  virtual ~LinearAerodynamics() = default;
  // After bind.
  virtual HarmonicLoads harmonicLoads(double omega) const = 0;
  virtual double liftSlope() const = 0;  // CL_alpha [1/rad], the steady one
};

// Transfer functions per unit W [m/s] at one omega [rad/s].
struct HarmonicResponse {
  Eigen::VectorXcd q;       // [q_unit per m/s]
  std::complex<double> dn;  // load factor of the plunge mode, q'' / g [g per m/s]
  std::complex<double> cl;  // [per m/s]
  std::complex<double> cm;  // [per m/s]
};

// plunge: the index of the plunge mode in modes (dn is 0 without one, -1); V [m/s], g [m/s^2].
HarmonicResponse harmonicResponse(const std::vector<Mode>& modes, const HarmonicLoads& loads,
                                  double V, double g, int plunge, double omega);
inline HarmonicResponse harmonicResponse(const std::vector<Mode>& modes, const LinearLoads& loads,
                                         double V, double g, int plunge, double omega) {
  return harmonicResponse(modes, atFrequency(loads, omega), V, g, plunge, omega);
}

}  // namespace gustwb::dynamics
