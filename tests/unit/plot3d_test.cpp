// Plot3D: the shared NACA 0012 grid reads as its README describes it; every encoding, byte order
// and precision round-trips; and each way a file can be wrong gives its own message.
#include <fstream>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "io/plot3d.hpp"
#include "support/test_support.hpp"

namespace gustwb::io {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const std::string kSharedGrid = std::string(GUSTWB_SOURCE_DIR) + "/share/grids/naca0012_c_257x65.x";

TEST(Plot3d, ReadsTheSharedNaca0012Grid) {
  ASSERT_TRUE(std::filesystem::exists(kSharedGrid)) << kSharedGrid;
  const Plot3dGrid g = readPlot3d(kSharedGrid);
  ASSERT_EQ(g.blocks.size(), 1u);
  EXPECT_EQ(g.format.encoding, Plot3dEncoding::FortranUnformatted);
  EXPECT_EQ(g.format.byte_order, ByteOrder::Little);
  EXPECT_EQ(g.format.real_bytes, 8);
  const mesh::StructuredBlock& b = g.blocks[0];
  EXPECT_EQ(b.points, (std::array<std::size_t, 3>{2, 257, 65}));
  // Trailing edges at j = 41 and 217, leading edge at j = 129, on the wall k = 1 (1-based).
  EXPECT_EQ(b.point(0, 40, 0), Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(b.point(0, 216, 0), Eigen::Vector3d(1, 0, 0));
  EXPECT_NEAR(b.point(0, 128, 0).norm(), 0.0, 1e-15);
  // The span: i-planes at y = 0 and y = -1; the far field about 25 chords away.
  EXPECT_EQ(b.point(0, 100, 30).y(), 0.0);
  EXPECT_EQ(b.point(1, 100, 30).y(), -1.0);
  EXPECT_NEAR(b.point(0, 128, 64).x(), -25.0, 1e-12);
  // The wake cut: j and 258 - j coincide on k = 1.
  for (std::size_t j = 0; j < 40; ++j) EXPECT_EQ(b.point(0, j, 0), b.point(0, 256 - j, 0));
}

std::vector<mesh::StructuredBlock> randomBlocks() {
  std::mt19937 g(7);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  std::vector<mesh::StructuredBlock> blocks(2);
  blocks[0].resize(3, 4, 2);
  blocks[1].resize(2, 2, 5);
  for (auto& b : blocks)
    for (auto* c : {&b.x, &b.y, &b.z})
      for (double& v : *c) v = u(g);
  return blocks;
}

class Plot3dRoundTrip : public ::testing::TestWithParam<Plot3dFormat> {};

TEST_P(Plot3dRoundTrip, ReadsBackWhatWasWritten) {
  test::TempDir dir;
  const auto blocks = randomBlocks();
  const auto file = dir.path() / "grid.x";
  writePlot3d(file, blocks, GetParam());
  const Plot3dGrid g = readPlot3d(file);
  EXPECT_EQ(g.format.encoding, GetParam().encoding);
  if (GetParam().encoding != Plot3dEncoding::Formatted) {
    EXPECT_EQ(g.format.byte_order, GetParam().byte_order);
    EXPECT_EQ(g.format.real_bytes, GetParam().real_bytes);
  }
  ASSERT_EQ(g.blocks.size(), blocks.size());
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    EXPECT_EQ(g.blocks[b].points, blocks[b].points);
    for (std::size_t n = 0; n < blocks[b].pointCount(); ++n) {
      if (GetParam().real_bytes == 4 && GetParam().encoding != Plot3dEncoding::Formatted)
        EXPECT_EQ(g.blocks[b].x[n], double(float(blocks[b].x[n])));
      else
        EXPECT_EQ(g.blocks[b].z[n], blocks[b].z[n]);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Formats, Plot3dRoundTrip,
    ::testing::Values(Plot3dFormat{Plot3dEncoding::FortranUnformatted, ByteOrder::Little, 8},
                      Plot3dFormat{Plot3dEncoding::FortranUnformatted, ByteOrder::Big, 8},
                      Plot3dFormat{Plot3dEncoding::FortranUnformatted, ByteOrder::Little, 4},
                      Plot3dFormat{Plot3dEncoding::FortranUnformatted, ByteOrder::Big, 4},
                      Plot3dFormat{Plot3dEncoding::Binary, ByteOrder::Little, 8},
                      Plot3dFormat{Plot3dEncoding::Binary, ByteOrder::Big, 4},
                      Plot3dFormat{Plot3dEncoding::Formatted, ByteOrder::Little, 8}));

std::string bytesOf(const std::vector<mesh::StructuredBlock>& blocks, const Plot3dFormat& f) {
  test::TempDir dir;
  writePlot3d(dir.path() / "g.x", blocks, f);
  std::ifstream in(dir.path() / "g.x", std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(Plot3dErrors, TruncatedFortranFile) {
  std::string b =
      bytesOf(randomBlocks(), {Plot3dEncoding::FortranUnformatted, ByteOrder::Little, 8});
  b.resize(b.size() - 100);
  EXPECT_THAT([&] { parsePlot3d(b, "g.x"); },
              ThrowsMessage<Error>(HasSubstr("the file is truncated or not Fortran unformatted")));
}

TEST(Plot3dErrors, MismatchedPrecision) {
  // The first block's coordinate record claims 8 bytes fewer than 3 N reals of either size.
  std::string b =
      bytesOf(randomBlocks(), {Plot3dEncoding::FortranUnformatted, ByteOrder::Little, 8});
  const std::size_t marker = 4 + 4 + 4 + 4 + 24 + 4;  // after the two header records
  std::int32_t length;
  std::memcpy(&length, b.data() + marker, 4);
  length -= 8;
  std::memcpy(b.data() + marker, &length, 4);
  EXPECT_THAT([&] { parsePlot3d(b, "g.x"); },
              ThrowsMessage<Error>(HasSubstr("which is neither 3 N x 4 (288) nor 3 N x 8 (576): "
                                             "mismatched precision")));
}

TEST(Plot3dErrors, AHeaderThatClaimsMorePointsThanTheFileHoldsIsRefusedBeforeAllocating) {
  std::string b;
  auto put = [&](std::int32_t v) { b.append(reinterpret_cast<const char*>(&v), 4); };
  put(4), put(1), put(4), put(12), put(1000000), put(1000000), put(1000000), put(12);
  EXPECT_THAT([&] { parsePlot3d(b, "g.x"); },
              ThrowsMessage<Error>(HasSubstr("the header claims 1000000 x 1000000 x 1000000 "
                                             "points for block 1, more than the")));
}

TEST(Plot3dErrors, FormattedFileWithAWord) {
  EXPECT_THAT([] { parsePlot3d("1\n2 2 2\n0 1 0 1 0 1 0 x\n", "g.fmt"); },
              ThrowsMessage<Error>(HasSubstr("g.fmt: error: ")));
  EXPECT_THAT([] { parsePlot3d("1\n2 2 2\n0 1 0 1\n", "g.fmt"); },
              ThrowsMessage<Error>(HasSubstr("more than the rest of the file can hold")));
}

TEST(Plot3dErrors, EmptyAndMissingFiles) {
  EXPECT_THAT([] { parsePlot3d("", "g.x"); }, ThrowsMessage<Error>("g.x: error: the file is empty "
                                                                   "(expected a Plot3D grid)"));
  EXPECT_THAT([] { readPlot3d("/nonexistent/g.x"); },
              ThrowsMessage<Error>(HasSubstr("no such file (expected a Plot3D grid)")));
}

}  // namespace
}  // namespace gustwb::io
