// The Cp cuts of a 3D run (RUN_DIR/sections.csv, flow/span_loads.hpp) as plots: one PNG a span
// station, plots/cp_eta_<eta>.png, the upper and lower surfaces' computed Cp against x/c (local
// chord), the measured points over them when the run wrote sections_measured.csv (the workflow's
// aerodynamics.loads.experiment_cp), Cp growing downwards. A 2D run's one station (eta 0, the
// section's wall) is plots/cp.png.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace gustwb::render {

// Returns the files written (none when the run has no sections.csv).
std::vector<std::filesystem::path> writeSectionPlots(const std::filesystem::path& run_dir,
                                                     const std::string& case_name);

}  // namespace gustwb::render
