#include "render/sweep_plots.hpp"

#include <algorithm>
#include <cctype>
#include <string>

#include "io/history_table.hpp"
#include "render/line_plot.hpp"

namespace gustwb::render {

namespace {

// A history column as a file name: "root_bending [N m]" -> "root_bending_N_m".
std::string fileName(const std::string& column) {
  std::string out;
  for (char ch : column) {
    const bool keep = std::isalnum(static_cast<unsigned char>(ch)) || ch == '-';
    if (keep)
      out += ch;
    else if (!out.empty() && out.back() != '_')
      out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out.empty() ? "monitor" : out;
}

}  // namespace

std::vector<std::filesystem::path> writeSweepPlots(const SweepSettings& sweep,
                                                   const std::vector<SweepRow>& rows,
                                                   const std::string& case_name,
                                                   const std::filesystem::path& folder,
                                                   const std::vector<SweepHistory>& critical) {
  std::vector<std::filesystem::path> written;
  std::filesystem::create_directories(folder);
  // By value: the refinement's cases come after the scan's in the table.
  std::vector<SweepRow> sorted = rows;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const SweepRow& a, const SweepRow& b) { return a.value < b.value; });
  // A series a combination of sweep.also's values (one, unnamed, without also).
  std::vector<std::vector<std::string>> combinations;
  for (const SweepRow& r : sorted)
    if (std::find(combinations.begin(), combinations.end(), r.also) == combinations.end())
      combinations.push_back(r.also);
  // The damping and frequency against the speed index with sweep.speed_index, else (and the
  // peaks always) against the swept key.
  const bool by_speed_index = sweep.speed_index.present;
  const auto plot = [&](const std::string& file, const std::string& y_label, auto value,
                        bool damping_only) {
    const bool x_index = damping_only && by_speed_index;
    LinePlot p;
    for (std::size_t c = 0; c < combinations.size(); ++c) {
      Series s;  // unnamed without also: no legend, the y axis names it
      s.colour = seriesColour(c);
      for (std::size_t d = 0; d < sweep.also.size() && d < combinations[c].size(); ++d)
        s.name += (d ? ", " : "") + sweep.also[d].key + " = " + combinations[c][d];
      for (const SweepRow& r : sorted)
        if (r.also == combinations[c] && (!damping_only || r.has_damping) &&
            (!x_index || r.has_speed_index)) {
          s.x.push_back(x_index ? r.speed_index : r.value);
          s.y.push_back(value(r));
        }
      if (!s.x.empty()) p.series.push_back(std::move(s));
    }
    if (p.series.empty()) return;
    p.title = case_name + ": sweep of " + sweep.key;
    p.x_label = x_index ? "speed index V / (b_s omega_alpha sqrt(mu)) [-]" : sweep.key;
    p.y_label = y_label;
    const auto png = folder / file;
    writeLinePlot(p, png);
    written.push_back(png);
  };
  // The first monitor's peaks in sweep_peak.png, each other's in sweep_peak_<column>.png.
  for (std::size_t m = 0; m < sweep.monitors.size(); ++m)
    plot(
        m == 0 ? "sweep_peak.png" : "sweep_peak_" + fileName(sweep.monitors[m]) + ".png",
        "peak |" + sweep.monitors[m] + "|", [m](const SweepRow& r) { return r.peak(m); }, false);
  if (!sweep.damping_column.empty()) {
    plot(
        "sweep_damping.png", "damping ratio of " + sweep.damping_column + " [-]",
        [](const SweepRow& r) { return r.damping; }, true);
    plot(
        "sweep_frequency.png", "frequency of " + sweep.damping_column + " [Hz]",
        [](const SweepRow& r) { return r.frequency_hz; }, true);
  }
  if (!critical.empty()) {
    LinePlot p;
    p.title = case_name + ": the critical cases";
    p.x_label = "t [c/V]";
    p.y_label = sweep.monitors.front();
    for (std::size_t k = 0; k < critical.size(); ++k) {
      const io::HistoryTable h = io::HistoryTable::read(critical[k].history);
      Series s;
      s.name = critical[k].label;
      s.colour = seriesColour(k);
      const auto t = h.column("t [c/V]"), y = h.column(sweep.monitors.front());
      s.x.assign(t.begin(), t.end());
      s.y.assign(y.begin(), y.end());
      p.series.push_back(std::move(s));
    }
    const auto png = folder / "sweep_critical.png";
    writeLinePlot(p, png);
    written.push_back(png);
  }
  return written;
}

}  // namespace gustwb::render
