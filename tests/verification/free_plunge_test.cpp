// Direct coupling against the quasi-steady model (Eqs. 7-8) on a free-plunging NACA 0012 at
// M 0.5 with the SST's mass ratio, in a harmonic gust: as the reduced frequency goes to zero the
// lift lag the quasi-steady model leaves out (Sears's function for the gust, Theodorsen's for the
// plunge) vanishes, so the load-factor amplitudes must approach each other. Run the way a user
// runs it: one workflow with compare_with, through runWorkflow, read back from the history files.
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "coupling/coupled_run.hpp"
#include "flow/steady_solver.hpp"
#include "mesh/naca_c_grid.hpp"
#include "support/naca0012_case.hpp"
#include "support/test_support.hpp"

namespace gustwb {
namespace {

constexpr const char* kGrid =
    "{generator: naca_c_grid, points_around: 65, points_normal: 17, points_wake: 11, "
    "far_field_chords: 20, wall_spacing_chords: 0.004}";

// The lift slope of the same solver on the same grid [1/rad], for the quasi-steady model.
double liftSlope() {
  mesh::NacaCGridSettings n;
  n.points_around = 65;
  n.points_normal = 17;
  n.points_wake = 11;
  n.far_field = 20.0;
  n.wall_spacing = 0.004;
  const double alpha = 0.01;
  auto solver_ptr = test::generatedNaca(n, 0.5, alpha);
  flow::FlowSolver& solver = *solver_ptr;
  flow::SteadySettings s;
  s.iterations = 2000;
  s.residual_drop = 8;
  s.multigrid_levels = 3;
  solver.solveSteady(s);
  return flow::wallCoefficients(solver.blocks(), solver.boundaries(), solver.freestream(), alpha,
                                1.0, {0.25, 0.0, 0.0})
             .cl /
         alpha;
}

std::vector<double> column(const std::filesystem::path& file, const std::string& name) {
  std::ifstream in(file);
  std::string line, cell;
  std::getline(in, line);
  std::stringstream header(line);
  int index = -1;
  for (int k = 0; std::getline(header, cell, ','); ++k)
    if (cell == name) index = k;
  EXPECT_GE(index, 0) << name << " not in " << file;
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    for (int k = 0; std::getline(row, cell, ','); ++k)
      if (k == index) out.push_back(std::stod(cell));
  }
  return out;
}

// The largest |dn| over the second half of the run, direct coupling and quasi-steady.
std::pair<double, double> amplitudes(double k, double cl_alpha) {
  test::TempDir dir;
  const double period = 2.0 * M_PI / k;  // [c/V]
  const int steps = 160;                 // two periods, 80 steps each
  const double dt = 2.0 * period / steps;
  const auto file = dir.path() / "free_plunge.yaml";
  std::ofstream(file) << fmt::format(
      "case: free_plunge\n"
      "reference: {{mach: 0.5, altitude_m: 9000, alpha_deg: 0, chord_m: 2.754, area_m2: 10.12, "
      "moment_point_m: [0.6885, 0, 0]}}\n"
      "aerodynamics: {{model: cfd, grid: {}, steady_iterations: 2000, residual_drop: 8, "
      "multigrid_levels: 3}}\n"
      "compare_with: {{model: quasi_steady, cl_alpha_per_rad: {}, cl_0: 0}}\n"
      "structure: {{plugin: rigid_plunge, mass_kg: 1950}}\n"
      "gust: {{plugin: harmonic, amplitude_m_s: 1.0, reduced_frequency: {}}}\n"
      "time: {{dt: {}, steps: {}, subiterations: 3}}\n",
      kGrid, cl_alpha, k, dt, steps);
  const Workflow wf = loadWorkflow(file, test::registry());
  CaseModels models = buildModels(wf, test::registry(), test::quietContext().log, dir.path());
  runWorkflow(wf, models, dir.path(), test::quietContext().log);
  runWorkflow(wf, models, *models.comparisons.at(0), "quasi_steady", dir.path(),
              test::quietContext().log);
  auto peak = [&](const std::string& name) {
    const auto dn = column(dir.path() / name, "dn [g]");
    double m = 0.0;
    for (std::size_t n = dn.size() / 2; n < dn.size(); ++n) m = std::max(m, std::abs(dn[n]));
    return m;
  };
  return {peak("history.csv"), peak("history_quasi_steady.csv")};
}

TEST(FreePlunge, DirectCouplingApproachesTheQuasiSteadyModelAsTheReducedFrequencyFalls) {
  const double cl_alpha = liftSlope();
  const auto [cfd_high, qs_high] = amplitudes(0.2, cl_alpha);
  const auto [cfd_low, qs_low] = amplitudes(0.05, cl_alpha);
  const double gap_high = std::abs(cfd_high / qs_high - 1.0);
  const double gap_low = std::abs(cfd_low / qs_low - 1.0);
  RecordProperty("cl_alpha", fmt::format("{:.4f}", cl_alpha));
  RecordProperty("gap_k0.2", fmt::format("{:.4f}", gap_high));
  RecordProperty("gap_k0.05", fmt::format("{:.4f}", gap_low));
  // Measured: 15.3 % apart at k = 0.2, 3.65 % at k = 0.05. The quasi-steady model leaves out
  // the lift's lag, which for a gust of k = omega c / V = 0.05 is Sears's |S| at the semichord
  // frequency 0.025, about 0.93 (1 / sqrt(1 + 2 pi k) fits it there): the gap must fall below
  // those 7 %, and to less than a third of the gap at k = 0.2.
  EXPECT_GT(qs_low, 0.0);
  EXPECT_LT(gap_low, 0.07);
  EXPECT_LT(gap_low, gap_high / 3.0);
}

}  // namespace
}  // namespace gustwb
