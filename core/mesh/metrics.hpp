// Finite-volume metrics of a structured block: the area vector of every cell face and the
// volume of every cell, in chords (c^2, c^3).
//
// A face with corners p1..p4 (in order round it) has the area vector S = (p3 - p1) x (p4 - p2) / 2,
// exact for a bilinear face; the six faces of a cell then sum to zero to round-off, which is
// what keeps a uniform flow uniform (free-stream preservation). A cell's volume is
// V = sum_f xbar_f . S_f / 3 over its outward faces, xbar_f the mean of the face's corners.
//
// Faces are stored per direction: i-faces are ni x (nj - 1) x (nk - 1), index i + ni (j + (nj-1)
// k), pointing to +i; likewise j- and k-faces. Cells index i + (ni-1) (j + (nj-1) k).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "mesh/structured_block.hpp"

namespace gustwb::mesh {

struct FaceVectors {
  std::array<std::size_t, 3> count{0, 0, 0};  // faces along i, j, k
  std::vector<double> x, y, z;                // area vector components [c^2]
  std::vector<double> area;                   // |S| [c^2]

  std::size_t index(std::size_t i, std::size_t j, std::size_t k) const {
    return i + count[0] * (j + count[1] * k);
  }
  // The step of index() from one face to the next along direction d (0 i, 1 j, 2 k).
  std::size_t step(int d) const { return d == 0 ? 1 : d == 1 ? count[0] : count[0] * count[1]; }
  Eigen::Vector3d at(std::size_t i, std::size_t j, std::size_t k) const {
    const std::size_t n = index(i, j, k);
    return {x[n], y[n], z[n]};
  }
};

struct BlockMetrics {
  std::uint64_t id = 0;  // unique to each computeMetrics result: what derived caches key on
  std::array<std::size_t, 3> cells{0, 0, 0};
  std::array<FaceVectors, 3> faces;  // normal to i, j, k
  std::vector<double> volume;        // [c^3]

  std::size_t cell(std::size_t i, std::size_t j, std::size_t k) const {
    return i + cells[0] * (j + cells[1] * k);
  }
};

// Throws gustwb::Error naming the block and the cell (1-based i, j, k) when a cell has a zero
// or negative volume (a left-handed or folded grid), or the block has fewer than 2 points in a
// direction.
BlockMetrics computeMetrics(const StructuredBlock& block);

// The centre of face (i, j, k) normal to direction d (indexed as FaceVectors): the mean of its
// four corners [c].
Eigen::Vector3d faceCentre(const StructuredBlock& block, int d, std::size_t i, std::size_t j,
                           std::size_t k);

// The centre of cell (i, j, k): the mean of its eight corners [c].
Eigen::Vector3d cellCentre(const StructuredBlock& block, std::size_t i, std::size_t j,
                           std::size_t k);

}  // namespace gustwb::mesh
