// The field outputs of a run as files ParaView opens as time series, in RUN_DIR/fields/:
//
//   volume_<step>.vtm + volume_<step>/<block>.vts   the flow blocks (VTK XML, binary appended,
//                                                   zlib-compressed)
//   wall_<step>.vtp                                 the wall surface
//   volume.pvd, wall.pvd                            the series, timestep = t [s] as in history.csv
//
// Under mpirun each rank writes the .vts of its own blocks and rank 0 the rest (ParaView opens
// the .vtm as it opens one rank's). Every file is written whole or not at all, and each .pvd is
// rewritten after each output, so a stopped run leaves a series that opens. On resume, the series
// keeps the outputs up to the step resumed from.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "render/field_snapshot.hpp"

namespace gustwb::parallel {
class Ranks;
}

namespace gustwb::render {

// One entry of a .pvd: the time and the file relative to the .pvd.
struct PvdEntry {
  double time = 0.0;  // [s]
  std::string file;
};

// The entries of a .pvd (throws gustwb::Error naming the file when it is not one).
std::vector<PvdEntry> readPvd(const std::filesystem::path& pvd);
void writePvd(const std::filesystem::path& pvd, const std::vector<PvdEntry>& entries);
// The step of a field file from its name (volume_000120.vtm -> 120).
std::optional<long long> stepOfFieldFile(const std::string& file);

// Under mpirun every rank has one (the same folder: the run directory, on a file system they
// share) and calls write together: each writes the .vts of the blocks its snapshot holds (its
// own), rank 0 then the .vtm, the wall and the series.
class FieldSeries {
 public:
  FieldSeries(const std::filesystem::path& folder, std::optional<long long> resume_after,
              const parallel::Ranks& ranks);

  // Writes the snapshot's files and adds them to the series; returns the files this rank wrote.
  std::vector<std::filesystem::path> write(const FieldSnapshot& snapshot);

 private:
  std::filesystem::path folder_;
  const parallel::Ranks* ranks_;
  std::vector<PvdEntry> volume_, wall_;
};

}  // namespace gustwb::render
