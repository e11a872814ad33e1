#include "flow/flow_block.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "gustwb/error.hpp"

namespace gustwb::flow {

bool isExtrusion(const mesh::BlockMetrics& metrics, int d) {
  const mesh::FaceVectors& f = metrics.faces[d];
  for (std::size_t k = 0; k < (d == 2 ? 1 : f.count[2]); ++k)
    for (std::size_t j = 0; j < (d == 1 ? 1 : f.count[1]); ++j)
      for (std::size_t i = 0; i < (d == 0 ? 1 : f.count[0]); ++i) {
        const std::array<std::size_t, 3> lo{i, j, k};
        std::array<std::size_t, 3> hi = lo;
        hi[d] = 1;
        const Eigen::Vector3d a = f.at(lo[0], lo[1], lo[2]), c = f.at(hi[0], hi[1], hi[2]);
        if ((a - c).norm() > 1e-12 * a.norm()) return false;
      }
  return true;
}

FlowBlock makeFlowBlock(const mesh::StructuredBlock& grid) {
  FlowBlock b;
  b.name = grid.name;
  b.grid = grid;
  b.metrics = mesh::computeMetrics(grid);
  for (int d = 0; d < 3; ++d) b.cells[d] = long(b.metrics.cells[d]);
  for (int d = 0; d < 3; ++d) {
    if (b.cells[d] != 1) continue;
    if (!isExtrusion(b.metrics, d))
      throw Error(
          fmt::format("grid block '{}' is one cell thick in {} but not an extrusion "
                      "(its two {}-faces differ): a 2D block must be a straight "
                      "extrusion of one plane",
                      grid.name, "ijk"[d], "ijk"[d]));
    b.thin[d] = true;
    b.halo[d] = 0;
  }
  b.stride = {1, b.cells[0] + 2 * b.halo[0],
              (b.cells[0] + 2 * b.halo[0]) * (b.cells[1] + 2 * b.halo[1])};
  for (Field* f : {&b.W, &b.Q, &b.R, &b.dQ}) f->resize(b.size());
  b.diagonal.assign(b.size(), 0.0);
  return b;
}

void zeroHalos(const FlowBlock& b, std::vector<double>& field) {
  const std::array<long, 3> h = b.halo, n = b.cells;
  double* f = field.data();
  for (long k = -h[2]; k < n[2] + h[2]; ++k) {
    double* plane = f + b.stride[2] * (k + h[2]);
    if (k < 0 || k >= n[2]) {
      std::fill_n(plane, b.stride[2], 0.0);
      continue;
    }
    for (long j = -h[1]; j < n[1] + h[1]; ++j) {
      double* row = plane + b.stride[1] * (j + h[1]);
      if (j < 0 || j >= n[1]) {
        std::fill_n(row, b.stride[1], 0.0);
        continue;
      }
      std::fill_n(row, h[0], 0.0);
      std::fill_n(row + h[0] + n[0], h[0], 0.0);
    }
  }
}

}  // namespace gustwb::flow
