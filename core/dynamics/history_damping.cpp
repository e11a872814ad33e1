#include "dynamics/history_damping.hpp"

#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "gustwb/error.hpp"

namespace gustwb::dynamics {

ColumnDamping historyDamping(const io::HistoryTable& table, const std::string& column,
                             std::optional<double> from_cv, std::optional<double> to_cv,
                             int order) {
  const auto t_cv = table.column("t [c/V]");
  const auto t_s = table.column("t [s]");
  const auto y = table.column(column);
  std::vector<std::size_t> rows;
  for (std::size_t k = 0; k < table.rows(); ++k) {
    if (from_cv && t_cv[k] < *from_cv - 1e-12) continue;
    if (to_cv && t_cv[k] > *to_cv + 1e-12) continue;
    rows.push_back(k);
  }
  if (rows.size() < 8)
    throw Error(fmt::format("{}: {} rows of '{}' in the window; at least 8 are needed",
                            table.file().string(), rows.size(), column));
  ColumnDamping out;
  out.window = rows.size();
  out.t_first = t_s[rows.front()];
  out.t_last = t_s[rows.back()];
  const double dt = (out.t_last - out.t_first) / double(rows.size() - 1);
  for (std::size_t k = 1; k < rows.size(); ++k)
    if (rows[k] != rows[k - 1] + 1 || std::abs(t_s[rows[k]] - t_s[rows[k - 1]] - dt) > 1e-6 * dt)
      throw Error(
          fmt::format("{}: the rows are not evenly spaced in time near t = {} s (a "
                      "resumed run with another dt?)",
                      table.file().string(), t_s[rows[k]]));
  out.stride = (rows.size() + kPencilRows - 1) / kPencilRows;
  std::vector<double> taken;
  for (std::size_t k = 0; k < rows.size(); k += out.stride) taken.push_back(y[rows[k]]);
  out.rows = taken.size();
  out.dt = dt * double(out.stride);
  out.seconds_per_cv = (t_s.back() - t_s.front()) / (t_cv.back() - t_cv.front());
  out.fit = matrixPencil(taken, out.dt, order);
  return out;
}

}  // namespace gustwb::dynamics
