// Modes from the structures team: a Nastran SOL 103 (normal modes) result in ASCII.
//
//   punch file (DISPLACEMENT(PUNCH) or VECTOR(PUNCH)): 72 columns of data a line (a record
//     number in 73-80, ignored); a mode starts at "$EIGENVALUE = lambda MODE = k" under "$"
//     header lines, then each grid has a line "ID G T1 T2 T3" and a line "-CONT- R1 R2 R3".
//     lambda = omega^2 [rad^2/s^2]: the model's time unit must be the second.
//   bulk data: the GRID cards, small field (8-column fields), large field (GRID*, 16-column
//     fields and a continuation) or free field (commas), Nastran's reals included ("1.5-3" is
//     1.5e-3). A grid in another coordinate system (CP or CD not 0) is refused: the shapes must
//     be in the basic system, which must be the body frame (x aft, y to port, z up) but for a
//     shift and the length unit.
//   f06 print file (optional): the REAL EIGENVALUES table, for the mass-normalisation check:
//     each mode's eigenvalue must be the punch file's, and its generalized mass is taken from
//     it (1 for Nastran's default NORM = MASS); without it the shapes are taken as
//     mass-normalised, and the log says so.
//
// Units: the model's length unit L [m per model length] and mass unit m_u [kg per model mass];
// shapes become [m per unit q] (times L), points [m] (times L, plus the shift), generalized
// masses [kg m^2] (times m_u L^2). Rotations are not read: the modal plugin takes them from the
// spline's slope of w, as for every mode file. Scalar points (type S) are skipped, and so are
// rigid-body modes (below kRigidBelowHz), each named in the notes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mode_file.hpp"

namespace gustwb::modal {

// Modes below this frequency are the model's rigid-body modes (a free-free model's six, with
// their numerical error) and are left out, each named in the notes [Hz].
inline constexpr double kRigidBelowHz = 0.01;
// The largest file read [bytes].
inline constexpr std::uintmax_t kMaxNastranBytes = std::uintmax_t(1) << 30;

struct NastranUnits {
  double length_m = 1.0;                              // [m] per model length unit
  double mass_kg = 1.0;                               // [kg] per model mass unit
  Eigen::Vector3d shift_m = Eigen::Vector3d::Zero();  // body frame = basic * L + shift [m]
};

struct NastranText {
  std::string text;
  std::string label;  // the file's name, for messages
};

struct NastranModes {
  ModeFile modes;
  std::vector<std::string> notes;  // what the log should say (no f06, modes not mass-normalised)
};

// Throws gustwb::Error "file:line: error: ..." on malformed input.
NastranModes parseNastranModes(const NastranText& punch, const NastranText& bulk,
                               const std::optional<NastranText>& f06, const NastranUnits& units,
                               double damping_ratio);
NastranModes readNastranModes(const std::filesystem::path& punch, const std::filesystem::path& bulk,
                              const std::optional<std::filesystem::path>& f06,
                              const NastranUnits& units, double damping_ratio);

}  // namespace gustwb::modal
