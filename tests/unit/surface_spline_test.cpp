// The Harder-Desmarais surface spline of the modal plugin: exact at the structural points,
// exact everywhere for a plane (its polynomial part), slopes of a plane exact, and a clear error
// for points on one line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gustwb/error.hpp"
#include "surface_spline.hpp"

namespace gustwb::structure {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::vector<Eigen::Vector3d> panel() {
  std::vector<Eigen::Vector3d> p;
  for (double y : {0.0, 1.0, 2.0, 3.0, 4.0})
    for (double x : {5.0, 6.0, 7.0, 8.0}) p.emplace_back(x, y, 0.0);
  return p;
}

TEST(SurfaceSpline, InterpolatesExactlyAtThePoints) {
  const auto p = panel();
  const SurfaceSpline spline(p);
  Eigen::VectorXd w(Eigen::Index(p.size()));
  for (std::size_t k = 0; k < p.size(); ++k) w[Eigen::Index(k)] = std::pow(p[k].y() / 4.0, 2);
  const Eigen::VectorXd c = spline.fit(w);
  for (std::size_t k = 0; k < p.size(); ++k)
    EXPECT_NEAR(spline.value(c, p[k]), w[Eigen::Index(k)], 1e-12);
}

TEST(SurfaceSpline, ReproducesAPlaneAndItsSlopesEverywhere) {
  const auto p = panel();
  const SurfaceSpline spline(p);
  auto plane = [](const Eigen::Vector3d& q) { return 0.3 - 0.2 * q.x() + 0.05 * q.y(); };
  Eigen::VectorXd w(Eigen::Index(p.size()));
  for (std::size_t k = 0; k < p.size(); ++k) w[Eigen::Index(k)] = plane(p[k]);
  const Eigen::VectorXd c = spline.fit(w);
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(5.5, 0.5, 0), Eigen::Vector3d(9.0, 6.0, 1.0),
                                   Eigen::Vector3d(6.05266, 2.2, 0)}) {
    EXPECT_NEAR(spline.value(c, q), plane(q), 1e-12);
    const Eigen::Vector2d g = spline.gradient(c, q);
    EXPECT_NEAR(g.x(), -0.2, 1e-12);
    EXPECT_NEAR(g.y(), 0.05, 1e-12);
  }
}

TEST(SurfaceSpline, GradientMatchesFiniteDifferences) {
  const auto p = panel();
  const SurfaceSpline spline(p);
  Eigen::VectorXd w(Eigen::Index(p.size()));
  for (std::size_t k = 0; k < p.size(); ++k)
    w[Eigen::Index(k)] = std::sin(p[k].x()) * p[k].y() * p[k].y();
  const Eigen::VectorXd c = spline.fit(w);
  const Eigen::Vector3d q(6.3, 2.7, 0.0);
  const double h = 1e-6;
  const Eigen::Vector2d g = spline.gradient(c, q);
  EXPECT_NEAR(g.x(),
              (spline.value(c, q + h * Eigen::Vector3d::UnitX()) -
               spline.value(c, q - h * Eigen::Vector3d::UnitX())) /
                  (2 * h),
              1e-7);
  EXPECT_NEAR(g.y(),
              (spline.value(c, q + h * Eigen::Vector3d::UnitY()) -
               spline.value(c, q - h * Eigen::Vector3d::UnitY())) /
                  (2 * h),
              1e-7);
}

TEST(SurfaceSpline, PointsOnOneLineAreRefused) {
  std::vector<Eigen::Vector3d> line;
  for (double y : {0.0, 1.0, 2.0, 3.0}) line.emplace_back(6.0, y, 0.0);
  EXPECT_THAT([&] { SurfaceSpline s(line); }, ThrowsMessage<Error>(HasSubstr("lie on one line")));
}

}  // namespace
}  // namespace gustwb::structure
