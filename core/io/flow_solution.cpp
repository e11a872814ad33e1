#include "io/flow_solution.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>

#include <fmt/format.h>

#include "flow/lusgs.hpp"
#include "gustwb/error.hpp"
#include "io/atomic_file.hpp"
#include "io/byte_stream.hpp"

namespace gustwb::io {

namespace {

constexpr char kMagic[16] = "gustwb-flow 2\n";
constexpr char kMagicV1[16] = "gustwb-flow 1\n";

// A file read whole and checked (magic, grid, size, checksum): its bytes after the header.
struct Loaded {
  std::string bytes;
  std::size_t data = 0;  // where the state begins
  std::optional<FlowCondition> condition;
};

Loaded load(const std::filesystem::path& file, const std::vector<flow::FlowBlock>& blocks) {
  const std::string name = file.string();
  std::ifstream f(file, std::ios::binary);
  if (!f) throw Error(fmt::format("{}: cannot open the flow solution", name));
  Loaded out;
  char magic[sizeof kMagic] = {};
  f.read(magic, sizeof magic);
  const bool v2 = f && std::memcmp(magic, kMagic, sizeof kMagic) == 0;
  if (!v2 && !(f && std::memcmp(magic, kMagicV1, sizeof kMagicV1) == 0))
    throw Error(
        fmt::format("{}: not a gustwb flow solution (expected the header 'gustwb-flow 2')", name));
  // The expected size follows from the grid; a file of any other size is refused before reading.
  std::size_t cells = 0;
  for (const auto& b : blocks) cells += std::size_t(b.cells[0] * b.cells[1] * b.cells[2]);
  const std::size_t header = sizeof(kMagic) + (v2 ? 24 : 0) + 8 + 24 * blocks.size();
  const std::size_t expected = header + 8 * flow::kVars * cells + 8;
  const auto size = std::filesystem::file_size(file);
  out.bytes.assign(std::min<std::uintmax_t>(size, expected), '\0');
  f.seekg(0);
  f.read(out.bytes.data(), std::streamsize(out.bytes.size()));
  ByteReader get(std::string_view(out.bytes).substr(sizeof(kMagic)), name);
  if (v2) {
    FlowCondition c;
    c.mach = get.get<double>();
    c.alpha_rad = get.get<double>();
    c.reynolds = get.get<double>();
    out.condition = c;
  }
  const auto count = get.get<std::uint64_t>();
  if (count != blocks.size())
    throw Error(fmt::format("{}: a solution of {} blocks, but the grid has {}", name, count,
                            blocks.size()));
  for (const auto& b : blocks) {
    std::uint64_t n[3];
    for (auto& c : n) c = get.get<std::uint64_t>();
    if (long(n[0]) != b.cells[0] || long(n[1]) != b.cells[1] || long(n[2]) != b.cells[2])
      throw Error(
          fmt::format("{}: block '{}' has {} x {} x {} cells in the file but {} x {} x {} "
                      "in the grid: the solution is of another grid",
                      name, b.name, n[0], n[1], n[2], b.cells[0], b.cells[1], b.cells[2]));
  }
  if (size != expected)
    throw Error(fmt::format("{}: {} bytes, but this grid's solution has {} ({})", name, size,
                            expected, size < expected ? "truncated" : "trailing data"));
  std::uint64_t stored = 0;
  std::memcpy(&stored, out.bytes.data() + expected - 8, 8);
  if (stored != fnv1a(std::string_view(out.bytes).substr(0, expected - 8)))
    throw Error(fmt::format("{}: the checksum does not match: the file is corrupt", name));
  out.data = header;
  return out;
}

}  // namespace

void writeFlowSolution(const std::filesystem::path& file,
                       const std::vector<flow::FlowBlock>& blocks, const FlowCondition& condition) {
  for (const auto& b : blocks)
    if (!b.holdsState())
      throw Error(
          fmt::format("{}: block '{}' is another rank's and its state was not gathered: "
                      "the whole field is rank 0's to write, after gatherState",
                      file.string(), b.name));
  ByteWriter out;
  for (char c : kMagic) out.put<char>(c);
  out.put<double>(condition.mach);
  out.put<double>(condition.alpha_rad);
  out.put<double>(condition.reynolds);
  out.put<std::uint64_t>(blocks.size());
  for (const auto& b : blocks)
    for (int d = 0; d < 3; ++d) out.put<std::uint64_t>(std::uint64_t(b.cells[d]));
  for (const auto& b : blocks)
    for (int v = 0; v < flow::kVars; ++v)
      for (long k = 0; k < b.cells[2]; ++k)
        for (long j = 0; j < b.cells[1]; ++j)
          for (long i = 0; i < b.cells[0]; ++i)
            out.put<double>(b.Q.v[v][std::size_t(b.index(i, j, k))]);
  out.put<std::uint64_t>(fnv1a(out.bytes()));
  writeFileAtomically(file, out.bytes(), "the flow solution");
}

std::optional<FlowCondition> readFlowCondition(const std::filesystem::path& file,
                                               const std::vector<flow::FlowBlock>& blocks) {
  return load(file, blocks).condition;
}

void readFlowSolution(const std::filesystem::path& file, std::vector<flow::FlowBlock>& blocks,
                      double gamma) {
  const std::string name = file.string();
  const Loaded in = load(file, blocks);
  ByteReader get(std::string_view(in.bytes).substr(in.data), name);
  // A block whose flow arrays this rank does not hold (another rank's: flow/flow_block.hpp) is
  // read past; its owner takes it and checks it below.
  for (auto& b : blocks)
    for (int v = 0; v < flow::kVars; ++v)
      for (long k = 0; k < b.cells[2]; ++k)
        for (long j = 0; j < b.cells[1]; ++j)
          for (long i = 0; i < b.cells[0]; ++i) {
            const double q = get.get<double>();
            if (b.holdsState()) b.Q.v[v][std::size_t(b.index(i, j, k))] = q;
          }
  for (auto& b : blocks) {
    if (!b.holdsState()) continue;
    for (long k = 0; k < b.cells[2]; ++k)
      for (long j = 0; j < b.cells[1]; ++j)
        for (long i = 0; i < b.cells[0]; ++i) {
          const std::size_t m = std::size_t(b.index(i, j, k));
          const double rho = b.Q.v[0][m];
          const double kinetic =
              0.5 *
              (b.Q.v[1][m] * b.Q.v[1][m] + b.Q.v[2][m] * b.Q.v[2][m] + b.Q.v[3][m] * b.Q.v[3][m]) /
              rho;
          const double p = (gamma - 1.0) * (b.Q.v[4][m] - kinetic);
          if (!(rho > 0.0 && p > 0.0))
            throw Error(
                fmt::format("{}: block '{}' cell ({}, {}, {}) has density {} and pressure "
                            "{}: not a flow",
                            name, b.name, i + 1, j + 1, k + 1, rho, p));
        }
    flow::primitiveFromConserved(b, gamma);
  }
}

}  // namespace gustwb::io
