// The plots of a sweep (coupling/sweep.hpp), in RUN_DIR/plots/: sweep_peak.png, the monitored
// column's peak against the swept key (the envelope of a gust-gradient search); with a damping
// column, sweep_damping.png and sweep_frequency.png against the key (a flutter sweep: where the
// damping crosses zero).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "case/workflow.hpp"
#include "coupling/sweep.hpp"

namespace gustwb::render {

std::vector<std::filesystem::path> writeSweepPlots(const SweepSettings& sweep,
                                                   const std::vector<SweepRow>& rows,
                                                   const std::string& case_name,
                                                   const std::filesystem::path& folder);

}  // namespace gustwb::render
