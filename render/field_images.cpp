#include "render/field_images.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataSetMapper.h>
#include <vtkDoubleArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkStructuredGrid.h>
#include <vtkStructuredGridGeometryFilter.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "gustwb/error.hpp"
#include "render/line_plot.hpp"
#include "render/png_output.hpp"
#include "render/scene.hpp"

namespace gustwb::render {

namespace {

// The undeformed wall: points less displacement.
vtkSmartPointer<vtkPolyData> undeformed(vtkPolyData* wall, double scale_of_displacement) {
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(wall);
  vtkDataArray* d = wall->GetPointData()->GetArray("displacement");
  if (!d) throw Error("the wall surface has no 'displacement' array");
  vtkPoints* points = out->GetPoints();
  for (vtkIdType n = 0; n < points->GetNumberOfPoints(); ++n) {
    double x[3], u[3];
    points->GetPoint(n, x);
    d->GetTuple(n, u);
    for (int k = 0; k < 3; ++k) x[k] += (scale_of_displacement - 1.0) * u[k];
    points->SetPoint(n, x);
  }
  return out;
}

// A section's outline: each wall quad's edge along the section (the one across less y).
vtkSmartPointer<vtkPolyData> sectionLines(vtkPolyData* wall) {
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(wall);
  vtkNew<vtkCellArray> lines;
  vtkPoints* p = wall->GetPoints();
  vtkCellArray* polys = wall->GetPolys();
  polys->InitTraversal();
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  while (polys->GetNextCell(count, ids)) {
    if (count != 4) continue;
    double a[3], b[3], c[3];
    p->GetPoint(ids[0], a);
    p->GetPoint(ids[1], b);
    p->GetPoint(ids[3], c);
    const vtkIdType edge[2] = {ids[0],
                               std::abs(b[1] - a[1]) < std::abs(c[1] - a[1]) ? ids[1] : ids[3]};
    lines->InsertNextCell(2, edge);
  }
  out->SetPolys(nullptr);
  out->SetLines(lines);
  return out;
}

}  // namespace

std::string caption(const FrameInfo& info) {
  return fmt::format("{}: t = {:.3f} c/V ({:.5f} s), CL = {:.5f}", info.case_name, info.t, info.t_s,
                     info.cl);
}

ColourScale writePressureImage(const FieldSnapshot& snapshot, const ImageSettings& settings,
                               const std::filesystem::path& png) {
  Scene scene(settings);
  ColourScale scale;
  scale.title = "Cp [-]";
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  auto widen = [&](vtkDataArray* a) {
    if (!a) throw Error(fmt::format("{}: the field output has no Cp", png.string()));
    double r[2];
    a->GetRange(r);
    lo = std::min(lo, r[0]);
    hi = std::max(hi, r[1]);
  };
  const bool section = snapshot.info.section_2d;
  if (section)
    for (unsigned b = 0; b < snapshot.volume->GetNumberOfBlocks(); ++b)
      widen(vtkDataSet::SafeDownCast(snapshot.volume->GetBlock(b))->GetCellData()->GetArray("Cp"));
  else
    widen(snapshot.wall->GetCellData()->GetArray("Cp"));
  scale.data = {lo, hi};
  scale.bar = nonEmpty(scale.data);
  auto lut = lookupTable(scale.bar, ColourMap::CoolToWarm);
  auto colourBy = [&](auto* mapper) {
    mapper->SetLookupTable(lut);
    mapper->SetScalarModeToUseCellFieldData();
    mapper->SelectColorArray("Cp");
    mapper->SetScalarRange(scale.bar[0], scale.bar[1]);
    mapper->ScalarVisibilityOn();
  };
  if (section) {
    for (unsigned b = 0; b < snapshot.volume->GetNumberOfBlocks(); ++b) {
      vtkNew<vtkDataSetMapper> mapper;
      mapper->SetInputData(vtkDataSet::SafeDownCast(snapshot.volume->GetBlock(b)));
      colourBy(mapper.Get());
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      scene.renderer->AddActor(actor);
    }
    // The section itself, in black, over the field.
    vtkNew<vtkPolyDataMapper> outline;
    outline->SetInputData(sectionLines(snapshot.wall));
    outline->ScalarVisibilityOff();
    vtkNew<vtkActor> actor;
    actor->SetMapper(outline);
    actor->GetProperty()->SetColor(0.0, 0.0, 0.0);
    actor->GetProperty()->SetLineWidth(2.0);
    scene.renderer->AddActor(actor);
  } else {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(snapshot.wall);
    colourBy(mapper.Get());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    scene.renderer->AddActor(actor);
  }
  scene.addColourBar(lut, scale.title);
  scene.addCaption(caption(snapshot.info));
  // Framed on the wall where it is (a plunging section stays in the picture).
  double bounds[6];
  snapshot.wall->GetBounds(bounds);
  placeCamera(scene.renderer, bounds, section, settings.camera, section ? 0.55 : 0.6);
  scene.window->Render();
  writeWindowPng(scene.window, png);
  return scale;
}

void writePressureChart(const FieldSnapshot& snapshot, const std::filesystem::path& png) {
  vtkPolyData* wall = snapshot.wall;
  vtkDataArray* cp = wall->GetCellData()->GetArray("Cp");
  if (!cp) throw Error(fmt::format("{}: the field output has no Cp", png.string()));
  auto base = undeformed(wall, 0.0);
  auto lines = sectionLines(base);
  // x/c along the undeformed chord, leading edge (least x) to trailing edge (most x); upper
  // and lower by the side of the chord line a face centre lies on.
  double bounds[6];
  base->GetBounds(bounds);
  vtkPoints* p = base->GetPoints();
  double le[3] = {bounds[1], 0, 0}, te[3] = {bounds[0], 0, 0};
  for (vtkIdType n = 0; n < p->GetNumberOfPoints(); ++n) {
    double x[3];
    p->GetPoint(n, x);
    if (x[0] < le[0]) std::copy(x, x + 3, le);
    if (x[0] > te[0]) std::copy(x, x + 3, te);
  }
  const double chord = te[0] - le[0];
  Series upper, lower;
  upper.name = "upper surface";
  lower.name = "lower surface";
  upper.colour = seriesColour(0);
  lower.colour = seriesColour(1);
  upper.markers = lower.markers = true;
  vtkCellArray* cells = lines->GetLines();
  cells->InitTraversal();
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  for (vtkIdType c = 0; cells->GetNextCell(count, ids); ++c) {
    double a[3], b[3];
    p->GetPoint(ids[0], a);
    p->GetPoint(ids[1], b);
    const double xc = 0.5 * (a[0] + b[0]), zc = 0.5 * (a[2] + b[2]);
    const double z_chord = le[2] + (xc - le[0]) / chord * (te[2] - le[2]);
    Series& s = zc >= z_chord ? upper : lower;
    s.x.push_back((xc - le[0]) / chord);
    s.y.push_back(cp->GetTuple1(c));
  }
  LinePlot plot;
  plot.title = caption(snapshot.info);
  plot.x_label = "x/c [-]";
  plot.y_label = "Cp [-]";
  plot.reverse_y = true;
  plot.width = 1000;
  plot.height = 700;
  if (!upper.x.empty()) plot.series.push_back(upper);
  if (!lower.x.empty()) plot.series.push_back(lower);
  writeLinePlot(plot, png);
}

ColourScale writeDeformationImage(const FieldSnapshot& snapshot, const ImageSettings& settings,
                                  const std::filesystem::path& png) {
  Scene scene(settings);
  const bool section = snapshot.info.section_2d;
  const double k = settings.deformation_scale;
  auto shown = undeformed(snapshot.wall, k);  // undeformed + k d
  auto base = undeformed(snapshot.wall, 0.0);
  // |d| in metres, on the points.
  vtkDataArray* d = snapshot.wall->GetPointData()->GetArray("displacement");
  vtkNew<vtkDoubleArray> magnitude;
  magnitude->SetName("|displacement| [m]");
  magnitude->SetNumberOfValues(d->GetNumberOfTuples());
  for (vtkIdType n = 0; n < d->GetNumberOfTuples(); ++n) {
    double u[3];
    d->GetTuple(n, u);
    magnitude->SetValue(n,
                        std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) * snapshot.info.chord_m);
  }
  shown->GetPointData()->AddArray(magnitude);
  ColourScale scale;
  scale.title = "|displacement| [m]";
  double r[2];
  magnitude->GetRange(r);
  scale.data = {r[0], r[1]};
  scale.bar = nonEmpty(scale.data);
  auto lut = lookupTable(scale.bar, ColourMap::Viridis);

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(section ? sectionLines(shown) : shown);
  mapper->SetLookupTable(lut);
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("|displacement| [m]");
  mapper->SetScalarRange(scale.bar[0], scale.bar[1]);
  mapper->ScalarVisibilityOn();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLineWidth(4.0);
  scene.renderer->AddActor(actor);

