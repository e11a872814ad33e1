// A block of ni x nj x nk unit cells from the origin (points at integer x, y, z): the simplest
// grid a test can ask for.
#pragma once

#include <cstddef>
#include <string>

#include "mesh/structured_block.hpp"

namespace gustwb::test {

inline mesh::StructuredBlock unitBox(std::size_t ni, std::size_t nj, std::size_t nk,
                                     const std::string& name = "box") {
  mesh::StructuredBlock g;
  g.name = name;
  g.resize(ni + 1, nj + 1, nk + 1);
  for (std::size_t k = 0; k <= nk; ++k)
    for (std::size_t j = 0; j <= nj; ++j)
      for (std::size_t i = 0; i <= ni; ++i) {
        const std::size_t n = g.index(i, j, k);
        g.x[n] = double(i);
        g.y[n] = double(j);
        g.z[n] = double(k);
      }
  return g;
}

}  // namespace gustwb::test
