// The plate's finite elements against closed-form and published results: the DKT triangle
// passes the constant-curvature patch test exactly; a square cantilever plate gives Leissa's
// frequency parameters; a long narrow cantilever strip gives the Euler-Bernoulli beam's first
// frequencies.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "dkt_element.hpp"
#include "planform.hpp"
#include "plate_modes.hpp"

namespace gustwb::plate {
namespace {

// Any quadratic w = a x^2 + b x y + c y^2 + d x + e y + f has the curvatures (2a, 2c, 2b)
// everywhere; the DKT reproduces them exactly on any triangle (its rotation field contains every
// linear beta). Tolerance: rounding, 1e-11 of the curvature.
TEST(DktElement, ReproducesConstantCurvatureExactly) {
  const Triangle t{
      {Eigen::Vector2d(0.3, -0.1), Eigen::Vector2d(1.7, 0.4), Eigen::Vector2d(0.6, 1.9)}};
  const double a = 0.7, b = -1.3, c = 2.1, d = 0.4, e = -0.9;
  Eigen::Matrix<double, 9, 1> q;
  for (int k = 0; k < 3; ++k) {
    const double x = t.xy[k].x(), y = t.xy[k].y();
    q.segment<3>(3 * k) << a * x * x + b * x * y + c * y * y + d * x + e * y + 0.2,
        2 * a * x + b * y + d, b * x + 2 * c * y + e;
  }
  for (const Eigen::Vector3d& L :
       {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0.2, 0.5, 0.3), Eigen::Vector3d(0.5, 0, 0.5)}) {
    const Eigen::Vector3d kappa = curvatureMatrix(t, L) * q;
    EXPECT_NEAR(kappa[0], 2 * a, 1e-11);
    EXPECT_NEAR(kappa[1], 2 * c, 1e-11);
    EXPECT_NEAR(kappa[2], 2 * b, 1e-11);
    // The rotations are the exact slopes at any point.
    const Eigen::Vector2d p = L[0] * t.xy[0] + L[1] * t.xy[1] + L[2] * t.xy[2];
    const Eigen::Vector2d beta = rotationMatrix(t, L) * q;
    EXPECT_NEAR(beta.x(), 2 * a * p.x() + b * p.y() + d, 1e-11);
    EXPECT_NEAR(beta.y(), b * p.x() + 2 * c * p.y() + e, 1e-11);
  }
}

// Rigid motions (w = f + d x + e y) store no energy: K q = 0 to rounding.
TEST(DktElement, RigidMotionsAreFreeOfStrain) {
  const Triangle t{{Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 0.3), Eigen::Vector2d(0.4, 1.1)}};
  const ElementMatrix K =
      stiffness(t, [](const Eigen::Vector2d&) { return bendingRigidity(1.0, 0.3); });
  Eigen::Matrix<double, 9, 1> q;
  for (int k = 0; k < 3; ++k)
    q.segment<3>(3 * k) << 0.5 + 0.3 * t.xy[k].x() - 0.7 * t.xy[k].y(), 0.3, -0.7;
  EXPECT_LT((K * q).norm(), 1e-13 * K.norm());
  EXPECT_LT((K - K.transpose()).norm(), 1e-14 * K.norm());
}

Planform rectangle(double chord, double span) {
  return Planform({{0.0, 0.0, chord, 0.0}, {span, 0.0, chord, 0.0}});
}

// A plate of D = 1 N m, m = 1 kg/m^2, and the rotary inertia of a solid plate of h / a = 1e-3
// (m h^2 / 12): Kirchhoff's plate to 1e-6 in frequency.
PlateSection thinPlate(const Eigen::Vector2d&) {
  return {1.0, 1.0, 1e-6 / 12.0};
}

// Leissa, Vibration of Plates, NASA SP-160 (1969), table 4.33 (Barton's Ritz solution, J. Appl.
// Mech. 18, 1951): the square cantilever plate, nu = 0.3, lambda = omega a^2 sqrt(rho h / D) =
// 3.492, 8.525, 21.43, 27.33, 31.11. Ritz values are upper bounds. The test asks of the 32 x 32
// mesh 1 %; of the three meshes monotone convergence from below (the lumped mass lowers the
// frequencies more than the element stiffens them) of second order (the DKT's energy error is
// O(h^2)); and of the Richardson extrapolation (order 2) of the two finest that it stays below
// the upper bound and within 1 % of it (it gives 3.471, 8.507, 21.28, 27.20, 30.95).
TEST(PlateModes, SquareCantileverMatchesLeissa) {
  const double leissa[5] = {3.492, 8.525, 21.43, 27.33, 31.11};
  std::vector<std::vector<double>> lambda;
  for (const int n : {8, 16, 32}) {
    const PlateMesh mesh = meshPlanform(rectangle(1.0, 1.0), n, n);
    const PlateModes modes = plateModes(mesh, 0.3, thinPlate, {}, 5);
    lambda.push_back(modes.omega);
  }
  for (int m = 0; m < 5; ++m) {
    const double l8 = lambda[0][m], l16 = lambda[1][m], l32 = lambda[2][m];
    const double order = std::log2((l16 - l8) / (l32 - l16));
    std::printf("mode %d: %.4f %.4f %.4f  Leissa %.3f  error %.2f %%  order %.2f\n", m + 1, l8, l16,
                l32, leissa[m], 100 * (l32 / leissa[m] - 1), order);
    const double richardson = l32 + (l32 - l16) / 3.0;
    EXPECT_NEAR(l32 / leissa[m], 1.0, 0.01) << "mode " << m + 1;
    EXPECT_LT(l8, l16) << "mode " << m + 1;
    EXPECT_LT(l16, l32) << "mode " << m + 1;
    EXPECT_LT(richardson, leissa[m]) << "mode " << m + 1;
    EXPECT_GT(richardson / leissa[m], 0.99) << "mode " << m + 1;
    EXPECT_GT(order, 1.6) << "mode " << m + 1;
    EXPECT_LT(order, 2.6) << "mode " << m + 1;
  }
}

// A cantilever strip of length L = 1 m and width b = L / 20: a beam of EI = E h^3 b / 12 =
// D (1 - nu^2) b (the narrow strip bends freely across: anticlastically), m' = m b, so
// omega_1 = 1.8751^2 sqrt(EI / (m' L^4)), omega_2 = 4.6941^2 sqrt(...) (Euler-Bernoulli). The
// plate is a little stiffer than the beam (the strip's width restrains the anticlastic bending
// near the root): within 1 %.
TEST(PlateModes, NarrowStripApproachesEulerBernoulli) {
  const double nu = 0.3, b = 0.05;
  const PlateMesh mesh = meshPlanform(rectangle(b, 1.0), 4, 80);
  const PlateModes modes = plateModes(mesh, nu, thinPlate, {}, 2);
  const double beam = std::sqrt((1.0 - nu * nu) * b / b);
  const double omega_1 = 1.8751 * 1.8751 * beam, omega_2 = 4.6941 * 4.6941 * beam;
  std::printf("strip: %.5f %.5f against %.5f %.5f\n", modes.omega[0], modes.omega[1], omega_1,
              omega_2);
  EXPECT_NEAR(modes.omega[0] / omega_1, 1.0, 0.01);
  EXPECT_NEAR(modes.omega[1] / omega_2, 1.0, 0.01);
  EXPECT_NEAR(modes.mass, b, 1e-12);
}

}  // namespace
}  // namespace gustwb::plate
