// The off-screen scene every 3D image of a run is drawn in: a white window of the image
// settings' size, a caption at the top left, a colour bar on the right with round labels
// (render/colour_maps.hpp), and the camera presets (a section from its side; a 3D body from the
// top, the front, or isometric: from ahead, left and above), placed from fixed bounds so that
// frames of a series share one view.
#pragma once

#include <array>
#include <string>

#include <vtkDataSet.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include "render/colour_maps.hpp"
#include "render/image_settings.hpp"

namespace gustwb::render {

// A colour range that shows something: a field constant to round-off (a rigid translation's
// displacement, the cruise's zero) gets one colour, the middle of a range 1e-3 of its value
// wide, not colours of its round-off.
std::array<double, 2> nonEmpty(std::array<double, 2> r);

struct Scene {
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  explicit Scene(const ImageSettings& s);
  void addCaption(const std::string& text);
  void addColourBar(vtkLookupTable* lut, const std::string& title);
};

// The bounds (xmin, xmax, ymin, ymax, zmin, zmax) that hold both datasets: a view of the
// undeformed and the displaced surface at once.
void unionBounds(vtkDataSet* a, vtkDataSet* b, double bounds[6]);

// The camera from bounds [m or c] (xmin, xmax, ymin, ymax, zmin, zmax): parallel projection,
// the picture zoom_chords of the bounds' size high and a little left of the middle, clear of
// the colour bar.
void placeCamera(vtkRenderer* renderer, const double bounds[6], bool section_2d,
                 const std::string& preset, double zoom_chords);

// A section's axes, x/c along the foot of the picture and z/c up its left side, in chords,
// over the part of the view left of the colour bar; after placeCamera (they take the view's
// extent from the camera). front_y: the y [c] of the section's face nearest the camera.
void addSectionAxes(vtkRenderer* renderer, double front_y);

}  // namespace gustwb::render
