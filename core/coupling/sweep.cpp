#include "coupling/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "dynamics/history_damping.hpp"
#include "gustwb/error.hpp"
#include "io/history_table.hpp"
#include "io/run_directory.hpp"

namespace gustwb {

std::string sweepCaseName(std::size_t k, std::size_t n) {
  const int digits = int(std::to_string(n).size());
  return fmt::format("case_{:0{}d}", k + 1, digits);
}

double modeOmega(const std::filesystem::path& modes_csv, long long q) {
  std::ifstream in(modes_csv);
  if (!in) throw Error(modes_csv.string() + ": cannot read the modes (the case wrote none?)");
  const auto fields = [](const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
    return out;
  };
  std::string line;
  std::getline(in, line);
  const auto header = fields(line);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end())
      throw Error(modes_csv.string() + ":1: expected a column '" + name + "', found " + line);
    return std::size_t(it - header.begin());
  };
  const std::size_t iq = column("q"), iomega = column("omega_rad_s");
  for (int n = 2; std::getline(in, line); ++n) {
    const auto f = fields(line);
    if (f.size() <= std::max(iq, iomega)) continue;
    if (f[iq] == std::to_string(q)) {
      try {
        return std::stod(f[iomega]);
      } catch (const std::exception&) {
        throw Error(fmt::format("{}:{}: expected a number in omega_rad_s, found '{}'",
                                modes_csv.string(), n, f[iomega]));
      }
    }
  }
  throw Error(
      fmt::format("{}: no mode q = {} (sweep.speed_index.torsion_mode)", modes_csv.string(), q));
}

SweepRow summarizeSweepCase(const SweepSettings& sweep, double value,
                            const std::filesystem::path& case_dir,
                            const ReferenceCondition* reference) {
  const io::HistoryTable table = io::HistoryTable::read(case_dir / kHistoryFile);
  const auto t = table.column("t [c/V]");
  SweepRow row;
  row.value = value;
  for (const std::string& monitor : sweep.monitors) {
    const auto y = table.column(monitor);
    SweepRow::Peak& p = row.peaks.emplace_back();
    for (std::size_t k = 0; k < y.size(); ++k)
      if (std::abs(y[k]) > p.value) p = {std::abs(y[k]), y[k], t[k]};
  }
  if (!sweep.damping_column.empty()) {
    const auto d =
        dynamics::historyDamping(table, sweep.damping_column, sweep.damping_from, std::nullopt);
    double largest = 0.0;
    for (const auto& m : d.fit.modes)
      if (m.frequency > 0.0) largest = std::max(largest, m.amplitude);
    const dynamics::PencilMode* least = nullptr;
    for (const auto& m : d.fit.modes)
      if (m.frequency > 0.0 && m.amplitude >= sweep.damping_floor * largest &&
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
  if (sweep.speed_index.present && reference) {
    // The flutter speed index (Yates): V / (b_s omega_alpha sqrt(mu)), mu = m / (rho V_a).
    const auto& si = sweep.speed_index;
    row.has_speed_index = true;
    row.omega_alpha = modeOmega(case_dir / "modes.csv", si.torsion_mode);
    row.mass_ratio = si.panel_mass_kg / (reference->density * si.air_volume_m3);
    row.speed_index =
        reference->velocity / (si.semichord_m * row.omega_alpha * std::sqrt(row.mass_ratio));
  }
  return row;
}

std::optional<DampingCrossing> zeroDampingCrossing(const std::vector<SweepRow>& rows) {
  for (std::size_t k = 0; k + 1 < rows.size(); ++k) {
    const SweepRow &a = rows[k], &b = rows[k + 1];
    if (!a.has_damping || !b.has_damping || !(a.damping > 0.0) || !(b.damping <= 0.0)) continue;
    const double s = a.damping / (a.damping - b.damping);
    DampingCrossing c{a.value + s * (b.value - a.value),
                      a.frequency_hz + s * (b.frequency_hz - a.frequency_hz)};
    c.before = k;
    if (a.has_speed_index && b.has_speed_index) {
      c.has_speed_index = true;
      c.speed_index = a.speed_index + s * (b.speed_index - a.speed_index);
      c.frequency_ratio = a.frequencyRatio() + s * (b.frequencyRatio() - a.frequencyRatio());
    }
    return c;
  }
  return std::nullopt;
}

std::string sweepTable(const SweepSettings& sweep, const std::vector<SweepRow>& rows) {
  std::string out = "case," + sweep.key;
  for (const auto& d : sweep.also) out += "," + d.key;
  for (const std::string& m : sweep.monitors)
    out += fmt::format(",peak |{}|,{} at peak,t at peak [c/V]", m, m);
  if (!sweep.damping_column.empty())
    out +=
        fmt::format(",frequency of {} [Hz],f c/V,damping ratio,fit residual", sweep.damping_column);
  if (sweep.speed_index.present)
    out +=
        ",speed index V/(b_s omega_alpha sqrt(mu)),mass ratio mu,omega_alpha [rad/s],"
        "omega/omega_alpha";
  out += ",critical\n";
  // The envelope's critical cases: a monitor's largest peak in each combination of sweep.also.
  std::vector<std::vector<std::string>> critical(rows.size());
  for (std::size_t m = 0; m < sweep.monitors.size(); ++m)
    for (std::size_t k = 0; k < rows.size(); ++k) {
      bool largest = true;
      for (std::size_t j = 0; j < rows.size() && largest; ++j)
        if (rows[j].also == rows[k].also &&
            (rows[j].peak(m) > rows[k].peak(m) || (rows[j].peak(m) == rows[k].peak(m) && j < k)))
          largest = false;
      if (largest) critical[k].push_back(sweep.monitors[m]);
    }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const SweepRow& r = rows[k];
    out += fmt::format("{},{:.9g}", sweepCaseName(k, rows.size()), r.value);
    for (const auto& v : r.also) out += "," + v;
    for (const SweepRow::Peak& p : r.peaks)
      out += fmt::format(",{:.9g},{:.9g},{:.9g}", p.value, p.at, p.time);
    if (!sweep.damping_column.empty()) {
      if (r.has_damping)
        out += fmt::format(",{:.9g},{:.9g},{:.9g},{:.3e}", r.frequency_hz, r.reduced_frequency,
                           r.damping, r.residual);
      else
        out += ",,,,";
    }
    if (sweep.speed_index.present) {
      if (r.has_speed_index)
        out += fmt::format(",{:.9g},{:.9g},{:.9g},{:.9g}", r.speed_index, r.mass_ratio,
                           r.omega_alpha, r.frequencyRatio());
      else
        out += ",,,,";
    }
    if (critical[k].empty())
      out += ",\n";
    else if (sweep.monitors.size() == 1)
      out += ",yes\n";
    else
      out += fmt::format(",{}\n", fmt::join(critical[k], "; "));
  }
  return out;
}

}  // namespace gustwb
