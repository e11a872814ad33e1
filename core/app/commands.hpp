// The gustwb commands. Each returns the process exit status: 0 done, 1 bad input (nothing run),
// 2 stopped during the run (a numerical guard, or a write that failed).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "case/workflow.hpp"
#include "plugin/registry.hpp"

namespace gustwb::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;
inline constexpr int kExitStopped = 2;
// Stopped by a signal (SIGINT, SIGTERM, SIGHUP, SIGUSR1, SIGUSR2) after a checkpoint.
inline constexpr int kExitSignal = 3;
inline constexpr int kExitWriteFailed = 4;  // an output could not be written (a full disk)

struct RunOptions {
  std::filesystem::path workflow;
  std::optional<std::filesystem::path> output;  // default: runs/<case>/ in the current folder
  bool force = false;
  std::optional<std::filesystem::path> resume;  // continue this run directory's run
  std::vector<std::string> overrides;           // --set PATH=VALUE, each
  bool sweep_case = false;  // one case of a sweep: its sweep section is not run again
};

struct RenderOptions {
  std::filesystem::path run_dir;
  std::optional<std::string> camera;        // default: the run's output.camera
  std::optional<double> deformation_scale;  // default: the run's output.deformation_scale
  bool plots_only = false;                  // no images of the field outputs
};

struct DampingOptions {
  std::filesystem::path run_dir;
  std::string column;          // a history column, "q2 [-]"
  std::optional<double> from;  // window start [c/V]
  std::optional<double> to;    // window end [c/V]
  int order = 0;               // poles to fit (0: from the singular values)
};

int run(const RunOptions& options);
// A workflow's sweep (sweep_command.cpp): called by run() for a workflow with a sweep section.
int runSweep(const RunOptions& options, const Workflow& workflow, PluginRegistry& registry);
// The frequencies and damping ratios in a history column (damping_command.cpp).
struct OverlayOptions {
  std::vector<std::filesystem::path> run_dirs;
  std::vector<std::string> labels;  // one a run directory, or none (their case names)
  std::filesystem::path output;     // plots/ and peaks.csv
  std::string title;                // the plots' title (default: the one run's label, or "N runs")
  bool compared = false;            // each run's compare_with histories too
};

int damping(const DampingOptions& options);

int overlay(const OverlayOptions& options);
// The images and plots of a finished run again, from its files (no solver).
int render(const RenderOptions& options);
int check(const std::filesystem::path& workflow, const std::vector<std::string>& overrides = {});
int plugins(const std::string& kind, const std::string& name, const std::string& section = "");
// "gustwb 0.1.0 (build tag ..., plugin ABI 3)".
std::string versionText();

}  // namespace gustwb::app
