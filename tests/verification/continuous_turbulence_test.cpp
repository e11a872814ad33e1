// Continuous turbulence (CS-25.341(b)): the von Karman spectrum, the von_karman plugin's
// realisations, and the quasi-steady response in the time domain against the frequency domain.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "aero/quasi_steady.hpp"
#include "case/workflow.hpp"
#include "coupling/coupled_run.hpp"
#include "coupling/turbulence_response.hpp"
#include "dynamics/frequency_response.hpp"
#include "dynamics/welch_psd.hpp"
#include "gustwb/gust_profile.hpp"
#include "io/history_table.hpp"
#include "support/harmonic_gust_check.hpp"
#include "support/sst_quasi_steady_case.hpp"
#include "support/test_support.hpp"
#include "von_karman_spectrum.hpp"

namespace gustwb {
namespace {

// The exact constant of the von Karman form: the a that makes the integral sigma^2,
// Gamma(1/3) / (sqrt(pi) Gamma(5/6)) = 1.338975...
const double kExactA =
    std::tgamma(1.0 / 3.0) / (std::sqrt(std::numbers::pi) * std::tgamma(5.0 / 6.0));

// int_0^inf f(Omega) dOmega by trapezoids in u = ln(Omega L) over e^-30 .. e^60 (the
// integrand Omega f decays as e^(-2u/3) and e^u at the ends: the rest is below 1e-13).
template <class F>
double integrate(F f, double L) {
  const int n = 40000;
  const double u0 = -30.0, u1 = 60.0, du = (u1 - u0) / n;
  double sum = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double Omega = std::exp(u0 + k * du) / L;
    sum += (k == 0 || k == n ? 0.5 : 1.0) * f(Omega) * Omega;
  }
  return sum * du;
}

TEST(VonKarmanSpectrum, IntegratesToSigmaSquaredToTheDigitsOfItsConstant) {
  const double sigma = 1.7, L = 762.0;
  const double vertical =
      integrate([&](double Omega) { return von_karman::transversePsd(Omega, sigma, L); }, L);
  const double longitudinal =
      integrate([&](double Omega) { return von_karman::longitudinalPsd(Omega, sigma, L); }, L);
  // With a = 1.339 in place of the exact 1.338975, the integral is sigma^2 * 1.338975 / 1.339.
  EXPECT_NEAR(vertical / (sigma * sigma), kExactA / von_karman::kA, 1e-9);
  EXPECT_NEAR(longitudinal / (sigma * sigma), kExactA / von_karman::kA, 1e-9);
  EXPECT_NEAR(kExactA, 1.339, 3e-5);
}

// The plane spectrum integrates across the span to the line's: int phi2(k1, k2) dk2 over all k2
// (by the substitution k2 = s tan(theta), s the spectrum's knee at k1, midpoints in theta) is
// phi(k1) / 2, the two-sided line spectrum, at five decades of k1.
TEST(VonKarmanSpectrum, ThePlaneSpectrumIntegratesAcrossTheSpanToTheLines) {
  const double sigma = 1.3, L = 762.0, a = von_karman::kA;
  for (double k1 : {1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1.0}) {
    const double knee = std::sqrt(1.0 + (a * L * k1) * (a * L * k1)) / (a * L);
    const int n = 200000;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      const double theta = (i + 0.5) / n * 0.5 * std::numbers::pi;
      const double k2 = knee * std::tan(theta);
      sum += von_karman::verticalPlanePsd(k1, k2, sigma, L) * knee /
             (std::cos(theta) * std::cos(theta));
    }
    const double across = 2.0 * sum * 0.5 * std::numbers::pi / n;
    // 1.1e-5: the constant 4 a^2 / (9 pi) is exact at the exact a (1.338975), the line's 1 / pi
    // at any; with a = 1.339 they part by that much, as the line's integral parts from sigma^2
    // by 1.9e-5 (above). The quadrature itself is good to 1e-9 (the ratio is the same at every
    // k1).
    EXPECT_NEAR(across / (0.5 * von_karman::transversePsd(k1, sigma, L)), 1.0, 2e-5) << k1;
  }
}

