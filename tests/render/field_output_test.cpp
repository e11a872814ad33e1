// The field outputs of a coarse pitching NACA 0012 run (forced pitch about the quarter chord,
// the grid rotating rigidly), read back with VTK's own readers, and the images drawn from them.
//
// The rigid rotation makes the geometric arrays exact: a point at distance r from the axis,
// turned by theta, has moved 2 r sin(|theta| / 2); over one step its grid velocity is
// 2 r sin(|theta_n - theta_(n-1)| / 2) / dt. Both to round-off (1e-9 relative).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>

#include <gtest/gtest.h>
#include <spdlog/spdlog.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStructuredGrid.h>
#include <vtkXMLMultiBlockDataReader.h>
#include <vtkXMLPolyDataReader.h>

#include "case/workflow.hpp"
#include "coupling/coupled_run.hpp"
#include "io/history_table.hpp"
#include "render/field_images.hpp"
#include "render/field_series.hpp"
#include "render/run_renderer.hpp"
#include "render_test_support.hpp"

namespace gustwb::render {
namespace {

constexpr double kAmplitude = 2.51 * std::numbers::pi / 180.0;  // [rad]
constexpr double kOmega = 2.0 * 0.0814;                         // [V/c]
constexpr double kDt = 0.385966;                                // [c/V]
constexpr int kSteps = 6, kEvery = 3;
constexpr std::size_t kAround = 65, kNormal = 17;  // grid points

double theta(double t) {
  return kAmplitude * std::sin(kOmega * t);
}

const char* kWorkflow = R"(case: field_output_test
reference: {mach: 0.755, altitude_m: 0, alpha_deg: 0.016, chord_m: 1.0, area_m2: 1.0,
            moment_point_m: [0.25, 0, 0]}
aerodynamics:
  model: cfd
  grid: {generator: naca_c_grid, points_around: 65, points_normal: 17, points_wake: 9,
         far_field_chords: 50, far_field_follows_normals: 0, orthogonal_wall_chords: 0}
  steady_iterations: 100
  multigrid_levels: 2
  residual_drop: 3
  forced_pitch: {amplitude_deg: 2.51, reduced_frequency: 0.0814, axis_chords: [0.25, 0, 0]}
time: {dt: 0.385966, steps: 6, subiterations: 2}
output: {fields_every: 3, deformation_scale: 4, progress_every_s: 1000}
)";

// Runs a workflow text in a scratch folder of that name with its fields written and drawn as a
// run does, the history plotted; returns the folder.
std::filesystem::path runRendered(const std::string& name, const char* yaml) {
  const auto dir = scratchFolder(name);
  const auto file = dir / "workflow.yaml";
  std::ofstream(file) << yaml;
  PluginRegistry registry;
  registry.addBuiltins();
  const Workflow wf = loadWorkflow(file, registry);
  auto log = std::make_shared<spdlog::logger>(name);
  CaseModels models = buildModels(wf, registry, log, dir);
  RunRenderer renderer(wf, dir, log, std::nullopt);
  RunControl control;
  control.on_fields = [&renderer](const OutputFrame& frame) { renderer.onFields(frame); };
  runWorkflow(wf, models, *models.aerodynamics, "", dir, log, control);
  renderer.drawPlots(runLabel(wf));
  return dir;
}

class FieldOutput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { dir_ = runRendered("field_output", kWorkflow); }
  static std::filesystem::path dir_;
};
std::filesystem::path FieldOutput::dir_;

vtkSmartPointer<vtkMultiBlockDataSet> readVolume(const std::filesystem::path& file) {
  vtkNew<vtkXMLMultiBlockDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  return vtkMultiBlockDataSet::SafeDownCast(reader->GetOutput());
}

vtkSmartPointer<vtkPolyData> readWall(const std::filesystem::path& file) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  return reader->GetOutput();
}

// The distance of a point from the pitch axis (y through the quarter chord) [c].
double radius(const double x[3]) {
  return std::hypot(x[0] - 0.25, x[2]);
}

TEST_F(FieldOutput, SeriesHasTheOutputStepsAtTheHistorysTimes) {
  const auto history = io::HistoryTable::read(dir_ / "history.csv");
  std::map<long long, double> t_of_step;
  for (std::size_t r = 0; r < history.rows(); ++r)
    t_of_step[std::llround(history.column("step")[r])] = history.column("t [s]")[r];
  for (const char* pvd : {"volume.pvd", "wall.pvd"}) {
    const auto entries = readPvd(dir_ / "fields" / pvd);
    ASSERT_EQ(entries.size(), 3u) << pvd;  // the cruise, step 3 and the last, step 6
    for (std::size_t n = 0; n < entries.size(); ++n) {
      const auto step = stepOfFieldFile(entries[n].file);
      ASSERT_TRUE(step.has_value()) << entries[n].file;
      EXPECT_EQ(*step, (long long)(n)*kEvery);
      EXPECT_NEAR(entries[n].time, t_of_step.at(*step), 1e-11) << entries[n].file;
    }
  }
}

