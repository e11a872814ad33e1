#include "io/checkpoint.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <vector>

#include <fmt/format.h>

#include "gustwb/error.hpp"
#include "io/atomic_file.hpp"
#include "io/byte_stream.hpp"
#include "io/write_error.hpp"

namespace gustwb::io {

namespace {

constexpr std::string_view kMagic = "gustwb-checkpoint 1\n";

std::vector<std::filesystem::path> checkpointFiles(const std::filesystem::path& run_dir) {
  std::vector<std::filesystem::path> files;
  const auto dir = run_dir / kCheckpointFolder;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return files;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.starts_with("step_") && name.ends_with(".ckpt")) files.push_back(e.path());
  }
  // The zero-padded step in the name sorts them by step.
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

std::filesystem::path writeCheckpoint(const std::filesystem::path& run_dir, const Checkpoint& c,
                                      int keep) {
  // The file's pieces in order: the header, then each section's name and length and its bytes
  // (in place: a section is the size of the flow, and is not copied), then the checksum of all.
  std::vector<ByteWriter> heads(c.sections.size());  // sized once: the views below stay valid
  ByteWriter header;
  header.put<std::int64_t>(c.step);
  header.put<double>(c.time);
  header.put<std::uint64_t>(c.workflow_hash);
  header.put<std::uint64_t>(c.sections.size());
  std::vector<std::string_view> pieces{kMagic, header.bytes()};
  std::size_t k = 0;
  for (const auto& [name, section] : c.sections) {
    heads[k].putString(name);
    heads[k].put<std::uint64_t>(section.size());
    pieces.push_back(heads[k].bytes());
    pieces.push_back(section);
    ++k;
  }
  std::uint64_t hash = kFnv1aBasis;
  for (const std::string_view piece : pieces) hash = fnv1a(piece, hash);
  ByteWriter tail;
  tail.put<std::uint64_t>(hash);
  pieces.push_back(tail.bytes());

  const auto dir = run_dir / kCheckpointFolder;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    throw WriteError(
        fmt::format("{}: cannot make the checkpoint folder: {}", dir.string(), ec.message()));
  const auto file = dir / fmt::format("step_{:010d}.ckpt", c.step);
  try {
    writeFileAtomically(file, pieces, "the checkpoint");
  } catch (const WriteError& e) {
    throw WriteError(std::string(e.what()) + "; the previous checkpoints are kept");
  }
  auto files = checkpointFiles(run_dir);
  for (std::size_t k = 0; k + std::size_t(std::max(keep, 1)) < files.size(); ++k)
    std::filesystem::remove(files[k], ec);
  return file;
}

Checkpoint readCheckpoint(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(fmt::format("{}: cannot open", file.string()));
  const std::string bytes{std::istreambuf_iterator<char>(in), {}};
  if (!bytes.starts_with(kMagic))
    throw Error(fmt::format("{}: not a gustwb checkpoint (expected the header '{}')", file.string(),
                            "gustwb-checkpoint 1"));
  if (bytes.size() < kMagic.size() + 8)
    throw Error(fmt::format("{}: truncated ({} bytes)", file.string(), bytes.size()));
  const std::string_view body(bytes.data(), bytes.size() - 8);
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  if (stored != fnv1a(body))
    throw Error(
        fmt::format("{}: the checksum does not match (truncated or corrupt)", file.string()));
  ByteReader r(body.substr(kMagic.size()), file.string());
  Checkpoint c;
  c.step = r.get<std::int64_t>();
  c.time = r.get<double>();
  c.workflow_hash = r.get<std::uint64_t>();
  const auto n = r.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < n; ++k) {
    std::string name = r.getString();
    c.sections[name] = r.getString();
  }
  if (!r.done()) r.fail("data after the last section");
  return c;
}

std::optional<Checkpoint> newestCheckpoint(
    const std::filesystem::path& run_dir, std::uint64_t workflow_hash,
    const std::function<void(const std::filesystem::path&, const std::string&)>& refused) {
  auto files = checkpointFiles(run_dir);
  for (auto it = files.rbegin(); it != files.rend(); ++it) {
    try {
      Checkpoint c = readCheckpoint(*it);
      if (c.workflow_hash != workflow_hash) {
        refused(*it, "it belongs to another workflow (the resolved case differs)");
        continue;
      }
      return c;
    } catch (const Error& e) {
      refused(*it, e.what());
    }
  }
  return std::nullopt;
}

}  // namespace gustwb::io
