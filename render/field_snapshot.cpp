#include "render/field_snapshot.hpp"

#include <cmath>

#include <fmt/format.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkStructuredGrid.h>
#include <vtkXMLMultiBlockDataReader.h>
#include <vtkXMLPolyDataReader.h>

#include "aero/cfd_model.hpp"
#include "gustwb/error.hpp"

namespace gustwb::render {

namespace {

vtkSmartPointer<vtkDoubleArray> array(const char* name, int components, vtkIdType tuples) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  return a;
}

vtkSmartPointer<vtkStructuredGrid> volumeBlock(const CfdModel& model, std::size_t bi) {
  const flow::FlowBlock& b = model.solver().blocks()[bi];
  const flow::Freestream& inf = model.solver().freestream();
  const auto& g = b.grid;
  auto grid = vtkSmartPointer<vtkStructuredGrid>::New();
  grid->SetDimensions(int(g.points[0]), int(g.points[1]), int(g.points[2]));
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(vtkIdType(g.pointCount()));
  for (std::size_t n = 0; n < g.pointCount(); ++n)
    points->SetPoint(vtkIdType(n), g.x[n], g.y[n], g.z[n]);
  grid->SetPoints(points);

  const vtkIdType cells = b.cells[0] * b.cells[1] * b.cells[2];
  auto rho = array("density", 1, cells), velocity = array("velocity", 3, cells),
       p = array("pressure", 1, cells), cp = array("Cp", 1, cells), mach = array("Mach", 1, cells);
  vtkIdType n = 0;
  const auto& W = b.W.v;
  for (long k = 0; k < b.cells[2]; ++k)
    for (long j = 0; j < b.cells[1]; ++j)
      for (long i = 0; i < b.cells[0]; ++i, ++n) {
        const long m = b.index(i, j, k);
        rho->SetValue(n, W[0][m]);
        velocity->SetTuple3(n, W[1][m], W[2][m], W[3][m]);
        p->SetValue(n, W[4][m]);
        cp->SetValue(n, (W[4][m] - inf.p) / 0.5);  // q_inf = 1/2 (nondimensional)
        const double speed = std::sqrt(W[1][m] * W[1][m] + W[2][m] * W[2][m] + W[3][m] * W[3][m]);
        mach->SetValue(n, speed / std::sqrt(inf.gamma * W[4][m] / W[0][m]));
      }
  for (auto* a : {rho.Get(), velocity.Get(), p.Get(), cp.Get(), mach.Get()})
    grid->GetCellData()->AddArray(a);
  if (!b.mu_t.empty()) {  // viscous flow with a turbulence model: mu_t [mu_inf]
    auto mu_t = array("eddy_viscosity", 1, cells);
    n = 0;
    for (long k = 0; k < b.cells[2]; ++k)
      for (long j = 0; j < b.cells[1]; ++j)
        for (long i = 0; i < b.cells[0]; ++i, ++n)
          mu_t->SetValue(n, b.mu_t[std::size_t(b.index(i, j, k))]);
    grid->GetCellData()->AddArray(mu_t);
  }
  grid->GetCellData()->SetActiveScalars("Cp");

  const auto v = model.gridVelocity(bi);
  auto grid_velocity = array("grid_velocity", 3, vtkIdType(v.size()));
  for (std::size_t q = 0; q < v.size(); ++q)
    grid_velocity->SetTuple3(vtkIdType(q), v[q].x(), v[q].y(), v[q].z());
  grid->GetPointData()->AddArray(grid_velocity);
  return grid;
}

vtkSmartPointer<vtkPolyData> wallSurface(const CfdModel& model) {
  const auto& blocks = model.solver().blocks();
  const auto& boundaries = model.solver().boundaries();
  const flow::Freestream& inf = model.solver().freestream();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> quads;
  std::vector<double> cp, mach;
  std::vector<Eigen::Vector3d> displacement;
  for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
    const flow::FlowBlock& b = blocks[bi];
    const mesh::StructuredBlock& base = model.undeformedGrid(bi);
    for (const flow::FaceBoundary& fb : boundaries.faces()[bi])
      for (long c = 0; c < fb.extent[1]; ++c)
        for (long a = 0; a < fb.extent[0]; ++a) {
          if (fb.kind[std::size_t(a + fb.extent[0] * c)] != flow::BoundaryKind::SlipWall) continue;
          const auto f = flow::faceIndex(b, fb.face, a, c);
          const int d = fb.face / 2;
          const std::array<int, 2> t{(d + 1) % 3, (d + 2) % 3};
          vtkIdType ids[4];
          const int corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
          for (int q = 0; q < 4; ++q) {
            std::array<std::size_t, 3> p = f;
            p[std::size_t(t[0])] += std::size_t(corner[q][0]);
            p[std::size_t(t[1])] += std::size_t(corner[q][1]);
            const Eigen::Vector3d x = b.grid.point(p[0], p[1], p[2]);
            ids[q] = points->InsertNextPoint(x.x(), x.y(), x.z());
            displacement.push_back(x - base.point(p[0], p[1], p[2]));
          }
          quads->InsertNextCell(4, ids);
          const auto cell = flow::faceCell(b, fb.face, a, c, 1);
          const long m = b.index(cell[0], cell[1], cell[2]);
          const auto& W = b.W.v;
          cp.push_back((W[4][m] - inf.p) / 0.5);
          const double speed = std::sqrt(W[1][m] * W[1][m] + W[2][m] * W[2][m] + W[3][m] * W[3][m]);
          mach.push_back(speed / std::sqrt(inf.gamma * W[4][m] / W[0][m]));
        }
  }
  auto wall = vtkSmartPointer<vtkPolyData>::New();
  wall->SetPoints(points);
  wall->SetPolys(quads);
  auto cp_array = array("Cp", 1, vtkIdType(cp.size()));
  auto mach_array = array("Mach", 1, vtkIdType(mach.size()));
  for (std::size_t n = 0; n < cp.size(); ++n) {
    cp_array->SetValue(vtkIdType(n), cp[n]);
    mach_array->SetValue(vtkIdType(n), mach[n]);
  }
  wall->GetCellData()->AddArray(cp_array);
  wall->GetCellData()->AddArray(mach_array);
  wall->GetCellData()->SetActiveScalars("Cp");
  auto d = array("displacement", 3, vtkIdType(displacement.size()));
  for (std::size_t n = 0; n < displacement.size(); ++n)
    d->SetTuple3(vtkIdType(n), displacement[n].x(), displacement[n].y(), displacement[n].z());
  wall->GetPointData()->AddArray(d);
  return wall;
}

}  // namespace