TEST_F(FieldOutput, VolumeArraysHaveTheirNamesSizesAndRanges) {
  for (long long step : {0, 3, 6}) {
    const auto volume = readVolume(dir_ / "fields" / fmt::format("volume_{:06d}.vtm", step));
    ASSERT_TRUE(volume);
    ASSERT_EQ(volume->GetNumberOfBlocks(), 1u);
    auto* grid = vtkStructuredGrid::SafeDownCast(volume->GetBlock(0));
    ASSERT_TRUE(grid);
    int dims[3];
    grid->GetDimensions(dims);
    const vtkIdType points = vtkIdType(dims[0]) * dims[1] * dims[2];
    const vtkIdType cells = vtkIdType(dims[0] - 1) * (dims[1] - 1) * (dims[2] - 1);
    EXPECT_EQ(points, vtkIdType(kAround * kNormal * 2));
    const std::pair<const char*, int> arrays[] = {
        {"density", 1}, {"velocity", 3}, {"pressure", 1}, {"Cp", 1}, {"Mach", 1}};
    for (const auto& [name, components] : arrays) {
      vtkDataArray* a = grid->GetCellData()->GetArray(name);
      ASSERT_TRUE(a) << name;
      EXPECT_EQ(a->GetNumberOfComponents(), components) << name;
      EXPECT_EQ(a->GetNumberOfTuples(), cells) << name;
    }
    EXPECT_FALSE(grid->GetCellData()->GetArray("eddy_viscosity"));  // inviscid: none
    double r[2];
    grid->GetCellData()->GetArray("density")->GetRange(r);
    EXPECT_GT(r[0], 0.5);  // a subsonic-to-mildly-supersonic flow: no vacuum, no pile-up
    EXPECT_LT(r[1], 1.6);
    grid->GetCellData()->GetArray("Mach")->GetRange(r);
    EXPECT_LT(r[0], 0.755);  // slower near the stagnation point ...
    EXPECT_GT(r[1], 0.755);  // ... faster over the crest
    // Cp at most the isentropic stagnation value, (1 + 0.2 M^2)^3.5 - 1 over 0.7 M^2. (The grid's
    // lines are straight and end evenly by index, as the generator makes them by itself for a
    // section this coarse: on these 49 section points the wall normal turns 38 deg from one to
    // the next at the leading edge, and lines leaving along the normals or ending where they
    // point make its wall cell overshoot the bound: Cp 1.22 with the orthogonal start, 1.36 with
    // both, against 1.152. On the generator's default 257 x 65 grid, 9.7 deg a point, they stay
    // below it: 1.160 against 1.170 at M 0.8.)
    const double M2 = 0.755 * 0.755;
    const double cp_stag = (std::pow(1.0 + 0.2 * M2, 3.5) - 1.0) / (0.7 * M2);
    grid->GetCellData()->GetArray("Cp")->GetRange(r);
    EXPECT_LT(r[1], cp_stag * 1.001);
    EXPECT_GT(r[1], 0.5 * cp_stag);

    // The grid velocity of a rigid rotation, point by point.
    vtkDataArray* v = grid->GetPointData()->GetArray("grid_velocity");
    ASSERT_TRUE(v);
    ASSERT_EQ(v->GetNumberOfTuples(), points);
    const double dtheta = step == 0 ? 0.0 : theta(step * kDt) - theta((step - 1) * kDt);
    double worst = 0.0;
    for (vtkIdType n = 0; n < points; ++n) {
      double x[3], u[3];
      grid->GetPoint(n, x);
      v->GetTuple(n, u);
      // The point now is at radius r from the axis as it was undeformed (a rotation).
      const double expected = 2.0 * radius(x) * std::sin(std::abs(dtheta) / 2.0) / kDt;
      worst = std::max(worst, std::abs(std::hypot(u[0], u[1], u[2]) - expected));
    }
    EXPECT_LT(worst, 1e-9) << "step " << step;
  }
}