  vtkNew<vtkPolyDataMapper> base_mapper;
  base_mapper->SetInputData(section ? sectionLines(base) : base);
  base_mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> base_actor;
  base_actor->SetMapper(base_mapper);
  base_actor->GetProperty()->SetColor(0.6, 0.6, 0.6);
  base_actor->GetProperty()->LightingOff();  // grey as given, not shaded dark
  base_actor->GetProperty()->SetLineWidth(2.0);
  if (!section) base_actor->GetProperty()->SetRepresentationToWireframe();
  scene.renderer->AddActor(base_actor);

  scene.addColourBar(lut, scale.title);
  scene.addCaption(caption(snapshot.info) +
                   fmt::format("; displacement x {:g}, undeformed in grey", k));
  // The view holds the undeformed wall and the displaced one.
  double bounds[6];
  unionBounds(base, shown, bounds);
  if (section) {
    // Wide enough for the section wherever it went, as wide as the chord at least.
    const double span = std::max(bounds[1] - bounds[0], bounds[5] - bounds[4]);
    const double cx = 0.5 * (bounds[0] + bounds[1]);
    bounds[0] = cx - 0.5 * span;
    bounds[1] = cx + 0.5 * span;
  }
  placeCamera(scene.renderer, bounds, section, settings.camera, section ? 0.5 : 0.6);
  scene.window->Render();
  writeWindowPng(scene.window, png);
  return scale;
}

}  // namespace gustwb::render