std::unique_ptr<GustProfile> turbulence(long long seed, double length_m) {
  return test::makePlugin<GustProfile>(
      "von_karman", fmt::format("{{sigma_m_s: 1.0, length_m: {}, seed: {}}}", length_m, seed));
}

// w at s = 0, ds, 2 ds, ... [V_inf].
std::vector<double> sampled(const GustProfile& g, double ds) {
  const GustExtent x = g.extent();
  std::vector<double> s, y, u, v, w;
  for (double t = x.s_begin; t <= x.s_end; t += ds) s.push_back(t);
  y.assign(s.size(), 0.0);
  u.resize(s.size());
  v.resize(s.size());
  w.resize(s.size());
  g.velocity({s, y, 0.0}, {u, v, w});  // frozen: t is not read
  return w;
}

TEST(VonKarmanGust, RealisationsFollowTheSpectrumWithinFivePercentOverTheBand) {
  // 8 realisations of 200 km each (SST chord 2.754 m), sampled at 0.25 c, Welch segments of
  // 2^14 samples: in bands of at least 64 bins (and 25 % wide), the averaged estimate's scatter
  // is about 1 / sqrt(64 * 8 * 16 * 0.5), 1.2 %: 5 % is four of it.
  const double ds = 0.25;
  const std::size_t segment = 1 << 14;
  std::vector<double> mean;
  dynamics::PowerSpectrum psd;
  GustSpectrum spectrum;
  for (long long seed = 1; seed <= 8; ++seed) {
    const auto g = turbulence(seed, 200000.0);
    spectrum = *g->spectrum();
    psd = dynamics::welch(sampled(*g, ds), ds, segment);  // per cycle per chord
    if (mean.empty()) mean.assign(psd.density.size(), 0.0);
    for (std::size_t m = 0; m < mean.size(); ++m) mean[m] += psd.density[m] / 8.0;
  }
  // The target per cycle per chord: phi(k) dk with k = 2 pi f.
  auto target = [&](double f) {
    return 2.0 * std::numbers::pi * spectrum.phi(2.0 * std::numbers::pi * f);
  };
  const double f_top = 0.9 * spectrum.k_max / (2.0 * std::numbers::pi);
  std::size_t m0 = 4, bands = 0;
  while (true) {
    const std::size_t width = std::max<std::size_t>(64, m0 / 4);
    const std::size_t m1 = m0 + width;
    if (psd.frequency[m1] > f_top) break;
    double measured = 0.0, expected = 0.0;
    for (std::size_t m = m0; m < m1; ++m) {
      measured += mean[m];
      expected += target(psd.frequency[m]);
    }
    EXPECT_NEAR(measured / expected, 1.0, 0.05)
        << "band " << psd.frequency[m0] << " .. " << psd.frequency[m1] << " cycles per chord";
    ++bands;
    m0 = m1;
  }
  EXPECT_GE(bands, 10u);
}

