// Continuous turbulence (CS-25.341(b)) in the time domain: a realisation of the von Karman
// spectrum (von_karman_spectrum.hpp), frozen in the air, that the aircraft flies through.
//
// The field is sampled along the flight path at dx = lambda_min / 16 (lambda_min the shortest
// wavelength it contains), synthesised by spectral_synthesis.hpp and interpolated linearly
// between samples (at lambda_min that keeps sinc^2(pi/16) = 98.7 % of the variance). It starts
// at the front (s = -x_f) and ends length_m later, each end ramped in by a half cosine over
// 2 lambda_min so that the gust stays continuous. The vertical component always, the lateral
// one (the same spectrum, its own random numbers) when asked; uniform along the span, or, with
// span_m, the vertical one varying along it too: a plane field of the spectrum over the
// horizontal plane (von_karman_spectrum.hpp, synthesisePlane), periodic across 4 span_m in
// span_samples rows, bilinear between samples, so that points at |y| <= span_m see the spanwise
// coherence of isotropic turbulence and every line y = const the line's spectrum.
//
// With the design condition (speed, Z_mo and the weights, as the discrete gust's), the limit
// turbulence intensity U_sigma = U_sigma_ref F_g of CS-25.341(b)(3) (TAS; half at V_D,
// ../shared/cs25_design_condition.hpp) goes with the spectrum, and the core's turbulence.csv
// gives each load's limit increment U_sigma A-bar (CS-25.341(b)(1): P_L = P_L-1g +- U_sigma
// A-bar).
//
// Units: sigma and L in SI at the boundary; inside, s in chords and w in V_inf.
//
//   gust: {plugin: von_karman, sigma_m_s: 1.0, length_m: 200000, seed: 1}
#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "cs25_design_condition.hpp"
#include "gustwb/gust_profile.hpp"
#include "gustwb/plugin_abi.hpp"
#include "spectral_synthesis.hpp"
#include "von_karman_spectrum.hpp"

namespace {

namespace vk = gustwb::von_karman;

constexpr double kSamplesPerWavelength = 16.0;
constexpr std::size_t kMaxSamples = std::size_t(1) << 24;  // 128 MB a component

class VonKarman final : public gustwb::GustProfile {
 public:
  static gustwb::ParamSchema schema() {
    gustwb::ParamSchema s;
    s.real("sigma_m_s")
        .unit("m/s")
        .required()
        .above(0.0)
        .doc("rms gust velocity sigma_w (TAS); 1 m/s makes the loads' rms their A-bar");
    s.real("scale_length_m")
        .unit("m")
        .byDefault(762.0)
        .above(0.0)
        .doc("Scale length L of the von Karman spectrum (CS-25.341(b): 762 m)");
    s.real("length_m")
        .unit("m")
        .required()
        .above(0.0)
        .doc(
            "Distance of turbulence the aircraft flies through (the record: the longer, the "
            "closer its statistics come to the spectrum's)");
    s.real("shortest_wavelength_chords")
        .unit("c")
        .byDefault(2.0)
        .above(0.0)
        .doc("Band limit: no component shorter than this wavelength (2 pi / k_max)");
    s.integer("seed").unit("-").byDefault(1).atLeast(0).doc(
        "Seed of the random numbers: the same seed gives the same gust");
    s.boolean("lateral").byDefault(false).doc(
        "Also a lateral component v (the same spectrum, independent of w; uniform along the span)");
    s.real("span_m").unit("m").optional().above(0.0).doc(
        "The vertical component varies along the span too, for points at |y| <= span_m (a "
        "plane field, periodic across 4 span_m): a wing's spanwise coherence");
    s.integer("span_samples")
        .unit("-")
        .byDefault(32)
        .atLeast(4)
        .atMost(1024)
        .doc("With span_m: rows of the plane field across its period, a power of two");
    s.real("start_chords")
        .unit("c")
        .byDefault(0.0)
        .doc("Body-x position of the turbulence's front at t = 0 from the reference point (x aft)");
    // The design condition (all five or none): U_sigma for the limit loads U_sigma A-bar.
    gustwb::gust::addDesignConditionKeys(s, false);
    return s;
  }

