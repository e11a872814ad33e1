// The one-minus-cosine profile of Eq. 10 that the 1-cos gust plugins share (the paper's, and the
// CS-25.341(a) design gust's), header-only: each plugin compiles its own copy.
//
//   w_g = (W0 / 2) [1 - cos(pi xi / H)]   for 0 <= xi <= 2 H,   zero before and after,
//
// xi = s + x_f the distance travelled into the gust [c], x_f the body-x position of the gust
// front at t = 0 relative to the reference point [c], H the gradient distance [c], W0 the peak
// [V_inf], signed (negative: a down gust). A train repeats the pulse n times, each starting d
// after the one before (d >= 2 H: the pulses never overlap, so the peak stays W0).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gustwb/gust_profile.hpp"

namespace gustwb::gust {

struct OneMinusCosineProfile {
  double w0 = 0.0;       // W0 / V_inf, signed
  double h = 1.0;        // H [c]
  double x_f = 0.0;      // front at t = 0 [c]
  int pulses = 1;        // n
  double spacing = 0.0;  // d [c], from one pulse's start to the next's (pulses > 1)

  void velocity(const GustQuery& query, const GustVelocity& out) const {
    for (std::size_t k = 0; k < query.s.size(); ++k) {
      double xi = query.s[k] + x_f;
      if (pulses > 1 && xi > spacing) {
        // Into the pulse it is in: the last one started before xi.
        const double before = std::min(std::floor(xi / spacing), double(pulses - 1));
        xi -= before * spacing;
      }
      const bool inside = xi >= 0.0 && xi <= 2.0 * h;
      out.u[k] = 0.0;
      out.v[k] = 0.0;
      out.w[k] = inside ? 0.5 * w0 * (1.0 - std::cos(std::numbers::pi * xi / h)) : 0.0;
    }
  }

  GustExtent extent() const {
    const double end = double(pulses - 1) * spacing + 2.0 * h - x_f;
    return {-x_f, end, std::abs(w0), true, pulses > 1 ? 2.0 * h : 0.0};
  }
};

}  // namespace gustwb::gust
