// Images of a 3D wall: a swept plate-like wing bent upwards, seen from every camera preset.
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include <vtkCell.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStructuredGrid.h>

#include "render/field_images.hpp"
#include "render_test_support.hpp"

namespace gustwb::render {
namespace {

// Upper and lower surface of a wing of chord 1, span 3, 30 deg-ish sweep, 6 % thick; Cp falls
// from the leading edge, the displacement is a bending w = 0.05 y^2 [c].
FieldSnapshot wing() {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> quads;
  vtkNew<vtkDoubleArray> cp, displacement;
  cp->SetName("Cp");
  displacement->SetName("displacement");
  displacement->SetNumberOfComponents(3);
  const int ni = 20, nj = 12;
  for (int side = 0; side < 2; ++side) {
    const vtkIdType first = points->GetNumberOfPoints();
    for (int j = 0; j <= nj; ++j)
      for (int i = 0; i <= ni; ++i) {
        const double s = double(i) / ni, y = 3.0 * j / nj;
        const double z = (side == 0 ? 1.0 : -1.0) * 0.3 * s * (1.0 - s);  // 6 % at mid chord
        points->InsertNextPoint(s + 0.5 * y, y, z);
        displacement->InsertNextTuple3(0.0, 0.0, 0.05 * y * y);
      }
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i) {
        const vtkIdType a = first + j * (ni + 1) + i;
        const vtkIdType ids[4] = {a, a + 1, a + ni + 2, a + ni + 1};
        quads->InsertNextCell(4, ids);
        const double s = (i + 0.5) / ni;
        cp->InsertNextValue((side == 0 ? -1.0 : -0.3) * (1.0 - s) + 0.2 * s);
      }
  }
  FieldSnapshot snapshot;
  snapshot.wall = vtkSmartPointer<vtkPolyData>::New();
  snapshot.wall->SetPoints(points);
  snapshot.wall->SetPolys(quads);
  snapshot.wall->GetCellData()->AddArray(cp);
  snapshot.wall->GetPointData()->AddArray(displacement);
  snapshot.volume = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  snapshot.info.case_name = "wing";
  snapshot.info.chord_m = 2.0;
  snapshot.info.section_2d = false;
  return snapshot;
}

TEST(SurfaceImage, EveryCameraShowsTheWallWithItsColourBar) {
  const auto dir = scratchFolder("surface_image");
  const FieldSnapshot snapshot = wing();
  std::set<std::string> pictures;
  for (const char* camera : {"top", "side", "front", "isometric"}) {
    ImageSettings settings;
    settings.camera = camera;
    settings.deformation_scale = 2.0;
    const auto pressure = dir / (std::string("pressure_") + camera + ".png");
    const ColourScale cp = writePressureImage(snapshot, settings, pressure);
    // The extremes of Cp: the upper surface's first cell (s = 1/40) and the lower surface's
    // last (s = 39/40).
    const double s0 = 0.5 / 20, s1 = 1.0 - s0;
    EXPECT_DOUBLE_EQ(cp.bar[0], -1.0 * (1.0 - s0) + 0.2 * s0) << camera;
    EXPECT_DOUBLE_EQ(cp.bar[1], -0.3 * (1.0 - s1) + 0.2 * s1) << camera;
    const Image image = readPng(pressure);
    EXPECT_EQ(image.width, 1200);
    // The wall is drawn in the table's shades: 20 chordwise cells a surface, one Cp each, so
    // at least 15 distinct colours left of the bar wherever the camera stands (a surface seen
    // edge-on loses a few to shading and overlap).
    EXPECT_GE(distinctColours(image, 0, 60, int(0.8 * image.width), image.height), 15u) << camera;
    pictures.insert(fileBytes(pressure));

    const auto deformation = dir / (std::string("deformation_") + camera + ".png");
    const ColourScale d = writeDeformationImage(snapshot, settings, deformation);
    EXPECT_DOUBLE_EQ(d.bar[0], 0.0) << camera;               // the root does not move
    EXPECT_DOUBLE_EQ(d.bar[1], 0.05 * 9.0 * 2.0) << camera;  // the tip: 0.45 c of 2 m
    EXPECT_GE(distinctColours(readPng(deformation), 0, 60, 960, 800), 10u) << camera;
  }
  EXPECT_EQ(pictures.size(), 4u);  // four cameras, four different pictures
}

// The wing with a Mach number on its wall: M = 0.6 + 0.8 s on the upper surface (sonic at half
// chord), 0.7 on the lower; `peak` scales the upper surface's rise.
FieldSnapshot wingWithMach(double peak) {
  FieldSnapshot snapshot = wing();
  vtkNew<vtkDoubleArray> mach;
  mach->SetName("Mach");
  const int ni = 20, nj = 12;
  for (int side = 0; side < 2; ++side)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i)
        mach->InsertNextValue(side == 0 ? 0.6 + peak * (i + 0.5) / ni : 0.7);
  snapshot.wall->GetCellData()->AddArray(mach);
  return snapshot;
}

