// What a sweep reports (case/workflow.hpp's SweepSettings): per case, the peak of each monitored
// history column and, with a damping column, the frequency and damping ratio of its least
// damped oscillating mode (the matrix pencil of the column after damping_from_chords; modes of
// less than damping_floor (1e-3) of the largest amplitude are the fit's noise and are passed
// over); over the cases, where that damping changes sign from stable to unstable (flutter), by
// linear interpolation between the two cases around it; with sweep.speed_index, each case's
// flutter speed index V / (b_s omega_alpha sqrt(mu)) and the crossing's.
#pragma once

#include <cstddef>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "case/workflow.hpp"

namespace gustwb {

struct SweepRow {
  std::vector<std::string> also;  // the values of sweep.also's keys for this case, in order
  double value = 0.0;             // the swept key's value
  bool refined = false;           // a golden-section case (not one of the scan's values)
  std::string case_name;          // its run directory in the sweep's (case_07)
  struct Peak {
    double value = 0.0;  // max |monitor| over the history
    double at = 0.0;     // the monitor there (signed)
    double time = 0.0;   // [c/V]
  };
  std::vector<Peak> peaks;  // one a monitor (SweepSettings::monitors), in order
  // The peak of monitor m (0: the first, which the confirmation follows).
  double peak(std::size_t m = 0) const { return m < peaks.size() ? peaks[m].value : 0.0; }
  bool has_damping = false;
  double frequency_hz = 0.0, reduced_frequency = 0.0, damping = 0.0, residual = 0.0;
  // sweep.speed_index: V / (b_s omega_alpha sqrt(mu)) [-], mu = m / (rho V_a) [-], omega_alpha
  // [rad/s] (the torsion mode's, from the case's modes.csv).
  bool has_speed_index = false;
  double speed_index = 0.0, mass_ratio = 0.0, omega_alpha = 0.0;
  // omega / omega_alpha of the least damped mode [-] (0 without both).
  double frequencyRatio() const {
    return has_damping && omega_alpha > 0.0 ? 2.0 * std::numbers::pi * frequency_hz / omega_alpha
                                            : 0.0;
  }
};

// The run directory of case k (0-based) of n: case_1 .. case_n, zero-padded to n's digits.
std::string sweepCaseName(std::size_t k, std::size_t n);

// Throws gustwb::Error naming the case's history for a missing column. reference: the case's
// flight condition (its density and speed), needed with sweep.speed_index.
SweepRow summarizeSweepCase(const SweepSettings& sweep, double value,
                            const std::filesystem::path& case_dir,
                            const ReferenceCondition* reference = nullptr);

// The circular frequency omega [rad/s] of mode q (1-based) in a run's modes.csv; throws
// gustwb::Error naming the file for a file, column or mode that is not there.
double modeOmega(const std::filesystem::path& modes_csv, long long q);

struct DampingCrossing {
  double value = 0.0;         // the swept key where the damping is zero
  double frequency_hz = 0.0;  // the mode's frequency there
  bool has_speed_index = false;
  double speed_index = 0.0, frequency_ratio = 0.0;  // there, with sweep.speed_index
  std::size_t before = 0;                           // the last stable case (0-based)
};
std::optional<DampingCrossing> zeroDampingCrossing(const std::vector<SweepRow>& rows);

// sweep.csv: a row a case, the header naming the key and the columns (a peak, its signed value
// and its time a monitor); the last, critical, marks the largest peak of each combination of
// sweep.also (the envelope's critical case): "yes" with one monitor, else the monitors it is
// critical for, joined by "; ".
std::string sweepTable(const SweepSettings& sweep, const std::vector<SweepRow>& rows);

}  // namespace gustwb
