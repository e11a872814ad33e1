// The run directory: where a run writes its resolved workflow, log, history and outputs.
//
// An existing one is never silently overwritten: it is refused unless force, and even then only
// a folder that is empty or holds a previous gustwb run (it has workflow.resolved.yaml) is
// cleared, and only of what gustwb writes (isRunOutput: the names below); anything else in it is
// kept and named in the returned `kept`. While a run owns the directory it holds an exclusive
// lock on RUN_DIR/.gustwb.lock (flock: the kernel releases it when the process ends, however it
// ends), so that a second run, with --force or --resume, is refused instead of clearing or
// writing over a live one.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace gustwb {

inline constexpr const char* kResolvedWorkflowFile = "workflow.resolved.yaml";
inline constexpr const char* kHistoryFile = "history.csv";
inline constexpr const char* kLogFile = "gustwb.log";
inline constexpr const char* kLockFile = ".gustwb.lock";

// Whether a top-level name in a run directory is one gustwb writes: the resolved workflow, the
// log, history.csv and history_<model>.csv, subiterations.csv and subiterations_<model>.csv,
// the cfd model's convergence.csv, surface.csv,
// spanload.csv, sections.csv, sections_measured.csv, grid_quality.txt and cruise.flow, the
// structure's modes.csv, a sweep's sweep.csv and case_<n>/ folders, and the folders fields/,
// images/, plots/ and checkpoints/.
bool isRunOutput(const std::string& name);

// The exclusive lock of a run directory, held while the object lives.
class RunDirectoryLock {
 public:
  RunDirectoryLock() = default;
  // Throws gustwb::Error naming the directory and the process that holds it.
  explicit RunDirectoryLock(const std::filesystem::path& dir);
  RunDirectoryLock(RunDirectoryLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  RunDirectoryLock& operator=(RunDirectoryLock&& other) noexcept;
  RunDirectoryLock(const RunDirectoryLock&) = delete;
  RunDirectoryLock& operator=(const RunDirectoryLock&) = delete;
  ~RunDirectoryLock();

 private:
  int fd_ = -1;
};

struct PreparedRunDirectory {
  std::filesystem::path path;     // absolute
  RunDirectoryLock lock;          // held for the run
  std::vector<std::string> kept;  // names --force left alone (not gustwb's)
};

// Creates (or with force, clears of gustwb's outputs) dir and locks it; throws gustwb::Error.
PreparedRunDirectory prepareRunDirectory(const std::filesystem::path& dir, bool force);

}  // namespace gustwb
