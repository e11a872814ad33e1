// The far field's point vortex (flow/boundaries.hpp, Thomas and Salas 1986): its circulation,
// its Prandtl-Glauert shape, its decay and its thermodynamics.
#include <cmath>

#include <gtest/gtest.h>

#include "flow/boundaries.hpp"

namespace gustwb::flow {
namespace {

Freestream withVortex(double mach, double alpha_deg, double gamma_c) {
  Freestream f = freestream(mach, alpha_deg * M_PI / 180.0);
  f.vortex.on = true;
  f.vortex.gamma = gamma_c;
  f.vortex.centre = Eigen::Vector3d(0.25, 0.0, 0.0);
  return f;
}

// The perturbation velocity at angle theta, distance r about the centre.
Eigen::Vector2d perturbation(const Freestream& f, double r, double theta) {
  const Eigen::Vector3d x =
      f.vortex.centre + r * Eigen::Vector3d(std::cos(theta), 0.0, std::sin(theta));
  const Freestream s = farFieldState(f, x);
  return {s.u - f.u, s.w - f.w};
}

TEST(FarFieldVortex, OffOrWithoutLiftItIsTheFreestream) {
  Freestream f = withVortex(0.8, 1.25, 0.0);
  const Freestream s = farFieldState(f, Eigen::Vector3d(30.0, 0.0, 40.0));
  EXPECT_EQ(s.u, f.u);
  EXPECT_EQ(s.w, f.w);
  EXPECT_EQ(s.p, f.p);
  f.vortex.gamma = 0.2;
  f.vortex.on = false;
  EXPECT_EQ(farFieldState(f, Eigen::Vector3d(30.0, 0.0, 40.0)).u, f.u);
  // Supersonic: no vortex (the far field of a supersonic section carries no 1/r field).
  f = withVortex(1.5, 2.0, 0.2);
  EXPECT_EQ(farFieldState(f, Eigen::Vector3d(30.0, 0.0, 40.0)).w, f.w);
}

TEST(FarFieldVortex, ItsCirculationIsTheSectionsAtEveryMachNumber) {
  // The line integral of the velocity round a circle, anticlockwise in the x-z plane, is -Gamma
  // (Gamma > 0 turns clockwise, lift along +z): the stretched vortex keeps its circulation.
  for (double mach : {0.1, 0.5, 0.8}) {
    const double gamma_c = 0.178;
    const Freestream f = withVortex(mach, 1.25, gamma_c);
    const int n = 20000;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      const double theta = 2.0 * M_PI * (i + 0.5) / n;
      const Eigen::Vector2d v = perturbation(f, 50.0, theta);
      sum += (-v.x() * std::sin(theta) + v.y() * std::cos(theta)) * 50.0 * 2.0 * M_PI / n;
    }
    EXPECT_NEAR(sum, -gamma_c, 1e-9 * gamma_c) << "M " << mach;
  }
}

TEST(FarFieldVortex, ItsShapeIsPrandtlGlauertsAndItFallsAsOneOverR) {
  const double mach = 0.8, alpha = 1.25 * M_PI / 180.0, gamma_c = 0.178;
  const double beta = std::sqrt(1.0 - mach * mach);
  const Freestream f = withVortex(mach, 1.25, gamma_c);
  // Along the freestream (theta = alpha) the speed Gamma beta / (2 pi r), across it (theta =
  // alpha + pi / 2) Gamma / (2 pi r beta): the incompressible one stretched by 1 / beta normal
  // to the flow.
  EXPECT_NEAR(perturbation(f, 100.0, alpha).norm(), gamma_c * beta / (2 * M_PI * 100.0), 1e-12);
  EXPECT_NEAR(perturbation(f, 100.0, alpha + M_PI / 2).norm(), gamma_c / (2 * M_PI * 100.0 * beta),
              1e-12);
  // Above the section (theta = 90 deg) the flow is faster, behind it (0 deg) it is turned down.
  EXPECT_GT(perturbation(f, 100.0, M_PI / 2).x(), 0.0);
  EXPECT_LT(perturbation(f, 100.0, 0.0).y(), 0.0);
  for (double theta : {0.3, 1.7, 4.0})
    EXPECT_NEAR(perturbation(f, 200.0, theta).norm() * 2.0, perturbation(f, 100.0, theta).norm(),
                1e-14);
}

TEST(FarFieldVortex, ItKeepsTheFreestreamsTotalEnthalpyAndEntropy) {
  const Freestream f = withVortex(0.8, 1.25, 0.178);
  const double g = f.gamma;
  auto h0 = [g](const Freestream& s) {
    return g * s.p / ((g - 1.0) * s.rho) + 0.5 * (s.u * s.u + s.v * s.v + s.w * s.w);
  };
  for (const Eigen::Vector3d& x : {Eigen::Vector3d(2.0, 0.0, 3.0), Eigen::Vector3d(-50.0, 0.0, 1.0),
                                   Eigen::Vector3d(0.3, 0.0, -4.0)}) {
    const Freestream s = farFieldState(f, x);
    EXPECT_NEAR(h0(s), h0(f), 1e-12 * h0(f));
    EXPECT_NEAR(s.p / std::pow(s.rho, g), f.p / std::pow(f.rho, g), 1e-12 * f.p);
  }
}

}  // namespace
}  // namespace gustwb::flow
