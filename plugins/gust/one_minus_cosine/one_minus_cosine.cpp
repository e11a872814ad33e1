// The discrete one-minus-cosine gust (Eq. 10):
//
//   w_g = (W0 / 2) [1 - cos(pi xi / H)]   for 0 <= xi <= 2 H,   zero before and after,
//
// xi = s + x_f the distance travelled into the gust [c], x_f the body-x position of the gust
// front at t = 0 relative to the reference point [c] (negative: ahead), H the gradient
// distance [c] (the paper: H = 12.5 c). W0 [m/s] is made nondimensional by V_inf.
//
// A train of n such pulses, each starting spacing_chords after the one before (at least 2 H;
// by default 2 H, back to back), when pulses > 1.
//
//   gust: {plugin: one_minus_cosine, amplitude_m_s: 15.24, gradient_chords: 12.5,
//          start_chords: -2.0}
#include <fmt/format.h>

#include "gustwb/gust_profile.hpp"
#include "gustwb/plugin_abi.hpp"
#include "one_minus_cosine_profile.hpp"

namespace {

class OneMinusCosine final : public gustwb::GustProfile {
 public:
  static gustwb::ParamSchema schema() {
    gustwb::ParamSchema s;
    s.real("amplitude_m_s")
        .unit("m/s")
        .required()
        .above(0.0)
        .doc("Design gust velocity W0 (Eq. 10); the peak of the profile");
    s.real("gradient_chords")
        .unit("c")
        .required()
        .above(0.0)
        .doc("Gust gradient distance H: the gust rises over H and falls over the next H");
    s.real("start_chords")
        .unit("c")
        .byDefault(0.0)
        .doc(
            "Body-x position of the gust front at t = 0 from the reference point (x aft: -2 is two "
            "chords ahead)");
    s.choice("sense").oneOf({"up", "down"}).byDefault("up").doc("Direction of the gust velocity");
    s.integer("pulses").unit("-").byDefault(1).atLeast(1).atMost(1000).doc(
        "Number of pulses of a train (1: the single gust of Eq. 10)");
    s.real("spacing_chords")
        .unit("c")
        .optional()
        .above(0.0)
        .doc("Distance from one pulse's start to the next's, at least 2 H (default 2 H)");
    return s;
  }

  OneMinusCosine(const gustwb::ParamSet& p, const gustwb::PluginContext& context)
      : profile_{p.real("amplitude_m_s") / context.reference->velocity *
                     (p.string("sense") == "down" ? -1.0 : 1.0),
                 p.real("gradient_chords"), p.real("start_chords"), int(p.integer("pulses")),
                 2.0 * p.real("gradient_chords")} {
    if (p.has("spacing_chords")) {
      profile_.spacing = p.real("spacing_chords");
      if (profile_.spacing < 2.0 * profile_.h)
        p.fail("spacing_chords",
               fmt::format("pulses {:.4g} c apart would overlap: give at least 2 H = {:.4g} c",
                           profile_.spacing, 2.0 * profile_.h));
    }
  }

  void velocity(const gustwb::GustQuery& query, const gustwb::GustVelocity& out) const override {
    profile_.velocity(query, out);
  }
  gustwb::GustExtent extent() const override { return profile_.extent(); }

 private:
  gustwb::gust::OneMinusCosineProfile profile_;
};

void registerAll(gustwb::PluginRegistrar& r) {
  r.add<OneMinusCosine>("one_minus_cosine", "Discrete one-minus-cosine gust (Eq. 10)");
}

}  // namespace

GUSTWB_PLUGIN("gustwb-gust-one_minus_cosine", "0.1.0", registerAll)
