#include "geometry/body_surface.hpp"

#include <algorithm>
#include <cmath>

namespace gustwb::geometry {

double BodySurface::radius(double x) const {
  const double s = x - body_.nose.x();  // [m] from the nose
  if (s <= 0.0 || s >= body_.length) return 0.0;
  if (body_.shape == BodyShape::SearsHaack) {
    const double xi = s / body_.length;
    return body_.max_radius * std::pow(4.0 * xi * (1.0 - xi), 0.75);
  }
  const auto& tx = body_.table_x;
  const auto& tr = body_.table_r;
  if (tx.empty() || s < tx.front() || s > tx.back()) return 0.0;
  const auto hi = std::upper_bound(tx.begin(), tx.end(), s);
  if (hi == tx.end()) return tr.back();
  const std::size_t n = std::size_t(hi - tx.begin());
  const double u = (s - tx[n - 1]) / (tx[n] - tx[n - 1]);
  return (1.0 - u) * tr[n - 1] + u * tr[n];
}

double BodySurface::maxRadius() const {
  if (body_.shape == BodyShape::SearsHaack) return body_.max_radius;
  return body_.table_r.empty() ? 0.0
                               : *std::max_element(body_.table_r.begin(), body_.table_r.end());
}

}  // namespace gustwb::geometry
