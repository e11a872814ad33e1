#include "mesh/gust_resolution.hpp"

#include <algorithm>

namespace gustwb::mesh {

StreamwiseCell longestStreamwiseCell(const std::vector<const StructuredBlock*>& blocks,
                                     const Eigen::AlignedBox3d& near) {
  StreamwiseCell out;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const StructuredBlock& g = *blocks[b];
    const auto [ni, nj, nk] = g.points;
    if (ni < 2 || nj < 2 || nk < 2) continue;
    for (std::size_t k = 0; k + 1 < nk; ++k)
      for (std::size_t j = 0; j + 1 < nj; ++j)
        for (std::size_t i = 0; i + 1 < ni; ++i) {
          Eigen::Vector3d centre = Eigen::Vector3d::Zero();
          double x_min = 1e300, x_max = -1e300;
          for (std::size_t c = 0; c < 8; ++c) {
            const Eigen::Vector3d p = g.point(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
            centre += 0.125 * p;
            x_min = std::min(x_min, p.x());
            x_max = std::max(x_max, p.x());
          }
          if (!near.contains(centre)) continue;
          ++out.cells_near;
          if (x_max - x_min > out.dx) {
            out.dx = x_max - x_min;
            out.block = b;
            out.cell = {i, j, k};
          }
        }
  }
  return out;
}

}  // namespace gustwb::mesh
