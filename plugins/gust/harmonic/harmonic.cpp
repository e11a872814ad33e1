// The harmonic gust (Eq. 9), frozen in the air:
//
//   w_g = +-w0 sin(k xi + phi)   for 0 <= xi <= xi_end,  zero ahead of the wave front and after,
//
// xi = s + x_f the distance travelled into the gust [c], k = omega c / V_inf the reduced
// frequency (at the reference point w_g = w0 sin(omega t) from the moment the front passes),
// phi a phase (90 deg: a cosine, starting at its crest), the sign from `sense`, and xi_end =
// periods 2 pi / k for a train of finitely many periods (other codes' "periods"; none: endless,
// the paper's Eq. 9). Either k or omega [rad/s] is given.
//
//   gust: {plugin: harmonic, amplitude_m_s: 15.24, reduced_frequency: 0.2513274}
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "gustwb/gust_profile.hpp"
#include "gustwb/plugin_abi.hpp"

namespace {

class Harmonic final : public gustwb::GustProfile {
 public:
  static gustwb::ParamSchema schema() {
    gustwb::ParamSchema s;
    s.real("amplitude_m_s").unit("m/s").required().above(0.0).doc("Amplitude w0 (Eq. 9)");
    s.real("reduced_frequency")
        .unit("-")
        .optional()
        .above(0.0)
        .doc("Reduced frequency k = omega c / V (the paper: pi / 12.5); give this or omega_rad_s");
    s.real("omega_rad_s")
        .unit("rad/s")
        .optional()
        .above(0.0)
        .doc("Circular frequency omega; give this or reduced_frequency");
    s.real("start_chords")
        .unit("c")
        .byDefault(0.0)
        .doc("Body-x position of the wave front at t = 0 from the reference point (x aft)");
    s.real("phase_deg")
        .unit("deg")
        .byDefault(0.0)
        .atLeast(-360.0)
        .atMost(360.0)
        .doc("Phase phi at the wave front: w0 sin(k xi + phi) (0: rising from zero; 90: a cosine)");
    s.real("periods").unit("-").optional().above(0.0).doc(
        "Number of periods of a finite train, after which the gust ends (none: endless)");
    s.choice("sense")
        .oneOf({"up", "down"})
        .byDefault("up")
        .doc("Sign of the gust: up (w0 sin ...) or down (-w0 sin ...)");
    return s;
  }

  Harmonic(const gustwb::ParamSet& p, const gustwb::PluginContext& context)
      : w0_(p.real("amplitude_m_s") / context.reference->velocity), x_f_(p.real("start_chords")) {
    const bool has_k = p.has("reduced_frequency"), has_omega = p.has("omega_rad_s");
    if (has_k == has_omega)
      p.fail(has_k ? "omega_rad_s" : "reduced_frequency",
             has_k ? "give reduced_frequency or omega_rad_s, not both"
                   : "missing required key: give reduced_frequency (k = omega c / V) or "
                     "omega_rad_s");
    k_ = has_k ? p.real("reduced_frequency")
               : p.real("omega_rad_s") * context.reference->timeScale();
    if (p.string("sense") == "down") w0_ = -w0_;
    phi_ = p.real("phase_deg") * std::numbers::pi / 180.0;
    if (p.has("periods")) xi_end_ = p.real("periods") * 2.0 * std::numbers::pi / k_;
    // The largest |sin| over the phases the train passes: 1 if it passes a crest or a trough.
    const double theta_0 = phi_, theta_1 = k_ * xi_end_ + phi_;
    const double first_crest =
        std::ceil((theta_0 - std::numbers::pi / 2.0) / std::numbers::pi) * std::numbers::pi +
        std::numbers::pi / 2.0;
    peak_ = first_crest <= theta_1
                ? 1.0
                : std::max(std::abs(std::sin(theta_0)), std::abs(std::sin(theta_1)));
    peak_ *= std::abs(w0_);
    // Continuous when it starts and ends at a zero of the sine.
    const auto zero = [](double theta) { return std::abs(std::sin(theta)) < 1e-12; };
    continuous_ = zero(theta_0) && (!std::isfinite(xi_end_) || zero(theta_1));
  }

  void velocity(const gustwb::GustQuery& query, const gustwb::GustVelocity& out) const override {
    for (std::size_t i = 0; i < query.s.size(); ++i) {
      const double xi = query.s[i] + x_f_;
      out.u[i] = 0.0;
      out.v[i] = 0.0;
      out.w[i] = xi >= 0.0 && xi <= xi_end_ ? w0_ * std::sin(k_ * xi + phi_) : 0.0;
    }
  }

  gustwb::GustExtent extent() const override {
    return {-x_f_, xi_end_ - x_f_, peak_, continuous_, 2.0 * std::numbers::pi / k_};
  }

 private:
  double w0_;                                                // w0 / V_inf, signed
  double x_f_;                                               // front at t = 0 [c]
  double k_;                                                 // omega c / V_inf
  double phi_ = 0.0;                                         // [rad]
  double xi_end_ = std::numeric_limits<double>::infinity();  // [c]
  double peak_ = 0.0;                                        // [V_inf]
  bool continuous_ = true;
};

void registerAll(gustwb::PluginRegistrar& r) {
  r.add<Harmonic>("harmonic", "Harmonic gust w0 sin(k xi), frozen in the air (Eq. 9)");
}

}  // namespace

GUSTWB_PLUGIN("gustwb-gust-harmonic", "0.1.0", registerAll)
