// The matrix pencil (matrix_pencil.hpp) of one column of a run's history: the rows of a window
// of time (t [c/V] from .. to), evenly spaced in t [s] (refused otherwise: a resumed run with
// another dt), at most kPencilRows of them (a longer window is taken every stride-th row; the
// result says so, and content above the new Nyquist frequency would alias).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "dynamics/matrix_pencil.hpp"
#include "io/history_table.hpp"

namespace gustwb::dynamics {

inline constexpr std::size_t kPencilRows = 1500;

struct ColumnDamping {
  PencilFit fit;                       // frequencies in Hz
  std::size_t rows = 0;                // rows fitted
  std::size_t window = 0;              // rows in the window
  std::size_t stride = 1;              // every stride-th row of the window
  double t_first = 0.0, t_last = 0.0;  // [s]
  double dt = 0.0;                     // between fitted rows [s]
  double seconds_per_cv = 0.0;         // c / V [s], for f c / V
};

// Throws gustwb::Error naming the file for a column it lacks, fewer than 8 rows in the window,
// or uneven rows.
ColumnDamping historyDamping(const io::HistoryTable& table, const std::string& column,
                             std::optional<double> from_cv, std::optional<double> to_cv,
                             int order = 0);

}  // namespace gustwb::dynamics
