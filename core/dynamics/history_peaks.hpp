// The extremes of a run's history, column by column: what a loads engineer reads off a gust
// response first (the peak dn, plunge, pitch and root bending moment, and when they occur).
// Time is the history's t [c/V]; every other column but the step and the times gets a row.
#pragma once

#include <string>
#include <vector>

#include "io/history_table.hpp"

namespace gustwb::dynamics {

struct ColumnPeak {
  std::string column;               // "dn [g]", with its units
  double max = 0.0, t_max = 0.0;    // the largest value and its first time [c/V]
  double min = 0.0, t_min = 0.0;    // the smallest value and its first time [c/V]
};

// One peak a column, in the history's column order. Throws gustwb::Error naming the file when
// it has no t [c/V] column or no rows.
std::vector<ColumnPeak> historyPeaks(const io::HistoryTable& table);

}  // namespace gustwb::dynamics
