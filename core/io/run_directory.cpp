#include "io/run_directory.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <string_view>

#include "gustwb/error.hpp"
#include "io/write_error.hpp"

namespace gustwb {

bool isRunOutput(const std::string& name) {
  static constexpr std::array<std::string_view, 15> kNames = {kResolvedWorkflowFile,
                                                              kLogFile,
                                                              kHistoryFile,
                                                              "convergence.csv",
                                                              "surface.csv",
                                                              "spanload.csv",
                                                              "sections.csv",
                                                              "sections_measured.csv",
                                                              "grid_quality.txt",
                                                              "blocks.csv",
                                                              "cruise.flow",
                                                              "modes.csv",
                                                              "fields",
                                                              "images",
                                                              "plots"};
  if (name == "checkpoints" || name == kLockFile || name == "sweep.csv" ||
      name == "turbulence.csv" || name == "spectra.csv")
    return true;
  // A sweep's cases: case_1 .. case_N (coupling/sweep.hpp), its confirmations confirm_1 ..
  if (name.size() > 5 && name.rfind("case_", 0) == 0 &&
      name.find_first_not_of("0123456789", 5) == std::string::npos)
    return true;
  if (name == "confirm.csv") return true;
  if (name.size() > 8 && name.rfind("confirm_", 0) == 0 &&
      name.find_first_not_of("0123456789", 8) == std::string::npos)
    return true;
  if (std::find(kNames.begin(), kNames.end(), name) != kNames.end()) return true;
  for (const std::string_view table : {"history", "subiterations"}) {
    const std::string bare = std::string(table) + ".csv", prefix = std::string(table) + "_";
    if (name == bare) return true;
    if (name.size() > prefix.size() + 4 && name.rfind(prefix, 0) == 0 &&
        name.compare(name.size() - 4, 4, ".csv") == 0)
      return true;
  }
  return false;
}

RunDirectoryLock::RunDirectoryLock(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / kLockFile;
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw Error("cannot lock run directory " + dir.string() + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char pid[32] = {};
    const ssize_t n = ::pread(fd_, pid, sizeof pid - 1, 0);
    std::string holder = n > 0 ? std::string(pid, std::size_t(n)) : std::string("?");
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
    ::close(fd_);
    fd_ = -1;
    throw Error("run directory " + dir.string() + " is in use by a running gustwb (pid " + holder +
                "): wait for it to finish or stop it (Ctrl-C, SIGTERM), or choose another "
                "--output");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    // The lock holds without the pid; the message of a second run just cannot name it.
  }
}

RunDirectoryLock& RunDirectoryLock::operator=(RunDirectoryLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

RunDirectoryLock::~RunDirectoryLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

PreparedRunDirectory prepareRunDirectory(const std::filesystem::path& dir, bool force) {
  namespace fs = std::filesystem;
  PreparedRunDirectory out;
  out.path = fs::absolute(dir).lexically_normal();
  const fs::path& path = out.path;
  std::error_code ec;
  if (fs::exists(path, ec)) {
    if (!fs::is_directory(path, ec))
      throw Error("run directory " + path.string() + " exists and is not a folder");
    if (!fs::is_empty(path, ec)) {
      if (!force)
        throw Error("run directory " + path.string() +
                    " exists already; use --force to replace it, or --output to choose another");
      if (!fs::exists(path / kResolvedWorkflowFile, ec))
        throw Error("run directory " + path.string() + " is not empty and holds no " +
                    kResolvedWorkflowFile +
                    ": it is not a gustwb run, so --force will not clear it");
      out.lock = RunDirectoryLock(path);  // before anything is removed
      for (const auto& item : fs::directory_iterator(path)) {
        const std::string name = item.path().filename().string();
        if (name == kLockFile) continue;
        if (isRunOutput(name))
          fs::remove_all(item.path());
        else
          out.kept.push_back(name);
      }
      std::sort(out.kept.begin(), out.kept.end());
      return out;
    }
  }
  fs::create_directories(path, ec);
  if (ec)
    throw io::WriteError("cannot create run directory " + path.string() + ": " + ec.message());
  out.lock = RunDirectoryLock(path);
  return out;
}

}  // namespace gustwb
