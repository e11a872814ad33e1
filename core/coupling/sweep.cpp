#include "coupling/sweep.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "dynamics/history_damping.hpp"
#include "io/history_table.hpp"
#include "io/run_directory.hpp"

namespace gustwb {

std::string sweepCaseName(std::size_t k, std::size_t n) {
  const int digits = int(std::to_string(n).size());
  return fmt::format("case_{:0{}d}", k + 1, digits);
}

SweepRow summarizeSweepCase(const SweepSettings& sweep, double value,
                            const std::filesystem::path& case_dir) {
  const io::HistoryTable table = io::HistoryTable::read(case_dir / kHistoryFile);
  const auto t = table.column("t [c/V]");
  const auto y = table.column(sweep.monitor);
  SweepRow row;
  row.value = value;
  for (std::size_t k = 0; k < y.size(); ++k)
    if (std::abs(y[k]) > row.peak) {
      row.peak = std::abs(y[k]);
      row.peak_signed = y[k];
      row.peak_time = t[k];
    }
  if (!sweep.damping_column.empty()) {
    const auto d =
        dynamics::historyDamping(table, sweep.damping_column, sweep.damping_from, std::nullopt);
    double largest = 0.0;
    for (const auto& m : d.fit.modes)
      if (m.frequency > 0.0) largest = std::max(largest, m.amplitude);
    const dynamics::PencilMode* least = nullptr;
    for (const auto& m : d.fit.modes)
      if (m.frequency > 0.0 && m.amplitude >= 1e-3 * largest &&
          (!least || m.damping < least->damping))
        least = &m;
    if (least) {
      row.has_damping = true;
      row.frequency_hz = least->frequency;
      row.reduced_frequency = least->frequency * d.seconds_per_cv;
      row.damping = least->damping;
      row.residual = d.fit.residual;
    }
  }
  return row;
}

std::optional<DampingCrossing> zeroDampingCrossing(const std::vector<SweepRow>& rows) {
  for (std::size_t k = 0; k + 1 < rows.size(); ++k) {
    const SweepRow &a = rows[k], &b = rows[k + 1];
    if (!a.has_damping || !b.has_damping || !(a.damping > 0.0) || !(b.damping <= 0.0)) continue;
    const double s = a.damping / (a.damping - b.damping);
    return DampingCrossing{a.value + s * (b.value - a.value),
                           a.frequency_hz + s * (b.frequency_hz - a.frequency_hz), k};
  }
  return std::nullopt;
}

std::string sweepTable(const SweepSettings& sweep, const std::vector<SweepRow>& rows) {
  std::string out = "case," + sweep.key;
  for (const auto& d : sweep.also) out += "," + d.key;
  out += fmt::format(",peak |{}|,{} at peak,t at peak [c/V]", sweep.monitor, sweep.monitor);
  if (!sweep.damping_column.empty())
    out +=
        fmt::format(",frequency of {} [Hz],f c/V,damping ratio,fit residual", sweep.damping_column);
  out += ",critical\n";
  // The envelope's critical case: the largest peak of each combination of sweep.also.
  std::vector<bool> critical(rows.size(), false);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    bool largest = true;
    for (std::size_t j = 0; j < rows.size() && largest; ++j)
      if (rows[j].also == rows[k].also &&
          (rows[j].peak > rows[k].peak || (rows[j].peak == rows[k].peak && j < k)))
        largest = false;
    critical[k] = largest;
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const SweepRow& r = rows[k];
    out += fmt::format("{},{:.9g}", sweepCaseName(k, rows.size()), r.value);
    for (const auto& v : r.also) out += "," + v;
    out += fmt::format(",{:.9g},{:.9g},{:.9g}", r.peak, r.peak_signed, r.peak_time);
    if (!sweep.damping_column.empty()) {
      if (r.has_damping)
        out += fmt::format(",{:.9g},{:.9g},{:.9g},{:.3e}", r.frequency_hz, r.reduced_frequency,
                           r.damping, r.residual);
      else
        out += ",,,,";
    }
    out += critical[k] ? ",yes\n" : ",\n";
  }
  return out;
}

}  // namespace gustwb
