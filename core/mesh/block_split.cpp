#include "mesh/block_split.hpp"

#include <fmt/format.h>
#include <algorithm>

#include "gustwb/error.hpp"

namespace gustwb::mesh {

namespace {

std::size_t cellCount(const StructuredBlock& b) {
  return (b.points[0] - 1) * (b.points[1] - 1) * (b.points[2] - 1);
}

StructuredBlock subBlock(const StructuredBlock& b, std::array<std::size_t, 3> lo,
                         std::array<std::size_t, 3> n, std::string name) {
  StructuredBlock s;
  s.name = std::move(name);
  s.resize(n[0], n[1], n[2]);
  for (std::size_t k = 0; k < n[2]; ++k)
    for (std::size_t j = 0; j < n[1]; ++j)
      for (std::size_t i = 0; i < n[0]; ++i) {
        const std::size_t from = b.index(lo[0] + i, lo[1] + j, lo[2] + k), to = s.index(i, j, k);
        s.x[to] = b.x[from];
        s.y[to] = b.y[from];
        s.z[to] = b.z[from];
      }
  return s;
}

}  // namespace

std::vector<SplitPiece> splitBlocks(const std::vector<StructuredBlock>& blocks,
                                    std::size_t max_cells, std::size_t multiple,
                                    std::array<bool, 3> splittable) {
  std::vector<SplitPiece> done, todo;
  for (std::size_t b = 0; b < blocks.size(); ++b) todo.push_back({blocks[b], b, {0, 0, 0}});
  while (!todo.empty()) {
    SplitPiece piece = std::move(todo.back());
    todo.pop_back();
    const StructuredBlock& b = piece.block;
    if (cellCount(b) <= max_cells) {
      done.push_back(std::move(piece));
      continue;
    }
    // The longest direction (in cells) that can still be cut into whole multigrid pieces with
    // two cells or more along it on the coarsest level: a direction of one cell there would be
    // taken for a 2D block's thin one (flow/flow_block.hpp), which it is not.
    int d = -1;
    for (int c = 0; c < 3; ++c) {
      const std::size_t cells = b.points[std::size_t(c)] - 1;
      if (!splittable[std::size_t(c)] || cells < 4 * multiple || cells % multiple != 0) continue;
      if (d < 0 || cells > b.points[std::size_t(d)] - 1) d = c;
    }
    if (d < 0)
      throw Error(fmt::format(
          "grid block '{}' ({} x {} x {} cells, {} in all) cannot be split to at most {} cells: "
          "no splittable direction has two pieces of {} cells or more (twice the multigrid "
          "levels' multiple, {}) left; raise max_block_cells",
          b.name, b.points[0] - 1, b.points[1] - 1, b.points[2] - 1, cellCount(b), max_cells,
          2 * multiple, multiple));
    const std::size_t cells = b.points[std::size_t(d)] - 1;
    const std::size_t cut = (cells / multiple / 2) * multiple;  // cells in the first piece
    std::array<std::size_t, 3> lo{0, 0, 0}, n = b.points;
    n[std::size_t(d)] = cut + 1;
    std::array<std::size_t, 3> lo2 = lo, n2 = b.points;
    lo2[std::size_t(d)] = cut;
    n2[std::size_t(d)] = cells - cut + 1;
    const char axis = "ijk"[d];
    SplitPiece first{subBlock(b, lo, n, fmt::format("{}.{}1", b.name, axis)), piece.parent,
                     piece.offset};
    SplitPiece second{subBlock(b, lo2, n2, fmt::format("{}.{}2", b.name, axis)), piece.parent,
                      piece.offset};
    second.offset[std::size_t(d)] += cut;
    todo.push_back(std::move(second));
    todo.push_back(std::move(first));
  }
  return done;
}

FaceKinds pieceKinds(const FaceKinds& parent, const std::array<std::size_t, 3>& parent_points,
                     const SplitPiece& piece) {
  FaceKinds out = parent;
  out.patches.clear();
  out.sheets.clear();
  const auto& n = piece.block.points;
  // A patch or sheet region of a parent face moved into the piece's face cells and cut to
  // them; false if the piece does not lie on that face or holds none of its cells. (A sheet
  // region's rows are kept as they are: the splitter never cuts a wall's normal lines, along
  // which they run.)
  auto restrict = [&](int face, std::array<long, 2>& lo, std::array<long, 2>& hi) {
    const int d = face / 2;  // the face's normal direction
    const bool on_parent_face = face % 2 == 0 ? piece.offset[std::size_t(d)] == 0
                                              : piece.offset[std::size_t(d)] + n[std::size_t(d)] ==
                                                    parent_points[std::size_t(d)];
    if (!on_parent_face) return false;
    bool empty = false;
    for (int t = 0; t < 2; ++t) {
      const std::size_t dir = std::size_t((d + 1 + t) % 3);
      const long shift = long(piece.offset[dir]), cells = long(n[dir]) - 1;
      lo[std::size_t(t)] = std::max(0L, lo[std::size_t(t)] - shift);
      hi[std::size_t(t)] = std::min(cells, hi[std::size_t(t)] - shift);
      empty = empty || lo[std::size_t(t)] >= hi[std::size_t(t)];
    }
    return !empty;
  };
  for (FacePatch p : parent.patches)
    if (restrict(p.face, p.lo, p.hi)) out.patches.push_back(p);
  for (SheetRegion r : parent.sheets)
    if (restrict(r.face, r.lo, r.hi)) out.sheets.push_back(r);
  return out;
}

}  // namespace gustwb::mesh
