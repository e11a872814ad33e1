// The matrix pencil estimate of frequencies and damping: exact for a sum of damped cosines and a
// constant (to rounding), close under noise, and clear errors for what it cannot fit.
#include <cmath>
#include <random>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dynamics/matrix_pencil.hpp"
#include "gustwb/error.hpp"

namespace gustwb::dynamics {
namespace {

// y = 2 e^(-s1 t) cos(2 pi 1.5 t + 0.4) + 0.7 e^(-s2 t) cos(2 pi 4 t) + 0.1, with s = zeta
// omega_n: zeta 0.03 and 0.005 (omega_n = omega_d / sqrt(1 - zeta^2)).
std::vector<double> signal(double dt, int n, double noise = 0.0) {
  const double z1 = 0.03, z2 = 0.005, w1 = 2 * M_PI * 1.5, w2 = 2 * M_PI * 4.0;
  const double s1 = z1 * w1 / std::sqrt(1 - z1 * z1), s2 = z2 * w2 / std::sqrt(1 - z2 * z2);
  std::mt19937 gen(7);
  std::normal_distribution<double> e(0.0, noise);
  std::vector<double> y;
  for (int k = 0; k < n; ++k) {
    const double t = k * dt;
    y.push_back(2.0 * std::exp(-s1 * t) * std::cos(w1 * t + 0.4) +
                0.7 * std::exp(-s2 * t) * std::cos(w2 * t) + 0.1 + (noise > 0 ? e(gen) : 0.0));
  }
  return y;
}

TEST(MatrixPencil, RecoversDampedCosinesExactly) {
  const auto y = signal(0.01, 600);
  const PencilFit fit = matrixPencil(y, 0.01);
  EXPECT_EQ(fit.order, 5);  // two pairs and the constant
  EXPECT_LT(fit.residual, 1e-10);
  ASSERT_EQ(fit.modes.size(), 3u);
  EXPECT_NEAR(fit.modes[0].frequency, 1.5, 1e-9);
  EXPECT_NEAR(fit.modes[0].damping, 0.03, 1e-9);
  EXPECT_NEAR(fit.modes[0].amplitude, 2.0, 1e-8);
  EXPECT_NEAR(fit.modes[0].phase, 0.4, 1e-8);
  EXPECT_NEAR(fit.modes[1].frequency, 4.0, 1e-9);
  EXPECT_NEAR(fit.modes[1].damping, 0.005, 1e-9);
  EXPECT_NEAR(fit.modes[1].amplitude, 0.7, 1e-8);
  EXPECT_EQ(fit.modes[2].frequency, 0.0);  // the constant: a real pole at s = 0
  EXPECT_NEAR(fit.modes[2].sigma, 0.0, 1e-9);
  EXPECT_NEAR(fit.modes[2].amplitude, 0.1, 1e-8);
}

// Noise of 1 % of the smaller mode's amplitude (0.007 RMS), order given: the frequencies within
// 0.1 % and the damping ratios within 0.002 of the truth (measured: 6e-5 and 7e-5 Hz, 2e-5 and
// 6e-6 off, printed).
TEST(MatrixPencil, StaysCloseUnderNoise) {
  const auto y = signal(0.01, 600, 0.007);
  const PencilFit fit = matrixPencil(y, 0.01, 5);
  ASSERT_GE(fit.modes.size(), 2u);
  EXPECT_NEAR(fit.modes[0].frequency, 1.5, 1.5e-3);
  EXPECT_NEAR(fit.modes[0].damping, 0.03, 2e-3);
  EXPECT_NEAR(fit.modes[1].frequency, 4.0, 4e-3);
  EXPECT_NEAR(fit.modes[1].damping, 0.005, 2e-3);
  std::printf("noise: f %.3e %.3e zeta %.3e %.3e\n", fit.modes[0].frequency - 1.5,
              fit.modes[1].frequency - 4.0, fit.modes[0].damping - 0.03,
              fit.modes[1].damping - 0.005);
  EXPECT_GT(fit.residual, 1e-3);  // the noise is left over, not fitted
}

TEST(MatrixPencil, RefusesWhatItCannotFit) {
  using ::testing::HasSubstr;
  const auto message = [](std::vector<double> y, int order) {
    try {
      matrixPencil(y, 0.1, order);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_THAT(message({1, 2, 3}, 0), HasSubstr("3 samples; at least 8"));
  EXPECT_THAT(message(std::vector<double>(12, 0.0), 0), HasSubstr("zero throughout"));
  EXPECT_THAT(message(std::vector<double>(12, 1.0), 6), HasSubstr("order 6 needs at least 18"));
}

}  // namespace
}  // namespace gustwb::dynamics