// The wall with each quad's four points its own, as field_snapshot.cpp writes a run's wall.
FieldSnapshot ownPointsPerQuad(const FieldSnapshot& shared) {
  FieldSnapshot out = shared;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> quads;
  vtkNew<vtkDoubleArray> displacement;
  displacement->SetName("displacement");
  displacement->SetNumberOfComponents(3);
  vtkDataArray* d = shared.wall->GetPointData()->GetArray("displacement");
  for (vtkIdType c = 0; c < shared.wall->GetNumberOfCells(); ++c) {
    vtkCell* cell = shared.wall->GetCell(c);
    vtkIdType ids[4];
    for (int q = 0; q < 4; ++q) {
      const vtkIdType p = cell->GetPointId(q);
      ids[q] = points->InsertNextPoint(shared.wall->GetPoint(p));
      displacement->InsertNextTuple(d->GetTuple(p));
    }
    quads->InsertNextCell(4, ids);
  }
  out.wall = vtkSmartPointer<vtkPolyData>::New();
  out.wall->SetPoints(points);
  out.wall->SetPolys(quads);
  out.wall->GetCellData()->ShallowCopy(shared.wall->GetCellData());
  out.wall->GetPointData()->AddArray(displacement);
  return out;
}

// A transonic wall gets its sonic line: black on the upper surface at half chord, seen from the
// top (x = s + 0.5 y there); a subsonic one has none to draw.
TEST(SurfaceImage, TheMachImageDrawsTheSonicLineWhereMachIsOne) {
  const auto dir = scratchFolder("surface_image_mach");
  const FieldSnapshot snapshot = wingWithMach(0.8);
  EXPECT_TRUE(transonic(snapshot));
  ImageSettings settings;
  settings.camera = "top";
  const ColourScale scale = writeMachImage(snapshot, settings, dir / "mach.png");
  EXPECT_EQ(scale.title, "M [-]");
  EXPECT_NEAR(scale.data[0], 0.62, 1e-12);  // the upper surface's first cell
  EXPECT_NEAR(scale.data[1], 1.38, 1e-12);  // its last
  EXPECT_GT(scale.iso_line_points, 12);     // a point at least a spanwise cell
  const Image image = readPng(dir / "mach.png");
  std::size_t black = 0;
  for (const auto& p : image.rgb) black += p[0] < 40 && p[1] < 40 && p[2] < 40;
  EXPECT_GT(black, 200u);  // the line, 3 pixels wide, across the span (the caption is smaller)

  // The same wall as a run writes it, each quad with its own four points: the line all the same.
  const FieldSnapshot unshared = ownPointsPerQuad(snapshot);
  ASSERT_EQ(unshared.wall->GetNumberOfPoints(), 4 * snapshot.wall->GetNumberOfCells());
  EXPECT_GT(writeMachImage(unshared, settings, dir / "mach_unshared.png").iso_line_points, 12);

  const FieldSnapshot subsonic = wingWithMach(0.3);
  EXPECT_FALSE(transonic(subsonic));
  EXPECT_EQ(writeMachImage(subsonic, settings, dir / "subsonic.png").iso_line_points, 0);
}

// A fixed Cp range (output.cp_range, or the cruise's) is the bar's whatever the frame's data.
TEST(SurfaceImage, AFixedCpRangeIsTheColourBarsInEveryFrame) {
  const auto dir = scratchFolder("surface_image_range");
  const FieldSnapshot snapshot = wing();
  ImageSettings settings;
  settings.cp_range = std::array<double, 2>{-2.0, 1.5};
  const ColourScale scale = writePressureImage(snapshot, settings, dir / "fixed.png");
  EXPECT_EQ(scale.bar, (std::array<double, 2>{-2.0, 1.5}));
  EXPECT_LT(scale.data[1] - scale.data[0], 1.5);  // the data's own range is narrower
  EXPECT_EQ(cpRange(snapshot), scale.data);
}

// A block of the volume: the box x 0..1.5, y y0..y0 + 1, z -1..1, 4 cells a side.
vtkSmartPointer<vtkStructuredGrid> boxBlock(double y0) {
  vtkNew<vtkPoints> points;
  for (int k = 0; k <= 4; ++k)
    for (int j = 0; j <= 4; ++j)
      for (int i = 0; i <= 4; ++i)
        points->InsertNextPoint(1.5 * i / 4.0, y0 + j / 4.0, -1.0 + 0.5 * k);
  auto grid = vtkSmartPointer<vtkStructuredGrid>::New();
  grid->SetDimensions(5, 5, 5);
  grid->SetPoints(points);
  return grid;
}

TEST(SurfaceImage, TheGridImageShowsTheWallsFacesAndTheSymmetryPlane) {
  const auto dir = scratchFolder("surface_image");
  FieldSnapshot snapshot = wing();
  snapshot.volume->SetNumberOfBlocks(2);
  snapshot.volume->SetBlock(0, boxBlock(0.0));  // its jmin face lies in y = 0
  snapshot.volume->SetBlock(1, boxBlock(1.0));  // none of this one's
  ImageSettings settings;
  settings.camera = "isometric";
  const auto png = dir / "grid.png";
  EXPECT_EQ(writeGridImage(snapshot, settings, png), 1);
  const Image image = readPng(png);
  // The symmetry plane's lines in blue, the wall's faces in light grey with dark edges.
  std::size_t blue = 0, grey = 0, dark = 0;
  for (const auto& p : image.rgb) {
    blue += p[2] > 150 && p[0] < 80;
    grey += p[0] > 120 && p[0] < 240 && std::abs(int(p[0]) - int(p[2])) < 12;
    dark += p[0] < 60 && p[1] < 60 && p[2] < 60;
  }
  EXPECT_GT(blue, 200u);
  EXPECT_GT(grey, 2000u);
  EXPECT_GT(dark, 2000u);
}

}  // namespace
}  // namespace gustwb::render
