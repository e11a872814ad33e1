#include "render/field_snapshot.hpp"

#include <algorithm>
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
#include "parallel/block_threads.hpp"
#include "parallel/ranks.hpp"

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

// The numbers of one wall face in wallFaces: its 4 corners [c], their 4 displacements [c], Cp,
// Mach.
constexpr std::size_t kWallFaceValues = 4 * 3 + 4 * 3 + 2;

// Block bi's wall faces (the same on every rank: its boundaries).
std::size_t wallFaceCount(const CfdModel& model, std::size_t bi) {
  std::size_t n = 0;
  for (const flow::FaceBoundary& fb : model.solver().boundaries().faces()[bi])
    n += std::size_t(std::count(fb.kind.begin(), fb.kind.end(), flow::BoundaryKind::SlipWall));
  return n;
}

// Block bi's wall faces, kWallFaceValues each: what wallSurface draws, from the block's owner.
std::vector<double> wallFaces(const CfdModel& model, std::size_t bi) {
  const flow::FlowBlock& b = model.solver().blocks()[bi];
  const flow::Freestream& inf = model.solver().freestream();
  const mesh::StructuredBlock& base = model.undeformedGrid(bi);
  std::vector<double> out;
  for (const flow::FaceBoundary& fb : model.solver().boundaries().faces()[bi])
    for (long c = 0; c < fb.extent[1]; ++c)
      for (long a = 0; a < fb.extent[0]; ++a) {
        if (fb.kind[std::size_t(a + fb.extent[0] * c)] != flow::BoundaryKind::SlipWall) continue;
        const auto f = flow::faceIndex(b, fb.face, a, c);
        const int d = fb.face / 2;
        const std::array<int, 2> t{(d + 1) % 3, (d + 2) % 3};
        const int corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        std::array<Eigen::Vector3d, 4> x, displacement;
        for (int q = 0; q < 4; ++q) {
          std::array<std::size_t, 3> p = f;
          p[std::size_t(t[0])] += std::size_t(corner[q][0]);
          p[std::size_t(t[1])] += std::size_t(corner[q][1]);
          x[std::size_t(q)] = b.grid.point(p[0], p[1], p[2]);
          displacement[std::size_t(q)] = x[std::size_t(q)] - base.point(p[0], p[1], p[2]);
        }
        for (const auto* v : {&x, &displacement})
          for (const Eigen::Vector3d& e : *v) out.insert(out.end(), {e.x(), e.y(), e.z()});
        const auto cell = flow::faceCell(b, fb.face, a, c, 1);
        const long m = b.index(cell[0], cell[1], cell[2]);
        const auto& W = b.W.v;
        out.push_back((W[4][m] - inf.p) / 0.5);  // Cp, q_inf = 1/2 (nondimensional)
        const double speed = std::sqrt(W[1][m] * W[1][m] + W[2][m] * W[2][m] + W[3][m] * W[3][m]);
        out.push_back(speed / std::sqrt(inf.gamma * W[4][m] / W[0][m]));
      }
  return out;
}

// The wall faces as quads, block by block in block order (the same surface at any rank count):
// under mpirun each block's faces come from its owner to rank 0, which alone gets the surface
// (an empty one elsewhere).
vtkSmartPointer<vtkPolyData> wallSurface(const CfdModel& model) {
  const auto& blocks = model.solver().blocks();
  const parallel::BlockThreads& threads = model.solver().threads();
  std::vector<std::vector<double>> faces(blocks.size());
  for (std::size_t bi = 0; bi < blocks.size(); ++bi)
    if (threads.owns(bi)) faces[bi] = wallFaces(model, bi);
  if (threads.ranks().distributed()) {
    // Rank 0 sizes the others' blocks by their wall faces, known on every rank.
    if (threads.ranks().rank() == 0)
      for (std::size_t bi = 0; bi < blocks.size(); ++bi)
        if (!threads.owns(bi)) faces[bi].resize(kWallFaceValues * wallFaceCount(model, bi));
    threads.ranks().gatherBlocks(threads.owner(), faces);
  }
  auto wall = vtkSmartPointer<vtkPolyData>::New();
  if (threads.ranks().rank() != 0) return wall;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> quads;
  std::size_t count = 0;
  for (const auto& f : faces) count += f.size() / kWallFaceValues;
  auto cp = array("Cp", 1, vtkIdType(count));
  auto mach = array("Mach", 1, vtkIdType(count));
  auto displacement = array("displacement", 3, vtkIdType(4 * count));
  vtkIdType n = 0;
  for (const auto& f : faces)
    for (std::size_t at = 0; at < f.size(); at += kWallFaceValues, ++n) {
      const double* v = f.data() + at;
      vtkIdType ids[4];
      for (int q = 0; q < 4; ++q) {
        ids[q] = points->InsertNextPoint(v[3 * q], v[3 * q + 1], v[3 * q + 2]);
        displacement->SetTuple3(ids[q], v[12 + 3 * q], v[13 + 3 * q], v[14 + 3 * q]);
      }
      quads->InsertNextCell(4, ids);
      cp->SetValue(n, v[24]);
      mach->SetValue(n, v[25]);
    }
  wall->SetPoints(points);
  wall->SetPolys(quads);
  wall->GetCellData()->AddArray(cp);
  wall->GetCellData()->AddArray(mach);
  wall->GetCellData()->SetActiveScalars("Cp");
  wall->GetPointData()->AddArray(displacement);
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

vtkSmartPointer<vtkMultiBlockDataSet> readVolume(const std::filesystem::path& fields,
                                                 long long step) {
  const auto volume_path = fields / fmt::format("volume_{:06d}.vtm", step);
  if (!std::filesystem::exists(volume_path)) return vtkSmartPointer<vtkMultiBlockDataSet>::New();
  vtkNew<vtkXMLMultiBlockDataReader> volume;
  volume->SetFileName(volume_path.c_str());
  volume->Update();
  vtkSmartPointer<vtkMultiBlockDataSet> out =
      vtkMultiBlockDataSet::SafeDownCast(volume->GetOutput());
  return out ? out : vtkSmartPointer<vtkMultiBlockDataSet>::New();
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
  snapshot.volume = readVolume(fields, snapshot.info.step);
  if (snapshot.volume->GetNumberOfBlocks() == 0 && snapshot.info.section_2d)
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
    if (model.solver().threads().owns(bi)) s.volume->SetBlock(unsigned(bi), volumeBlock(model, bi));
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
