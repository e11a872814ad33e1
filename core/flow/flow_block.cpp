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

FlowBlock makeFlowBlock(const mesh::StructuredBlock& grid, BlockStorage storage) {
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
  setStorage(b, storage);
  return b;
}

namespace {

// Empties v and gives its memory back (clear() alone keeps the capacity).
template <class T>
void release(std::vector<T>& v) {
  std::vector<T>().swap(v);
}

void release(Field& f) {
  for (auto& c : f.v) release(c);
}

}  // namespace

void setStorage(FlowBlock& b, BlockStorage storage) {
  if (storage == BlockStorage::Full) {
    if (!b.holdsMetrics()) b.metrics = mesh::computeMetrics(b.grid);
    for (Field* f : {&b.W, &b.Q, &b.R, &b.dQ})
      if (f->v[0].size() != b.size()) f->resize(b.size());
    if (b.diagonal.size() != b.size()) b.diagonal.assign(b.size(), 0.0);
    return;
  }
  for (Field* f : {&b.W, &b.Q, &b.R, &b.dQ, &b.P, &b.time_source}) release(*f);
  release(b.diagonal);
  release(b.mu_t);
  for (auto& l : b.viscous_lambda) release(l);
  for (auto& g : b.grid_flux) release(g);
  release(b.gust_flux_sum);
  release(b.time_diagonal);
  if (storage == BlockStorage::Geometry) return;
  for (mesh::FaceVectors& S : b.metrics.faces)
    for (auto* v : {&S.x, &S.y, &S.z, &S.area}) release(*v);
  release(b.metrics.volume);
}

void markSheetFaces(FlowBlock& b, const std::vector<mesh::SheetRegion>& sheets) {
  for (auto& flags : b.sheet_face) flags.clear();
  for (const mesh::SheetRegion& r : sheets) {
    const int d = r.face / 2;
    const std::size_t t0 = std::size_t(d + 1) % 3, t1 = std::size_t(d + 2) % 3;
    const long rows = std::min(r.rows, b.cells[std::size_t(d)]);
    for (long c = std::max(0L, r.lo[1]); c < std::min(r.hi[1], b.cells[t1]); ++c)
      for (long a = std::max(0L, r.lo[0]); a < std::min(r.hi[0], b.cells[t0]); ++a)
        for (long layer = 0; layer < rows; ++layer) {
          std::array<std::size_t, 3> cell{0, 0, 0};
          cell[t0] = std::size_t(a);
          cell[t1] = std::size_t(c);
          cell[std::size_t(d)] =
              std::size_t(r.face % 2 == 0 ? layer : b.cells[std::size_t(d)] - 1 - layer);
          for (int e = 0; e < 3; ++e) {
            if (b.thin[std::size_t(e)]) continue;
            const mesh::FaceVectors& S = b.metrics.faces[std::size_t(e)];
            auto& flags = b.sheet_face[std::size_t(e)];
            if (flags.empty()) flags.assign(S.count[0] * S.count[1] * S.count[2], 0);
            std::array<std::size_t, 3> upper = cell;
            upper[std::size_t(e)] += 1;
            flags[S.index(cell[0], cell[1], cell[2])] = 1;
            flags[S.index(upper[0], upper[1], upper[2])] = 1;
          }
        }
  }
}

}  // namespace gustwb::flow
