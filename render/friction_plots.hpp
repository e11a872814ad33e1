// The skin friction of a flat-plate run against the plate's correlations: plots/cf.png, the
// computed cf_x of RUN_DIR/surface.csv (traction / q_inf along x, one a wall face) against the
// local Reynolds number Re_x = Re_c x / c on logarithmic axes, over
//
//   Blasius (laminar)                  cf = 0.664 / sqrt(Re_x)
//   White and Christoph (turbulent)    cf = 0.42 / ln^2(0.056 Re_x)   (White, Viscous Fluid
//                                      Flow, 3rd ed., Eq. 6-121, with its Re_x)
//
// both drawn whatever the run's model, so that a reader sees which one it follows.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace gustwb::render {

// reynolds_per_chord: Re_c = rho V c / mu of the reference condition; the plate's leading edge
// at x = 0 (the flat_plate generator's). Returns the file written, none when surface.csv has no
// cf_x (an inviscid run) or no face on the plate.
std::optional<std::filesystem::path> writeFrictionPlot(const std::filesystem::path& run_dir,
                                                       const std::string& case_name,
                                                       double reynolds_per_chord);

}  // namespace gustwb::render
