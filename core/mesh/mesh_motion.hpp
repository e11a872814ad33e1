// The grid in motion: the whole grid moves rigidly with the aircraft (plunge, pitch), and the
// elastic modes deform it, their surface displacement decaying smoothly into the volume.
//
//   x = c0 + R_y(theta) (x0 + d(x0) - c0) + T,   d(x0) = f(r(x0)) sum_i q_i phi_i(x0)
//
// x0 the undeformed point, c0 the pitch centre, T the translation, phi_i the elastic mode shape
// evaluated at the point (the structural plugin's shape, which extends smoothly off the surface),
// r the distance of x0 from the nearest wall face centre, and f the taper
//
//   f = 1 for r <= r_inner,  f = 1 - 3 s^2 + 2 s^3 with s = (r - r_inner) / (r_outer - r_inner),
//   f = 0 for r >= r_outer,
//
// once continuously differentiable, so that cells near the wall move with it and the far field
// stays put. A cell that inverts all the same is reported by the metrics (block and cell named).
//
// Units: chords for positions, radians for theta; the shapes per unit q_i in chords.
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "mesh/structured_block.hpp"
#include "parallel/block_threads.hpp"

namespace gustwb::mesh {

struct RigidMotion {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();       // pitch centre c0 [c]
  double theta = 0.0;                                     // pitch, nose up about +y [rad]
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // T [c]

  // R_y(theta): nose up for x aft and z up, x' = x cos + z sin, z' = -x sin + z cos.
  Eigen::Vector3d apply(const Eigen::Vector3d& x) const { return map()(x); }

  // The same map with its cosine and sine computed once, for a grid's every point.
  struct Map {
    Eigen::Vector3d centre, translation;
    double c, s;
    Eigen::Vector3d operator()(const Eigen::Vector3d& x) const {
      const Eigen::Vector3d r = x - centre;
      return centre + Eigen::Vector3d(c * r.x() + s * r.z(), r.y(), -s * r.x() + c * r.z()) +
             translation;
    }
  };
  Map map() const;
};

class GridMotion {
 public:
  // base: the undeformed grid; wall: the wall face centres [c] (for the taper's distance);
  // owned: the blocks this rank places (empty: all), the only ones whose taper and mode shapes
  // are computed and held (under mpirun each rank's share, not the whole grid's).
  GridMotion(std::vector<StructuredBlock> base, std::vector<Eigen::Vector3d> wall, double r_inner,
             double r_outer, std::vector<bool> owned = {});

  const std::vector<StructuredBlock>& base() const { return base_; }
  bool owns(std::size_t block) const { return owned_.empty() || owned_[block]; }
  // The taper f at every point of every owned block (computed on first use; empty elsewhere).
  const std::vector<std::vector<double>>& taper();
  // An elastic mode: its shape at every point of every owned block [c per unit q], as base()
  // (another block's may be empty).
  void addMode(std::vector<std::vector<Eigen::Vector3d>> shape);
  std::size_t modes() const { return shapes_.size(); }

  // The grid for a rigid motion and the elastic coordinates q (one per added mode).
  // ... of the blocks this rank owns, a block a thread (the others' points are left as they
  // were: their owners place them).
  void place(const RigidMotion& rigid, std::span<const double> q, std::vector<StructuredBlock>& out,
             const parallel::BlockThreads& blocks = {});

 private:
  std::vector<StructuredBlock> base_;
  std::vector<Eigen::Vector3d> wall_;
  double r_inner_, r_outer_;
  std::vector<bool> owned_;
  std::vector<std::vector<double>> taper_;
  std::vector<std::vector<std::vector<Eigen::Vector3d>>> shapes_;  // mode, block, point (tapered)
};

}  // namespace gustwb::mesh
