// The discrete Kirchhoff triangle (DKT) of Batoz, Bathe and Ho (Int. J. Numer. Meth. Eng. 15,
// 1980, pp. 1771-1812), the thin-plate bending element: three corners with the freedoms
// (w, w_x, w_y) each, q = (w_1, w_x1, w_y1, w_2, ..., w_y3), and the rotations
// beta = (beta_x, beta_y), which stand for grad w, interpolated quadratically over the corners
// and the edge midpoints. Kirchhoff's hypothesis is imposed at the corners (beta = grad w) and
// along the edges: at a midpoint the tangential rotation is the slope of the cubic w through the
// edge's end values and end slopes, and the normal rotation is the mean of its ends'. The
// curvatures kappa = (beta_x,x, beta_y,y, beta_x,y + beta_y,x) = (w_xx, w_yy, 2 w_xy) are then
// linear over the triangle, and the bending energy is U = 1/2 integral kappa^T D kappa dA.
//
// Units: coordinates [m], w [m], slopes [-], D [N m].
#pragma once

#include <array>
#include <functional>

#include <Eigen/Core>

namespace gustwb::plate {

using ElementMatrix = Eigen::Matrix<double, 9, 9>;
using RotationMatrix = Eigen::Matrix<double, 2, 9>;
using CurvatureMatrix = Eigen::Matrix<double, 3, 9>;

// Corners counter-clockwise in the plane [m].
struct Triangle {
  std::array<Eigen::Vector2d, 3> xy;
};

double area(const Triangle& t);
// The area coordinates (L1, L2, L3) of p; they sum to one and are all >= 0 inside.
Eigen::Vector3d areaCoordinates(const Triangle& t, const Eigen::Vector2d& p);

// The isotropic plate's constitutive matrix: moments (M_x, M_y, M_xy) = D kappa,
// D = D0 [[1, nu, 0], [nu, 1, 0], [0, 0, (1 - nu) / 2]], D0 [N m].
Eigen::Matrix3d bendingRigidity(double D0, double nu);

// A specially orthotropic material turned in the plane: moduli E1 (along the fibres) and E2,
// Poisson's ratio nu12 (nu21 = nu12 E2 / E1), shear modulus G12, the fibres at angle theta from
// the body x axis towards +y [rad]; the plane-stress stiffness Q of laminate theory (Jones,
// Mechanics of Composite Materials, Eqs. 2.84 and 2.93) turned into the body axes, Q-bar, for
// the engineering twist 2 w_xy, times the section's factor (h^3 / 12 for a solid plate) [N m].
Eigen::Matrix3d orthotropicRigidity(double E1, double E2, double nu12, double G12, double theta,
                                    double factor);

// beta(L) = R(L) q: the element's rotation field at area coordinates L.
RotationMatrix rotationMatrix(const Triangle& t, const Eigen::Vector3d& L);
// kappa(L) = B(L) q.
CurvatureMatrix curvatureMatrix(const Triangle& t, const Eigen::Vector3d& L);

// K = integral B^T D B dA by the three-point rule at the edge midpoints (exact for a D constant
// over the element, B being linear); D is asked at each of the three points [N m].
ElementMatrix stiffness(const Triangle& t,
                        const std::function<Eigen::Matrix3d(const Eigen::Vector2d&)>& D);

}  // namespace gustwb::plate
