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

// The same over a plane, periodic across it: a field w(x_j, y_l), x_j = j dx (j < N), y_l = l dy
// (l < M, M >= 2 a power of two, the period M dy), of the components
//
//   w = sum_{n >= 1, m} [a_nm cos(Omega_n x + Omega_m y) + b_nm sin(Omega_n x + Omega_m y)],
//   Omega_m = 2 pi m / (M dy),  -M/2 < m <= M/2,  a_nm, b_nm ~ N(0, 2 dOmega_1 S_nm),
//
// S_nm the two-sided plane spectrum phi2 over the m-th band of Omega_2 (half way to its
// neighbours), aliased as the rows' sampling aliases it: the band's interval and those 2 pi / dy
// and 4 pi / dy away on either side, and an even share of what lies beyond (each by 8-point
// Gauss-Legendre in theta, Omega_2 = knee(Omega_1) tan(theta), knee the scale over which phi2
// varies in Omega_2, so that a band far wider than the spectrum's peak is integrated as well as a
// narrow one). So along every line y = const the variance of component n is the line's,
// phi(Omega_n) dOmega_1, whatever M (the line spectrum is that of synthesise()), and between rows
// the correlation is phi2's at the bands' resolution. Omega_n
// <= grid.omega_max as there. Returned row by row: w[l * N + j].
std::vector<double> synthesisePlane(const std::function<double(double, double)>& phi2,
                                    const std::function<double(double)>& knee,
                                    const SynthesisGrid& grid, std::size_t rows, double dy,
                                    std::uint64_t seed);

}  // namespace gustwb::von_karman
