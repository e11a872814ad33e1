// The discrete profiles a user reaches for (issue 19, item 6): the harmonic gust with a phase, a
// sign and a finite number of periods, the 1-cos train, the indicial step; values at their
// defining points, extents, and the refusals.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gustwb/error.hpp"
#include "gustwb/gust_profile.hpp"
#include "support/test_support.hpp"

namespace gustwb {
namespace {

using ::testing::HasSubstr;

double w0(double m_s) {
  return m_s / test::sstReference().velocity;
}  // [V_inf]

TEST(HarmonicGust, APhaseASignAndAFiniteTrainOfPeriods) {
  // k = 0.5: a wavelength of 4 pi chords; a cosine (90 deg) of 2 periods, down.
  const auto g = test::makePlugin<GustProfile>(
      "harmonic",
      "{amplitude_m_s: 10, reduced_frequency: 0.5, phase_deg: 90, periods: 2, sense: down}");
  const double lambda = 4.0 * std::numbers::pi;
  EXPECT_NEAR(g->velocityAt(0.0).z(), -w0(10.0), 1e-15);          // the crest, negated
  EXPECT_NEAR(g->velocityAt(lambda / 4.0).z(), 0.0, 1e-15);       // cos(pi/2)
  EXPECT_NEAR(g->velocityAt(lambda / 2.0).z(), w0(10.0), 1e-15);  // the trough, negated
  EXPECT_EQ(g->velocityAt(2.0 * lambda + 1e-9).z(), 0.0);         // the train has ended
  EXPECT_EQ(g->velocityAt(-1e-9).z(), 0.0);                       // not yet begun
  const GustExtent x = g->extent();
  EXPECT_DOUBLE_EQ(x.s_end, 2.0 * lambda);
  EXPECT_DOUBLE_EQ(x.peak, w0(10.0));
  EXPECT_FALSE(x.continuous);  // a cosine starts at its crest
  EXPECT_DOUBLE_EQ(x.feature_length, lambda);
}

TEST(HarmonicGust, WholeHalfPeriodsFromZeroAreContinuousAndAShortTrainPeaksAtItsEnd) {
  const auto whole = test::makePlugin<GustProfile>(
      "harmonic", "{amplitude_m_s: 10, reduced_frequency: 0.5, periods: 1.5}");
  EXPECT_TRUE(whole->extent().continuous);
  EXPECT_DOUBLE_EQ(whole->extent().peak, w0(10.0));
  // A tenth of a period from zero never reaches the crest: its peak is sin(0.2 pi) at the end.
  const auto short_train = test::makePlugin<GustProfile>(
      "harmonic", "{amplitude_m_s: 10, reduced_frequency: 0.5, periods: 0.1}");
  EXPECT_NEAR(short_train->extent().peak, w0(10.0) * std::sin(0.2 * std::numbers::pi), 1e-15);
  EXPECT_FALSE(short_train->extent().continuous);
  // Without periods: Eq. 9, endless, rising from zero.
  const auto endless =
      test::makePlugin<GustProfile>("harmonic", "{amplitude_m_s: 10, reduced_frequency: 0.5}");
  EXPECT_TRUE(std::isinf(endless->extent().s_end));
  EXPECT_NEAR(endless->velocityAt(std::numbers::pi).z(), w0(10.0), 1e-15);
}

TEST(OneMinusCosineGust, ATrainOfPulsesPeaksAtEachCentreAndRestsBetween) {
  // H = 5 c, 3 pulses 15 c apart: peaks at 5, 20, 35 c; zero from 10 to 15 and 25 to 30.
  const auto g = test::makePlugin<GustProfile>(
      "one_minus_cosine", "{amplitude_m_s: 12, gradient_chords: 5, pulses: 3, spacing_chords: 15}");
  for (double centre : {5.0, 20.0, 35.0}) EXPECT_NEAR(g->velocityAt(centre).z(), w0(12.0), 1e-15);
  for (double rest : {12.0, 14.9, 27.0}) EXPECT_EQ(g->velocityAt(rest).z(), 0.0) << rest;
  EXPECT_NEAR(g->velocityAt(17.5).z(), g->velocityAt(2.5).z(), 1e-15);
  EXPECT_EQ(g->velocityAt(40.0 + 1e-9).z(), 0.0);
  const GustExtent x = g->extent();
  EXPECT_DOUBLE_EQ(x.s_end, 40.0);
  EXPECT_DOUBLE_EQ(x.feature_length, 10.0);  // the time step must resolve a pulse, not the train
  // Back to back by default: the second pulse starts where the first ends.
  const auto packed = test::makePlugin<GustProfile>(
      "one_minus_cosine", "{amplitude_m_s: 12, gradient_chords: 5, pulses: 2}");
  EXPECT_DOUBLE_EQ(packed->extent().s_end, 20.0);
  EXPECT_NEAR(packed->velocityAt(15.0).z(), w0(12.0), 1e-15);
}

TEST(OneMinusCosineGust, OverlappingPulsesAreRefusedByName) {
  const PluginEntry& e = test::registry().find(PluginKind::Gust, "one_minus_cosine");
  Diagnostics d;
  const ParamSet p = test::validate(
      e, test::parse("{amplitude_m_s: 12, gradient_chords: 5, pulses: 2, spacing_chords: 8}"), ".",
      d);
  ASSERT_TRUE(d.empty());
  EXPECT_THAT([&] { test::registry().create<GustProfile>(e, p, test::quietContext()); },
              ::testing::ThrowsMessage<Error>(
                  HasSubstr("spacing_chords: pulses 8 c apart would overlap: give at least 2 H = "
                            "10 c")));
}

TEST(IndicialStepGust, TheWholeFieldAtOnceFromTheFirstInstantOn) {
  const auto g = test::makePlugin<GustProfile>("indicial_step", "{alpha_deg: 2}");
  const double w = std::tan(2.0 * std::numbers::pi / 180.0);
  // At t* = 0 (the cruise) nothing; at t* > 0 the same w at every s, ahead or aft.
  EXPECT_EQ(g->velocityAt(0.0).z(), 0.0);
  for (double s : {-50.0, -0.1, 0.0, 3.0})
    EXPECT_DOUBLE_EQ(g->velocityAt(s, 0.0, 0.01).z(), w) << s;
  EXPECT_EQ(g->velocityAt(5.0, 0.0, -1.0).z(), 0.0);
  EXPECT_FALSE(g->extent().frozen);
  EXPECT_FALSE(g->extent().continuous);
}

}  // namespace
}  // namespace gustwb
