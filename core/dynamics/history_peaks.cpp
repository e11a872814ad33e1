#include "dynamics/history_peaks.hpp"

#include <fmt/format.h>

#include "gustwb/error.hpp"

namespace gustwb::dynamics {

namespace {
constexpr const char* kTimeConvective = "t [c/V]";
}

std::vector<ColumnPeak> historyPeaks(const io::HistoryTable& table) {
  if (!table.has(kTimeConvective))
    throw Error(fmt::format("{}: a history needs a '{}' column for the times of its peaks",
                            table.file().string(), kTimeConvective));
  if (table.rows() == 0)
    throw Error(fmt::format("{}: the history has no rows", table.file().string()));
  const auto t = table.column(kTimeConvective);
  std::vector<ColumnPeak> peaks;
  for (const std::string& name : table.columns()) {
    if (name == "step" || name == kTimeConvective || name == "t [s]") continue;
    const auto v = table.column(name);
    ColumnPeak p;
    p.column = name;
    p.max = p.min = v[0];
    p.t_max = p.t_min = t[0];
    for (std::size_t r = 1; r < v.size(); ++r) {
      if (v[r] > p.max) {
        p.max = v[r];
        p.t_max = t[r];
      }
      if (v[r] < p.min) {
        p.min = v[r];
        p.t_min = t[r];
      }
    }
    peaks.push_back(p);
  }
  return peaks;
}

}  // namespace gustwb::dynamics
