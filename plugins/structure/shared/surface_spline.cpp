#include "surface_spline.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "gustwb/error.hpp"

namespace gustwb::structure {

namespace {

constexpr const char* kCollinear =
    "surface spline: the structural points lie on one line (or coincide) in the x-y plane; the "
    "plate spline needs points that span the planform";

// r^2 ln r, continuous at r = 0.
double kernel(double r2) {
  return r2 > 0.0 ? 0.5 * r2 * std::log(r2) : 0.0;
}
// grad (r^2 ln r) = (2 ln r + 1) (p - p_j) = (ln r^2 + 1) (p - p_j).
double kernelSlope(double r2) {
  return r2 > 0.0 ? std::log(r2) + 1.0 : 0.0;
}

}  // namespace

SurfaceSpline::SurfaceSpline(std::span<const Eigen::Vector3d> points) {
  const std::size_t n = points.size();
  if (n < 3)
    throw Error("surface spline: " + std::to_string(n) +
                " structural points; at least three not on one line are needed");
  for (const auto& p : points) nodes_.emplace_back(p.x(), p.y());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n + 3, n + 3);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) a(i, j) = kernel((nodes_[i] - nodes_[j]).squaredNorm());
    a(i, n) = a(n, i) = 1.0;
    a(i, n + 1) = a(n + 1, i) = nodes_[i].x();
    a(i, n + 2) = a(n + 2, i) = nodes_[i].y();
  }
  // The spline exists for distinct points that span the plane: the points' spread (their x-y
  // covariance) must have two directions, and the factored system a reciprocal condition
  // number above rounding (coincident points make it singular).
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& q : nodes_) mean += q / double(n);
  Eigen::Matrix2d spread = Eigen::Matrix2d::Zero();
  for (const auto& q : nodes_) spread += (q - mean) * (q - mean).transpose();
  const Eigen::Vector2d extent =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(spread).eigenvalues();
  if (!(extent[0] > 1e-12 * extent[1])) throw Error(kCollinear);
  lu_.compute(a);  // partial pivoting: O(n^3 / 3), a third of full pivoting's work
  if (!(lu_.rcond() > 1e-14)) throw Error(kCollinear);
}

Eigen::VectorXd SurfaceSpline::fit(const Eigen::VectorXd& values) const {
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(Eigen::Index(nodes_.size()) + 3);
  rhs.head(values.size()) = values;
  return lu_.solve(rhs);
}

Eigen::MatrixXd SurfaceSpline::fitColumns(const Eigen::MatrixXd& values) const {
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(Eigen::Index(nodes_.size()) + 3, values.cols());
  rhs.topRows(values.rows()) = values;
  return lu_.solve(rhs);
}

Eigen::Matrix<double, 3, Eigen::Dynamic> SurfaceSpline::basis(const Eigen::Vector3d& p) const {
  const auto n = Eigen::Index(nodes_.size());
  const Eigen::Vector2d q(p.x(), p.y());
  Eigen::Matrix<double, 3, Eigen::Dynamic> B(3, n + 3);
  for (Eigen::Index j = 0; j < n; ++j) {
    const Eigen::Vector2d d = q - nodes_[std::size_t(j)];
    const double r2 = d.squaredNorm();
    B(0, j) = kernel(r2);
    B.block<2, 1>(1, j) = kernelSlope(r2) * d;
  }
  B.col(n) << 1.0, 0.0, 0.0;
  B.col(n + 1) << q.x(), 1.0, 0.0;
  B.col(n + 2) << q.y(), 0.0, 1.0;
  return B;
}

double SurfaceSpline::value(const Eigen::VectorXd& c, const Eigen::Vector3d& p) const {
  const std::size_t n = nodes_.size();
  const Eigen::Vector2d q(p.x(), p.y());
  double f = c[Eigen::Index(n)] + c[Eigen::Index(n) + 1] * q.x() + c[Eigen::Index(n) + 2] * q.y();
  for (std::size_t j = 0; j < n; ++j)
    f += c[Eigen::Index(j)] * kernel((q - nodes_[j]).squaredNorm());
  return f;
}

Eigen::Vector2d SurfaceSpline::gradient(const Eigen::VectorXd& c, const Eigen::Vector3d& p) const {
  const std::size_t n = nodes_.size();
  const Eigen::Vector2d q(p.x(), p.y());
  Eigen::Vector2d g(c[Eigen::Index(n) + 1], c[Eigen::Index(n) + 2]);
  for (std::size_t j = 0; j < n; ++j) {
    const Eigen::Vector2d d = q - nodes_[j];
    g += c[Eigen::Index(j)] * kernelSlope(d.squaredNorm()) * d;
  }
  return g;
}

}  // namespace gustwb::structure
