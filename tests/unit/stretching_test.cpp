// Vinokur's point distributions (stretching.hpp): the two-sided one gives the end slopes it is
// asked for, on both of its branches (tanh: ends finer than uniform, tan: coarser), and is
// monotone from 0 to 1.
#include <gtest/gtest.h>

#include <cstddef>

#include "mesh/stretching.hpp"

namespace gustwb::mesh {
namespace {

// xi'(eta) at an end by a one-sided difference of step h (error O(h xi'')).
double slopeAt(const TwoSidedStretching& xi, double eta, double h) {
  return eta == 0.0 ? (xi(h) - xi(0.0)) / h : (xi(1.0) - xi(1.0 - h)) / h;
}

TEST(TwoSidedStretching, GivesTheEndIntervalsAskedForAndIsMonotone) {
  const std::size_t n = 40;
  struct Ends {
    double first, last;  // fractions of the line
  };
  for (Ends e : {Ends{1e-4, 0.01}, Ends{0.02, 0.001}, Ends{0.05, 0.08}, Ends{0.025, 0.025},
                 Ends{0.001, 0.2}}) {
    SCOPED_TRACE(::testing::Message() << "first " << e.first << ", last " << e.last);
    const TwoSidedStretching xi(e.first, e.last, n);
    EXPECT_DOUBLE_EQ(xi(0.0), 0.0);
    EXPECT_NEAR(xi(1.0), 1.0, 1e-15);
    // The slopes are the intervals times n (Vinokur's condition); the difference's step 1e-7
    // keeps its error below 1e-5 of them.
    EXPECT_NEAR(slopeAt(xi, 0.0, 1e-7) / (e.first * double(n)), 1.0, 1e-5);
    EXPECT_NEAR(slopeAt(xi, 1.0, 1e-7) / (e.last * double(n)), 1.0, 1e-5);
    double previous = 0.0;
    for (std::size_t m = 1; m <= n; ++m) {
      const double now = xi(double(m) / double(n));
      EXPECT_GT(now, previous) << m;
      previous = now;
    }
  }
  // Strongly stretched, the slope condition gives a first interval up to a quarter larger than
  // asked; withFirstInterval gives it to the bisection's 1e-12.
  for (Ends e : {Ends{1e-4, 0.01}, Ends{0.005, 0.05}}) {
    const double slope_only = TwoSidedStretching(e.first, e.last, n)(1.0 / double(n));
    const TwoSidedStretching xi = TwoSidedStretching::withFirstInterval(e.first, e.last, n);
    EXPECT_NEAR(xi(1.0 / double(n)) / e.first, 1.0, 1e-12) << e.first;
    EXPECT_GT(slope_only / e.first, 1.01) << e.first;  // what it mends
    EXPECT_NEAR(xi(1.0), 1.0, 1e-15);
  }
  // Both ends at the uniform interval: uniform.
  const TwoSidedStretching uniform(1.0 / double(n), 1.0 / double(n), n);
  EXPECT_NEAR(uniform(0.3), 0.3, 1e-12);
}

}  // namespace
}  // namespace gustwb::mesh
