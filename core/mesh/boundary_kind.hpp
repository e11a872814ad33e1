// The boundary vocabulary of a grid: what each block face (or each cell of it) is. Grid sources
// (generators and readers) speak it; the flow solver's boundary conditions (flow/boundaries.hpp)
// act on it.
//
//   SlipWall     a wall (slip in inviscid flow, no slip in viscous)
//   FarField     characteristic far field
//   Symmetry     a symmetry plane
//   Extrapolate  zeroth-order extrapolation
//   Outflow      a pressure outlet
//   Interface    1-to-1 with another block's face cell (found from coincident faces)
//   Thin         the two faces of a 2D (one cell thick) direction
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace gustwb::mesh {

enum class BoundaryKind { SlipWall, FarField, Symmetry, Extrapolate, Outflow, Interface, Thin };

// A kind for part of a block face (a CGNS boundary condition's point range, a line of a Plot3D
// boundary file): the face (BlockFace order) and the face cells [lo, hi) along its two
// tangential directions (d + 1, d + 2 mod 3 of its normal direction d), 0-based.
struct FacePatch {
  int face = 0;
  std::array<long, 2> lo{0, 0}, hi{0, 0};
  BoundaryKind kind = BoundaryKind::SlipWall;
};

// Where a grid source expects a captured vortex sheet: the `rows` layers of cells inward from
// the face cells [lo, hi) of a face (as FacePatch), such as a C-grid's wake cut, the sheet
// behind a wing's trailing edge lying across it. The flux schemes may treat the faces of those
// cells apart (FaceStates::sheet, gustwb/flux_scheme.hpp).
struct SheetRegion {
  int face = 0;
  std::array<long, 2> lo{0, 0}, hi{0, 0};
  long rows = 0;
};

// The kinds of one block's faces: "imin" .. "kmax" -> kind for whole faces, and patches over
// parts of them (a later patch over an earlier one, both over the whole face's kind). A face
// cell that matches another face is an interface whatever it is given; one that matches none
// must be given a kind, or its block is refused.
struct FaceKinds : std::map<std::string, BoundaryKind> {
  using std::map<std::string, BoundaryKind>::map;
  std::vector<FacePatch> patches;
  std::vector<SheetRegion> sheets;  // not kinds: where the vortex sheets are expected

  // The kinds of the block coarsened by 2 in every direction (a multigrid level): each patch's
  // range halved, so that a coarse face cell takes the patch of its first fine one.
  FaceKinds coarsened() const {
    FaceKinds c = *this;
    for (auto& p : c.patches)
      for (int t = 0; t < 2; ++t) {
        p.lo[std::size_t(t)] /= 2;
        p.hi[std::size_t(t)] = (p.hi[std::size_t(t)] + 1) / 2;
      }
    // A sheet's region the same, and its depth too, rounded up (a coarse cell any of whose fine
    // ones is in it).
    for (auto& r : c.sheets) {
      for (int t = 0; t < 2; ++t) {
        r.lo[std::size_t(t)] /= 2;
        r.hi[std::size_t(t)] = (r.hi[std::size_t(t)] + 1) / 2;
      }
      r.rows = (r.rows + 1) / 2;
    }
    return c;
  }
};

// The face names in BlockFace order (imin, imax, jmin, jmax, kmin, kmax).
inline constexpr std::array<const char*, 6> kFaceNames = {"imin", "imax", "jmin",
                                                          "jmax", "kmin", "kmax"};

// The kind a workflow or a boundary file names: wall, farfield, symmetry, extrapolate, outflow
// (nullopt for any other name).
inline std::optional<BoundaryKind> boundaryKindNamed(const std::string& name) {
  if (name == "wall") return BoundaryKind::SlipWall;
  if (name == "farfield") return BoundaryKind::FarField;
  if (name == "symmetry") return BoundaryKind::Symmetry;
  if (name == "extrapolate") return BoundaryKind::Extrapolate;
  if (name == "outflow") return BoundaryKind::Outflow;
  return std::nullopt;
}

}  // namespace gustwb::mesh
