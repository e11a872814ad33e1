// The gust_file plugin (plugins/gust/gust_file/): a table sampled from the 1-cos gust flies as
// that gust (to the linear interpolation's error), a 2D table varies along the span, and every
// fault of a table is named with its file and line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include <fmt/format.h>

#include "gustwb/error.hpp"
#include "gustwb/gust_profile.hpp"
#include "support/test_support.hpp"

namespace gustwb {
namespace {

using ::testing::HasSubstr;

std::unique_ptr<GustProfile> fromFile(const std::filesystem::path& file,
                                      const std::string& more = "") {
  return test::makePlugin<GustProfile>("gust_file",
                                       fmt::format("{{file: {}{}}}", file.string(), more));
}

TEST(GustFile, ASampledOneMinusCosineFliesAsTheOneMinusCosine) {
  // W0 = 10 m/s, H = 5 c on the SST chord, sampled every 0.05 c in feet (0.3048 m), as ft/s.
  test::TempDir dir;
  const double c = test::sstReference().chord, ft = 0.3048, H = 5.0;
  std::ofstream out(dir.path() / "g.csv");
  out << "# a 1-cos gust in feet\nx,w\n";
  const int n = 200;
  for (int k = 0; k <= n; ++k) {
    const double xi = 2.0 * H * k / n;  // [c]
    out << fmt::format("{:.17g},{:.17g}\n", xi * c / ft,
                       5.0 * (1.0 - std::cos(std::numbers::pi * xi / H)) / ft);
  }
  out.close();
  const auto g =
      fromFile(dir.path() / "g.csv",
               fmt::format(", length_unit_m: {}, velocity_unit_m_s: {}, start_chords: -2", ft, ft));
  const auto exact = test::makePlugin<GustProfile>(
      "one_minus_cosine", "{amplitude_m_s: 10, gradient_chords: 5, start_chords: -2}");
  // Linear interpolation of a 1-cos sampled at h = 0.05 c: at most (pi/H)^2 W0/2 h^2/8.
  const double bound =
      std::pow(std::numbers::pi / H, 2) * 0.5 * std::pow(0.05, 2) / 8.0 * exact->extent().peak;
  for (double s = 1.0; s < 13.0; s += 0.0137)
    ASSERT_NEAR(g->velocityAt(s).z(), exact->velocityAt(s).z(), 1.01 * bound) << s;
  EXPECT_DOUBLE_EQ(g->extent().s_begin, 2.0);
  EXPECT_NEAR(g->extent().s_end, 12.0, 1e-12);
  EXPECT_TRUE(g->extent().continuous);
  EXPECT_NEAR(g->extent().feature_length, 0.2, 1e-12);  // 4 sample spacings
  EXPECT_EQ(g->velocityAt(1.99).z(), 0.0);
  EXPECT_EQ(g->velocityAt(12.01).z(), 0.0);
}

TEST(GustFile, ATableAlongTheSpanIsBilinearAndHoldsItsEdgesBeyond) {
  test::TempDir dir;
  std::ofstream(dir.path() / "g.csv") << "y,x,w,v\n"
                                         "0,0,0,1\n0,10,2,1\n"
                                         "5,10,6,1\n5,0,0,1\n";  // any row order
  const auto g = fromFile(dir.path() / "g.csv", ", velocity_unit_m_s: 1");
  const double c = test::sstReference().chord, V = test::sstReference().velocity;
  // At x = 5 m and y = 2.5 m: w = (1 + 3) / 2 = 2 m/s.
  EXPECT_NEAR(g->velocityAt(5.0 / c, 2.5 / c).z() * V, 2.0, 1e-12);
  EXPECT_NEAR(g->velocityAt(5.0 / c, 2.5 / c).y() * V, 1.0, 1e-12);
  EXPECT_NEAR(g->velocityAt(5.0 / c, 50.0 / c).z() * V, 3.0, 1e-12);  // y beyond: the edge's
  EXPECT_NEAR(g->velocityAt(5.0 / c, -50.0 / c).z() * V, 1.0, 1e-12);
  EXPECT_FALSE(g->extent().continuous);  // it ends at w = 2 and 6
}

TEST(GustFile, EveryFaultOfATableIsNamedWithItsLine) {
  test::TempDir dir;
  const PluginEntry& e = test::registry().find(PluginKind::Gust, "gust_file");
  auto refusal = [&](const std::string& text) {
    std::ofstream(dir.path() / "bad.csv") << text;
    Diagnostics d;
    const ParamSet p = test::validate(
        e, test::parse(fmt::format("{{file: {}}}", (dir.path() / "bad.csv").string())), ".", d);
    try {
      test::registry().create<GustProfile>(e, p, test::quietContext());
    } catch (const Error& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  const std::string f = (dir.path() / "bad.csv").string();
  EXPECT_THAT(refusal("x,q\n0,1\n"), HasSubstr(f + ":1: expected a header of x, y, u, v, w"));
  EXPECT_THAT(refusal("x,w\n0,1\n# note\n1,oops\n"),
              HasSubstr(f + ":4: expected a finite number in column 'w', found 'oops'"));
  EXPECT_THAT(refusal("x,w\n0,1\n1\n"),
              HasSubstr(f + ":3: expected 2 values (as the header), found 1"));
  EXPECT_THAT(refusal("x,y,w\n0,0,1\n1,0,1\n0,1,1\n"),
              HasSubstr("expected a grid of 2 x by 2 y values (4 points), found 3 points"));
  EXPECT_THAT(refusal("x,y,w\n0,0,1\n1,0,1\n0,1,1\n0,0,2\n"),
              HasSubstr(f + ":5: the point x = 0, y = 0 is there twice (first at line 2)"));
  EXPECT_THAT(refusal("x,w\n0,1\n"), HasSubstr("expected at least two values of x, found 1"));
  EXPECT_THAT(refusal("x,w\n0,1\n1,inf\n"), HasSubstr(f + ":3: expected a finite number"));
  std::filesystem::remove(dir.path() / "bad.csv");
  Diagnostics d;
  const ParamSet p = test::validate(
      e, test::parse(fmt::format("{{file: {}}}", (dir.path() / "none.csv").string())), ".", d);
  EXPECT_THAT([&] { test::registry().create<GustProfile>(e, p, test::quietContext()); },
              ::testing::ThrowsMessage<Error>(HasSubstr("none.csv: cannot be read")));
}

}  // namespace
}  // namespace gustwb
