// The quasi-steady model's frequency response (dynamics/frequency_response.hpp with
// QuasiSteady::linearize) against the closed form of Eq. 7: with plunge alone,
// M z'' = q S CL_alpha (w_g - z') / V, so for w_g = W e^{i omega t}
//
//   dn / W = i omega / (g (1 + i omega tau)),   tau = M V / (q S CL_alpha).
#include <gtest/gtest.h>

#include <complex>

#include "aero/quasi_steady.hpp"
#include "case/workflow.hpp"
#include "coupling/coupled_run.hpp"
#include "support/sst_quasi_steady_case.hpp"
#include "support/test_support.hpp"

namespace gustwb {
namespace {

TEST(FrequencyResponse, QuasiSteadyPlungeMatchesEq7InClosedForm) {
  test::TempDir dir;
  const auto file = test::writeSstQuasiSteadyCase(
      dir.path(), test::kSstPlunge, "{plugin: harmonic, amplitude_m_s: 1, reduced_frequency: 0.1}",
      "{dt: 0.1, steps: 10}");
  const Workflow wf = loadWorkflow(file, test::registry());
  CaseModels models = buildModels(wf, test::registry(), test::quietContext().log);
  const auto modes = models.structure->modes();
  models.aerodynamics->bind(*models.structure, modes, *models.gust);
  const auto& qs = dynamic_cast<const QuasiSteady&>(*models.aerodynamics);
  const dynamics::LinearLoads L = qs.linearize();
  const ReferenceCondition& ref = wf.reference;
  const double qS_cla = ref.dynamicPressure() * ref.area * 2.15;  // [N / rad]
  const double tau = 1950.0 * ref.velocity / qS_cla;              // [s]
  for (double omega : {0.01, 0.3, 1.0, 7.0, 60.0}) {
    const auto r = dynamics::harmonicResponse(modes, L, ref.velocity, ref.g, 0, omega);
    const std::complex<double> i_omega(0.0, omega);
    const std::complex<double> expected = i_omega / (ref.g * (1.0 + i_omega * tau));
    EXPECT_NEAR(std::abs(r.dn - expected), 0.0, 1e-12 * std::abs(expected)) << omega;
    // dCL = CL_alpha (w_g - z') / V = (M g / qS) dn.
    EXPECT_NEAR(std::abs(r.cl - 1950.0 * ref.g / (ref.dynamicPressure() * ref.area) * expected),
                0.0, 1e-12 * std::abs(r.cl))
        << omega;
  }
}

}  // namespace
}  // namespace gustwb
