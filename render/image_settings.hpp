// How the images of field outputs are drawn (the workflow's output section, or gustwb render).
#pragma once

#include <array>
#include <optional>
#include <string>

namespace gustwb::render {

struct ImageSettings {
  std::string camera = "isometric";  // top, side, front, isometric (3D)
  double deformation_scale = 1.0;    // magnification of the displacement
  // The Cp of the pressure images' colour bar, the same over a series; none: each image its own
  // (a run and gustwb render fix it from the first frame they draw, the cruise).
  std::optional<std::array<double, 2>> cp_range;
  int width = 1200, height = 800;  // [pixels]
};

}  // namespace gustwb::render
