// A steady solution's convergence as plots (issue 21: steady runs drew none): from the cfd
// model's RUN_DIR/convergence.csv (iteration, residual, CL, CD, Cm a row), the residual's
// log10 and each load against the multigrid cycle, one PNG each in RUN_DIR/plots/:
// convergence_residual.png, convergence_CL.png, convergence_CD.png, convergence_Cm.png.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace gustwb::render {

// The files written (none when the run has no convergence.csv). Needs a display.
std::vector<std::filesystem::path> writeConvergencePlots(const std::filesystem::path& run_dir,
                                                         const std::string& case_name);

}  // namespace gustwb::render
