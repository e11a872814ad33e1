// The natural modes of a thin plate clamped along its root row, or free (RootEdge): DKT
// stiffness (dkt_element.hpp)
// and a lumped mass (a third of each triangle's mass and rotary inertia at each corner, point
// masses at the nearest node, line masses in pieces as point masses), assembled sparse, and the
// generalized eigenproblem K phi = omega^2 M phi solved for the lowest modes by Spectra's
// shift-and-invert Lanczos (SymGEigsShiftSolver; shift 0 where the clamped plate's K is positive
// definite, below 0 where a free plate's rigid motions make it singular).
//
// Units: SI. The shapes are mass-normalised, phi^T M phi = 1 kg m^2, so q is dimensionless and
// a shape is in metres (w) and radians (slopes) per unit q.
#pragma once

#include <functional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "planform.hpp"

namespace gustwb::plate {

// The plate's section at a point: the bending stiffness D [N m], moments (M_x, M_y, M_xy) = D
// (w_xx, w_yy, 2 w_xy) in the body axes (bendingRigidity() for an isotropic plate,
// orthotropicRigidity() for fibres at an angle), mass per area m [kg/m^2] and rotary inertia
// per area j [kg] (= integral of rho z^2 dz; it keeps M positive definite on the slopes, and is
// what Mindlin's theory adds to Kirchhoff's: a change of order (h / L)^2).
struct PlateSection {
  Eigen::Matrix3d bending = Eigen::Matrix3d::Zero();
  double mass = 0.0;
  double rotary_inertia = 0.0;
};
using SectionLaw = std::function<PlateSection(const Eigen::Vector2d&)>;

struct PointMass {
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();  // [m]
  double mass = 0.0;                             // [kg]
};

// A mass spread evenly along a straight line over the plate (a spar's or a fuel tank's share, a
// leading-edge device): its share of each of `pieces` equal pieces at the piece's middle, which
// plateModes lumps at the nearest node as any point mass.
struct LineMass {
  Eigen::Vector2d from = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();  // [m]
  double mass_per_length = 0.0;                                                  // [kg/m]
};
std::vector<PointMass> lineMassPoints(const LineMass& line, int pieces);

// The root row's support:
//   Clamped   w, w_x and w_y held (the body carries the rigid modes)
//   Symmetry  w_y held: the root lies on the plane of symmetry y = 0 and the plate moves
//             symmetrically (the paper's motion), otherwise free: its rigid plunge w = 1 and
//             pitch w = x are not elastic modes and are left out
//   Free      nothing held (a plate free all round): its rigid w = 1, x, y are left out
// The elastic modes of a free plate are M-orthogonal to its rigid motions: the aircraft's
// rigid plunge and pitch (the structural model's rigid freedoms) stand beside them.
enum class RootEdge { Clamped, Symmetry, Free };

struct PlateModes {
  std::vector<double> omega;  // natural circular frequencies [rad/s], ascending
  // Column i: mode i's (w, w_x, w_y) at every node (3 n_nodes rows), zero where held.
  Eigen::MatrixXd shapes;
  double mass = 0.0;  // the plate's mass with its point masses [kg]
};

// Throws gustwb::Error when the plate has fewer freedoms than the modes asked for, the
// eigensolver does not converge, or a free plate's lowest modes are not its rigid motions.
PlateModes plateModes(const PlateMesh& mesh, const SectionLaw& section,
                      std::span<const PointMass> point_masses, int n_modes,
                      RootEdge root = RootEdge::Clamped);

}  // namespace gustwb::plate
