// An indicial step in angle of attack over the whole field at once: the air everywhere takes
// the vertical velocity w0 = V_inf tan(d_alpha) at t = 0+ and keeps it,
//
//   w_g(t*) = V_inf tan(d_alpha)   for t* > 0,  zero before (and at the cruise, t* = 0),
//
// for the indicial responses of the flow (Wagner's function at low Mach, the compressible
// ones of Lomax et al.): unlike a gust switched on far ahead, no part of the field waits for a
// front to reach it. It is not frozen in the air (gust_profile.hpp): it reads the query's t*,
// not s. Units: d_alpha in degrees at the boundary; w in V_inf inside.
//
//   gust: {plugin: indicial_step, alpha_deg: 1.0}
#include <cmath>
#include <limits>
#include <numbers>

#include "gustwb/gust_profile.hpp"
#include "gustwb/plugin_abi.hpp"

namespace {

class IndicialStep final : public gustwb::GustProfile {
 public:
  static gustwb::ParamSchema schema() {
    gustwb::ParamSchema s;
    s.real("alpha_deg")
        .unit("deg")
        .required()
        .atLeast(-10.0)
        .atMost(10.0)
        .doc("The step in angle of attack d_alpha (w0 = V tan(d_alpha); negative: nose-down)");
    return s;
  }

  IndicialStep(const gustwb::ParamSet& p, const gustwb::PluginContext&)
      : w0_(std::tan(p.real("alpha_deg") * std::numbers::pi / 180.0)) {
    if (w0_ == 0.0) p.fail("alpha_deg", "a step of 0 deg is no step: give a non-zero angle");
  }

  void velocity(const gustwb::GustQuery& query, const gustwb::GustVelocity& out) const override {
    const double w = query.t > 0.0 ? w0_ : 0.0;
    for (std::size_t i = 0; i < query.s.size(); ++i) {
      out.u[i] = 0.0;
      out.v[i] = 0.0;
      out.w[i] = w;
    }
  }

  gustwb::GustExtent extent() const override {
    gustwb::GustExtent x;
    x.s_begin = 0.0;
    x.s_end = std::numeric_limits<double>::infinity();
    x.peak = std::abs(w0_);
    x.continuous = false;
    x.frozen = false;
    return x;
  }

 private:
  double w0_;  // tan(d_alpha) = w0 / V_inf
};

void registerAll(gustwb::PluginRegistrar& r) {
  r.add<IndicialStep>("indicial_step",
                      "Indicial step in angle of attack over the whole field at t = 0 (not "
                      "frozen: for indicial responses)");
}

}  // namespace

GUSTWB_PLUGIN("gustwb-gust-indicial_step", "0.1.0", registerAll)
