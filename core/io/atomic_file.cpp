#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include <fmt/format.h>

#include "gustwb/error.hpp"
#include "io/write_error.hpp"

namespace gustwb::io {

namespace {

void fsyncPath(const std::filesystem::path& p, bool directory) {
  const int fd = ::open(p.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& file, std::string_view bytes,
                         std::string_view what) {
  writeFileAtomically(file, std::span<const std::string_view>(&bytes, 1), what);
}

void writeFileAtomically(const std::filesystem::path& file,
                         std::span<const std::string_view> pieces, std::string_view what) {
  const std::filesystem::path dir = file.has_parent_path() ? file.parent_path() : ".";
  std::string name = file.filename().string();
  name.insert(0, 1, '.');
  name.append(".tmp");
  const std::filesystem::path temporary = dir / name;
  std::error_code ec;
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    for (const std::string_view bytes : pieces)
      out.write(bytes.data(), std::streamsize(bytes.size()));
    out.flush();
    if (!out) {
      std::filesystem::remove(temporary, ec);
      throw WriteError(fmt::format("{}: writing {} failed (disk full?)", temporary.string(), what));
    }
  }
  fsyncPath(temporary, false);
  std::filesystem::rename(temporary, file, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw WriteError(
        fmt::format("{}: cannot rename {} into place: {}", file.string(), what, ec.message()));
  }
  fsyncPath(dir, true);
}

}  // namespace gustwb::io
