// The plate's planform and its mesh: a wing between span stations (leading edge, chord and
// thickness ratio linear in y between two), cut into rows at every station and at equal steps
// of span between them, and into equal chordwise strips (chordwise fraction xi = (x - x_le) / c);
// each cell split into two DKT triangles, the diagonal alternating like a chessboard so that
// the mesh has no preferred direction.
//
// Units: metres, in the body frame's x-y plane (x aft, y to port).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "dkt_element.hpp"

namespace gustwb::plate {

struct PlanformStation {
  double y = 0.0;          // [m]
  double x_le = 0.0;       // leading edge [m]
  double chord = 0.0;      // [m]
  double thickness = 0.0;  // t / c [-]
};

class Planform {
 public:
  // Throws gustwb::Error for fewer than two stations, y not increasing or a chord <= 0.
  explicit Planform(std::vector<PlanformStation> stations);

  double rootY() const { return stations_.front().y; }
  double tipY() const { return stations_.back().y; }
  const std::vector<PlanformStation>& stations() const { return stations_; }
  // The section at y (clamped to the planform), linear between its stations.
  PlanformStation at(double y) const;
  // The planform cut at y_cut (root side removed): the plate of a wing clamped at y_cut.
  Planform outboardOf(double y_cut) const;

 private:
  std::vector<PlanformStation> stations_;
};

struct PlateMesh {
  std::vector<Eigen::Vector2d> nodes;         // [m]
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise
  std::vector<double> rows;                   // y of the node rows, root first [m]
  int chordwise = 0;                          // cells a row

  int node(int i, int j) const { return j * (chordwise + 1) + i; }
  Triangle triangle(std::size_t e) const;
};

// chordwise cells a row; spanwise cells shared among the planform's panels by their span (at
// least one a panel).
PlateMesh meshPlanform(const Planform& planform, int chordwise, int spanwise);

// The plate's point nearest p in (xi, y): p itself when it lies over the plate [m].
Eigen::Vector2d nearestPoint(const Planform& planform, const Eigen::Vector2d& p);

}  // namespace gustwb::plate
