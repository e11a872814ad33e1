#include "coupling/gust_in_time.hpp"

#include <cmath>

#include <fmt/format.h>

namespace gustwb {

void checkGustInTime(const GustExtent& gust, const std::string& gust_name, const Workflow& wf,
                     const std::shared_ptr<spdlog::logger>& log) {
  const double dt = wf.time.dt;  // [c/V]
  if (wf.time.steps <= 0 || !(dt > 0.0)) return;
  const double t_end = double(wf.time.steps) * dt;  // [c/V]
  if (gust.s_begin >= t_end)
    log->warn(
        "the gust '{}' begins at s = {:.4g} c, after the run's last step (t = {:.4g} c/V): the "
        "run never meets it (raise time.steps to at least {})",
        gust_name, gust.s_begin, t_end, std::ceil(gust.s_end < 1e300 ? gust.s_end / dt : 0.0));
  // The shortest rise and fall the gust has (a pulse, a wavelength), or its whole length.
  const double length = gust.resolvedLength();  // [c]
  if (!(length > 0.0)) return;
  const bool whole = !(gust.feature_length > 0.0);
  const double steps = length / dt;
  const std::string what =
      whole ? fmt::format(
                  "the gust '{}' ({:.4g} c long, s = {:.4g} to {:.4g} c) is crossed in {:.3g} "
                  "steps of dt = {:.4g} c/V",
                  gust_name, length, gust.s_begin, gust.s_end, steps, dt)
            : fmt::format(
                  "the gust '{}' rises and falls over {:.4g} c (a pulse or its shortest "
                  "wavelength), crossed in {:.3g} steps of dt = {:.4g} c/V",
                  gust_name, length, steps, dt);
  if (steps < kGustStepsRefused)
    wf.time_params.fail("dt", what +
                                  ": too few to see it (its peak falls between steps); give "
                                  "dt <= " +
                                  fmt::format("{:.4g}", length / kGustStepsWarned) +
                                  " c/V for 20 steps across it");
  if (steps < kGustStepsWarned)
    log->warn("{}: its peak is underestimated; dt <= {:.4g} c/V gives 20 steps across it", what,
              length / kGustStepsWarned);
}

}  // namespace gustwb
