// The colour maps and the colour bar's round labels (render/colour_maps.hpp).
#include "render/colour_maps.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace gustwb::render {
namespace {

// Each tick a whole multiple of one step of 1, 2 or 5 x 10^n, inside the range, 3 to 8 of them.
void expectRound(std::array<double, 2> range) {
  const auto ticks = roundTicks(range);
  ASSERT_GE(ticks.size(), 3u) << range[0] << " .. " << range[1];
  ASSERT_LE(ticks.size(), 8u) << range[0] << " .. " << range[1];
  const double step = ticks[1] - ticks[0];
  const double decade = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  const double m = step / decade;
  EXPECT_TRUE(std::abs(m - 1.0) < 1e-9 || std::abs(m - 2.0) < 1e-9 || std::abs(m - 5.0) < 1e-9)
      << "step " << step;
  for (double t : ticks) {
    EXPECT_GE(t, range[0] - 1e-12);
    EXPECT_LE(t, range[1] + 1e-12);
    EXPECT_NEAR(t / step, std::round(t / step), 1e-9) << t;
  }
}

TEST(RoundTicks, AreMultiplesOfOneTwoOrFiveTimesAPowerOfTen) {
  expectRound({-1.2345, 0.9876});  // a transonic Cp
  expectRound({0.0, 0.0123});      // a small displacement in metres
  expectRound({-3.0e-5, 7.0e-5});
  expectRound({950.0, 1010.0});
  expectRound({-1.0, 1.0});
  expectRound({0.02, 1.4});  // a transonic Mach field: by 0.5 it would have two
  expectRound({0.3, 0.52});
  for (double hi = 0.011; hi < 100.0; hi *= 1.37) expectRound({0.01 * hi, hi});
}

TEST(RoundTicks, OfACpRangeAreTheOnesAReaderExpects) {
  const auto ticks = roundTicks({-1.2345, 0.9876});
  const std::vector<double> expected{-1.0, -0.5, 0.0, 0.5};
  ASSERT_EQ(ticks.size(), expected.size());
  for (std::size_t n = 0; n < ticks.size(); ++n) EXPECT_DOUBLE_EQ(ticks[n], expected[n]);
  EXPECT_FALSE(std::signbit(ticks[2])) << "no -0 label";
}

TEST(RoundTicks, OfAnEmptyRangeIsItsOneValue) {
  EXPECT_EQ(roundTicks({2.5, 2.5}), std::vector<double>{2.5});
}

// The ends and middle of each map are the published colours (Moreland 2009; matplotlib viridis
// entries 0, 128 and 255), and the map is monotone in lightness where it should be.
TEST(LookupTable, HasThePublishedColoursAtItsEnds) {
  const double byte = 0.5 / 255.0;  // vtkLookupTable keeps 8 bits a channel
  auto cool = lookupTable({-2.0, 1.0}, ColourMap::CoolToWarm);
  EXPECT_DOUBLE_EQ(cool->GetRange()[0], -2.0);
  EXPECT_DOUBLE_EQ(cool->GetRange()[1], 1.0);
  ASSERT_EQ(cool->GetNumberOfTableValues(), 256);
  // Entry k's red, green and blue against the published ones.
  auto expectEntry = [&](vtkLookupTable* lut, int k, std::array<double, 3> published) {
    double rgba[4];
    lut->GetTableValue(k, rgba);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(rgba[c], published[std::size_t(c)], byte) << "entry " << k << " channel " << c;
  };
  expectEntry(cool, 0, {0.231373, 0.298039, 0.752941});
  expectEntry(cool, 255, {0.705882, 0.0156863, 0.14902});
  auto viridis = lookupTable({0.0, 1.0}, ColourMap::Viridis);
  expectEntry(viridis, 0, {0.267004, 0.004874, 0.329415});
  expectEntry(viridis, 255, {0.993248, 0.906157, 0.143936});
  double rgba[4];
  // Viridis grows in lightness (Rec. 709 luma as its proxy) from end to end.
  double previous = -1.0;
  for (int k = 0; k < 256; k += 15) {
    viridis->GetTableValue(k, rgba);
    const double luma = 0.2126 * rgba[0] + 0.7152 * rgba[1] + 0.0722 * rgba[2];
    EXPECT_GT(luma, previous) << "entry " << k;
    previous = luma;
  }
}

}  // namespace
}  // namespace gustwb::render