TEST_F(FieldOutput, WallDisplacementIsThePitchRotation) {
  for (long long step : {0, 3, 6}) {
    const auto wall = readWall(dir_ / "fields" / fmt::format("wall_{:06d}.vtp", step));
    ASSERT_GT(wall->GetNumberOfCells(), 0);
    for (const char* name : {"Cp", "Mach"}) {
      ASSERT_TRUE(wall->GetCellData()->GetArray(name)) << name;
      EXPECT_EQ(wall->GetCellData()->GetArray(name)->GetNumberOfTuples(), wall->GetNumberOfCells());
    }
    vtkDataArray* d = wall->GetPointData()->GetArray("displacement");
    ASSERT_TRUE(d);
    ASSERT_EQ(d->GetNumberOfTuples(), wall->GetNumberOfPoints());
    const double th = theta(step * kDt);
    double worst = 0.0, largest = 0.0;
    for (vtkIdType n = 0; n < wall->GetNumberOfPoints(); ++n) {
      double x[3], u[3];
      wall->GetPoint(n, x);
      d->GetTuple(n, u);
      const double moved = std::hypot(u[0], u[1], u[2]);
      largest = std::max(largest, moved);
      worst = std::max(worst, std::abs(moved - 2.0 * radius(x) * std::sin(std::abs(th) / 2.0)));
    }
    EXPECT_LT(worst, 1e-9) << "step " << step;
    if (step > 0) {
      EXPECT_GT(largest, 0.5 * 0.75 * std::abs(th));  // the trailing edge moved
    }
  }
}

TEST_F(FieldOutput, ImagesHaveTheirSizeAreNotBlankAndTheColourBarSpansTheData) {
  for (const char* name : {"pressure_000006.png", "deformation_000006.png", "cp_000006.png"}) {
    const Image image = readPng(dir_ / "images" / name);
    const bool chart = std::string(name).starts_with("cp");
    EXPECT_EQ(image.width, chart ? 1000 : 1200) << name;
    EXPECT_EQ(image.height, chart ? 700 : 800) << name;
    EXPECT_GT(distinctColours(image, 0, 0, image.width, image.height), 50u) << name;
  }
  // The pressure image of step 6 from the files: its colour bar spans the Cp of the volume.
  FieldSnapshot snapshot;
  snapshot.volume = readVolume(dir_ / "fields" / "volume_000006.vtm");
  snapshot.wall = readWall(dir_ / "fields" / "wall_000006.vtp");
  snapshot.info = frameOf(snapshot.wall, "wall_000006.vtp");
  EXPECT_TRUE(snapshot.info.section_2d);
  EXPECT_TRUE(snapshot.info.moving);
  EXPECT_EQ(snapshot.info.step, 6);
  double cp[2];
  vtkStructuredGrid::SafeDownCast(snapshot.volume->GetBlock(0))
      ->GetCellData()
      ->GetArray("Cp")
      ->GetRange(cp);
  ImageSettings settings;
  const auto png = dir_ / "pressure_again.png";
  const ColourScale scale = writePressureImage(snapshot, settings, png);
  EXPECT_EQ(scale.title, "Cp [-]");
  EXPECT_DOUBLE_EQ(scale.bar[0], cp[0]);
  EXPECT_DOUBLE_EQ(scale.bar[1], cp[1]);
  // The bar is drawn: cool-to-warm's blue at its foot, its red at its head (Moreland's end
  // points, 8 bits a channel).
  const Image image = readPng(png);
  const double column = 0.84 * image.width + 0.025 * image.width;
  EXPECT_TRUE(nearColour(image, column, (1.0 - 0.14) * image.height, {59, 76, 192}, 6));
  EXPECT_TRUE(nearColour(image, column, (1.0 - 0.86) * image.height, {180, 4, 38}, 6));
  // The section's axes: the x/c labels in black along the foot, under the field (the band below
  // the axis line at 0.9 of the height, left of the bar), where the field alone has no black.
  std::size_t dark = 0;
  for (int r = int(0.91 * image.height); r < image.height; ++r)
    for (int c = int(0.1 * image.width); c < int(0.8 * image.width); ++c) {
      const auto px = image.at(c, r);
      dark += px[0] < 60 && px[1] < 60 && px[2] < 60;
    }
  EXPECT_GT(dark, 100u);
  // The run drew every frame over the cruise's Cp range (one scale over the series): step 6
  // redrawn with it is the run's image, byte for byte, and its own range is another.
  const FieldSnapshot cruise = readSnapshot(dir_ / "fields", "wall_000000.vtp");
  EXPECT_EQ(cruise.info.step, 0);
  ImageSettings series;
  series.cp_range = cpRange(cruise);
  EXPECT_NE(*series.cp_range, scale.bar);
  writePressureImage(snapshot, series, dir_ / "pressure_cruise_range.png");
  EXPECT_EQ(fileBytes(dir_ / "pressure_cruise_range.png"),
            fileBytes(dir_ / "images" / "pressure_000006.png"));
  // The deformation image's bar spans |displacement| [m] (chord 1 m), not magnified.
  const ColourScale deformation =
      writeDeformationImage(snapshot, settings, dir_ / "deformation_again.png");
  EXPECT_EQ(deformation.title, "|displacement| [m]");
  EXPECT_DOUBLE_EQ(deformation.bar[0], deformation.data[0]);
  EXPECT_DOUBLE_EQ(deformation.bar[1], deformation.data[1]);
  EXPECT_NEAR(deformation.data[1], 2.0 * 0.75 * std::sin(std::abs(theta(6 * kDt)) / 2.0), 0.02);
}

