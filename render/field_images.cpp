#include "render/field_images.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellDataToPointData.h>
#include <vtkCleanPolyData.h>
#include <vtkContourFilter.h>
#include <vtkCutter.h>
#include <vtkDataSetMapper.h>
#include <vtkDoubleArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPlane.h>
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

namespace {

// The cell field `name` of the frame's shown cells (the 2D volume, or the 3D wall): its range.
std::array<double, 2> cellRange(const FieldSnapshot& snapshot, const char* name,
                                const std::filesystem::path& png) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  auto widen = [&](vtkDataArray* a) {
    if (!a) throw Error(fmt::format("{}: the field output has no {}", png.string(), name));
    double r[2];
    a->GetRange(r);
    lo = std::min(lo, r[0]);
    hi = std::max(hi, r[1]);
  };
  if (snapshot.info.section_2d)
    for (unsigned b = 0; b < snapshot.volume->GetNumberOfBlocks(); ++b)
      widen(vtkDataSet::SafeDownCast(snapshot.volume->GetBlock(b))->GetCellData()->GetArray(name));
  else
    widen(snapshot.wall->GetCellData()->GetArray(name));
  return {lo, hi};
}

// The cell data averaged to the points, the cell data kept: colours interpolated across a cell
// (Gouraud) instead of one a cell, and the iso-lines of a field. A wall's quads each have their
// own four points (field_snapshot.hpp): its coincident points are merged first, or every quad
// would average to its own value and no iso-line would cross one.
vtkSmartPointer<vtkDataSet> withPointData(vtkDataSet* cells) {
  vtkSmartPointer<vtkDataSet> shared = cells;
  if (auto* surface = vtkPolyData::SafeDownCast(cells)) {
    vtkNew<vtkCleanPolyData> merge;
    merge->SetInputData(surface);
    merge->PointMergingOn();
    merge->SetTolerance(0.0);  // the same points only
    merge->ConvertPolysToLinesOff();
    merge->ConvertLinesToPointsOff();
    merge->ConvertStripsToPolysOff();
    merge->Update();
    shared = merge->GetOutput();
  }
  vtkNew<vtkCellDataToPointData> average;
  average->SetInputData(shared);
  average->PassCellDataOn();
  average->Update();
  vtkSmartPointer<vtkDataSet> out;
  out.TakeReference(average->GetOutput()->NewInstance());
  out->ShallowCopy(average->GetOutput());
  return out;
}

// The iso-line field = level of a shown dataset: on a section, in its middle plane y = const
// (the block is one cell thick); on a 3D wall, the line on the surface. Black, over the colours.
// Returns the number of points of the line.
vtkIdType addIsoLine(vtkRenderer* renderer, vtkDataSet* shown, const char* name, double level,
                     bool section) {
  vtkSmartPointer<vtkDataSet> cut = shown;
  double bounds[6];
  shown->GetBounds(bounds);
  if (section) {
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(0.0, 0.5 * (bounds[2] + bounds[3]), 0.0);
    plane->SetNormal(0.0, 1.0, 0.0);
    vtkNew<vtkCutter> cutter;
    cutter->SetInputData(shown);
    cutter->SetCutFunction(plane);
    cutter->Update();
    cut = cutter->GetOutput();
  }
  vtkNew<vtkContourFilter> contour;
  contour->SetInputData(cut);
  contour->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name);
  contour->SetValue(0, level);
  contour->ComputeScalarsOff();
  contour->Update();
  auto lines = vtkSmartPointer<vtkPolyData>::New();
  lines->ShallowCopy(contour->GetOutput());
  if (lines->GetNumberOfPoints() == 0) return 0;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(lines);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.0, 0.0, 0.0);
  actor->GetProperty()->SetLineWidth(3.0);
  // A section is seen along +y (scene.hpp): the line moved from the middle plane to just in
  // front of the face at the least y, which would hide it.
  if (section) actor->SetPosition(0.0, -0.51 * (bounds[3] - bounds[2]), 0.0);
  renderer->AddActor(actor);
  return lines->GetNumberOfPoints();
}

struct FieldImage {
  const char* array;  // "Cp", "Mach"
  std::string title;  // the colour bar's
  ColourMap map;
  std::optional<std::array<double, 2>> range;  // the bar's; none: the data's
  std::optional<double> iso_level;             // a black iso-line of the field (M = 1)
  std::string caption_tail;                    // "; sonic line (M = 1) in black"
};

// The frame's field, point-interpolated: the flow around a section seen from its side, or a 3D
// wall from the camera; the section's outline in black; a colour bar and the caption.
ColourScale writeFieldImage(const FieldSnapshot& snapshot, const ImageSettings& settings,
                            const FieldImage& field, const std::filesystem::path& png) {
  Scene scene(settings);
  ColourScale scale;
  scale.title = field.title;
  scale.data = cellRange(snapshot, field.array, png);
  scale.bar = field.range.value_or(nonEmpty(scale.data));
  auto lut = lookupTable(scale.bar, field.map);
  auto show = [&](vtkDataSet* cells) {
    const auto shown = withPointData(cells);
    vtkNew<vtkDataSetMapper> mapper;
    mapper->SetInputData(shown);
    mapper->SetLookupTable(lut);
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray(field.array);
    mapper->SetScalarRange(scale.bar[0], scale.bar[1]);
    mapper->InterpolateScalarsBeforeMappingOn();
    mapper->ScalarVisibilityOn();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    scene.renderer->AddActor(actor);
    if (field.iso_level)
      scale.iso_line_points += addIsoLine(scene.renderer, shown, field.array, *field.iso_level,
                                          snapshot.info.section_2d);
  };
  const bool section = snapshot.info.section_2d;
  if (section) {
    for (unsigned b = 0; b < snapshot.volume->GetNumberOfBlocks(); ++b)
      show(vtkDataSet::SafeDownCast(snapshot.volume->GetBlock(b)));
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
    show(snapshot.wall);
  }
  scene.addColourBar(lut, scale.title);
  scene.addCaption(caption(snapshot.info) + field.caption_tail);
  // Framed on the wall where it is (a plunging section stays in the picture).
  double bounds[6];
  snapshot.wall->GetBounds(bounds);
  placeCamera(scene.renderer, bounds, section, settings.camera, section ? 0.55 : 0.6);
  if (section) addSectionAxes(scene.renderer, bounds[2] - 0.02 * (bounds[3] - bounds[2]));
  scene.window->Render();
  writeWindowPng(scene.window, png);
  return scale;
}

}  // namespace

std::array<double, 2> cpRange(const FieldSnapshot& snapshot) {
  return nonEmpty(cellRange(snapshot, "Cp", "the field output"));
}

bool transonic(const FieldSnapshot& snapshot) {
  const auto mach = cellRange(snapshot, "Mach", "the field output");
  return mach[0] < 1.0 && mach[1] > 1.0;
}

ColourScale writePressureImage(const FieldSnapshot& snapshot, const ImageSettings& settings,
                               const std::filesystem::path& png) {
  return writeFieldImage(snapshot, settings,
                         {"Cp", "Cp [-]", ColourMap::CoolToWarm, settings.cp_range, {}, ""}, png);
}

ColourScale writeMachImage(const FieldSnapshot& snapshot, const ImageSettings& settings,
                           const std::filesystem::path& png) {
  return writeFieldImage(
      snapshot, settings,
      {"Mach", "M [-]", ColourMap::Viridis, {}, 1.0, "; sonic line (M = 1) in black"}, png);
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
