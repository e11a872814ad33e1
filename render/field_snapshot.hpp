// The flow at one field output as VTK datasets, the same whether taken from the running solver
// or read back from the files of a finished run (so `gustwb render` draws what the run drew):
//
//   volume  a multiblock of structured grids, one a flow block: points [c]; cell data density
//           [rho_inf], velocity [V_inf], pressure [rho_inf V_inf^2], Cp, Mach; point data
//           grid_velocity [V_inf]
//   wall    the wall faces as quads: points [c] where the wall is now; cell data Cp, Mach;
//           point data displacement [c] from the undeformed (cruise) wall
//
// Both carry the frame as field data: case, step, t [c/V], t [s], CL, chord [m], section_2d,
// moving (absent from the files of runs before it: read as moving).
#pragma once

#include <filesystem>
#include <string>

#include <vtkMultiBlockDataSet.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

namespace gustwb {
class CfdModel;
}

namespace gustwb::render {

struct FrameInfo {
  std::string case_name;
  long long step = 0;
  double t = 0.0;           // [c/V]
  double t_s = 0.0;         // [s]
  double cl = 0.0;          // total lift coefficient
  double chord_m = 1.0;     // [m] per c
  bool section_2d = false;  // one cell thick in y: a section in the x-z plane
  bool moving = true;       // the grid moves or deforms (a fixed one has no deformation to show)
};

struct FieldSnapshot {
  FrameInfo info;
  vtkSmartPointer<vtkMultiBlockDataSet> volume;
  vtkSmartPointer<vtkPolyData> wall;
};

// The running solver's frame. Under mpirun (collective: every rank calls it at the same output)
// the volume holds this rank's blocks (the others' are null) and the wall is rank 0's alone,
// gathered from the blocks' owners (empty elsewhere).
FieldSnapshot takeSnapshot(const CfdModel& model, const FrameInfo& info);
// The volume_<step>.vtm of a fields/ folder (an empty multiblock when there is none).
vtkSmartPointer<vtkMultiBlockDataSet> readVolume(const std::filesystem::path& fields,
                                                 long long step);
// A field output read back from a run's fields/ folder: the wall file wall_<step>.vtp there and
// the volume_<step>.vtm of its step (none for a 3D frame without one; a section needs it).
// Throws gustwb::Error naming the file when either is missing or empty.
FieldSnapshot readSnapshot(const std::filesystem::path& fields, const std::string& wall_file);

// The frame stored in a dataset's field data (by takeSnapshot); throws gustwb::Error naming
// `source` when it has none.
FrameInfo frameOf(vtkDataObject* data, const std::string& source);
void attachFrame(vtkDataObject* data, const FrameInfo& info);

}  // namespace gustwb::render
