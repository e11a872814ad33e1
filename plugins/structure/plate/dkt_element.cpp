#include "dkt_element.hpp"

#include <cmath>

namespace gustwb::plate {
namespace {

// The six nodes of the quadratic rotation field: corners 0, 1, 2, then the midpoints of the
// edges (0, 1), (1, 2), (2, 0). Each node's beta in terms of q: beta_a = T_a q.
std::array<RotationMatrix, 6> nodeRotations(const Triangle& t) {
  std::array<RotationMatrix, 6> T;
  for (int i = 0; i < 3; ++i) {
    T[i].setZero();
    T[i](0, 3 * i + 1) = 1.0;  // beta_x = w_x at the corner
    T[i](1, 3 * i + 2) = 1.0;  // beta_y = w_y
  }
  for (int e = 0; e < 3; ++e) {
    const int i = e, j = (e + 1) % 3;
    const Eigen::Vector2d edge = t.xy[j] - t.xy[i];
    const double length = edge.norm();
    const Eigen::Vector2d s = edge / length;  // tangent
    const Eigen::Vector2d n(s.y(), -s.x());   // normal (its sign cancels in n n^T)
    const Eigen::Matrix2d tangential = s * s.transpose();
    const Eigen::Matrix2d normal = n * n.transpose();
    // Midpoint slope of the cubic Hermite w(s) on the edge: 3/(2 l) (w_j - w_i) - (w_s,i +
    // w_s,j)/4; the normal slope is linear: (w_n,i + w_n,j)/2.
    RotationMatrix& Tm = T[3 + e];
    Tm.setZero();
    Tm.col(3 * j) += 1.5 / length * s;
    Tm.col(3 * i) -= 1.5 / length * s;
    const Eigen::Matrix2d ends = -0.25 * tangential + 0.5 * normal;
    for (const int c : {i, j}) Tm.block<2, 2>(0, 3 * c + 1) += ends;
  }
  return T;
}

struct ShapeFunctions {
  std::array<double, 6> N;
  std::array<Eigen::Vector2d, 6> grad;  // (d/dx, d/dy) [1/m]
};

// The quadratic Lagrange functions on the six nodes and their gradients: corner
// N_i = L_i (2 L_i - 1), midpoint N_ij = 4 L_i L_j, with dL_k/dx = b_k / (2A), dL_k/dy =
// c_k / (2A), b_k = y_{k+1} - y_{k+2}, c_k = x_{k+2} - x_{k+1}.
ShapeFunctions shapeFunctions(const Triangle& t, const Eigen::Vector3d& L) {
  const double two_area = 2.0 * area(t);
  std::array<Eigen::Vector2d, 3> dL;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d& p1 = t.xy[(k + 1) % 3];
    const Eigen::Vector2d& p2 = t.xy[(k + 2) % 3];
    dL[k] = Eigen::Vector2d(p1.y() - p2.y(), p2.x() - p1.x()) / two_area;
  }
  ShapeFunctions f;
  for (int i = 0; i < 3; ++i) {
    f.N[i] = L[i] * (2.0 * L[i] - 1.0);
    f.grad[i] = (4.0 * L[i] - 1.0) * dL[i];
  }
  for (int e = 0; e < 3; ++e) {
    const int i = e, j = (e + 1) % 3;
    f.N[3 + e] = 4.0 * L[i] * L[j];
    f.grad[3 + e] = 4.0 * (L[j] * dL[i] + L[i] * dL[j]);
  }
  return f;
}

}  // namespace

double area(const Triangle& t) {
  const Eigen::Vector2d a = t.xy[1] - t.xy[0], b = t.xy[2] - t.xy[0];
  return 0.5 * (a.x() * b.y() - a.y() * b.x());
}

