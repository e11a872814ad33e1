// The cost of the parts of a quasi-steady time step: a batched gust evaluation, one Eq. 6
// subiteration, and a whole coupled step of the SST 1-cos workflow (p = 3).
#include <benchmark/benchmark.h>

#include "coupling/coupled_run.hpp"
#include "coupling/time_loop.hpp"
#include "support/test_support.hpp"

namespace gustwb {
namespace {

void BM_GustBatch(benchmark::State& state) {
  const PluginEntry& e = test::registry().find(PluginKind::Gust, "one_minus_cosine");
  Diagnostics d;
  const auto ex = test::example(PluginKind::Gust, "one_minus_cosine");
  auto gust = test::registry().create<GustProfile>(e, test::validate(e, ex.section, ex.dir, d),
                                                   test::quietContext());
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  std::vector<double> s(n), y(n, 0.0), u(n), v(n), w(n);
  for (std::size_t k = 0; k < n; ++k) s[k] = 30.0 * double(k) / double(n);
  for (auto _ : state) {
    gust->velocity(GustQuery{s, y, 0.0}, GustVelocity{u, v, w});
    benchmark::DoNotOptimize(w.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_GustBatch)->Arg(257)->Arg(65536);

void BM_CoupledStepQuasiSteady(benchmark::State& state) {
  Workflow wf =
      loadWorkflow(std::string(GUSTWB_SOURCE_DIR) + "/workflows/sst_quasi_steady_1mcos_pitch.yaml",
                   test::registry());
  CaseModels m = buildModels(wf, test::registry(), test::quietContext().log);
  const auto modes = m.structure->modes();
  m.aerodynamics->bind(*m.structure, modes, *m.gust);
  std::vector<ModeCoefficients> c;
  for (const auto& mode : modes) c.push_back({mode.generalized_mass, mode.omega, mode.zeta});
  ModalIntegrator integrator(c, wf.time.phi, wf.time.dt * wf.reference.timeScale());
  CoupledTimeLoop loop(*m.aerodynamics, integrator, wf.time);
  loop.initialize();
  for (auto _ : state) loop.step();
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CoupledStepQuasiSteady);

}  // namespace
}  // namespace gustwb
