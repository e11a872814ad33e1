#include "render/scene.hpp"

#include <algorithm>
#include <cmath>

#include <vtkCamera.h>
#include <vtkCoordinate.h>
#include <vtkCubeAxesActor.h>
#include <vtkDoubleArray.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

namespace gustwb::render {

// A colour range that shows something: a field constant to round-off (a rigid translation's
// displacement, the cruise's zero) gets one colour, the middle of a range 1e-3 of its value
// wide, not colours of its round-off.
std::array<double, 2> nonEmpty(std::array<double, 2> r) {
  const double size = std::max(std::abs(r[0]), std::abs(r[1]));
  if (r[1] - r[0] > 1e-9 * size && r[1] > r[0]) return r;
  const double middle = 0.5 * (r[0] + r[1]);
  const double pad = std::max(1e-12, 1e-3 * size);
  return {middle - pad, middle + pad};
}

Scene::Scene(const ImageSettings& s) {
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(s.width, s.height);
  window->AddRenderer(renderer);
  renderer->SetBackground(1.0, 1.0, 1.0);
}
void Scene::addCaption(const std::string& text) {
  vtkNew<vtkTextActor> actor;
  actor->SetInput(text.c_str());
  actor->GetTextProperty()->SetFontSize(20);
  actor->GetTextProperty()->SetColor(0.0, 0.0, 0.0);
  actor->SetDisplayPosition(12, window->GetSize()[1] - 34);
  renderer->AddActor2D(actor);
}
void Scene::addColourBar(vtkLookupTable* lut, const std::string& title) {
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(lut);
  bar->SetTitle(title.c_str());
  // Round labels (issue 21): 1, 2 or 5 times a power of ten, at their values.
  const std::vector<double> ticks = roundTicks({lut->GetRange()[0], lut->GetRange()[1]});
  vtkNew<vtkDoubleArray> labels;
  for (double t : ticks) labels->InsertNextValue(t);
  bar->SetCustomLabels(labels);
  bar->UseCustomLabelsOn();
  bar->SetLabelFormat("%g");
  bar->GetTitleTextProperty()->SetColor(0.0, 0.0, 0.0);
  bar->GetLabelTextProperty()->SetColor(0.0, 0.0, 0.0);
  bar->GetTitleTextProperty()->SetFontSize(18);
  bar->GetLabelTextProperty()->SetFontSize(16);
  bar->UnconstrainedFontSizeOn();
  bar->SetPosition(0.84, 0.12);
  bar->SetWidth(0.1);
  bar->SetHeight(0.76);
  renderer->AddActor2D(bar);
}

void addSectionAxes(vtkRenderer* renderer, double front_y) {
  const int* size = renderer->GetRenderWindow()->GetSize();
  // The world point at a pixel (display coordinates: origin at the bottom left).
  auto world = [&](double column, double row) {
    vtkNew<vtkCoordinate> at;
    at->SetCoordinateSystemToDisplay();
    at->SetValue(column, row, 0.0);
    const double* w = at->GetComputedWorldValue(renderer);
    return std::array<double, 3>{w[0], w[1], w[2]};
  };
  // Inside the margins that hold the labels, left of the colour bar (at 0.84 of the width).
  const auto low = world(0.09 * size[0], 0.1 * size[1]);
  const auto high = world(0.8 * size[0], 0.88 * size[1]);
  vtkNew<vtkCubeAxesActor> axes;
  axes->SetBounds(low[0], high[0], front_y, front_y, low[2], high[2]);
  axes->SetCamera(renderer->GetActiveCamera());
  axes->SetFlyModeToStaticTriad();  // x along the foot, z up the left, where the bounds start
  axes->SetYAxisVisibility(false);
  axes->SetXTitle("x/c");
  axes->SetZTitle("z/c");
  axes->SetXAxisMinorTickVisibility(false);
  axes->SetZAxisMinorTickVisibility(false);
  axes->SetUse2DMode(1);  // screen text of the properties' font size, not text scaled in 3D
  for (int k : {0, 2}) {
    axes->GetTitleTextProperty(k)->SetColor(0.0, 0.0, 0.0);
    axes->GetLabelTextProperty(k)->SetColor(0.0, 0.0, 0.0);
    axes->GetTitleTextProperty(k)->SetFontSize(18);
    axes->GetLabelTextProperty(k)->SetFontSize(16);
  }
  axes->GetXAxesLinesProperty()->SetColor(0.0, 0.0, 0.0);
  axes->GetZAxesLinesProperty()->SetColor(0.0, 0.0, 0.0);
  renderer->AddActor(axes);
}

void unionBounds(vtkDataSet* a, vtkDataSet* b, double bounds[6]) {
  double b0[6], b1[6];
  a->GetBounds(b0);
  b->GetBounds(b1);
  for (int n = 0; n < 6; n += 2) {
    bounds[n] = std::min(b0[n], b1[n]);
    bounds[n + 1] = std::max(b0[n + 1], b1[n + 1]);
  }
}

// The camera: a section from its side (looking along +y, x to the right, z up); a 3D body from
// a preset direction. Both from the undeformed wall's bounds, so every frame has the same view.
void placeCamera(vtkRenderer* renderer, const double bounds[6], bool section_2d,
                 const std::string& preset, double zoom_chords) {
  const double centre[3] = {0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
                            0.5 * (bounds[4] + bounds[5])};
  const double size =
      std::max({bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4], 1e-6});
  vtkCamera* camera = renderer->GetActiveCamera();
  double direction[3] = {0.0, 1.0, 0.0}, up[3] = {0.0, 0.0, 1.0};  // looking along +y
  if (!section_2d) {
    if (preset == "top") {
      direction[1] = 0.0;
      direction[2] = -1.0;
      up[0] = -1.0;  // the nose (least x) at the top
      up[2] = 0.0;
    } else if (preset == "front") {
      direction[0] = 1.0;
      direction[1] = 0.0;
    } else if (preset == "isometric") {
      direction[0] = 1.0 / std::sqrt(3.0);  // from ahead, left and above
      direction[1] = 1.0 / std::sqrt(3.0);
      direction[2] = -1.0 / std::sqrt(3.0);
    }
  }
  // The picture a tenth of its width left of the middle, clear of the colour bar: the focal
  // point moves along the screen's right, direction x up.
  const double scale = zoom_chords * (section_2d ? bounds[1] - bounds[0] : size);
  const int* pixels = renderer->GetRenderWindow()->GetSize();
  const double width = 2.0 * scale * double(pixels[0]) / double(pixels[1]);
  const double right[3] = {direction[1] * up[2] - direction[2] * up[1],
                           direction[2] * up[0] - direction[0] * up[2],
                           direction[0] * up[1] - direction[1] * up[0]};
  const double norm = std::sqrt(right[0] * right[0] + right[1] * right[1] + right[2] * right[2]);
  double focal[3];
  for (int k = 0; k < 3; ++k) focal[k] = centre[k] + 0.06 * width * right[k] / norm;
  camera->SetFocalPoint(focal);
  camera->SetPosition(focal[0] - 10.0 * size * direction[0], focal[1] - 10.0 * size * direction[1],
                      focal[2] - 10.0 * size * direction[2]);
  camera->SetViewUp(up);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(scale);
  renderer->ResetCameraClippingRange();
}

}  // namespace gustwb::render
