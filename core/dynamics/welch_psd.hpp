// The power spectral density of a uniformly sampled record by Welch's method (Welch, IEEE
// Trans. Audio Electroacoust. 15(2), 1967, pp. 70-73): Hann-windowed segments, overlapping by
// half, each less its mean, averaged periodograms:
//
//   P(f_m) = c_m / (f_s U K) sum_k |sum_j w_j x_{k,j} e^{-2 pi i j m / N}|^2,
//   U = sum_j w_j^2,  f_s = 1 / dt,  f_m = m f_s / N,  c_m = 2 (1 at f = 0 and at Nyquist),
//
// one-sided, so that the sum of P df over m = 0 .. N/2 is the record's variance (less the
// segment means). Units: dt in any time unit; f is per that unit, P in x^2 per that frequency.
#pragma once

#include <span>
#include <vector>

namespace gustwb::dynamics {

struct PowerSpectrum {
  std::vector<double> frequency;  // f_m, m = 0 .. N/2 [1 / time unit]
  std::vector<double> density;    // P(f_m) [x^2 per (1 / time unit)]
  std::size_t segments = 0;       // K, the periodograms averaged
  double df() const { return frequency.size() > 1 ? frequency[1] : 0.0; }
};

// segment: N, a power of two not longer than the record (throws std::invalid_argument else).
PowerSpectrum welch(std::span<const double> x, double dt, std::size_t segment);

// The longest power-of-two segment that still gives at least `segments` half-overlapping
// segments in n samples (at least 16 samples; 0 when n is shorter than that).
std::size_t welchSegment(std::size_t n, std::size_t segments);

}  // namespace gustwb::dynamics