  VonKarman(const gustwb::ParamSet& p, const gustwb::PluginContext& context)
      : c_(context.reference->chord),
        V_(context.reference->velocity),
        sigma_(p.real("sigma_m_s")),
        L_(p.real("scale_length_m")),
        x_f_(p.real("start_chords")) {
    const gustwb::ReferenceCondition& r = *context.reference;
    const bool design = p.has("speed") || p.has("z_mo_m") || p.has("mtow_kg") || p.has("mlw_kg") ||
                        p.has("mzfw_kg");
    if (design) {
      for (const char* key : {"speed", "z_mo_m", "mtow_kg", "mlw_kg", "mzfw_kg"})
        if (!p.has(key))
          p.fail(key,
                 "the design condition needs speed, z_mo_m, mtow_kg, mlw_kg and mzfw_kg "
                 "together (for U_sigma of CS-25.341(b)(3)); this one is missing");
      const gustwb::gust::DesignCondition d = gustwb::gust::designCondition(p, r);
      u_sigma_ =
          gustwb::gust::referenceTurbulenceIntensity(r.altitude_m) * d.F_g * (d.at_vd ? 0.5 : 1.0);
      context.log->info(
          "CS-25.341(b) design turbulence: U_sigma_ref = {:.4g} m/s TAS at {:.0f} m{}, F_g = "
          "{:.5g} (F_gz {:.5g}, F_gm {:.5g}), U_sigma = {:.5g} m/s TAS",
          gustwb::gust::referenceTurbulenceIntensity(r.altitude_m), r.altitude_m,
          d.at_vd ? " (halved at V_D)" : "", d.F_g, d.F_gz, d.F_gm, u_sigma_);
    }
    const double lambda_min = p.real("shortest_wavelength_chords");  // [c]
    length_ = p.real("length_m") / c_;                               // [c]
    if (length_ < 8.0 * lambda_min)
      p.fail("length_m", fmt::format("the record is {:.4g} chords, shorter than 8 of its shortest "
                                     "wavelengths ({:.4g} c): give a longer length_m",
                                     length_, 8.0 * lambda_min));
    dx_ = lambda_min / kSamplesPerWavelength;
    std::size_t N = 1;
    while (double(N - 1) * dx_ < length_) N *= 2;
    if (N > kMaxSamples)
      p.fail("length_m",
             fmt::format("{:.4g} m at a shortest wavelength of {:.4g} c needs {} samples, more "
                         "than the {} allowed: shorten length_m or lengthen "
                         "shortest_wavelength_chords",
                         p.real("length_m"), lambda_min, N, kMaxSamples));
    k_min_ = 2.0 * std::numbers::pi / (double(N) * dx_);
    k_max_ = 2.0 * std::numbers::pi / lambda_min;
    taper_ = 2.0 * lambda_min;
    const vk::SynthesisGrid grid{N, dx_, k_max_};
    const auto seed = std::uint64_t(p.integer("seed"));
    if (p.has("span_m")) {
      const auto rows = std::size_t(p.integer("span_samples"));
      if ((rows & (rows - 1)) != 0)
        p.fail("span_samples", fmt::format("expected a power of two, found {}", rows));
      if (N * rows > kMaxSamples)
        p.fail("span_samples",
               fmt::format("{} rows of {} samples are more than the {} allowed: fewer rows, a "
                           "shorter length_m or a longer shortest_wavelength_chords",
                           rows, N, kMaxSamples));
      rows_ = rows;
      dy_ = 4.0 * p.real("span_m") / c_ / double(rows);  // [c]
      // phi2 varies in k2 over sqrt(k1^2 + 1 / (a L)^2) [rad/c].
      const double k_L = c_ / (vk::kA * L_);
      plane_ = vk::synthesisePlane([this](double k1, double k2) { return phi2(k1, k2); },
                                   [k_L](double k1) { return std::hypot(k1, k_L); }, grid, rows,
                                   dy_, 2 * seed);
    }
    // The line (or, with the plane, only its length: the plane holds the field).
    w_ = plane_.empty() ? vk::synthesise([this](double k) { return phi(k); }, grid, 2 * seed)
                        : std::vector<double>(N, 0.0);
    if (p.boolean("lateral"))
      v_ = vk::synthesise([this](double k) { return phi(k); }, grid, 2 * seed + 1);
    w_.resize(std::size_t(std::floor(length_ / dx_)) + 1);
    for (std::size_t j = 0; j < w_.size(); ++j) {
      w_[j] *= ramp(double(j) * dx_);
      if (plane_.empty()) peak_ = std::max(peak_, std::abs(w_[j]));
    }
    for (std::size_t l = 0; l < rows_; ++l)
      for (std::size_t j = 0; j < N; ++j) {
        double& w = plane_[l * N + j];
        w = j < w_.size() ? w * ramp(double(j) * dx_) : 0.0;
        peak_ = std::max(peak_, std::abs(w));
      }
    n_ = N;
    if (!v_.empty()) {
      v_.resize(w_.size());
      for (std::size_t j = 0; j < v_.size(); ++j) v_[j] *= ramp(double(j) * dx_);
    }
  }

