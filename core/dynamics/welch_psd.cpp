#include "dynamics/welch_psd.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

#include <unsupported/Eigen/FFT>

namespace gustwb::dynamics {

PowerSpectrum welch(std::span<const double> x, double dt, std::size_t segment) {
  const std::size_t N = segment;
  if (N < 2 || (N & (N - 1)) != 0 || N > x.size())
    throw std::invalid_argument("welch: the segment (" + std::to_string(N) +
                                ") must be a power of two, 2 to the record's " +
                                std::to_string(x.size()) + " samples");
  // Hann window (periodic) and its power U.
  std::vector<double> window(N);
  double U = 0.0;
  for (std::size_t j = 0; j < N; ++j) {
    window[j] = 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * double(j) / double(N)));
    U += window[j] * window[j];
  }
  PowerSpectrum out;
  out.frequency.resize(N / 2 + 1);
  out.density.assign(N / 2 + 1, 0.0);
  const double fs = 1.0 / dt;
  for (std::size_t m = 0; m <= N / 2; ++m) out.frequency[m] = double(m) * fs / double(N);
  Eigen::FFT<double> fft;
  std::vector<double> piece(N);
  std::vector<std::complex<double>> X;
  for (std::size_t start = 0; start + N <= x.size(); start += N / 2) {
    double mean = 0.0;
    for (std::size_t j = 0; j < N; ++j) mean += x[start + j];
    mean /= double(N);
    for (std::size_t j = 0; j < N; ++j) piece[j] = window[j] * (x[start + j] - mean);
    fft.fwd(X, piece);
    for (std::size_t m = 0; m <= N / 2; ++m) out.density[m] += std::norm(X[m]);
    ++out.segments;
  }
  for (std::size_t m = 0; m <= N / 2; ++m) {
    const double c = (m == 0 || m == N / 2) ? 1.0 : 2.0;
    out.density[m] *= c / (fs * U * double(out.segments));
  }
  return out;
}

std::size_t welchSegment(std::size_t n, std::size_t segments) {
  // K half-overlapping segments of N take (K + 1) N / 2 samples.
  std::size_t N = 16;
  if ((segments + 1) * N / 2 > n) return 0;
  while ((segments + 1) * (2 * N) / 2 <= n) N *= 2;
  return N;
}

}  // namespace gustwb::dynamics
