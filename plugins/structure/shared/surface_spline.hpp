// The infinite-plate (thin-plate) surface spline of Harder and Desmarais (J. Aircraft 9(2),
// 1972), the classic interpolant from a structural grid to an aerodynamic surface:
//
//   f(x, y) = a0 + a1 x + a2 y + sum_j c_j r_j^2 ln r_j,   r_j = |(x, y) - (x_j, y_j)|
//
// fitted exactly through the structural points (with sum c_j = sum c_j x_j = sum c_j y_j = 0),
// in the planform plane x-y. Its gradient gives the small rotations of a deflected plate.
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

namespace gustwb::structure {

class SurfaceSpline {
 public:
  // Throws gustwb::Error when the points do not span the plane (fewer than three, or all on
  // one line).
  explicit SurfaceSpline(std::span<const Eigen::Vector3d> points);

  // Coefficients (c_1..c_N, a0, a1, a2) interpolating values at the points.
  Eigen::VectorXd fit(const Eigen::VectorXd& values) const;
  // Coefficients for several sets of values at once, one a column.
  Eigen::MatrixXd fitColumns(const Eigen::MatrixXd& values) const;
  // The spline's basis at p: rows (value, d/dx, d/dy), so that B * coefficients gives the value
  // and the gradient of every fitted column at once.
  Eigen::Matrix<double, 3, Eigen::Dynamic> basis(const Eigen::Vector3d& p) const;
  // The spline's value and gradient (d/dx, d/dy) at p.
  double value(const Eigen::VectorXd& coefficients, const Eigen::Vector3d& p) const;
  Eigen::Vector2d gradient(const Eigen::VectorXd& coefficients, const Eigen::Vector3d& p) const;

 private:
  std::vector<Eigen::Vector2d> nodes_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

}  // namespace gustwb::structure
