// The indicial strip model (aero/indicial_strip.hpp): its functions' asymptotes and lag
// integrals, its lift after a step in angle of attack and after entering a sharp-edged gust
// against Wagner's and Kuessner's functions, its time loop against its frequency response, and
// its plunge response to the 1-cos gust of H = 12.5 c against Pratt and Walker's alleviation
// factor, which was fitted to that very calculation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "aero/indicial_functions.hpp"
#include "aero/indicial_strip.hpp"
#include "case/workflow.hpp"
#include "coupling/coupled_run.hpp"
#include "dynamics/frequency_response.hpp"
#include "dynamics/pratt_walker.hpp"
#include "io/history_table.hpp"
#include "support/harmonic_gust_check.hpp"
#include "support/sst_quasi_steady_case.hpp"
#include "support/test_support.hpp"

namespace gustwb {
namespace {

TEST(IndicialFunctions, AsymptotesLagIntegralsAndTransferFunctions) {
  EXPECT_DOUBLE_EQ(aero::kWagner.at(0.0), 0.5);
  EXPECT_DOUBLE_EQ(aero::kKuessner.at(0.0), 0.0);
  EXPECT_NEAR(aero::kWagner.at(1e4), 1.0, 1e-15);
  EXPECT_NEAR(aero::kKuessner.at(1e4), 1.0, 1e-15);
  // int_0^inf (1 - f) ds by trapezoids to s = 2000 (e^{-0.0455 s} is 4e-40 there).
  for (const auto* f : {&aero::kWagner, &aero::kKuessner}) {
    double sum = 0.0;
    const double ds = 1e-3;
    for (int k = 0; k < 2000000; ++k) sum += 0.5 * ds * (2.0 - f->at(k * ds) - f->at((k + 1) * ds));
    EXPECT_NEAR(sum, f->lag(), 1e-6);
  }
  EXPECT_NEAR(aero::kWagner.lag(), 4.743, 5e-4);
  EXPECT_NEAR(aero::kKuessner.lag(), 4.346, 5e-4);
  // Steady (kappa = 0) the whole lift; fast, the function's value at s = 0.
  EXPECT_EQ(aero::kWagner.transfer(0.0), 1.0);
  EXPECT_NEAR(std::abs(aero::kWagner.transfer(1e9) - 0.5), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(aero::kKuessner.transfer(1e9)), 0.0, 1e-9);
}

// The SST reference at M 0.9 (beta^2 = 0.19) on a fixed structure (no modes): the lift history.
std::vector<std::pair<double, double>> liftHistory(const std::string& gust, double dt, int steps,
                                                   test::TempDir& dir) {
  const auto file = dir.path() / "strip.yaml";
  std::ofstream(file) << fmt::format(
      "case: strip\n"
      "reference: {{mach: 0.9, altitude_m: 9000, alpha_deg: 2.14, chord_m: 2.754, "
      "area_m2: 10.12, moment_point_m: [6.05266, 0, 0]}}\n"
      "aerodynamics: {{model: indicial_strip, cl_alpha_per_rad: 2.15, cl_0: 0.1}}\n"
      "gust: {}\n"
      "time: {{dt: {}, steps: {}, subiterations: 2}}\n"
      "output: {{images: false}}\n",
      gust, dt, steps);
  const Workflow wf = loadWorkflow(file, test::registry());
  CaseModels models = buildModels(wf, test::registry(), test::quietContext().log, dir.path());
  runWorkflow(wf, models, dir.path(), test::quietContext().log);
  const auto h = io::HistoryTable::read(dir.path() / "history.csv");
  std::vector<std::pair<double, double>> out;
  const auto t = h.column("t [c/V]"), cl = h.column("CL");
  for (std::size_t r = 0; r < t.size(); ++r) out.emplace_back(t[r], cl[r] - 0.1);
  return out;
}

TEST(IndicialStrip, AStepInAngleOfAttackBuildsLiftAsWagnersFunctionInScaledTime) {
  test::TempDir dir;
  const double alpha = 1.0 * std::numbers::pi / 180.0, beta2 = 1.0 - 0.81, dt = 0.01;
  const auto h = liftHistory("{plugin: indicial_step, alpha_deg: 1.0}", dt, 3000, dir);
  // The input rises over the first step (linear in it): the response is Wagner's, shifted by
  // dt / 2 to first order, so 2 beta^2 (dt / 2) phi' < 1e-4 off.
  for (std::size_t n : {10u, 100u, 500u, 3000u}) {
    const double s = 2.0 * beta2 * (h[n].first - dt / 2.0);
    EXPECT_NEAR(h[n].second / (2.15 * std::tan(alpha)), aero::kWagner.at(s), 1e-4) << n;
  }
}

TEST(IndicialStrip, EnteringASharpEdgedGustBuildsLiftAsKuessnersFunction) {
  test::TempDir dir;
  const double w = 5.0, V = test::sstReference().velocity, beta2 = 0.19, dt = 0.01;
  // The front at the leading edge at t = 0 (a quarter chord ahead of the moment point).
  const auto h =
      liftHistory(fmt::format("{{plugin: sharp_edged, amplitude_m_s: {}, start_chords: -0.25}}", w),
                  dt, 3000, dir);
  for (std::size_t n : {10u, 100u, 500u, 3000u}) {
    const double s = 2.0 * beta2 * (h[n].first - dt / 2.0);
    EXPECT_NEAR(h[n].second / (2.15 * w / V), aero::kKuessner.at(s), 2e-4) << n;
  }
}

TEST(IndicialStrip, TheTimeLoopMatchesItsFrequencyResponseInAHarmonicGust) {
  const auto peaks = test::harmonicGustPeaks({"aerodynamics.model=indicial_strip"});
  RecordProperty("dn_time", fmt::format("{:.6g}", peaks.time_domain));
  RecordProperty("dn_frequency", fmt::format("{:.6g}", peaks.frequency_domain));
  // The recursion is exact for inputs linear over a step: second order, 1e-5 measured.
  EXPECT_NEAR(peaks.time_domain / peaks.frequency_domain, 1.0, 1e-3);
}

TEST(PrattWalker, TheSstByHand) {
  // m = 1950 kg, S = 10.12 m^2, c = 2.754 m, a = 2.15 /rad at M 0.9, 9000 m ISA (rho = 0.46635
  // kg/m^3, V = 273.41 m/s), U = 15.24 m/s: mu_g = 3900 / (0.46635 * 2.754 * 2.15 * 10.12) =
  // 139.56, K_g = 0.88 * 139.56 / 144.86 = 0.8478, dn = 0.8478 * 0.46635 * 15.24 * 273.41 *
  // 2.15 * 10.12 / (2 * 1950 * 9.80665) = 0.9372 g.
  const ReferenceCondition& ref = test::sstReference();
  const auto p = dynamics::prattWalker(1950.0, ref.density, ref.chord, ref.area, 2.15, 15.24,
                                       ref.velocity, ref.g);
  EXPECT_NEAR(p.mu_g, 139.56, 0.01);
  EXPECT_NEAR(p.K_g, 0.8478, 1e-4);
  EXPECT_NEAR(p.dn, 0.9372, 1e-4);
}

// Pratt and Walker fitted K_g to the peak of nearly this: a rigid aircraft in plunge, the
// incompressible unsteady lift, a 1-cos gust 25 chords long (H = 12.5 c), K_g as a function of
// mu_g alone (Pratt, NACA TN 2964, 1953; NACA Report 1206, 1954). Their lift functions were
// those of a wing of aspect ratio 6, the strip model's are the 2D ones of Wagner and Kuessner,
// and the formula is a fit: a few per cent apart is what agreement means here, 3 % (measured:
// 2.6 % above). The quasi-steady model, with no lift lag, lies 12.9 % above.
TEST(IndicialStrip, APlungingAircraftIn1CosGustHasPrattAndWalkersAlleviation) {
  test::TempDir dir;
  const auto file = test::writeSstQuasiSteadyCase(
      dir.path(), test::kSstPlunge,
      "{plugin: one_minus_cosine, amplitude_m_s: 15.24, gradient_chords: 12.5, start_chords: "
      "-0.25}",
      "{dt: 0.05, steps: 1200, subiterations: 3}");
  auto peak = [&](const std::vector<std::string>& set) {
    const Workflow wf = loadWorkflow(file, test::registry(), set);
    CaseModels models = buildModels(wf, test::registry(), test::quietContext().log, dir.path());
    return runWorkflow(wf, models, dir.path(), test::quietContext().log).peak_dn;
  };
  const double strip =
      peak({"aerodynamics.model=indicial_strip", "aerodynamics.compressibility=none",
            "aerodynamics.cm_alpha_per_rad=0", "aerodynamics.cm_q_per_rad=0"});
  const double quasi = peak({"aerodynamics.cm_alpha_per_rad=0", "aerodynamics.cm_q_per_rad=0"});
  const ReferenceCondition& ref = test::sstReference();
  const auto pw = dynamics::prattWalker(1950.0, ref.density, ref.chord, ref.area, 2.15, 15.24,
                                        ref.velocity, ref.g);
  RecordProperty("strip_over_pratt_walker", fmt::format("{:.4f}", strip / pw.dn));
  RecordProperty("quasi_steady_over_pratt_walker", fmt::format("{:.4f}", quasi / pw.dn));
  EXPECT_NEAR(strip / pw.dn, 1.0, 0.03);
  EXPECT_GT(quasi, strip);
}

}  // namespace
}  // namespace gustwb