Eigen::Vector3d areaCoordinates(const Triangle& t, const Eigen::Vector2d& p) {
  const double A = area(t);
  Eigen::Vector3d L;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d a = t.xy[(k + 1) % 3] - p, b = t.xy[(k + 2) % 3] - p;
    L[k] = 0.5 * (a.x() * b.y() - a.y() * b.x()) / A;
  }
  return L;
}

Eigen::Matrix3d bendingRigidity(double D0, double nu) {
  Eigen::Matrix3d D;
  D << 1.0, nu, 0.0, nu, 1.0, 0.0, 0.0, 0.0, 0.5 * (1.0 - nu);
  return D0 * D;
}

Eigen::Matrix3d orthotropicRigidity(double E1, double E2, double nu12, double G12, double theta,
                                    double factor) {
  const double nu21 = nu12 * E2 / E1, d = 1.0 - nu12 * nu21;
  const double Q11 = E1 / d, Q22 = E2 / d, Q12 = nu12 * E2 / d, Q66 = G12;
  const double c = std::cos(theta), s = std::sin(theta);
  const double c2 = c * c, s2 = s * s, c4 = c2 * c2, s4 = s2 * s2, sc = s * c;
  Eigen::Matrix3d Q;
  Q(0, 0) = Q11 * c4 + 2.0 * (Q12 + 2.0 * Q66) * s2 * c2 + Q22 * s4;
  Q(1, 1) = Q11 * s4 + 2.0 * (Q12 + 2.0 * Q66) * s2 * c2 + Q22 * c4;
  Q(0, 1) = Q(1, 0) = (Q11 + Q22 - 4.0 * Q66) * s2 * c2 + Q12 * (s4 + c4);
  Q(2, 2) = (Q11 + Q22 - 2.0 * Q12 - 2.0 * Q66) * s2 * c2 + Q66 * (s4 + c4);
  Q(0, 2) = Q(2, 0) = (Q11 - Q12 - 2.0 * Q66) * sc * c2 + (Q12 - Q22 + 2.0 * Q66) * sc * s2;
  Q(1, 2) = Q(2, 1) = (Q11 - Q12 - 2.0 * Q66) * sc * s2 + (Q12 - Q22 + 2.0 * Q66) * sc * c2;
  return factor * Q;
}

RotationMatrix rotationMatrix(const Triangle& t, const Eigen::Vector3d& L) {
  const auto T = nodeRotations(t);
  const ShapeFunctions f = shapeFunctions(t, L);
  RotationMatrix R = RotationMatrix::Zero();
  for (int a = 0; a < 6; ++a) R += f.N[a] * T[a];
  return R;
}

CurvatureMatrix curvatureMatrix(const Triangle& t, const Eigen::Vector3d& L) {
  const auto T = nodeRotations(t);
  const ShapeFunctions f = shapeFunctions(t, L);
  CurvatureMatrix B = CurvatureMatrix::Zero();
  for (int a = 0; a < 6; ++a) {
    const double dx = f.grad[a].x(), dy = f.grad[a].y();
    B.row(0) += dx * T[a].row(0);                     // beta_x,x
    B.row(1) += dy * T[a].row(1);                     // beta_y,y
    B.row(2) += dy * T[a].row(0) + dx * T[a].row(1);  // beta_x,y + beta_y,x
  }
  return B;
}

ElementMatrix stiffness(const Triangle& t,
                        const std::function<Eigen::Matrix3d(const Eigen::Vector2d&)>& D) {
  const double A = area(t);
  ElementMatrix K = ElementMatrix::Zero();
  for (int e = 0; e < 3; ++e) {
    Eigen::Vector3d L = Eigen::Vector3d::Zero();
    L[e] = L[(e + 1) % 3] = 0.5;
    const Eigen::Vector2d p = 0.5 * (t.xy[e] + t.xy[(e + 1) % 3]);
    const CurvatureMatrix B = curvatureMatrix(t, L);
    K += (A / 3.0) * B.transpose() * D(p) * B;
  }
  return K;
}

}  // namespace gustwb::plate
