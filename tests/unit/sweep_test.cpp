// A sweep's summary of its cases: the peak of the monitored column, the least damped mode of
// the damping column (the matrix pencil after damping_from), where that damping changes sign
// (interpolated linearly between the cases), and the table written from it.
#include <cmath>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "coupling/sweep.hpp"
#include "gustwb/error.hpp"
#include "support/test_support.hpp"

namespace gustwb {
namespace {

// A case's history: dn a pulse of height `peak` at t = 5 c/V; q2 from t = 10 c/V a cosine of
// 3 Hz (c/V = 0.01 s) at damping ratio zeta, with a faster, better damped one beside it.
void writeCase(const std::filesystem::path& dir, double peak, double zeta) {
  std::filesystem::create_directories(dir);
  std::ofstream out(dir / "history.csv");
  out.precision(17);
  out << "step,t [c/V],t [s],dn [g],q2 [-]\n";
  const double w = 2 * M_PI * 3.0, w2 = 2 * M_PI * 11.0;
  for (int k = 0; k <= 3000; ++k) {
    const double t = 0.1 * k, ts = 0.01 * t;  // [c/V], [s]
    const double dn = peak * std::exp(-std::pow(t - 5.0, 2));
    const double s = ts - 0.1;
    const double q = t < 10.0
                         ? 0.0
                         : std::exp(-zeta * w * s / std::sqrt(1 - zeta * zeta)) * std::cos(w * s) +
                               0.3 * std::exp(-0.2 * w2 * s) * std::cos(w2 * s + 1.0);
    out << k << ',' << t << ',' << ts << ',' << dn << ',' << q << '\n';
  }
}

TEST(Sweep, SummarisesPeaksAndFindsWhereTheDampingCrossesZero) {
  test::TempDir tmp;
  SweepSettings sweep;
  sweep.present = true;
  sweep.key = "reference.altitude_m";
  sweep.values = {1000, 2000, 3000};
  sweep.monitors = {"dn [g]"};
  sweep.damping_column = "q2 [-]";
  sweep.damping_from = 10.0;
  const double zetas[3] = {0.03, 0.01, -0.01};
  std::vector<SweepRow> rows;
  for (std::size_t k = 0; k < 3; ++k) {
    const auto dir = tmp.path() / sweepCaseName(k, 3);
    writeCase(dir, -1.5 + 0.5 * double(k), zetas[k]);
    rows.push_back(summarizeSweepCase(sweep, sweep.values[k], dir));
  }
  EXPECT_EQ(sweepCaseName(0, 3), "case_1");
  EXPECT_EQ(sweepCaseName(9, 12), "case_10");
  EXPECT_EQ(sweepCaseName(0, 12), "case_01");
  ASSERT_EQ(rows[0].peaks.size(), 1u);
  EXPECT_NEAR(rows[0].peak(), 1.5, 1e-12);  // |x| at its largest, the sign kept beside
  EXPECT_NEAR(rows[0].peaks[0].at, -1.5, 1e-12);
  EXPECT_NEAR(rows[0].peaks[0].time, 5.0, 1e-12);
  for (std::size_t k = 0; k < 3; ++k) {
    ASSERT_TRUE(rows[k].has_damping);
    EXPECT_NEAR(rows[k].frequency_hz, 3.0, 1e-6) << k;  // the least damped of the two modes
    EXPECT_NEAR(rows[k].damping, zetas[k], 1e-6) << k;
    EXPECT_NEAR(rows[k].reduced_frequency, 0.03, 1e-8) << k;  // f c / V, c/V = 0.01 s
  }
  const auto zero = zeroDampingCrossing(rows);
  ASSERT_TRUE(zero.has_value());
  EXPECT_NEAR(zero->value, 2500.0, 1e-3);  // linear between 0.01 at 2000 and -0.01 at 3000
  EXPECT_EQ(zero->before, 1u);
  const std::string table = sweepTable(sweep, rows);
  EXPECT_THAT(table, ::testing::StartsWith(
                         "case,reference.altitude_m,peak |dn [g]|,dn [g] at peak,t at peak [c/V],"
                         "frequency of q2 [-] [Hz],f c/V,damping ratio,fit residual,critical\n"
                         "case_1,1000,1.5,-1.5,5,3,0.03,0.03"));
  // No crossing when every case is stable.
  rows.pop_back();
  EXPECT_FALSE(zeroDampingCrossing(rows).has_value());
}

// Two monitors: a peak, its value and time each, in the monitors' order; the critical column names
// the monitors whose largest peak a case holds (a tie to the earlier case).
TEST(Sweep, EveryMonitorHasItsPeaksAndItsCriticalCase) {
  test::TempDir tmp;
  SweepSettings sweep;
  sweep.key = "gust.gradient_chords";
  sweep.values = {1, 2, 3};
  sweep.monitors = {"dn [g]", "q2 [-]"};
  std::vector<SweepRow> rows;
  const double peaks[3] = {0.5, 2.0, -1.0};
  for (std::size_t k = 0; k < 3; ++k) {
    const auto dir = tmp.path() / sweepCaseName(k, 3);
    writeCase(dir, peaks[k], 0.02);
    rows.push_back(summarizeSweepCase(sweep, sweep.values[k], dir));
  }
  ASSERT_EQ(rows[1].peaks.size(), 2u);
  EXPECT_NEAR(rows[1].peak(0), 2.0, 1e-12);
  EXPECT_NEAR(rows[2].peaks[0].at, -1.0, 1e-12);
  // q2 is the same damped cosine in every case: its largest |x| at its start, t = 10 c/V.
  EXPECT_NEAR(rows[0].peak(1), 1.0 + 0.3 * std::cos(1.0), 1e-9);
  EXPECT_NEAR(rows[0].peaks[1].time, 10.0, 1e-12);
  EXPECT_EQ(rows[2].peak(1), rows[0].peak(1));
  const std::string table = sweepTable(sweep, rows);
  EXPECT_THAT(table, ::testing::StartsWith(
                         "case,gust.gradient_chords,peak |dn [g]|,dn [g] at peak,t at peak [c/V],"
                         "peak |q2 [-]|,q2 [-] at peak,t at peak [c/V],critical\n"
                         "case_1,1,0.5,0.5,5,"));
  EXPECT_THAT(table, ::testing::HasSubstr(",q2 [-]\ncase_2,2,2,2,5,"));   // case_1: q2's
  EXPECT_THAT(table, ::testing::HasSubstr(",dn [g]\ncase_3,3,1,-1,5,"));  // case_2: dn's
  EXPECT_THAT(table, ::testing::EndsWith(",\n"));                         // case_3: none
}

// The flutter speed index V / (b_s omega_alpha sqrt(mu)), mu = m / (rho V_a), of each case from its
// flight condition and its modes.csv; at the crossing it and omega / omega_alpha are interpolated
// as the swept key is. Figures: the AGARD 445.6 at M 0.954 (Yates: rho 0.06339 kg/m^3, V 307.36
// m/s, mu 225.82, b_s 0.2794 m, omega_alpha 239.3 rad/s, speed index 0.3059).
TEST(Sweep, ReportsTheFlutterSpeedIndexOfEachCaseAndAtTheCrossing) {
  test::TempDir tmp;
  SweepSettings sweep;
  sweep.key = "reference.density_kg_m3";
  sweep.values = {0.05, 0.06339, 0.08};
  sweep.monitors = {"dn [g]"};
  sweep.damping_column = "q2 [-]";
  sweep.damping_from = 10.0;
  const double V_a = 0.130352, m = 225.82 * 0.06339 * V_a;  // [m^3], [kg]
  sweep.speed_index = {true, 0.2794, 2, m, V_a};
  const double zetas[3] = {0.02, 0.0, -0.02};
  std::vector<SweepRow> rows;
  for (std::size_t k = 0; k < 3; ++k) {
    const auto dir = tmp.path() / sweepCaseName(k, 3);
    writeCase(dir, 1.0, zetas[k]);
    std::ofstream(dir / "modes.csv") << "q,name,kind,frequency_hz,omega_rad_s\n"
                                     << "1,plate_1,elastic,9.6,60.3\n"
                                     << "2,plate_2,elastic,38.09,239.3\n";
    ReferenceCondition r;
    r.density = sweep.values[k];
    r.velocity = 307.36;
    rows.push_back(summarizeSweepCase(sweep, sweep.values[k], dir, &r));
  }
  ASSERT_TRUE(rows[1].has_speed_index);
  EXPECT_NEAR(rows[1].mass_ratio, 225.82, 1e-9);
  EXPECT_NEAR(rows[1].omega_alpha, 239.3, 1e-12);
  EXPECT_NEAR(rows[1].speed_index, 0.3059, 5e-4);  // Yates' figure, to its 4 digits' rounding
  // The index goes as sqrt(rho) at a fixed speed.
  EXPECT_NEAR(rows[2].speed_index / rows[0].speed_index, std::sqrt(0.08 / 0.05), 1e-12);
  EXPECT_NEAR(rows[1].frequencyRatio(), 2 * M_PI * 3.0 / 239.3, 1e-6);  // the 3 Hz mode
  // The damping is a little off zero in case 2 (the fit's), so the crossing is near it.
  const auto zero = zeroDampingCrossing(rows);
  ASSERT_TRUE(zero.has_value());
  ASSERT_TRUE(zero->has_speed_index);
  const std::size_t a = zero->before;
  const double s = rows[a].damping / (rows[a].damping - rows[a + 1].damping);
  EXPECT_NEAR(zero->speed_index,
              rows[a].speed_index + s * (rows[a + 1].speed_index - rows[a].speed_index), 1e-12);
  EXPECT_NEAR(zero->speed_index, rows[1].speed_index, 0.05 * rows[1].speed_index);
  EXPECT_NEAR(zero->frequency_ratio, 2 * M_PI * 3.0 / 239.3, 1e-6);
  EXPECT_THAT(sweepTable(sweep, rows),
              ::testing::HasSubstr("fit residual,speed index V/(b_s omega_alpha sqrt(mu)),mass "
                                   "ratio mu,omega_alpha [rad/s],omega/omega_alpha,critical\n"));
  // A torsion mode the case's modes.csv does not have is named with the file.
  sweep.speed_index.torsion_mode = 7;
  ReferenceCondition r;
  r.density = 0.05;
  r.velocity = 300.0;
  try {
    summarizeSweepCase(sweep, 0.05, tmp.path() / sweepCaseName(0, 3), &r);
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("modes.csv: no mode q = 7"));
  }
}

// damping_floor: a mode of 0.5 % of the largest amplitude, undamped, is the least damped at the
// default floor (1e-3) and the fit's noise at 0.01, where the 3 Hz mode (zeta 0.03) is reported.
TEST(Sweep, ModesBelowTheDampingFloorAreNotTheLeastDamped) {
  test::TempDir tmp;
  {
    std::ofstream out(tmp.path() / "history.csv");
    out.precision(17);
    out << "step,t [c/V],t [s],q1 [-]\n";
    const double w = 2 * M_PI * 3.0, w3 = 2 * M_PI * 20.0, zeta = 0.03;
    for (int k = 0; k <= 3000; ++k) {
      const double t = 0.1 * k, ts = 0.01 * t;
      const double q = std::exp(-zeta * w * ts / std::sqrt(1 - zeta * zeta)) * std::cos(w * ts) +
                       0.005 * std::cos(w3 * ts);
      out << k << ',' << t << ',' << ts << ',' << q << '\n';
    }
  }
  SweepSettings sweep;
  sweep.key = "reference.density_kg_m3";
  sweep.damping_column = "q1 [-]";
  const SweepRow noisy = summarizeSweepCase(sweep, 1.0, tmp.path());
  ASSERT_TRUE(noisy.has_damping);
  EXPECT_NEAR(noisy.frequency_hz, 20.0, 1e-6);
  EXPECT_NEAR(noisy.damping, 0.0, 1e-6);
  sweep.damping_floor = 0.01;
  const SweepRow row = summarizeSweepCase(sweep, 1.0, tmp.path());
  ASSERT_TRUE(row.has_damping);
  EXPECT_NEAR(row.frequency_hz, 3.0, 1e-6);
  EXPECT_NEAR(row.damping, 0.03, 1e-6);
}

TEST(Sweep, AMissingColumnIsNamedWithItsFile) {
  test::TempDir tmp;
  writeCase(tmp.path(), 1.0, 0.02);
  SweepSettings sweep;
  sweep.key = "gust.gradient_chords";
  sweep.monitors = {"dn"};
  try {
    summarizeSweepCase(sweep, 1.0, tmp.path());
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("history.csv: no column 'dn'"));
  }
}

}  // namespace
}  // namespace gustwb
