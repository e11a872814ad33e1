#include "flow/surface_loads.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace gustwb::flow {

namespace {

const char* kFaceNames[6] = {"imin", "imax", "jmin", "jmax", "kmin", "kmax"};

struct WallFace {
  std::string patch;  // "block/face"
  int face;           // block face and face cell
  long a, c;
  Eigen::Vector3d centre;  // [c]
  Eigen::Vector3d s_out;   // out of the flow, into the body [c^2]
  std::size_t cell;        // the wall cell's index in its block
  const FlowBlock* block;
  std::size_t block_index;
};

template <class Visit>
void forEachWallFace(const std::vector<FlowBlock>& blocks, const Boundaries& boundaries,
                     Visit&& visit) {
  for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
    const FlowBlock& b = blocks[bi];
    for (const FaceBoundary& fb : boundaries.faces()[bi])
      for (long c = 0; c < fb.extent[1]; ++c)
        for (long a = 0; a < fb.extent[0]; ++a) {
          if (fb.kind[std::size_t(a + fb.extent[0] * c)] != BoundaryKind::SlipWall) continue;
          const auto cell = faceCell(b, fb.face, a, c, 1);
          // The face centre is the mean of its corners (a cell-centred grid has no wall point).
          visit(WallFace{b.name + "/" + kFaceNames[fb.face], fb.face, a, c,
                         boundaryFaceCentre(b, fb.face, a, c), outwardArea(b, fb.face, a, c),
                         std::size_t(b.index(cell[0], cell[1], cell[2])), &b, bi});
        }
  }
}

// The force of the flow on one wall face: pressure, and friction when viscous.
Eigen::Vector3d faceForce(const WallFace& w, double p_inf, const ViscousSettings* viscous) {
  Eigen::Vector3d f = (w.block->W.v[4][w.cell] - p_inf) * w.s_out;
  if (viscous) f += wallViscousForce(*w.block, w.face, w.a, w.c, *viscous);
  return f;
}

// Force and moment of wall faces, then coefficients.
struct Accumulated {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // sum of r x f
  void add(const WallFace& w, double p_inf, const Eigen::Vector3d& moment_point,
           const ViscousSettings* viscous) {
    const Eigen::Vector3d f = faceForce(w, p_inf, viscous);
    force += f;
    moment += (w.centre - moment_point).cross(f);
  }
  Coefficients coefficients(double alpha_rad, double reference_area) const {
    Coefficients c;
    const double q_s = 0.5 * reference_area;
    const Eigen::Vector3d drag_dir(std::cos(alpha_rad), 0.0, std::sin(alpha_rad));
    const Eigen::Vector3d lift_dir(-std::sin(alpha_rad), 0.0, std::cos(alpha_rad));
    c.force = force;
    c.cl = force.dot(lift_dir) / q_s;
    c.cd = force.dot(drag_dir) / q_s;
    c.cm = moment.y() / q_s;  // (r x f)_y, nose up
    c.cy = force.y() / q_s;
    c.c_roll = moment.x() / q_s;
    c.c_yaw = moment.z() / q_s;
    c.moment = moment;
    return c;
  }
};

}  // namespace

Coefficients wallCoefficients(const std::vector<FlowBlock>& blocks, const Boundaries& boundaries,
                              const Freestream& inf, double alpha_rad, double reference_area,
                              const Eigen::Vector3d& moment_point, const ViscousSettings* viscous) {
  Accumulated total;
  forEachWallFace(blocks, boundaries,
                  [&](const WallFace& w) { total.add(w, inf.p, moment_point, viscous); });
  return total.coefficients(alpha_rad, reference_area);
}

std::vector<PatchLoads> wallCoefficientsByPatch(const std::vector<FlowBlock>& blocks,
                                                const Boundaries& boundaries, const Freestream& inf,
                                                double alpha_rad, double reference_area,
                                                const Eigen::Vector3d& moment_point,
                                                const ViscousSettings* viscous) {
  std::vector<std::pair<std::string, Accumulated>> patches;
  forEachWallFace(blocks, boundaries, [&](const WallFace& w) {
    if (patches.empty() || patches.back().first != w.patch)
      patches.emplace_back(w.patch, Accumulated{});
    patches.back().second.add(w, inf.p, moment_point, viscous);
  });
  std::vector<PatchLoads> out;
  for (const auto& [name, a] : patches)
    out.push_back({name, a.coefficients(alpha_rad, reference_area)});
  return out;
}

std::vector<WallForce> wallForces(const std::vector<FlowBlock>& blocks,
                                  const Boundaries& boundaries, const Freestream& inf,
                                  const ViscousSettings* viscous) {
  std::vector<WallForce> out;
  forEachWallFace(blocks, boundaries, [&](const WallFace& w) {
    out.push_back({w.centre, faceForce(w, inf.p, viscous), w.block_index, w.face});
  });
  return out;
}

std::vector<SurfacePoint> wallPressure(const std::vector<FlowBlock>& blocks,
                                       const Boundaries& boundaries, const Freestream& inf) {
  std::vector<SurfacePoint> out;
  forEachWallFace(blocks, boundaries, [&](const WallFace& w) {
    const auto& W = w.block->W.v;
    const std::size_t m = w.cell;
    const double speed = std::sqrt(W[1][m] * W[1][m] + W[2][m] * W[2][m] + W[3][m] * W[3][m]);
    const double a = std::sqrt(inf.gamma * W[4][m] / W[0][m]);
    out.push_back({w.centre, (W[4][m] - inf.p) / 0.5, speed / a, -w.s_out.z() >= 0.0 ? 1 : -1});
  });
  return out;
}

std::vector<WallFriction> skinFriction(const std::vector<FlowBlock>& blocks,
                                       const Boundaries& boundaries,
                                       const ViscousSettings& settings) {
  std::vector<WallFriction> out;
  forEachWallFace(blocks, boundaries, [&](const WallFace& w) {
    out.push_back(
        {w.centre, wallViscousForce(*w.block, w.face, w.a, w.c, settings) / w.s_out.norm() / 0.5});
  });
  return out;
}

}  // namespace gustwb::flow