// A field varying along the span (span_m 20 m, 32 rows across its 80 m period, shortest
// wavelength 4 c): 6 realisations of 100 km, sampled every 0.5 c on lines y = 0 and dy (rows of
// the field: between rows its bilinear interpolation damps the shortest spanwise waves).
// Along the line, the spectrum is the line's within 5 % in bands (the scatter, as above, about
// 1.5 %); across it, the structure function D(dy) = E[(w(y) - w(y + dy))^2] / E[w^2] at dy =
// 2.5, 5 and 10 m (1, 2 and 4 rows) against the plane spectrum's, 2 (1 - rho), rho the integral
// over the band of phi2 cos(k2 dy) over that of phi (the test's own quadrature, not the
// synthesis' bands): within 5 % (measured when written: 0.02273 / 0.02226, 0.04828 / 0.04770,
// 0.09152 / 0.09123, 2.1, 1.2 and 0.3 % high; the bands' resolution, 2 pi / 80 m, and the six
// records' scatter). A field uniform along the span has D = 0, rows drawn independently D = 2,
// and the same field without the rows' aliasing (the energy beyond their Nyquist folded into the
// top band) 11 % too much at one row.
TEST(VonKarmanGust, APlaneFieldHasTheLinesSpectrumAndTheSpanwiseCoherence) {
  const ReferenceCondition& r = test::sstReference();
  const double c = r.chord, ds = 0.5, y0 = 0.0;  // y = 0 and the separations fall on rows
  const std::vector<double> dy_m{2.5, 5.0, 10.0};
  const std::size_t segment = 1 << 13;
  std::vector<double> mean, D(dy_m.size(), 0.0);
  double variance = 0.0;
  dynamics::PowerSpectrum psd;
  GustSpectrum spectrum;
  const int seeds = 6;
  for (long long seed = 1; seed <= seeds; ++seed) {
    const auto g = test::makePlugin<GustProfile>(
        "von_karman", fmt::format("{{sigma_m_s: 1.0, length_m: 100000, seed: {}, span_m: 20, "
                                  "span_samples: 32, shortest_wavelength_chords: 4}}",
                                  seed));
    spectrum = *g->spectrum();
    const GustExtent x = g->extent();
    auto line = [&](double y) {
      std::vector<double> s, yy, u, v, w;
      for (double t = x.s_begin; t <= x.s_end; t += ds) s.push_back(t);
      yy.assign(s.size(), y);
      u.resize(s.size());
      v.resize(s.size());
      w.resize(s.size());
      g->velocity({s, yy, 0.0}, {u, v, w});
      return w;
    };
    const std::vector<double> w0 = line(y0);
    psd = dynamics::welch(w0, ds, segment);
    if (mean.empty()) mean.assign(psd.density.size(), 0.0);
    for (std::size_t m = 0; m < mean.size(); ++m) mean[m] += psd.density[m] / seeds;
    for (double w : w0) variance += w * w;
    for (std::size_t d = 0; d < dy_m.size(); ++d) {
      const std::vector<double> w1 = line(y0 + dy_m[d] / c);
      for (std::size_t k = 0; k < w0.size(); ++k) D[d] += (w0[k] - w1[k]) * (w0[k] - w1[k]);
    }
  }
  auto target = [&](double f) {
    return 2.0 * std::numbers::pi * spectrum.phi(2.0 * std::numbers::pi * f);
  };
  const double f_top = 0.9 * spectrum.k_max / (2.0 * std::numbers::pi);
  std::size_t bands = 0;
  for (std::size_t m0 = 4;;) {
    const std::size_t m1 = m0 + std::max<std::size_t>(64, m0 / 4);
    if (psd.frequency[m1] > f_top) break;
    double measured = 0.0, expected = 0.0;
    for (std::size_t m = m0; m < m1; ++m) {
      measured += mean[m];
      expected += target(psd.frequency[m]);
    }
    EXPECT_NEAR(measured / expected, 1.0, 0.05) << "band at " << psd.frequency[m0];
    ++bands;
    m0 = m1;
  }
  EXPECT_GE(bands, 8u);
  // The plane spectrum's D over the realisation's band k_min .. k_max [rad/m].
  const double L = 762.0, a = von_karman::kA;
  const double k_min = spectrum.k_min / c, k_max = spectrum.k_max / c;
  for (std::size_t d = 0; d < dy_m.size(); ++d) {
    double num = 0.0, den = 0.0;
    const int n1 = 400, n2 = 4000;
    for (int i = 0; i < n1; ++i) {
      const double ka = k_min * std::pow(k_max / k_min, double(i) / n1);
      const double kb = k_min * std::pow(k_max / k_min, double(i + 1) / n1);
      const double k1 = std::sqrt(ka * kb), dk1 = kb - ka;
      const double knee = std::sqrt(1.0 + (a * L * k1) * (a * L * k1)) / (a * L);
      double across = 0.0;
      for (int j = 0; j < n2; ++j) {
        const double theta = (j + 0.5) / n2 * 0.5 * std::numbers::pi;
        const double k2 = knee * std::tan(theta);
        across += von_karman::verticalPlanePsd(k1, k2, 1.0, L) * std::cos(k2 * dy_m[d]) * knee /
                  (std::cos(theta) * std::cos(theta));
      }
      num += 2.0 * across * 0.5 * std::numbers::pi / n2 * dk1;
      den += 0.5 * von_karman::transversePsd(k1, 1.0, L) * dk1;
    }
    const double expected = 2.0 * (1.0 - num / den), measured = D[d] / variance;
    RecordProperty(fmt::format("D_{}m", dy_m[d]),
                   fmt::format("{:.5f} (plane spectrum {:.5f})", measured, expected));
    EXPECT_NEAR(measured / expected, 1.0, 0.05) << "dy = " << dy_m[d] << " m";
    EXPECT_GT(expected, 0.02);
  }
}