void attachFrame(vtkDataObject* data, const FrameInfo& info) {
  vtkNew<vtkFieldData> field;
  vtkNew<vtkStringArray> name;
  name->SetName("case");
  name->InsertNextValue(info.case_name);
  field->AddArray(name);
  const std::pair<const char*, double> values[] = {
      {"step", double(info.step)}, {"t [c/V]", info.t},
      {"t [s]", info.t_s},         {"CL", info.cl},
      {"chord [m]", info.chord_m}, {"section_2d", info.section_2d},
      {"moving", info.moving}};
  for (const auto& [key, value] : values) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(key);
    a->InsertNextValue(value);
    field->AddArray(a);
  }
  data->SetFieldData(field);
}

FrameInfo frameOf(vtkDataObject* data, const std::string& source) {
  vtkFieldData* field = data ? data->GetFieldData() : nullptr;
  auto number = [&](const char* key) {
    vtkDataArray* a = field ? field->GetArray(key) : nullptr;
    if (!a || a->GetNumberOfTuples() < 1)
      throw Error(
          fmt::format("{}: expected the field-data array '{}' of a gustwb field output, "
                      "found none",
                      source, key));
    return a->GetTuple1(0);
  };
  FrameInfo info;
  auto* name = field ? vtkStringArray::SafeDownCast(field->GetAbstractArray("case")) : nullptr;
  info.case_name = name && name->GetNumberOfValues() > 0 ? name->GetValue(0) : std::string();
  info.step = static_cast<long long>(std::llround(number("step")));
  info.t = number("t [c/V]");
  info.t_s = number("t [s]");
  info.cl = number("CL");
  info.chord_m = number("chord [m]");
  info.section_2d = number("section_2d") != 0.0;
  if (vtkDataArray* moving = field->GetArray("moving"); moving && moving->GetNumberOfTuples() > 0)
    info.moving = moving->GetTuple1(0) != 0.0;
  return info;
}

FieldSnapshot readSnapshot(const std::filesystem::path& fields, const std::string& wall_file) {
  FieldSnapshot snapshot;
  const auto wall_path = fields / wall_file;
  vtkNew<vtkXMLPolyDataReader> wall;
  wall->SetFileName(wall_path.c_str());
  wall->Update();
  if (wall->GetOutput()->GetNumberOfCells() == 0)
    throw Error(fmt::format("{}: expected a wall surface, found none (an incomplete file?)",
                            wall_path.string()));
  snapshot.wall = wall->GetOutput();
  snapshot.info = frameOf(snapshot.wall, wall_path.string());
  const auto volume_path = fields / fmt::format("volume_{:06d}.vtm", snapshot.info.step);
  snapshot.volume = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  if (std::filesystem::exists(volume_path)) {
    vtkNew<vtkXMLMultiBlockDataReader> volume;
    volume->SetFileName(volume_path.c_str());
    volume->Update();
    snapshot.volume = vtkMultiBlockDataSet::SafeDownCast(volume->GetOutput());
  }
  if ((!snapshot.volume || snapshot.volume->GetNumberOfBlocks() == 0) && snapshot.info.section_2d)
    throw Error(fmt::format("{}: expected the volume of step {} of a section, found none",
                            volume_path.string(), snapshot.info.step));
  return snapshot;
}

FieldSnapshot takeSnapshot(const CfdModel& model, const FrameInfo& info) {
  FieldSnapshot s;
  s.info = info;
  // A section: every block one cell thick (an extrusion; gustwb's sections lie in x-z).
  s.info.section_2d = true;
  for (const auto& b : model.solver().blocks())
    s.info.section_2d = s.info.section_2d && (b.thin[0] || b.thin[1] || b.thin[2]);
  s.volume = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  const auto& blocks = model.solver().blocks();
  s.volume->SetNumberOfBlocks(unsigned(blocks.size()));
  for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
    s.volume->SetBlock(unsigned(bi), volumeBlock(model, bi));
    s.volume->GetMetaData(unsigned(bi))
        ->Set(vtkCompositeDataSet::NAME(),
              blocks[bi].name.empty() ? fmt::format("block{}", bi + 1) : blocks[bi].name);
  }
  s.wall = wallSurface(model);
  attachFrame(s.volume, s.info);
  attachFrame(s.wall, s.info);
  return s;
}

}  // namespace gustwb::render
