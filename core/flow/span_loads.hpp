// The loads along a wing's span, from the wall faces of any structured grid:
//
//   spanwise strips   the wall forces binned by the y of their face centres between edges y_n
//                     (root to tip): per strip the force and the moment about the strip's own
//                     local quarter chord, so that c_l c / c_ref = (f . e_L) / (q dy c_ref) and
//                     c_m = m_y / (q dy c^2) (q = 1/2, lengths in chords)
//   section cuts      the surface pressure cut by the plane y = y_s: on each wall face the two
//                     face centres either side of the plane along the face's spanwise grid
//                     direction (the one along which y changes most), Cp and the point
//                     interpolated linearly between them
//   root moments      about an axis through a root point: bending about x, (r x f)_x, and
//                     torsion about y, (r x f)_y, of the faces outboard of it
//
// Each takes the walls `select` picks (all when it is empty).
//
// Units: lengths in chords, forces in rho_inf V_inf^2 c^2 (nondimensional, as the flow's).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "flow/boundaries.hpp"
#include "flow/surface_loads.hpp"
#include "flow/viscous_residual.hpp"

namespace gustwb::flow {

struct SpanStrip {
  double y0 = 0.0, y1 = 0.0;                         // [c]
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // [rho V^2 c^2]
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // about the strip's quarter chord
};

// edges: n + 1 increasing y [c]; quarter_chords: per strip, the wing's local quarter-chord
// point at its middle [c]. Faces outside the edges are left out.
std::vector<SpanStrip> spanStrips(const std::vector<FlowBlock>& blocks,
                                  const Boundaries& boundaries, const Freestream& inf,
                                  const std::vector<double>& edges,
                                  const std::vector<Eigen::Vector3d>& quarter_chords,
                                  const ViscousSettings* viscous = nullptr,
                                  const WallSelection& select = {});

struct CutPoint {
  Eigen::Vector3d x;  // [c]
  double cp;
  int side;  // +1 the face looks up (upper surface), -1 down
};

// The cut of the wall at y = y_s [c], in no particular order.
std::vector<CutPoint> sectionCut(const std::vector<FlowBlock>& blocks, const Boundaries& boundaries,
                                 const Freestream& inf, double y_s,
                                 const WallSelection& select = {});

struct RootMoments {
  double bending = 0.0;  // about +x through the root point [rho V^2 c^3]
  double torsion = 0.0;  // about +y through it (nose up)
};

// Of the wall faces with y > root.y().
RootMoments rootMoments(const std::vector<FlowBlock>& blocks, const Boundaries& boundaries,
                        const Freestream& inf, const Eigen::Vector3d& root,
                        const ViscousSettings* viscous = nullptr, const WallSelection& select = {});

}  // namespace gustwb::flow