TEST(VonKarmanGust, TheSameSeedGivesTheSameGustBitForBitAndAnotherSeedAnother) {
  const auto a = sampled(*turbulence(11, 20000.0), 0.37);
  const auto b = sampled(*turbulence(11, 20000.0), 0.37);
  const auto c = sampled(*turbulence(12, 20000.0), 0.37);
  ASSERT_EQ(a.size(), c.size());
  EXPECT_EQ(a, b);
  std::size_t same = 0;
  for (std::size_t k = 0; k < a.size(); ++k) same += a[k] == c[k];
  EXPECT_LT(same, a.size() / 100);  // only the ramps' zeros agree
}

// The SST in plunge and pitch in a harmonic gust: the time loop's steady-state dn against the
// frequency response's |H_dn| (the same model both ways; BDF2 at omega dt = 0.0025 is exact to
// 1e-5, the fit of the last ten periods to the sampling).
TEST(QuasiSteadyFrequencyResponse, MatchesTheTimeLoopInAHarmonicGust) {
  const auto peaks = test::harmonicGustPeaks({});
  RecordProperty("dn_time", fmt::format("{:.6g}", peaks.time_domain));
  RecordProperty("dn_frequency", fmt::format("{:.6g}", peaks.frequency_domain));
  // Sampling a sine at 2513 points a period misses its peak by < 1e-6.
  EXPECT_NEAR(peaks.time_domain / peaks.frequency_domain, 1.0, 1e-4);
}

// sigma of the quasi-steady response through 8 realisations of 150 km: the time domain's
// against the frequency domain's (the issue asks for 3 %). One realisation scatters by about
// 2.5 % (dn) and 2.7 % (theta) about the mean (measured over seeds 1-7: +3.2, -0.1, -4.3, -2.1,
// -0.1, -0.3, +2.1 % for dn), so the mean variance of 8 is good to about 1 %: 3 % is three of it.
TEST(QuasiSteadyTurbulenceResponse, TimeDomainSigmaIsTheFrequencyDomainsWithinThreePercent) {
  double dn_var = 0.0, theta_var = 0.0, dn_fd = 0.0, theta_fd = 0.0;
  const int seeds = 8;
  for (int seed = 1; seed <= seeds; ++seed) {
    test::TempDir dir;
    const auto file = test::writeSstQuasiSteadyCase(
        dir.path(), test::kSstPlungePitch,
        fmt::format("{{plugin: von_karman, sigma_m_s: 1.0, length_m: 150000, seed: {}}}", seed),
        "{dt: 0.25, steps: 220000, subiterations: 3}");
    const Workflow wf = loadWorkflow(file, test::registry());
    CaseModels models = buildModels(wf, test::registry(), test::quietContext().log, dir.path());
    runWorkflow(wf, models, dir.path(), test::quietContext().log);
    const auto stats = writeTurbulenceResponse(
        wf, *models.gust, models.structure->modes(),
        {{"quasi_steady", models.aerodynamics.get(), dir.path() / "history.csv"}}, dir.path(),
        test::quietContext().log);
    for (const auto& s : stats) {
      if (s.quantity == "dn [g]") {
        dn_var += s.sigma * s.sigma / seeds;
        dn_fd = *s.sigma_frequency_domain;
      }
      if (s.quantity == "theta [deg]") {
        theta_var += s.sigma * s.sigma / seeds;
        theta_fd = *s.sigma_frequency_domain;
      }
    }
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "spectra.csv"));
  }
  RecordProperty("dn_sigma_ratio", fmt::format("{:.5f}", std::sqrt(dn_var) / dn_fd));
  RecordProperty("theta_sigma_ratio", fmt::format("{:.5f}", std::sqrt(theta_var) / theta_fd));
  EXPECT_NEAR(std::sqrt(dn_var) / dn_fd, 1.0, 0.03);
  EXPECT_NEAR(std::sqrt(theta_var) / theta_fd, 1.0, 0.03);
}

}  // namespace
}  // namespace gustwb
