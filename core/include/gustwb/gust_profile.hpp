// Plugin kind "gust": the gust velocity field.
//
// The gust is frozen in the air and the aircraft flies into it at V_inf. In the body frame the
// air moves aft at V_inf, so the gust at a point depends on its position only through
//
//   s = t* - (x - x_ref) / c      [chords]
//
// the distance the aircraft has flown since t = 0, less the point's distance aft of the
// reference point (at the reference point s = t*). A frozen profile maps (s, y) to a velocity
// and never looks at t. A field that is not frozen in the air (an indicial step in angle of
// attack everywhere at once) says so in its extent and reads the query's t* as well. Evaluation
// is batched: one call for many points at one time.
#pragma once

#include <functional>
#include <limits>
#include <optional>
#include <span>

#include <Eigen/Core>

#include "gustwb/export.hpp"
#include "gustwb/plugin.hpp"

namespace gustwb {

struct GustQuery {
  std::span<const double> s;  // [c], as above
  std::span<const double> y;  // spanwise position [c]; the same size as s
  double t;                   // t* of every point [c/V] (only a field that is not frozen reads it)
};

struct GustVelocity {
  std::span<double> u, v, w;  // gust velocity in the body frame [V_inf]; the size of the query
};

struct GustExtent {
  double s_begin = 0.0;                                    // the gust is zero for s < s_begin [c]
  double s_end = std::numeric_limits<double>::infinity();  // and for s > s_end [c]
  double peak = 0.0;                                       // the largest |w| it reaches [V_inf]
  bool continuous = true;  // continuous in s (1-cos, harmonic) or not (sharp-edged)
  // The shortest distance over which the gust rises and falls [c], for the check that the time
  // step resolves it: a 1-cos pulse's 2 H, a harmonic's wavelength, a turbulence's shortest
  // wavelength; 0: s_end - s_begin.
  double feature_length = 0.0;
  // Frozen in the air: a function of s alone. Not frozen: of the query's t* too (then the
  // extent is of s = t* at the reference point).
  bool frozen = true;

  // The length the time step and the grid must resolve [c]: feature_length, else the whole
  // extent; 0 when there is none to resolve (a discontinuous gust, an endless one stating none).
  double resolvedLength() const {
    if (!continuous) return 0.0;
    if (feature_length > 0.0) return feature_length;
    return s_end < std::numeric_limits<double>::infinity() ? s_end - s_begin : 0.0;
  }
};

// What a stochastic gust (continuous turbulence) draws its realisations from, so that the
// response of a linear model can be found in the frequency domain too. The vertical component,
// frozen in the air: spatial frequency as the reduced k = Omega c [rad per chord] (a temporal
// frequency omega [rad/s] is k V / c at the reference point).
struct GustSpectrum {
  double sigma = 0.0;  // the target rms of w [V_inf]: sigma^2 = integral of phi over (0, inf)
  // One-sided PSD of w: the variance in [k, k + dk] is phi(k) dk [V_inf^2 per (rad/c)].
  std::function<double(double)> phi;
  // The band the realisations contain [rad/c]: below k_min the record is too short, above
  // k_max the field is band-limited (what lies outside is not in the time histories either).
  double k_min = 0.0;
  double k_max = std::numeric_limits<double>::infinity();
  // The limit turbulence intensity U_sigma of CS-25.341(b)(3) [V_inf, TAS] when the gust was
  // given the design condition; 0: none (then no limit loads U_sigma A-bar).
  double design_sigma = 0.0;
};

class GUSTWB_API GustProfile : public PluginObject {
 public:
  static constexpr PluginKind kind = PluginKind::Gust;
  ~GustProfile() override;

  // Called on one object from several threads at once (a block a thread, the workflow's
  // parallel.threads): it must keep no state between calls.
  virtual void velocity(const GustQuery& query, const GustVelocity& out) const = 0;
  virtual GustExtent extent() const = 0;
  // A stochastic gust's spectrum; a discrete gust has none.
  virtual std::optional<GustSpectrum> spectrum() const { return std::nullopt; }

  // One point, for callers that need one value [V_inf]: the reference point at t* = s (or
  // another point's s at t*, for a field that is not frozen).
  Eigen::Vector3d velocityAt(double s, double y = 0.0) const { return velocityAt(s, y, s); }
  Eigen::Vector3d velocityAt(double s, double y, double t) const;
};

}  // namespace gustwb