  void velocity(const gustwb::GustQuery& query, const gustwb::GustVelocity& out) const override {
    for (std::size_t i = 0; i < query.s.size(); ++i) {
      const double x = query.s[i] + x_f_;  // into the field [c]
      out.u[i] = 0.0;
      out.v[i] = v_.empty() ? 0.0 : sample(v_, x);
      out.w[i] = plane_.empty() ? sample(w_, x) : samplePlane(x, query.y[i]);
    }
  }

  gustwb::GustExtent extent() const override {
    return {-x_f_, -x_f_ + double(w_.size() - 1) * dx_, peak_, true};
  }

  std::optional<gustwb::GustSpectrum> spectrum() const override {
    gustwb::GustSpectrum s;
    s.sigma = sigma_ / V_;
    s.phi = [c = c_, V = V_, sigma = sigma_, L = L_](double k) { return phi(k, c, V, sigma, L); };
    s.k_min = k_min_;
    s.k_max = k_max_;
    s.design_sigma = u_sigma_ / V_;
    return s;
  }

 private:
  // phi(k) [V_inf^2 per rad/c] at k = Omega c (the variance in dk is Phi(Omega) dk / c).
  static double phi(double k, double c, double V, double sigma, double L) {
    return vk::transversePsd(k / c, sigma, L) / (c * V * V);
  }
  double phi(double k) const { return phi(k, c_, V_, sigma_, L_); }
  // The plane's two-sided phi2(k1, k2) [V_inf^2 per (rad/c)^2] at k = Omega c.
  double phi2(double k1, double k2) const {
    return vk::verticalPlanePsd(k1 / c_, k2 / c_, sigma_, L_) / (c_ * c_ * V_ * V_);
  }

  // Bilinear in the plane; y periodic across rows_ dy_ (centred on y = 0); zero outside the
  // record along x [V_inf].
  double samplePlane(double x, double y_chords) const {
    if (!(x >= 0.0)) return 0.0;
    const double j = x / dx_;
    const auto j0 = std::size_t(j);
    if (j0 + 1 >= w_.size()) return 0.0;
    const double t = j - double(j0);
    const double period = double(rows_) * dy_;
    double yy = std::fmod(y_chords + 0.5 * period, period);
    if (yy < 0.0) yy += period;
    const double l = yy / dy_;
    const auto l0 = std::min(std::size_t(l), rows_ - 1);
    const std::size_t l1 = (l0 + 1) % rows_;
    const double u = l - double(l0);
    auto at = [&](std::size_t row, std::size_t col) { return plane_[row * n_ + col]; };
    return (1.0 - u) * ((1.0 - t) * at(l0, j0) + t * at(l0, j0 + 1)) +
           u * ((1.0 - t) * at(l1, j0) + t * at(l1, j0 + 1));
  }

  // The half-cosine ramp in at the front and out at the end of the record [-].
  double ramp(double x) const {
    const double end = std::floor(length_ / dx_) * dx_;
    const double d = std::min(x, end - x);
    if (d >= taper_) return 1.0;
    return 0.5 * (1.0 - std::cos(std::numbers::pi * std::max(d, 0.0) / taper_));
  }

  // Linear between samples; zero outside the record [V_inf].
  double sample(const std::vector<double>& f, double x) const {
    if (!(x >= 0.0)) return 0.0;
    const double j = x / dx_;
    const auto j0 = std::size_t(j);
    if (j0 + 1 >= f.size()) return j0 + 1 == f.size() && j == double(j0) ? f[j0] : 0.0;
    const double t = j - double(j0);
    return (1.0 - t) * f[j0] + t * f[j0 + 1];
  }

  double c_, V_;                                  // chord [m], V_inf [m/s]
  double sigma_, L_;                              // [m/s], [m]
  double u_sigma_ = 0.0;                          // U_sigma [m/s TAS]; 0: no design condition
  double x_f_;                                    // front at t = 0 [c]
  double length_ = 0.0, dx_ = 0.0, taper_ = 0.0;  // [c]
  double k_min_ = 0.0, k_max_ = 0.0;              // [rad/c]
  double peak_ = 0.0;                             // [V_inf]
  std::vector<double> w_, v_;                     // samples [V_inf]
  std::vector<double> plane_;                     // with span_m: w[l * n_ + j] [V_inf]
  std::size_t rows_ = 0, n_ = 0;                  // the plane's rows and row length
  double dy_ = 0.0;                               // its row spacing [c]
};

void registerAll(gustwb::PluginRegistrar& r) {
  r.add<VonKarman>("von_karman",
                   "Continuous turbulence: a seeded realisation of the von Karman spectrum, "
                   "frozen in the air (CS-25.341(b))");
}

}  // namespace

GUSTWB_PLUGIN("gustwb-gust-von_karman", "0.1.0", registerAll)