namespace gustwb::render {

int writeGridImage(const FieldSnapshot& snapshot, const ImageSettings& settings,
                   const std::filesystem::path& png) {
  Scene scene(settings);
  // The wall's faces in light grey with their edges.
  vtkNew<vtkPolyDataMapper> wall;
  wall->SetInputData(snapshot.wall);
  wall->ScalarVisibilityOff();
  vtkNew<vtkActor> surface;
  surface->SetMapper(wall);
  surface->GetProperty()->SetColor(0.85, 0.85, 0.85);
  surface->GetProperty()->EdgeVisibilityOn();
  surface->GetProperty()->SetEdgeColor(0.1, 0.1, 0.1);
  surface->GetProperty()->SetAmbient(0.6);  // light grey from every side the camera stands
  surface->GetProperty()->SetDiffuse(0.4);
  scene.renderer->AddActor(surface);
  // Every block face lying in the plane y = 0 (the symmetry plane of a half model, or the
  // root plane of a full one; a wing-body's, most of whose points lie in it, the rest on the
  // body), as blue grid lines.
  double bounds[6];
  snapshot.wall->GetBounds(bounds);
  const double size = std::max({bounds[1] - bounds[0], bounds[3] - bounds[2], 1e-6});
  int planes = 0;
  for (unsigned b = 0; b < snapshot.volume->GetNumberOfBlocks(); ++b) {
    auto* grid = vtkStructuredGrid::SafeDownCast(snapshot.volume->GetBlock(b));
    if (!grid) continue;
    int dims[3];
    grid->GetDimensions(dims);
    for (int d = 0; d < 3; ++d)
      for (int side = 0; side < 2; ++side) {
        int extent[6] = {0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1};
        extent[2 * d] = extent[2 * d + 1] = side == 0 ? 0 : dims[d] - 1;
        long in_plane = 0, points = 0;
        for (int k = extent[4]; k <= extent[5]; ++k)
          for (int j = extent[2]; j <= extent[3]; ++j)
            for (int i = extent[0]; i <= extent[1]; ++i) {
              double x[3];
              grid->GetPoint(vtkIdType(i + dims[0] * (j + dims[1] * k)), x);
              in_plane += std::abs(x[1]) <= 1e-9 * size;
              ++points;
            }
        const bool on_plane = 2 * in_plane > points;
        if (!on_plane) continue;
        vtkNew<vtkStructuredGridGeometryFilter> face;
        face->SetInputData(grid);
        face->SetExtent(extent);
        vtkNew<vtkPolyDataMapper> mapper;
        mapper->SetInputConnection(face->GetOutputPort());
        mapper->ScalarVisibilityOff();
        vtkNew<vtkActor> actor;
        actor->SetMapper(mapper);
        actor->GetProperty()->SetRepresentationToWireframe();
        actor->GetProperty()->SetColor(0.1, 0.3, 0.8);
        actor->GetProperty()->LightingOff();  // lines in their colour whichever way they run
        scene.renderer->AddActor(actor);
        ++planes;
      }
  }
  scene.addCaption(
      fmt::format("{}: the wall's grid ({} faces) and the plane y = 0 ({} block "
                  "faces)",
                  snapshot.info.case_name, snapshot.wall->GetNumberOfCells(), planes));
  placeCamera(scene.renderer, bounds, false, settings.camera, 0.6);
  scene.window->Render();
  writeWindowPng(scene.window, png);
  return planes;
}

}  // namespace gustwb::render
