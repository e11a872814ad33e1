#include "mesh/mesh_motion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "gustwb/error.hpp"

namespace gustwb::mesh {

RigidMotion::Map RigidMotion::map() const {
  return {centre, translation, std::cos(theta), std::sin(theta)};
}

GridMotion::GridMotion(std::vector<StructuredBlock> base, std::vector<Eigen::Vector3d> wall,
                       double r_inner, double r_outer, std::vector<bool> owned)
    : base_(std::move(base)),
      wall_(std::move(wall)),
      r_inner_(r_inner),
      r_outer_(r_outer),
      owned_(std::move(owned)) {
  if (!owned_.empty() && owned_.size() != base_.size())
    throw Error(fmt::format("grid motion: {} blocks owned or not, for {} blocks", owned_.size(),
                            base_.size()));
  if (!(r_inner >= 0.0 && r_outer > r_inner))
    throw Error(fmt::format(
        "grid motion: the deformation taper needs 0 <= r_inner < r_outer, not {} and {}", r_inner,
        r_outer));
}

const std::vector<std::vector<double>>& GridMotion::taper() {
  if (!taper_.empty()) return taper_;
  taper_.resize(base_.size());
  for (std::size_t bi = 0; bi < base_.size(); ++bi) {
    if (!owns(bi)) continue;
    const StructuredBlock& b = base_[bi];
    auto& f = taper_[bi];
    f.resize(b.pointCount());
    for (std::size_t n = 0; n < b.pointCount(); ++n) {
      const Eigen::Vector3d x(b.x[n], b.y[n], b.z[n]);
      double r2 = std::numeric_limits<double>::infinity();
      for (const auto& w : wall_) r2 = std::min(r2, (x - w).squaredNorm());
      const double r = std::sqrt(r2);
      const double s = std::clamp((r - r_inner_) / (r_outer_ - r_inner_), 0.0, 1.0);
      f[n] = 1.0 - s * s * (3.0 - 2.0 * s);
    }
  }
  return taper_;
}

void GridMotion::addMode(std::vector<std::vector<Eigen::Vector3d>> shape) {
  const auto& f = taper();
  if (shape.size() != base_.size())
    throw Error("grid motion: a mode shape must be given on every block");
  for (std::size_t bi = 0; bi < base_.size(); ++bi) {
    if (!owns(bi)) {
      shape[bi].clear();  // its owner places it
      continue;
    }
    if (shape[bi].size() != base_[bi].pointCount())
      throw Error(fmt::format("grid motion: a mode shape on block '{}' has {} points, not {}",
                              base_[bi].name, shape[bi].size(), base_[bi].pointCount()));
    for (std::size_t n = 0; n < shape[bi].size(); ++n) shape[bi][n] *= f[bi][n];
  }
  shapes_.push_back(std::move(shape));
}

void GridMotion::place(const RigidMotion& rigid, std::span<const double> q,
                       std::vector<StructuredBlock>& out, const parallel::BlockThreads& blocks) {
  if (q.size() != shapes_.size())
    throw Error(
        fmt::format("grid motion: {} elastic coordinates for {} modes", q.size(), shapes_.size()));
  if (out.size() != base_.size()) out = base_;
  const RigidMotion::Map rotate = rigid.map();
  blocks.forEach(base_.size(), [&](std::size_t bi, int) {
    if (!owns(bi))
      throw Error(fmt::format("grid motion: block '{}' is placed here but was not owned here",
                              base_[bi].name));
    const StructuredBlock& b = base_[bi];
    StructuredBlock& o = out[bi];
    if (o.points != b.points) o = b;
    for (std::size_t n = 0; n < b.pointCount(); ++n) {
      Eigen::Vector3d x(b.x[n], b.y[n], b.z[n]);
      for (std::size_t i = 0; i < shapes_.size(); ++i) x += q[i] * shapes_[i][bi][n];
      x = rotate(x);
      o.x[n] = x.x();
      o.y[n] = x.y();
      o.z[n] = x.z();
    }
  });
}

}  // namespace gustwb::mesh
