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

}  // namespace gustwb::von_karman
