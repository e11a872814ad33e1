// A request to stop a run cleanly (a signal to `gustwb run`, core/app/commands.cpp), for the
// parts of a run that can end early and be continued with `--resume`: the time loop after a step
// (coupling/coupled_run.cpp) and the flow solver's steady cruise after an iteration
// (aero/cfd_model.cpp), which no step boundary interrupts and which takes hours on a fine grid.
#pragma once

#include <atomic>
#include <stdexcept>
#include <string>

namespace gustwb {

// Whether the run in progress has been asked to stop: the flag runWorkflow holds for its
// duration (RunControl::stop); false outside a run or when it has none. This rank's view: a
// collective decision takes parallel::Ranks::any of it.
bool stopRequested();

// Makes `flag` the run's stop request until destroyed (then the one before is back).
class ScopedStopRequest {
 public:
  explicit ScopedStopRequest(const std::atomic<bool>* flag);
  ~ScopedStopRequest();
  ScopedStopRequest(const ScopedStopRequest&) = delete;
  ScopedStopRequest& operator=(const ScopedStopRequest&) = delete;

 private:
  const std::atomic<bool>* before_;
};

// Thrown from an aerodynamic model's initialize() when a stop request ended its cruise before it
// converged. state: the bytes to continue it from, which the model's restoreState() takes back
// (runWorkflow writes them as the run's checkpoint of an unfinished cruise); what(): how far the
// cruise got, for the log.
class CruiseStopped : public std::runtime_error {
 public:
  CruiseStopped(std::string state, const std::string& reached)
      : std::runtime_error(reached), state_(std::move(state)) {}
  const std::string& state() const { return state_; }

 private:
  std::string state_;
};

}  // namespace gustwb
