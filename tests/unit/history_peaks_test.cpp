#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dynamics/history_peaks.hpp"
#include "gustwb/error.hpp"
#include "support/test_support.hpp"

namespace gustwb {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

io::HistoryTable table(const test::TempDir& dir, const std::string& text) {
  const auto file = dir.path() / "history.csv";
  std::ofstream(file) << text;
  return io::HistoryTable::read(file);
}

TEST(HistoryPeaks, EachColumnsExtremesAtTheirFirstTimesTheTimesLeftOut) {
  test::TempDir dir;
  const auto peaks = dynamics::historyPeaks(table(dir,
                                                  "step,t [c/V],t [s],dn [g],theta [deg]\n"
                                                  "0,0,0,0,0\n"
                                                  "1,0.5,0.01,0.8,-1.5\n"
                                                  "2,1,0.02,-0.3,0.2\n"
                                                  "3,1.5,0.03,0.8,-1.5\n"));
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_EQ(peaks[0].column, "dn [g]");
  EXPECT_DOUBLE_EQ(peaks[0].max, 0.8);
  EXPECT_DOUBLE_EQ(peaks[0].t_max, 0.5);  // the first of two equal maxima
  EXPECT_DOUBLE_EQ(peaks[0].min, -0.3);
  EXPECT_DOUBLE_EQ(peaks[0].t_min, 1.0);
  EXPECT_EQ(peaks[1].column, "theta [deg]");
  EXPECT_DOUBLE_EQ(peaks[1].max, 0.2);
  EXPECT_DOUBLE_EQ(peaks[1].t_max, 1.0);
  EXPECT_DOUBLE_EQ(peaks[1].min, -1.5);
  EXPECT_DOUBLE_EQ(peaks[1].t_min, 0.5);
}

TEST(HistoryPeaks, AHistoryWithoutConvectiveTimeIsRefusedNamingTheFile) {
  test::TempDir dir;
  EXPECT_THAT([&] { dynamics::historyPeaks(table(dir, "step,t [s],CL\n0,0,0.1\n")); },
              ThrowsMessage<Error>(HasSubstr("history.csv: a history needs a 't [c/V]' column")));
}

}  // namespace
}  // namespace gustwb
