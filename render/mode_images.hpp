// One image a structural mode, the paper's Fig. 2: the wing's upper surface displaced by the
// mode's shape (as the structural model samples it, so what the flow grid will be given),
// magnified so that its largest displacement is a tenth of the semispan (the caption's "x k"),
// coloured by the vertical displacement over its peak (w / |w|max, -1 to 1: the nodal lines are
// where the colour crosses the middle), over the undeformed wing in grey. The caption gives the
// case, the mode, its frequency in Hz and as the reduced frequency f c / V, and its damping ratio.
//
//   images/mode_<i>_<name>.png, i the generalized coordinate's number (q_i)
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "gustwb/geometry.hpp"
#include "gustwb/reference.hpp"
#include "gustwb/structural_model.hpp"
#include "render/image_settings.hpp"

namespace gustwb::render {

// The elastic modes' images (rigid modes have none); the files written.
std::vector<std::filesystem::path> writeModeImages(const AircraftGeometry& geometry,
                                                   const StructuralModel& structure,
                                                   const ReferenceCondition& reference,
                                                   const std::string& case_name,
                                                   const ImageSettings& settings,
                                                   const std::filesystem::path& folder);

}  // namespace gustwb::render
