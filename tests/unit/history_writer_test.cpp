#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "io/history_writer.hpp"
#include "io/write_error.hpp"
#include "support/test_support.hpp"

namespace gustwb {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(HistoryWriter, HeaderThenOneFlushedRowPerCall) {
  test::TempDir dir;
  HistoryWriter h(dir.path() / "history.csv", {"step", "t [c/V]", "CL"});
  h.write(std::vector<double>{0, 0.0, 0.1});
  // Flushed already, while the writer is still open: a stopped run keeps its rows.
  EXPECT_EQ(read(dir.path() / "history.csv"), "step,t [c/V],CL\n0,0,0.1\n");
  h.write(std::vector<double>{1, 0.05, 0.123456789012345});
  EXPECT_EQ(read(dir.path() / "history.csv"), "step,t [c/V],CL\n0,0,0.1\n1,0.05,0.123456789012\n");
}

TEST(HistoryWriter, ARowOfTheWrongWidthIsAnError) {
  test::TempDir dir;
  HistoryWriter h(dir.path() / "h.csv", {"a", "b"});
  EXPECT_THAT([&] { h.write(std::vector<double>{1.0}); },
              ThrowsMessage<Error>(HasSubstr("a row of 1 values for 2 columns")));
}

TEST(HistoryWriter, AnUnwritablePlaceIsAClearError) {
  // A WriteError: the command line exits 4 (an I/O failure), not 2 (a numerical guard).
  EXPECT_THAT(
      [] { HistoryWriter("/nonexistent/folder/h.csv", {"a"}); },
      ThrowsMessage<io::WriteError>(HasSubstr("/nonexistent/folder/h.csv: cannot be written")));
}

TEST(HistoryWriter, AFullDiskIsAClearError) {
  // /dev/full takes the open and refuses every write with ENOSPC, as a full disk does.
  EXPECT_THAT(
      [] { HistoryWriter("/dev/full", {"a"}); },
      ThrowsMessage<io::WriteError>(HasSubstr("/dev/full: write failed: No space left on device")));
}

TEST(HistoryWriter, AResumedFileKeepsItsRowsUpToTheStepAndContinues) {
  test::TempDir dir;
  const auto file = dir.path() / "history.csv";
  {
    HistoryWriter h(file, {"step", "CL"});
    for (int n = 0; n <= 5; ++n) h.write(std::vector<double>{double(n), 0.1 * n});
  }
  {
    HistoryWriter h(file, {"step", "CL"}, 3);
    h.write(std::vector<double>{4, 0.9});
  }
  EXPECT_EQ(read(file), "step,CL\n0,0\n1,0.1\n2,0.2\n3,0.3\n4,0.9\n");
  EXPECT_THAT(
      [&] {
        HistoryWriter(file, {"step", "CD"}, 3);
      },
      ThrowsMessage<Error>(HasSubstr("its columns are not this run's")));
}

}  // namespace
}  // namespace gustwb
