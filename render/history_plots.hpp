// The time histories of a run as plots (the paper's Figs. 5, 7, 8 and 9): one PNG a quantity
// in RUN_DIR/plots/, against time in seconds and in c/V, with every history of the run overlaid
// (history.csv of the main run and history_<model>.csv of a compare_with run).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace gustwb::render {

struct HistoryRun {
  std::filesystem::path file;  // a history CSV
  std::string label;           // its legend entry: "cfd (direct coupling)", "quasi_steady"
};

// The histories of a run directory: history.csv labelled main_label, then each
// history_<name>.csv labelled <name>.
std::vector<HistoryRun> findHistories(const std::filesystem::path& run_dir,
                                      const std::string& main_label);

// Writes plots/<quantity>.png for CL, CD, Cm, dn, z, theta, the gust velocity, every q_i and
// F_i, each column of any of the histories (a column that is zero throughout in every run is
// left out, but for the q_i and F_i),
// against t [s] with t [c/V] on a second axis at the top; and, where the angle of attack moves
// (alpha [deg] varies), plots/CL_alpha.png and plots/Cm_alpha.png, each run's loop.
// Returns the files written.
std::vector<std::filesystem::path> writeHistoryPlots(const std::vector<HistoryRun>& runs,
                                                     const std::string& case_name,
                                                     const std::filesystem::path& folder);

}  // namespace gustwb::render
