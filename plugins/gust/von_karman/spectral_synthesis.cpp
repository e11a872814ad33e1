#include "spectral_synthesis.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <random>

#include <unsupported/Eigen/FFT>

namespace gustwb::von_karman {
namespace {

// A normal variate pair by Box-Muller from two uniforms in (0, 1].
class Normal {
 public:
  explicit Normal(std::uint64_t seed) : engine_(seed) {}
  std::pair<double, double> pair() {
    const double u1 = uniform(), u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double theta = 2.0 * std::numbers::pi * u2;
    return {r * std::cos(theta), r * std::sin(theta)};
  }

 private:
  // (0, 1]: the top 53 bits, plus one, over 2^53.
  double uniform() { return (double(engine_() >> 11) + 1.0) * 0x1.0p-53; }
  std::mt19937_64 engine_;
};

}  // namespace

std::vector<double> synthesise(const std::function<double(double)>& phi, const SynthesisGrid& grid,
                               std::uint64_t seed) {
  const std::size_t N = grid.samples;
  const double d_omega = 2.0 * std::numbers::pi / (double(N) * grid.dx);
  // X_n = (N / 2)(a_n - i b_n) and its conjugate at N - n: the inverse transform (with its 1/N)
  // gives w_j = a_n cos + b_n sin for each n.
  std::vector<std::complex<double>> X(N, 0.0);
  Normal normal(seed);
  for (std::size_t n = 1; n < N / 2; ++n) {
    const double Omega = double(n) * d_omega;
    if (Omega > grid.omega_max) break;
    const double sd = std::sqrt(phi(Omega) * d_omega);
    const auto [a, b] = normal.pair();
    X[n] = 0.5 * double(N) * sd * std::complex<double>(a, -b);
    X[N - n] = std::conj(X[n]);
  }
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> x;
  fft.inv(x, X);
  std::vector<double> w(N);
  for (std::size_t j = 0; j < N; ++j) w[j] = x[j].real();
  return w;
}

std::vector<double> synthesisePlane(const std::function<double(double, double)>& phi2,
                                    const std::function<double(double)>& knee,
                                    const SynthesisGrid& grid, std::size_t rows, double dy,
                                    std::uint64_t seed) {
  const std::size_t N = grid.samples, M = rows;
  const double d_omega = 2.0 * std::numbers::pi / (double(N) * grid.dx);
  const double d_omega_2 = 2.0 * std::numbers::pi / (double(M) * dy);
  // phi2 over theta_lo .. theta_hi, Omega_2 = s tan(theta), s = knee(Omega_1), by 8-point
  // Gauss-Legendre (an edge at +-infinity is theta = +-pi/2).
  static constexpr double kNode[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                      -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                      0.7966664774136267,  0.9602898564975363};
  static constexpr double kWeight[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                        0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                        0.2223810344533745, 0.1012285362903763};
  auto band = [&](double Omega_1, double s, double theta_lo, double theta_hi) {
    double sum = 0.0;
    for (int q = 0; q < 8; ++q) {
      const double theta = 0.5 * (theta_lo + theta_hi) + 0.5 * (theta_hi - theta_lo) * kNode[q];
      const double cos_theta = std::cos(theta);
      sum += kWeight[q] * phi2(Omega_1, s * std::tan(theta)) * s / (cos_theta * cos_theta);
    }
    return 0.5 * (theta_hi - theta_lo) * sum;
  };
  // X[l][n]: rows of Omega_2 (m = l for l <= M/2, l - M above), columns of Omega_1.
  std::vector<std::complex<double>> X(N * M, 0.0);
  Normal normal(seed);
  const double scale = 0.5 * double(N) * double(M);
  for (std::size_t n = 1; n < N / 2; ++n) {
    const double Omega_1 = double(n) * d_omega;
    if (Omega_1 > grid.omega_max) break;
    const double s_knee = knee(Omega_1);
    auto theta = [&](double Omega_2) { return std::atan(Omega_2 / s_knee); };
    // Sampled on rows dy apart, the field's spectrum across is phi2's aliased with the period
    // K = M dOmega_2 = 2 pi / dy: band m takes its own interval and those K, 2 K away; what
    // lies beyond (a few per mille of the variance at the band's top) is spread evenly.
    const double K = double(M) * d_omega_2;
    const double top = (double(M / 2) + 0.5) * d_omega_2 + 2.0 * K,
                 bottom = -(double(M / 2) - 0.5) * d_omega_2 - 2.0 * K;
    const double beyond = band(Omega_1, s_knee, theta(top), 0.5 * std::numbers::pi) +
                          band(Omega_1, s_knee, -0.5 * std::numbers::pi, theta(bottom));
    for (std::size_t l = 0; l < M; ++l) {
      const long m = l <= M / 2 ? long(l) : long(l) - long(M);
      const double lo = (double(m) - 0.5) * d_omega_2, hi = (double(m) + 0.5) * d_omega_2;
      double S = beyond / double(M);
      for (int alias = -2; alias <= 2; ++alias)
        S += band(Omega_1, s_knee, theta(lo + alias * K), theta(hi + alias * K));
      const double sd = std::sqrt(2.0 * S * d_omega);
      const auto [a, b] = normal.pair();
      X[l * N + n] = scale * sd * std::complex<double>(a, -b);
      X[((M - l) % M) * N + (N - n)] = std::conj(X[l * N + n]);
    }
  }
  // The inverse transform: along Omega_1 in each row, then along Omega_2 in each column.
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> in(N), out;
  for (std::size_t l = 0; l < M; ++l) {
    std::copy_n(X.begin() + std::ptrdiff_t(l * N), N, in.begin());
    fft.inv(out, in);
    std::copy_n(out.begin(), N, X.begin() + std::ptrdiff_t(l * N));
  }
  std::vector<std::complex<double>> column(M), result;
  std::vector<double> w(N * M);
  for (std::size_t j = 0; j < N; ++j) {
    for (std::size_t l = 0; l < M; ++l) column[l] = X[l * N + j];
    fft.inv(result, column);
    for (std::size_t l = 0; l < M; ++l) w[l * N + j] = result[l].real();
  }
  return w;
}

}  // namespace gustwb::von_karman
