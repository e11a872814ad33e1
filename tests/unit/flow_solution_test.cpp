// The flow-solution file (io/flow_solution.hpp): the conserved state comes back bit for bit, and
// every file that is not this grid's solution is refused with the reason.
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "flow/lusgs.hpp"
#include "io/byte_stream.hpp"
#include "io/flow_solution.hpp"
#include "mesh/naca_c_grid.hpp"
#include "support/test_support.hpp"

namespace gustwb::io {
namespace {

using ::testing::HasSubstr;

constexpr FlowCondition kCondition{0.8, 0.0218166, 0.0};  // M 0.8, 1.25 deg, inviscid

std::vector<flow::FlowBlock> blocks(std::size_t around = 33) {
  mesh::NacaCGridSettings n;
  n.points_around = around;
  n.points_normal = 9;
  n.points_wake = 5;
  std::vector<flow::FlowBlock> out;
  out.push_back(flow::makeFlowBlock(mesh::nacaCGrid(n)));
  // A state that is not uniform, so that a misplaced value would show.
  auto& b = out[0];
  for (std::size_t m = 0; m < b.size(); ++m) {
    b.W.v[0][m] = 1.0 + 1e-3 * double(m % 17);
    b.W.v[1][m] = 0.9 + 1e-4 * double(m % 13);
    b.W.v[2][m] = 0.0;
    b.W.v[3][m] = 0.01 * double(m % 5);
    b.W.v[4][m] = 2.0 + 1e-3 * double(m % 7);
  }
  flow::conservedFromPrimitive(b, 1.4);
  return out;
}

std::string slurp(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void spit(const std::filesystem::path& f, const std::string& bytes) {
  std::ofstream(f, std::ios::binary) << bytes;
}

std::string errorOf(const std::filesystem::path& f, std::vector<flow::FlowBlock> into) {
  try {
    readFlowSolution(f, into, 1.4);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(FlowSolution, TheConservedStateComesBackBitForBit) {
  test::TempDir dir;
  const auto file = dir.path() / "cruise.flow";
  const auto written = blocks();
  writeFlowSolution(file, written, kCondition);
  auto read = blocks();
  for (auto& v : read[0].Q.v) std::fill(v.begin(), v.end(), 0.0);
  readFlowSolution(file, read, 1.4);
  const auto& a = written[0];
  const auto& b = read[0];
  for (long k = 0; k < a.cells[2]; ++k)
    for (long j = 0; j < a.cells[1]; ++j)
      for (long i = 0; i < a.cells[0]; ++i)
        for (int v = 0; v < flow::kVars; ++v) {
          const std::size_t m = std::size_t(a.index(i, j, k));
          ASSERT_EQ(a.Q.v[v][m], b.Q.v[v][m]);
          ASSERT_DOUBLE_EQ(a.W.v[v][m], b.W.v[v][m]);
        }
  EXPECT_FALSE(std::filesystem::exists(file.string() + ".tmp"));
}

TEST(FlowSolution, AFlippedByteIsACorruptFile) {
  test::TempDir dir;
  const auto file = dir.path() / "cruise.flow";
  writeFlowSolution(file, blocks(), kCondition);
  std::string bytes = slurp(file);
  bytes[bytes.size() / 2] ^= 0x10;
  spit(file, bytes);
  EXPECT_THAT(errorOf(file, blocks()), HasSubstr("checksum does not match"));
}

TEST(FlowSolution, ATruncatedFileIsRefusedWithItsSize) {
  test::TempDir dir;
  const auto file = dir.path() / "cruise.flow";
  writeFlowSolution(file, blocks(), kCondition);
  const std::string bytes = slurp(file);
  spit(file, bytes.substr(0, bytes.size() - 100));
  EXPECT_THAT(errorOf(file, blocks()), HasSubstr("truncated"));
}

TEST(FlowSolution, ASolutionOfAnotherGridIsRefused) {
  test::TempDir dir;
  const auto file = dir.path() / "cruise.flow";
  writeFlowSolution(file, blocks(33), kCondition);
  EXPECT_THAT(errorOf(file, blocks(65)), HasSubstr("the solution is of another grid"));
}

TEST(FlowSolution, AFileOfAnotherKindIsNotASolution) {
  test::TempDir dir;
  const auto file = dir.path() / "grid.x";
  spit(file, "this is a text file, not a flow solution\n");
  EXPECT_THAT(errorOf(file, blocks()), HasSubstr("not a gustwb flow solution"));
  EXPECT_THAT(errorOf(dir.path() / "missing.flow", blocks()), HasSubstr("cannot open"));
}

TEST(FlowSolution, AStateThatIsNoFlowIsRefusedWithTheCell) {
  test::TempDir dir;
  const auto file = dir.path() / "cruise.flow";
  auto bad = blocks();
  bad[0].Q.v[0][std::size_t(bad[0].index(0, 3, 2))] = -1.0;  // a negative density, checksum fine
  writeFlowSolution(file, bad, kCondition);
  const std::string message = errorOf(file, blocks());
  EXPECT_THAT(message, HasSubstr("not a flow"));
  EXPECT_THAT(message, HasSubstr("cell (1, 4, 3)"));
}

TEST(FlowSolution, TheFlightConditionIsStoredAndAVersion1FileHasNone) {
  test::TempDir dir;
  const auto file = dir.path() / "cruise.flow";
  writeFlowSolution(file, blocks(), {0.5, 0.01, 6.5e6});
  const auto c = readFlowCondition(file, blocks());
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->mach, 0.5);
  EXPECT_EQ(c->alpha_rad, 0.01);
  EXPECT_EQ(c->reynolds, 6.5e6);
  // Version 1: the same without the condition (and its own checksum), still read.
  std::string bytes = slurp(file);
  std::string v1 = "gustwb-flow 1\n";
  v1.resize(16, '\0');
  v1 += bytes.substr(16 + 24, bytes.size() - 16 - 24 - 8);
  const std::uint64_t hash = fnv1a(v1);
  v1.append(reinterpret_cast<const char*>(&hash), 8);
  spit(file, v1);
  EXPECT_FALSE(readFlowCondition(file, blocks()).has_value());
  std::vector<flow::FlowBlock> into = blocks();
  readFlowSolution(file, into, 1.4);
  EXPECT_EQ(into[0].Q.v[4], blocks()[0].Q.v[4]);
}

}  // namespace
}  // namespace gustwb::io
