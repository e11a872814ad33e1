// A linear model's time loop against its own frequency response (dynamics/frequency_response):
// the SST in plunge and pitch (sst_quasi_steady_case.hpp) in a harmonic gust of 1 m/s at
// k = 0.05 for 60 periods, dt = 0.05 c/V (2513 steps a period), the steady state's |dn| over
// the last ten periods against |H_dn(omega)|.
#pragma once

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "case/workflow.hpp"
#include "coupling/coupled_run.hpp"
#include "dynamics/frequency_response.hpp"
#include "io/history_table.hpp"
#include "support/sst_quasi_steady_case.hpp"
#include "support/test_support.hpp"

namespace gustwb::test {

struct HarmonicPeaks {
  double time_domain = 0.0;       // [g]
  double frequency_domain = 0.0;  // [g]
};

// overrides: --set's of the case (the aerodynamic model, say).
inline HarmonicPeaks harmonicGustPeaks(const std::vector<std::string>& overrides) {
  TempDir dir;
  const double k = 0.05, dt = 0.05;
  const int steps = int(std::ceil(60.0 * 2.0 * std::numbers::pi / k / dt));
  const auto file = writeSstQuasiSteadyCase(
      dir.path(), kSstPlungePitch,
      fmt::format("{{plugin: harmonic, amplitude_m_s: 1.0, reduced_frequency: {}}}", k),
      fmt::format("{{dt: {}, steps: {}, subiterations: 3}}", dt, steps));
  const Workflow wf = loadWorkflow(file, registry(), overrides);
  CaseModels models = buildModels(wf, registry(), quietContext().log, dir.path());
  runWorkflow(wf, models, dir.path(), quietContext().log);
  const auto history = io::HistoryTable::read(dir.path() / "history.csv");
  const auto dn = history.column("dn [g]");
  const auto last_10 = std::size_t(10.0 * 2.0 * std::numbers::pi / k / dt);
  HarmonicPeaks peaks;
  for (std::size_t n = dn.size() - last_10; n < dn.size(); ++n)
    peaks.time_domain = std::max(peaks.time_domain, std::abs(dn[n]));
  const auto& linear = dynamic_cast<const dynamics::LinearAerodynamics&>(*models.aerodynamics);
  const ReferenceCondition& ref = wf.reference;
  const double omega = k * ref.velocity / ref.chord;
  peaks.frequency_domain =
      std::abs(dynamics::harmonicResponse(models.structure->modes(), linear.harmonicLoads(omega),
                                          ref.velocity, ref.g, 0, omega)
                   .dn);
  return peaks;
}

}  // namespace gustwb::test
