// The plots of a run through continuous turbulence (coupling/turbulence_response.hpp), in
// RUN_DIR/plots/, from RUN_DIR/spectra.csv: one log-log plot a quantity, spectra_<name>.png,
// the Welch PSD of each run's history overlaid with the frequency domain's (and, for w_g, the
// von Karman target), against f [Hz].
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace gustwb::render {

// Nothing when the run has no spectra.csv.
std::vector<std::filesystem::path> writeSpectraPlots(const std::filesystem::path& run_dir,
                                                     const std::string& case_name);

}  // namespace gustwb::render
