// Welch's PSD (dynamics/welch_psd.hpp): Parseval for a sine on a bin, the level of white noise,
// and the segment rules.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "dynamics/welch_psd.hpp"

namespace gustwb::dynamics {
namespace {

TEST(WelchPsd, ASineOnABinHasItsMeanSquareUnderThePeak) {
  const double dt = 0.01, A = 3.0;
  const std::size_t N = 256;
  const double f = 20.0 / (double(N) * dt);  // bin 20
  std::vector<double> x(8 * N);
  for (std::size_t j = 0; j < x.size(); ++j)
    x[j] = 1.5 + A * std::sin(2.0 * std::numbers::pi * f * double(j) * dt);
  const PowerSpectrum p = welch(x, dt, N);
  EXPECT_EQ(p.segments, 15u);
  double total = 0.0, peak = 0.0, where = 0.0;
  for (std::size_t m = 0; m < p.density.size(); ++m) {
    total += p.density[m] * p.df();
    if (p.density[m] > peak) peak = p.density[m], where = p.frequency[m];
  }
  // Parseval over the Hann window's three bins: exactly A^2 / 2 (the mean 1.5 is removed).
  EXPECT_NEAR(total, A * A / 2.0, 1e-12 * A * A);
  EXPECT_DOUBLE_EQ(where, f);
}

TEST(WelchPsd, WhiteNoiseIsFlatAtTwiceItsVarianceTimesDt) {
  const double dt = 0.002, sigma = 0.7;
  std::mt19937_64 engine(42);
  std::normal_distribution<double> normal(0.0, sigma);
  std::vector<double> x(1 << 18);
  for (double& v : x) v = normal(engine);
  const PowerSpectrum p = welch(x, dt, 512);
  // One-sided level 2 sigma^2 dt; averaged over the 255 inner bins of ~1023 segments, the
  // estimate's scatter is about 1 / sqrt(255 * 1023 * 0.5), 0.3 %: 2 % is six of it.
  double mean = 0.0;
  for (std::size_t m = 1; m + 1 < p.density.size(); ++m) mean += p.density[m];
  mean /= double(p.density.size() - 2);
  EXPECT_NEAR(mean / (2.0 * sigma * sigma * dt), 1.0, 0.02);
}

TEST(WelchPsd, SegmentsArePowersOfTwoInsideTheRecord) {
  const std::vector<double> x(100, 1.0);
  EXPECT_THROW(welch(x, 1.0, 48), std::invalid_argument);
  EXPECT_THROW(welch(x, 1.0, 128), std::invalid_argument);
  EXPECT_EQ(welchSegment(100000, 8), 16384u);  // 9 halves of 16384 = 73728 <= 100000
  EXPECT_EQ(welchSegment(50, 8), 0u);
}

}  // namespace
}  // namespace gustwb::dynamics
