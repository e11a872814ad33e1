// One workflow run, end to end: build the models, run the coupled time loop, write history.csv,
// and show progress.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <span>

#include <spdlog/logger.h>

#include "case/workflow.hpp"
#include "gustwb/aerodynamic_model.hpp"
#include "io/checkpoint.hpp"

namespace gustwb {

// The three models of a workflow, built from their validated parameters. Building them is part
// of checking a workflow: checks that span parameters are made by the constructors.
struct CaseModels {
  std::unique_ptr<GustProfile> gust;
  std::unique_ptr<StructuralModel> structure;
  std::unique_ptr<AerodynamicModel> aerodynamics;
  std::vector<std::unique_ptr<AerodynamicModel>> comparisons;  // compare_with's, in order
};

// output_dir: where the models may write (the run directory; empty when only checking).
CaseModels buildModels(const Workflow& workflow, const PluginRegistry& registry,
                       const std::shared_ptr<spdlog::logger>& log,
                       const std::filesystem::path& output_dir = {});

// The state at a field output (the cruise, every output.fields_every steps, the last step), for
// whoever writes fields and images (render/): the aerodynamic model holds the flow.
struct OutputFrame {
  long long step = 0;
  double t = 0.0;    // [c/V]
  double t_s = 0.0;  // [s]
  const AeroLoads* loads = nullptr;
  std::span<const double> q;  // the generalized coordinates, SI (the structure's units)
  const std::vector<Mode>* modes = nullptr;
  const AerodynamicModel* aerodynamics = nullptr;
};

// What a run does besides stepping: checkpoints, resuming, stopping cleanly, field output.
struct RunControl {
  const io::Checkpoint* resume = nullptr;   // continue from it instead of computing the cruise
  const std::atomic<bool>* stop = nullptr;  // set by a signal: finish the step, checkpoint, return
  std::uint64_t workflow_hash = 0;          // fnv1a of the resolved workflow, for checkpoints
  bool checkpoints = false;                 // write them (the main run; not a compare_with)
  std::function<void(const OutputFrame&)> on_fields;  // at every field output, when given
};

// The one section of the checkpoint of a cruise that a stop request ended (step 0): the
// aerodynamic model's state to continue it from (CruiseStopped, coupling/stop_request.hpp). The
// finished cruise's checkpoint, also step 0, replaces it.
inline constexpr const char* kUnfinishedCruiseSection = "unfinished cruise";

struct RunSummary {
  bool stopped = false;                   // by control.stop, after a checkpoint (in the cruise too)
  std::filesystem::path last_checkpoint;  // the newest one written ("" for none)
  long long steps = 0;
  double wall_seconds = 0.0;
  double peak_dn = 0.0;       // largest |dn| [g]
  double peak_dn_time = 0.0;  // when [c/V]
};

// Runs the case with models.aerodynamics into history.csv and subiterations.csv, or with
// another aerodynamic model into history_<suffix>.csv and subiterations_<suffix>.csv. With
// control.checkpoints, a checkpoint after the cruise, every output.checkpoint_every steps, at
// the end and when control.stop is set (then the run returns, stopped, after that step).
RunSummary runWorkflow(const Workflow& workflow, CaseModels& models,
                       const std::filesystem::path& run_dir,
                       const std::shared_ptr<spdlog::logger>& log);
RunSummary runWorkflow(const Workflow& workflow, CaseModels& models, AerodynamicModel& aero,
                       const std::string& suffix, const std::filesystem::path& run_dir,
                       const std::shared_ptr<spdlog::logger>& log, const RunControl& control = {});

}  // namespace gustwb
