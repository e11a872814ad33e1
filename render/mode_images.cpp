#include "render/mode_images.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>

#include "geometry/wing_surface.hpp"
#include "render/png_output.hpp"
#include "render/scene.hpp"

namespace gustwb::render {

namespace {

constexpr int kChordwise = 24, kSpanwise = 40;  // surface cells of the picture

// The upper surface as quads over (xi, y): cosine-spaced along the chord, even along the span.
vtkSmartPointer<vtkPolyData> upperSurface(const geometry::WingSurface& wing,
                                          std::vector<Eigen::Vector3d>& points) {
  points.clear();
  for (int j = 0; j <= kSpanwise; ++j) {
    const double y = wing.rootY() + (wing.tipY() - wing.rootY()) * j / kSpanwise;
    for (int i = 0; i <= kChordwise; ++i) {
      const double xi = 0.5 * (1.0 - std::cos(std::numbers::pi * i / kChordwise));
      points.push_back(wing.point(y, xi, +1));
    }
  }
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> p;
  for (const auto& x : points) p->InsertNextPoint(x.x(), x.y(), x.z());
  vtkNew<vtkCellArray> quads;
  for (int j = 0; j < kSpanwise; ++j)
    for (int i = 0; i < kChordwise; ++i) {
      const vtkIdType a = j * (kChordwise + 1) + i;
      const vtkIdType ids[4] = {a, a + 1, a + kChordwise + 2, a + kChordwise + 1};
      quads->InsertNextCell(4, ids);
    }
  surface->SetPoints(p);
  surface->SetPolys(quads);
  return surface;
}

}  // namespace

std::vector<std::filesystem::path> writeModeImages(const AircraftGeometry& geometry,
                                                   const StructuralModel& structure,
                                                   const ReferenceCondition& reference,
                                                   const std::string& case_name,
                                                   const ImageSettings& settings,
                                                   const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> written;
  const std::vector<Mode> modes = structure.modes();
  if (geometry.stations().size() < 2 || std::none_of(modes.begin(), modes.end(), [](const Mode& m) {
        return m.kind == ModeKind::Elastic;
      }))
    return written;
  const geometry::WingSurface wing(geometry.wing);
  std::vector<Eigen::Vector3d> points;
  const auto base = upperSurface(wing, points);
  std::vector<ModeSample> shapes(modes.size() * points.size());
  structure.shapes(points, shapes);
  std::filesystem::create_directories(folder);
  for (std::size_t i = 0; i < modes.size(); ++i) {
    const Mode& mode = modes[i];
    if (mode.kind != ModeKind::Elastic) continue;
    const ModeSample* s = &shapes[i * points.size()];
    double peak = 0.0, peak_w = 0.0;
    for (std::size_t k = 0; k < points.size(); ++k) {
      peak = std::max(peak, s[k].displacement.norm());
      peak_w = std::max(peak_w, std::abs(s[k].displacement.z()));
    }
    const double scale = peak > 0.0 ? 0.1 * geometry.semispan() / peak : 0.0;
    auto shown = vtkSmartPointer<vtkPolyData>::New();
    shown->DeepCopy(base);
    vtkNew<vtkDoubleArray> w;
    w->SetName("w / |w|max [-]");
    for (std::size_t k = 0; k < points.size(); ++k) {
      const Eigen::Vector3d x = points[k] + scale * s[k].displacement;
      shown->GetPoints()->SetPoint(vtkIdType(k), x.x(), x.y(), x.z());
      w->InsertNextValue(peak_w > 0.0 ? s[k].displacement.z() / peak_w : 0.0);
    }
    shown->GetPointData()->SetScalars(w);

    Scene scene(settings);
    const auto lut = lookupTable({-1.0, 1.0}, ColourMap::CoolToWarm);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(shown);
    mapper->SetLookupTable(lut);
    mapper->SetScalarRange(-1.0, 1.0);
    mapper->SetScalarModeToUsePointData();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetInterpolationToGouraud();
    scene.renderer->AddActor(actor);
    vtkNew<vtkPolyDataMapper> base_mapper;
    base_mapper->SetInputData(base);
    base_mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> base_actor;
    base_actor->SetMapper(base_mapper);
    base_actor->GetProperty()->SetColor(0.6, 0.6, 0.6);
    base_actor->GetProperty()->LightingOff();
    base_actor->GetProperty()->SetRepresentationToWireframe();
    scene.renderer->AddActor(base_actor);
    scene.addColourBar(lut, "w / |w|max [-]");
    const double hz = mode.omega / (2.0 * std::numbers::pi);
    scene.addCaption(
        fmt::format("{}: q{} {}, f = {:.4g} Hz (f c/V = {:.4g}), zeta = {:.3g}; x {:.3g}",
                    case_name, i + 1, mode.name, hz, hz * reference.timeScale(), mode.zeta, scale));
    double bounds[6];
    unionBounds(base, shown, bounds);
    placeCamera(scene.renderer, bounds, false, settings.camera, 0.6);
    scene.window->Render();
    const auto png = folder / fmt::format("mode_{}_{}.png", i + 1, mode.name);
    writeWindowPng(scene.window, png);
    written.push_back(png);
  }
  return written;
}

}  // namespace gustwb::render
