// The damped modes of a uniformly sampled response by the matrix pencil method (Hua and Sarkar,
// IEEE Trans. Acoust. Speech Signal Process. 38(5), 1990, pp. 814-824): the samples y_k, k = 0
// .. N-1, are fitted by
//
//   y_k = sum_i R_i z_i^k,   z_i = exp(s_i dt),   s_i = sigma_i + j omega_i,
//
// from the Hankel matrix of the samples (pencil parameter L = N/3): its SVD keeps M singular
// values (the model order: those above threshold x the largest, or M given), the poles z_i are
// the eigenvalues of V1^+ V2 (V1, V2: the kept right singular vectors without their last and
// first rows), and the residues R_i the least-squares solution of the Vandermonde system.
// Frequency f = omega / 2 pi, damping ratio zeta = -sigma / |s| (positive: decaying).
//
// Units: dt in seconds (or any time unit: f and sigma are then per that unit).
#pragma once

#include <complex>
#include <span>
#include <vector>

namespace gustwb::dynamics {

struct PencilMode {
  double frequency = 0.0;  // omega / 2 pi [1 / time unit]; 0 for a real pole
  double damping = 0.0;    // zeta = -sigma / |s| [-]; +1 (-1) for a decaying (growing) real pole
  double sigma = 0.0;      // [1 / time unit]
  double amplitude = 0.0;  // |R| of a real pole, 2 |R| of a conjugate pair: the cosine's amplitude
  double phase = 0.0;      // arg R [rad]
};

struct PencilFit {
  std::vector<PencilMode> modes;  // each conjugate pair once, by amplitude, largest first
  int order = 0;                  // M: poles fitted (a pair counts two)
  double residual = 0.0;          // ||y - fit|| / ||y||
};

// Throws gustwb::Error for fewer than 8 samples, dt <= 0, an order that does not fit
// (order > N/3), or a signal of zeros.
PencilFit matrixPencil(std::span<const double> y, double dt, int order = 0,
                       double threshold = 1e-4);

}  // namespace gustwb::dynamics