TEST_F(FieldOutput, PlotsOfTheHistoryAreMade) {
  for (const char* name : {"CL.png", "CD.png", "Cm.png"}) {
    const Image image = readPng(dir_ / "plots" / name);
    EXPECT_EQ(image.width, 1000) << name;
    EXPECT_GT(distinctColours(image, 0, 0, image.width, image.height), 10u) << name;
  }
  // No plunge or pitch mode: no empty plots of them.
  EXPECT_FALSE(std::filesystem::exists(dir_ / "plots" / "z.png"));
}

TEST_F(FieldOutput, RenderFromTheFilesRemakesTheSameImages) {
  const auto made = dir_ / "images_of_the_run";
  std::filesystem::remove_all(made);
  std::filesystem::rename(dir_ / "images", made);
  PluginRegistry registry;
  registry.addBuiltins();
  std::ofstream(dir_ / "resolved.yaml") << kWorkflow;
  const Workflow wf = loadWorkflow(dir_ / "resolved.yaml", registry);
  ImageSettings settings;
  settings.deformation_scale = 4.0;
  renderRunDirectory(dir_, wf, settings, true, std::make_shared<spdlog::logger>("render"));
  std::size_t compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(made)) {
    const auto again = dir_ / "images" / entry.path().filename();
    ASSERT_TRUE(std::filesystem::exists(again)) << again;
    EXPECT_EQ(fileBytes(entry.path()), fileBytes(again)) << entry.path().filename();
    ++compared;
  }
  EXPECT_EQ(compared, 9u);  // 3 outputs x (pressure, cp, deformation)
}

// A viscous run's volumes also carry the turbulence model's eddy viscosity (mu_t / mu_inf, one a
// cell): a turbulent flat plate at Re 1e7, steady only (the cruise's volume is written).
const char* kTurbulentWorkflow = R"(case: field_output_turbulent
reference: {mach: 0.2, altitude_m: 0, alpha_deg: 0, chord_m: 2.14628, area_m2: 2.14628,
            moment_point_m: [0, 0, 0]}
aerodynamics:
  model: cfd
  grid: {generator: flat_plate, points_plate: 33, points_upstream: 9, points_normal: 33,
         wall_spacing_chords: 2e-5}
  viscous: {turbulence: {plugin: baldwin_lomax}}
  steady_iterations: 300
  multigrid_levels: 2
  residual_drop: 3
time: {dt: 0.05, steps: 0}
output: {progress_every_s: 1000}
)";

TEST(FieldOutputViscous, VolumesCarryTheEddyViscosity) {
  const auto dir = runRendered("field_output_turbulent", kTurbulentWorkflow);
  const auto volume = readVolume(dir / "fields" / "volume_000000.vtm");
  ASSERT_TRUE(volume);
  double largest = 0.0;
  for (unsigned n = 0; n < volume->GetNumberOfBlocks(); ++n) {  // the plate and the run-up
    auto* grid = vtkStructuredGrid::SafeDownCast(volume->GetBlock(n));
    ASSERT_TRUE(grid);
    vtkDataArray* mu_t = grid->GetCellData()->GetArray("eddy_viscosity");
    ASSERT_TRUE(mu_t) << "block " << n;
    EXPECT_EQ(mu_t->GetNumberOfTuples(), grid->GetNumberOfCells());
    double r[2];
    mu_t->GetRange(r);
    EXPECT_GE(r[0], 0.0);
    largest = std::max(largest, r[1]);
  }
  EXPECT_GT(largest, 10.0);  // a turbulent layer at Re 1e7: mu_t of tens of mu_inf and more
  // A grid that never moves: its frame says so, and it gets a pressure image but no deformation
  // image (issue 21); the pitching case's frames say they move.
  EXPECT_FALSE(frameOf(readWall(dir / "fields" / "wall_000000.vtp"), "wall_000000.vtp").moving);
  EXPECT_TRUE(std::filesystem::exists(dir / "images" / "pressure_000000.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "images" / "deformation_000000.png"));
}

}  // namespace
}  // namespace gustwb::render
