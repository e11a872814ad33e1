// The time-accurate flow solver on a NACA 0012 (coarse C-grid, M 0.5 and the CT5 pitching case):
// the field-velocity gust against the equivalent grid motion, and the temporal order of BDF2 with
// converged subiterations.
#include <cmath>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "flow/multigrid.hpp"
#include "flow/unsteady_solver.hpp"
#include "mesh/mesh_motion.hpp"
#include "mesh/naca_c_grid.hpp"
#include "support/naca0012_case.hpp"
#include "support/pitching_case.hpp"
#include "support/test_support.hpp"

namespace gustwb::flow {
namespace {

constexpr int kLevels = 3;

std::unique_ptr<FlowSolver> steadyNaca(double mach, double alpha_rad, std::size_t around = 129,
                                       std::size_t normal = 33, std::size_t wake = 21) {
  mesh::NacaCGridSettings n;
  n.points_around = around;
  n.points_normal = normal;
  n.points_wake = wake;
  n.far_field = 20.0;
  n.wall_spacing = 0.004;
  auto solver = test::generatedNaca(n, mach, alpha_rad);
  SteadySettings s;
  s.iterations = 2000;
  s.residual_drop = 6;
  s.multigrid_levels = kLevels;
  const SteadyResult r = solver->solveSteady(s);
  // The symmetric section at alpha 0 stalls near 7 orders on this grid; 6 is far below what the
  // comparisons below resolve.
  EXPECT_GE(r.orders, 6.0) << "the steady start is not converged";
  return solver;
}

double lift(const FlowSolver& solver, double alpha_rad) {
  return wallCoefficients(solver.blocks(), solver.boundaries(), solver.freestream(), alpha_rad, 1.0,
                          {0.25, 0.0, 0.0})
      .cl;
}

TEST(UnsteadyFlow, AUniformGustOfAmplitudeWGivesTheLiftOfAPlungeAtRateMinusW) {
  // The field-velocity gust adds -w . S to every face's grid flux; a grid translating at -w
  // sweeps w |S_z| dt per step, the same. With backward Euler (phi = 0) the first step of the
  // plunge is already at rate -w, so the two runs solve the same equations on grids translated
  // against each other, and their lift may differ by round-off only (1e-9 of the lift holds
  // the ~1e-13 differences of the face vectors of the moved grid, amplified by the slowly
  // converging subiterations). BDF2 would see the plunge start from rest (a first step at
  // 1.5 w) and differ by a decaying transient: 1.3 % at t = 1.7 c/V, 0.43 % at t = 3 measured.
  const double w = 0.01;  // [V_inf]
  const double V = test::sstReference().velocity;
  auto gust = test::makePlugin<GustProfile>(
      "sharp_edged", fmt::format("amplitude_m_s: {}\nstart_chords: 1000\n", w * V));
  auto gusted = steadyNaca(0.5, 0.0);
  auto plunging = steadyNaca(0.5, 0.0);
  UnsteadyFlow a(*gusted, kLevels, 1.0), b(*plunging, kLevels, 1.0);
  std::vector<mesh::StructuredBlock> base, grids;
  for (const auto& blk : plunging->blocks()) base.push_back(blk.grid);
  mesh::GridMotion motion(base, {}, 0.0, 1.0);
  const double dt = 0.1;
  double worst = 0.0, cl_end = 0.0;
  for (int n = 1; n <= 20; ++n) {
    a.beginStep(dt, 0.0);
    b.beginStep(dt, 0.0);
    mesh::RigidMotion rigid;
    rigid.translation = {0.0, 0.0, -w * dt * n};
    motion.place(rigid, {}, grids);
    for (int p = 0; p < 5; ++p) {
      a.setGust(*gust, dt * n, 0.25);
      a.subiterate();
      b.moveGrid(grids);
      b.subiterate();
    }
    a.endStep();
    b.endStep();
    const double cl_a = lift(*gusted, 0.0), cl_b = lift(*plunging, 0.0);
    cl_end = cl_a;
    worst = std::max(worst, std::abs(cl_a - cl_b) / std::abs(cl_a));
  }
  RecordProperty("CL_end", fmt::format("{:.5f}", cl_end));
  RecordProperty("worst_relative_difference", fmt::format("{:.3e}", worst));
  EXPECT_GT(cl_end, 0.02);  // lift builds towards 7.26 w = 0.073 (Prandtl-Glauert at M 0.5)
  EXPECT_LT(worst, 1e-9);
}

TEST(UnsteadyFlow, PitchingCaseIsSecondOrderInTimeWithConvergedSubiterations) {
  const auto start = steadyNaca(0.755, 0.016 * M_PI / 180.0, 65, 17, 11);
  // The differences of CL(t) between successive halvings in the RMS over the common times
  // (0.4 to 9.6 c/V, a quarter cycle, on a 65 x 17 C-grid). The subiterations must go 5 orders
  // down each step: the differences at dt/2 are about 1e-5 in CL, and with 4 orders the
  // subiteration residue still shows (observed 2.24 on 10 steps of a 129 x 33 grid). Pointwise
  // ratios scatter between 1.6 and 2.4 (the limiter); the RMS over the quarter cycle gave 1.99.
  const double dt = 0.4;
  const int steps = 24;
  const auto [order, c4] = test::timeRefinement(*start, kLevels, dt, steps, 5.0);
  RecordProperty("observed_order", fmt::format("{:.3f}", order));
  // 2.5 deg nose down at the end: Prandtl-Glauert's slope (9.6 /rad at M 0.755) gives -0.42, the
  // lag of the unsteady lift less.
  EXPECT_LT(c4.back(), -0.1);
  EXPECT_GT(c4.back(), -0.5);
  EXPECT_GE(order, 1.8);
  EXPECT_LE(order, 2.2);
}

// The indicial lift of a step in angle of attack at M 0.5 (the indicial_step gust: w = 0.01 V
// over the whole field from t = 0+), against linear compressible theory:
//  - at t = 0+ the lift is impulsive, CL = 4 alpha / M (piston theory; Lomax, Heaslet, Fuller and
//    Sluder, NACA Report 1077, 1952), and falls at once; the first step of dt = 0.05 averages the
//    fall (0.90 of it measured), so the test asks for 0.8-1.0 of 4 alpha / M there;
//  - the circulatory lift follows Wagner's function in R. T. Jones's approximation,
//    phi(s) = 1 - 0.165 exp(-0.0455 beta^2 s) - 0.335 exp(-0.3 beta^2 s), s in semichords, with
//    Prandtl-Glauert's scaling of time by beta^2 (Leishman, J. Aircraft 25(10), 1988; Berci and
//    Righi, arXiv:1608.02933, 2016), towards the steady lift of the same solver and grid. At
//    t = 10 c/V (phi = 0.913) the non-circulatory part has long decayed and the approximation is
//    good to about 1 %: 2 % there (0.9131 against 0.913 measured); at t = 5 c/V the acoustic part
//    still lowers the lift below the circulatory curve (0.815 against 0.848 measured): 5 %.
TEST(UnsteadyFlow, AStepInAngleOfAttackAtMach05BuildsLiftLikeTheCompressibleWagnerFunction) {
  const double w = 0.01, mach = 0.5, beta2 = 1.0 - mach * mach;
  auto gust = test::makePlugin<GustProfile>(
      "indicial_step", fmt::format("alpha_deg: {:.17g}\n", std::atan(w) * 180.0 / M_PI));
  auto steady = steadyNaca(mach, w);
  const double cl_steady = lift(*steady, w);
  auto solver = steadyNaca(mach, 0.0);
  UnsteadyFlow unsteady(*solver, kLevels, 1.0);
  const double dt = 0.05;
  auto wagner = [&](double t) {
    const double s = 2.0 * t;  // semichords
    return 1.0 - 0.165 * std::exp(-0.0455 * beta2 * s) - 0.335 * std::exp(-0.3 * beta2 * s);
  };
  double first = 0.0, at5 = 0.0, at10 = 0.0;
  for (int n = 1; n <= 200; ++n) {
    unsteady.beginStep(dt, 0.5);
    for (int p = 0; p < 6; ++p) {
      unsteady.setGust(*gust, dt * n, 0.25);
      unsteady.subiterate();
    }
    unsteady.endStep();
    const double cl = lift(*solver, 0.0);
    if (n == 1) first = cl;
    if (n == 100) at5 = cl;
    if (n == 200) at10 = cl;
  }
  RecordProperty("CL_alpha_steady", fmt::format("{:.4f}", cl_steady / w));
  RecordProperty("first_step_over_4_alpha_over_M", fmt::format("{:.4f}", first / (4.0 * w / mach)));
  RecordProperty("t5_over_steady", fmt::format("{:.4f}", at5 / cl_steady));
  RecordProperty("t10_over_steady", fmt::format("{:.4f}", at10 / cl_steady));
  EXPECT_GT(first, 0.8 * 4.0 * w / mach);
  EXPECT_LT(first, 1.0 * 4.0 * w / mach);
  EXPECT_NEAR(at5 / cl_steady, wagner(5.0), 0.05 * wagner(5.0));
  EXPECT_NEAR(at10 / cl_steady, wagner(10.0), 0.02 * wagner(10.0));
}

// The lift of a sharp-edged gust entering at M 0.5 (w = 0.01 V, the front at the leading edge at
// t = 0.25 c/V), against Kuessner's function in the Sears-Sparks form,
// psi(s) = 1 - 0.5 exp(-0.13 s) - 0.5 exp(-s), s the semichords the front has travelled past the
// leading edge, with the same Prandtl-Glauert scaling of time by beta^2 as for Wagner's function
// (Berci and Righi, arXiv:1608.02933, 2016, do the same for the gust), towards the steady lift
// of the same solver and grid. Scaled so, the incompressible function is an approximation of the
// compressible response, not its exact form: 3 % at s = 10 and 20 (measured 1.5 % and 2.3 %
// below it on this 129 x 33 grid: 0.799 against 0.811, 0.908 against 0.929).
TEST(UnsteadyFlow, ASharpEdgedGustAtMach05BuildsLiftLikeTheCompressibleKuessnerFunction) {
  const double w = 0.01, mach = 0.5, beta2 = 1.0 - mach * mach;
  const double V = test::sstReference().velocity;
  auto gust = test::makePlugin<GustProfile>(
      "sharp_edged", fmt::format("amplitude_m_s: {}\nstart_chords: -0.25\n", w * V));
  const double cl_steady = lift(*steadyNaca(mach, w), w);
  auto solver = steadyNaca(mach, 0.0);
  UnsteadyFlow unsteady(*solver, kLevels, 1.0);
  const double dt = 0.05;
  auto kuessner = [&](double t) {
    const double s = 2.0 * (t - 0.25);  // semichords past the leading edge
    return 1.0 - 0.5 * std::exp(-0.13 * beta2 * s) - 0.5 * std::exp(-beta2 * s);
  };
  double at5 = 0.0, at10 = 0.0;
  for (int n = 1; n <= 205; ++n) {
    unsteady.beginStep(dt, 0.5);
    for (int p = 0; p < 4; ++p) {
      unsteady.setGust(*gust, dt * n, 0.25);
      unsteady.subiterate();
    }
    unsteady.endStep();
    if (n == 105) at5 = lift(*solver, 0.0);
    if (n == 205) at10 = lift(*solver, 0.0);
  }
  RecordProperty("s10_over_steady", fmt::format("{:.4f}", at5 / cl_steady));
  RecordProperty("s20_over_steady", fmt::format("{:.4f}", at10 / cl_steady));
  RecordProperty("kuessner_s10", fmt::format("{:.4f}", kuessner(5.25)));
  RecordProperty("kuessner_s20", fmt::format("{:.4f}", kuessner(10.25)));
  EXPECT_NEAR(at5 / cl_steady, kuessner(5.25), 0.03 * kuessner(5.25));
  EXPECT_NEAR(at10 / cl_steady, kuessner(10.25), 0.03 * kuessner(10.25));
}

}  // namespace
}  // namespace gustwb::flow
