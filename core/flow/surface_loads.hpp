// Forces and moments on the walls from the surface pressure, as coefficients.
//
// The force on the body is sum over wall faces of (p_w - p_inf) S_out, S_out the face vector out
// of the flow (into the body), p_w the pressure of the cell next to the wall, plus, in a viscous
// flow, the friction of each face (flow/viscous_residual.hpp). Coefficients use
// q_inf = 1/2 (nondimensional), the reference area S_ref [c^2] and chord 1; lift and drag are
// normal and parallel to the freestream in the x-z plane, the moment is about +y (nose up); the
// side force along +y, the rolling and yawing moments about +x and +z of the body frame (x aft, y
// to port, z up), all moments over the reference chord (c = 1), not the span.
#pragma once

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "flow/boundaries.hpp"
#include "flow/viscous_residual.hpp"

namespace gustwb::flow {

struct Coefficients {
  double cl = 0.0, cd = 0.0, cm = 0.0;
  double cy = 0.0, c_roll = 0.0, c_yaw = 0.0;        // CY, Cl, Cn
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // [rho_inf V_inf^2 c^2]
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // about the moment point [rho V^2 c^3]
};

struct SurfacePoint {
  Eigen::Vector3d x;  // face centre [c]
  double cp;          // (p - p_inf) / q_inf
  double mach;        // local Mach number of the wall cell
  int side = 0;       // +1 the face looks up (its normal out of the body has z >= 0), -1 down
};

// The loads of the wall faces of one block face (a patch), "block/face".
struct PatchLoads {
  std::string patch;
  Coefficients loads;
};

// viscous: the flow's settings when it is viscous, to add the wall friction (nullptr: pressure
// only).
Coefficients wallCoefficients(const std::vector<FlowBlock>& blocks, const Boundaries& boundaries,
                              const Freestream& inf, double alpha_rad, double reference_area,
                              const Eigen::Vector3d& moment_point,
                              const ViscousSettings* viscous = nullptr);

// The same, per wall patch; the patches' forces and moments add up to the total.
std::vector<PatchLoads> wallCoefficientsByPatch(const std::vector<FlowBlock>& blocks,
                                                const Boundaries& boundaries, const Freestream& inf,
                                                double alpha_rad, double reference_area,
                                                const Eigen::Vector3d& moment_point,
                                                const ViscousSettings* viscous = nullptr);

// The pressure force of every wall face, (p_w - p_inf) S_out [rho_inf V_inf^2 c^2], at its centre
// [c], in the same order at every call (for the generalized forces of Eq. 5).
struct WallForce {
  Eigen::Vector3d centre;
  Eigen::Vector3d force;
  std::size_t block = 0;  // the block and its face (BlockFace order) the wall face is on
  int face = 0;
};
// Which walls a load takes, by block and block face (one component's: the wing's span loads
// without the body); empty: every wall.
using WallSelection = std::function<bool(std::size_t block, int face)>;
std::vector<WallForce> wallForces(const std::vector<FlowBlock>& blocks,
                                  const Boundaries& boundaries, const Freestream& inf,
                                  const ViscousSettings* viscous = nullptr);

// `width` sums over every wall face of part(face, index, sums), sums its block's part (index:
// the face's place in wallForces' order). Each block's part is taken by its owner over its own
// faces and shared (`width` doubles a block, not the faces), and the parts are added in block
// order: the same bits at any rank count; collective. The loads of a subiteration (the generalized
// forces of Eq. 5, the root moments) go this way; wallCoefficients too.
using WallForceSum = std::function<void(const WallForce& face, std::size_t index, double* sums)>;
std::vector<double> sumOverWallForces(const std::vector<FlowBlock>& blocks,
                                      const Boundaries& boundaries, const Freestream& inf,
                                      const ViscousSettings* viscous, std::size_t width,
                                      const WallForceSum& part);

// The skin friction of every wall face, in the order of wallPressure: the traction of the flow
// on the wall (its viscous force over its area) over q_inf (= 1/2).
struct WallFriction {
  Eigen::Vector3d centre;  // face centre [c]
  Eigen::Vector3d cf;      // traction / q_inf
};
std::vector<WallFriction> skinFriction(const std::vector<FlowBlock>& blocks,
                                       const Boundaries& boundaries,
                                       const ViscousSettings& settings);

std::vector<SurfacePoint> wallPressure(const std::vector<FlowBlock>& blocks,
                                       const Boundaries& boundaries, const Freestream& inf);

}  // namespace gustwb::flow
