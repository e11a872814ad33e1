// A realisation of a stationary Gaussian process along a line from its one-sided PSD, by the
// inverse FFT of random Fourier coefficients (Shinozuka and Deodatis, Appl. Mech. Rev. 44,
// 1991, with Gaussian rather than fixed amplitudes, so that every realisation is Gaussian and
// only their average follows the spectrum):
//
//   w_j = sum_n [a_n cos(Omega_n x_j) + b_n sin(Omega_n x_j)],   x_j = j dx,  j = 0 .. N-1,
//   Omega_n = 2 pi n / (N dx),  a_n, b_n ~ N(0, Phi(Omega_n) dOmega),  dOmega = 2 pi / (N dx),
//
// over the components n = 1 .. with Omega_n <= Omega_max (band-limited: nothing above it),
// so that E[w_j^2] = sum_n Phi(Omega_n) dOmega. Units are the caller's (x and Omega reciprocal).
//
// The random numbers: std::mt19937_64 (its sequence is fixed by the C++ standard), uniform by
// its top 53 bits, normal by Box-Muller; the same seed gives the same realisation, bit for bit,
// on one build.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

namespace gustwb::von_karman {

struct SynthesisGrid {
  std::size_t samples = 0;  // N, a power of two
  double dx = 0.0;          // sample spacing
  double omega_max = 0.0;   // the band limit (no component above it)
};

std::vector<double> synthesise(const std::function<double(double)>& phi, const SynthesisGrid& grid,
                               std::uint64_t seed);

}  // namespace gustwb::von_karman
