#include "planform.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "gustwb/error.hpp"

namespace gustwb::plate {

Planform::Planform(std::vector<PlanformStation> stations) : stations_(std::move(stations)) {
  if (stations_.size() < 2) throw Error("a plate planform needs at least two span stations");
  for (std::size_t k = 0; k < stations_.size(); ++k) {
    if (!(stations_[k].chord > 0.0))
      throw Error("plate planform station " + std::to_string(k + 1) + ": chord must be > 0");
    if (k > 0 && !(stations_[k].y > stations_[k - 1].y))
      throw Error("plate planform station " + std::to_string(k + 1) +
                  ": y must increase from root to tip");
  }
}

PlanformStation Planform::at(double y) const {
  y = std::clamp(y, rootY(), tipY());
  std::size_t k = 1;
  while (k + 1 < stations_.size() && stations_[k].y < y) ++k;
  const PlanformStation& a = stations_[k - 1];
  const PlanformStation& b = stations_[k];
  const double s = (y - a.y) / (b.y - a.y);
  return {y, a.x_le + s * (b.x_le - a.x_le), a.chord + s * (b.chord - a.chord),
          a.thickness + s * (b.thickness - a.thickness)};
}

Planform Planform::outboardOf(double y_cut) const {
  if (!(y_cut >= rootY() && y_cut < tipY()))
    throw Error("the plate's root y = " + std::to_string(y_cut) + " m is not on the wing (y " +
                std::to_string(rootY()) + " to " + std::to_string(tipY()) + " m)");
  std::vector<PlanformStation> out{at(y_cut)};
  for (const auto& s : stations_)
    if (s.y > y_cut + 1e-9 * (tipY() - rootY())) out.push_back(s);
  return Planform(std::move(out));
}

Triangle PlateMesh::triangle(std::size_t e) const {
  const auto& t = triangles[e];
  return {{nodes[std::size_t(t[0])], nodes[std::size_t(t[1])], nodes[std::size_t(t[2])]}};
}

PlateMesh meshPlanform(const Planform& planform, int chordwise, int spanwise) {
  if (chordwise < 1 || spanwise < 1) throw Error("a plate mesh needs at least one cell each way");
  const auto& st = planform.stations();
  const double span = planform.tipY() - planform.rootY();
  PlateMesh mesh;
  mesh.chordwise = chordwise;
  mesh.rows.push_back(st.front().y);
  for (std::size_t k = 1; k < st.size(); ++k) {
    const double panel = st[k].y - st[k - 1].y;
    const int cells = std::max(1, int(std::lround(spanwise * panel / span)));
    for (int c = 1; c <= cells; ++c) mesh.rows.push_back(st[k - 1].y + panel * c / cells);
    mesh.rows.back() = st[k].y;
  }
  for (const double y : mesh.rows) {
    const PlanformStation s = planform.at(y);
    for (int i = 0; i <= chordwise; ++i)
      mesh.nodes.emplace_back(s.x_le + s.chord * double(i) / chordwise, y);
  }
  for (int j = 0; j + 1 < int(mesh.rows.size()); ++j)
    for (int i = 0; i < chordwise; ++i) {
      const int a = mesh.node(i, j), b = mesh.node(i + 1, j), c = mesh.node(i + 1, j + 1),
                d = mesh.node(i, j + 1);
      if ((i + j) % 2 == 0) {
        mesh.triangles.push_back({a, b, c});
        mesh.triangles.push_back({a, c, d});
      } else {
        mesh.triangles.push_back({a, b, d});
        mesh.triangles.push_back({b, c, d});
      }
    }
  return mesh;
}

Eigen::Vector2d nearestPoint(const Planform& planform, const Eigen::Vector2d& p) {
  const PlanformStation s = planform.at(p.y());
  const double xi = std::clamp((p.x() - s.x_le) / s.chord, 0.0, 1.0);
  return {s.x_le + xi * s.chord, s.y};
}

}  // namespace gustwb::plate
