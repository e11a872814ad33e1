// gustwb overlay RUN_DIR RUN_DIR ... --output DIR [--label NAME ...] [--title T] [--compared]:
// several runs' histories in one set of plots and one table of peaks, for the comparisons a
// gust study is made of (rigid against flexible, with and without pitch: the paper's Figs. 7-9).
//
//   DIR/plots/<quantity>.png   every quantity of any of the histories, one series a run
//                              (render/history_plots.hpp), against t [s] and t [c/V]
//   DIR/peaks.csv              run, column, max, t_max [c/V], min, t_min [c/V], one row a
//                              column of each history (dynamics/history_peaks.hpp)
//
// A run is labelled by its case name (its workflow.resolved.yaml) unless --label names it;
// --compared adds each run's compare_with histories (history_<model>.csv), labelled
// "<label>: <model>". The standard output lists the peaks of the loads a gust study reports.
#include <fstream>
#include <iostream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "app/commands.hpp"
#include "dynamics/history_peaks.hpp"
#include "gustwb/error.hpp"
#include "io/atomic_file.hpp"
#include "io/run_directory.hpp"
#include "render/headless_display.hpp"
#include "render/history_plots.hpp"

namespace gustwb::app {

namespace {

// The case name a run directory's resolved workflow gives, or the directory's name.
std::string caseLabel(const std::filesystem::path& run_dir) {
  const auto resolved = run_dir / kResolvedWorkflowFile;
  if (std::filesystem::exists(resolved)) {
    try {
      const YAML::Node root = YAML::LoadFile(resolved.string());
      if (root["case"] && root["case"].IsScalar()) return root["case"].as<std::string>();
    } catch (const YAML::Exception&) {
      // a damaged resolved file names no case: the directory does
    }
  }
  return std::filesystem::absolute(run_dir).lexically_normal().filename().string();
}

// The quantities a gust study reports first, in this order, where a history has them.
constexpr const char* kReported[] = {"CL", "dn [g]", "z [c]", "theta [deg]", "root_bending [N m]"};

}  // namespace

int overlay(const OverlayOptions& options) {
  try {
    if (options.run_dirs.empty()) throw Error("gustwb overlay: no run directories given");
    if (!options.labels.empty() && options.labels.size() != options.run_dirs.size())
      throw Error(
          fmt::format("gustwb overlay: {} --label for {} run directories (give one for "
                      "each, in their order, or none)",
                      options.labels.size(), options.run_dirs.size()));
    std::vector<render::HistoryRun> runs;
    for (std::size_t r = 0; r < options.run_dirs.size(); ++r) {
      const auto& dir = options.run_dirs[r];
      if (!std::filesystem::exists(dir / kHistoryFile))
        throw Error(fmt::format("{}: not a gustwb run directory (it has no {})", dir.string(),
                                kHistoryFile));
      const std::string label = options.labels.empty() ? caseLabel(dir) : options.labels[r];
      if (!options.compared) {
        runs.push_back({dir / kHistoryFile, label});
        continue;
      }
      for (auto& h : render::findHistories(dir, label)) {
        if (h.label != label) h.label = label + ": " + h.label;
        runs.push_back(std::move(h));
      }
    }

    // The peaks, every run's every column, before any plot: the table needs no display.
    std::filesystem::create_directories(options.output);
    std::string csv = "run,column,max,t_max [c/V],min,t_min [c/V]\n";
    for (const auto& run : runs) {
      const auto peaks = dynamics::historyPeaks(io::HistoryTable::read(run.file));
      std::string line;
      for (const char* name : kReported)
        for (const auto& p : peaks)
          if (p.column == name)
            line += fmt::format("  {} {:.5g} at {:.4g} c/V ({:.5g} at {:.4g});", p.column, p.max,
                                p.t_max, p.min, p.t_min);
      std::cout << run.label << ":" << (line.empty() ? " no reported loads" : line) << "\n";
      for (const auto& p : peaks)
        csv += fmt::format("\"{}\",\"{}\",{:.10g},{:.10g},{:.10g},{:.10g}\n", run.label, p.column,
                           p.max, p.t_max, p.min, p.t_min);
    }
    io::writeFileAtomically(options.output / "peaks.csv", csv, "the table of peaks");
    std::cout << "wrote " << (options.output / "peaks.csv").string() << "\n";

    render::HeadlessDisplay display;
    if (!display.available()) {
      std::cerr << "gustwb overlay: no plots: " << display.reason() << "\n";
      return kExitOk;
    }
    // The default title: the one run's label, or how many runs there are.
    const std::string title = !options.title.empty() ? options.title
                              : options.run_dirs.size() == 1
                                  ? runs.front().label
                                  : fmt::format("{} runs", options.run_dirs.size());
    const auto written = render::writeHistoryPlots(runs, title, options.output / "plots");
    std::cout << fmt::format("drew {} plots into {}\n", written.size(),
                             (options.output / "plots").string());
    return kExitOk;
  } catch (const Error& e) {
    for (const auto& d : e.diagnostics()) std::cerr << d << "\n";
    return kExitBadInput;
  }
}

}  // namespace gustwb::app
