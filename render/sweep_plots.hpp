// The plots of a sweep (coupling/sweep.hpp), in RUN_DIR/plots/: sweep_peak.png, the first
// monitored column's peak against the swept key (the envelope of a gust-gradient search), a
// series a combination of sweep.also, and sweep_peak_<column>.png each other monitor's;
// sweep_critical.png, the critical cases' time histories of the first monitored column (each
// combination's, and their confirmations); with a damping column,
// sweep_damping.png and sweep_frequency.png against the key, or with sweep.speed_index against
// the flutter speed index (a flutter sweep: where the damping crosses zero).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "case/workflow.hpp"
#include "coupling/sweep.hpp"

namespace gustwb::render {

// A case's history for the plot of the critical cases: its legend and its history.csv.
struct SweepHistory {
  std::string label;
  std::filesystem::path history;
};

// critical: the histories of sweep_critical.png, the monitored column against t (none: no plot).
std::vector<std::filesystem::path> writeSweepPlots(const SweepSettings& sweep,
                                                   const std::vector<SweepRow>& rows,
                                                   const std::string& case_name,
                                                   const std::filesystem::path& folder,
                                                   const std::vector<SweepHistory>& critical = {});

}  // namespace gustwb::render
