#include "coupling/coupled_run.hpp"

#include <chrono>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "coupling/gust_in_time.hpp"
#include "coupling/stop_request.hpp"
#include "coupling/time_loop.hpp"
#include "io/atomic_file.hpp"
#include "io/history_table.hpp"
#include "io/history_writer.hpp"
#include "io/run_directory.hpp"
#include "parallel/ranks.hpp"

namespace gustwb {

namespace {

std::string forceUnit(const std::string& q_unit) {
  if (q_unit == "m") return "N";
  if (q_unit == "rad" || q_unit == "-") return "N m";
  return "N m/" + q_unit;
}

// The aircraft held fixed: no modes.
class FixedStructure final : public StructuralModel {
 public:
  std::vector<Mode> modes() const override { return {}; }
  void shapes(std::span<const Eigen::Vector3d>, std::span<ModeSample>) const override {}
};

// Still air.
class NoGust final : public GustProfile {
 public:
  void velocity(const GustQuery&, const GustVelocity& out) const override {
    for (std::size_t k = 0; k < out.w.size(); ++k) out.u[k] = out.v[k] = out.w[k] = 0.0;
  }
  GustExtent extent() const override { return {0.0, 0.0, 0.0, true}; }
};

PluginContext contextFor(const PluginRegistry& registry, PluginKind kind, const std::string& name,
                         const ReferenceCondition& reference, const AircraftGeometry* geometry,
                         const std::shared_ptr<spdlog::logger>& log,
                         const std::filesystem::path& output_dir, int threads) {
  auto child =
      std::make_shared<spdlog::logger>("gustwb." + std::string(toString(kind)) + "." + name,
                                       log->sinks().begin(), log->sinks().end());
  child->set_level(log->level());
  PluginContext context;
  context.reference = &reference;
  context.geometry = geometry;
  context.log = child;
  context.output_dir = output_dir;
  context.threads = threads;
  context.create = [&registry, &reference, geometry, log, output_dir, threads](
                       PluginKind k, const NestedParams& chosen) {
    const PluginEntry& entry = registry.find(k, chosen.plugin);
    return registry.createObject(
        entry, chosen.params,
        contextFor(registry, k, chosen.plugin, reference, geometry, log, output_dir, threads));
  };
  return context;
}

template <class Interface>
std::unique_ptr<Interface> make(const PluginRegistry& registry, const PluginSelection& selection,
                                const ReferenceCondition& reference,
                                const AircraftGeometry* geometry,
                                const std::shared_ptr<spdlog::logger>& log,
                                const std::filesystem::path& output_dir, int threads) {
  const PluginEntry& entry = *selection.entry;
  return registry.create<Interface>(
      entry, selection.params,
      contextFor(registry, entry.kind, entry.name, reference, geometry, log, output_dir, threads));
}

// "42 s", "3 min 05 s", "2 h 07 min".
std::string wallTime(double seconds) {
  const long long s = std::llround(std::max(0.0, seconds));
  if (s < 60) return fmt::format("{} s", s);
  if (s < 3600) return fmt::format("{} min {:02d} s", s / 60, s % 60);
  return fmt::format("{} h {:02d} min", s / 3600, (s % 3600) / 60);
}

}  // namespace

CaseModels buildModels(const Workflow& wf, const PluginRegistry& registry,
                       const std::shared_ptr<spdlog::logger>& log,
                       const std::filesystem::path& output_dir) {
  CaseModels models;
  const AircraftGeometry* geometry = wf.geometry.present ? &wf.geometry.geometry : nullptr;
  if (wf.gust.entry) {
    models.gust =
        make<GustProfile>(registry, wf.gust, wf.reference, geometry, log, output_dir, wf.threads);
    checkGustInTime(models.gust->extent(), wf.gust.entry->name, wf, log);
  } else
    models.gust = std::make_unique<NoGust>();
  if (wf.structure.entry)
    models.structure = make<StructuralModel>(registry, wf.structure, wf.reference, geometry, log,
                                             output_dir, wf.threads);
  else
    models.structure = std::make_unique<FixedStructure>();
  models.aerodynamics = make<AerodynamicModel>(registry, wf.aerodynamics, wf.reference, geometry,
                                               log, output_dir, wf.threads);
  for (const PluginSelection& c : wf.comparisons)
    if (c.entry)
      models.comparisons.push_back(
          make<AerodynamicModel>(registry, c, wf.reference, geometry, log, output_dir, wf.threads));
  return models;
}

RunSummary runWorkflow(const Workflow& wf, CaseModels& models, const std::filesystem::path& run_dir,
                       const std::shared_ptr<spdlog::logger>& log) {
  return runWorkflow(wf, models, *models.aerodynamics, "", run_dir, log);
}

RunSummary runWorkflow(const Workflow& wf, CaseModels& models, AerodynamicModel& aero_model,
                       const std::string& suffix, const std::filesystem::path& run_dir,
                       const std::shared_ptr<spdlog::logger>& log, const RunControl& control) {
  const ReferenceCondition& ref = wf.reference;
  auto& gust = models.gust;
  auto& structure = models.structure;
  AerodynamicModel* aero = &aero_model;
  const std::string tail = suffix.empty() ? ".csv" : "_" + suffix + ".csv";

  const std::vector<Mode> modes = structure->modes();
  std::vector<ModeCoefficients> coefficients;
  std::ptrdiff_t plunge = -1, pitch = -1;
  for (std::size_t i = 0; i < modes.size(); ++i) {
    const Mode& m = modes[i];
    coefficients.push_back({m.generalized_mass, m.omega, m.zeta});
    if (m.kind == ModeKind::Plunge && plunge < 0) plunge = std::ptrdiff_t(i);
    if (m.kind == ModeKind::Pitch && pitch < 0) pitch = std::ptrdiff_t(i);
    log->info("mode q{} = {} ({}): M = {:.6g} {}, omega = {:.6g} rad/s, zeta = {:.4g}", i + 1,
              m.name, toString(m.kind), m.generalized_mass, m.mass_unit, m.omega, m.zeta);
  }
  // modes.csv: the structure's modes as the run integrates them (Eq. 5), frequencies in Hz and
  // as f c / V, whatever plugin gave them.
  if (suffix.empty() && !run_dir.empty()) {
    std::string table =
        "q,name,kind,frequency_hz,reduced_frequency_fc_v,omega_rad_s,generalized_mass,mass_unit,"
        "q_unit,damping_ratio\n";
    for (std::size_t i = 0; i < modes.size(); ++i) {
      const Mode& m = modes[i];
      const double hz = m.omega / (2.0 * std::numbers::pi);
      table += fmt::format("{},{},{},{:.9g},{:.9g},{:.9g},{:.9g},{},{},{:.6g}\n", i + 1, m.name,
                           toString(m.kind), hz, hz * ref.timeScale(), m.omega, m.generalized_mass,
                           m.mass_unit, m.q_unit, m.zeta);
    }
    io::writeFileAtomically(run_dir / "modes.csv", table, "the mode table");
  }
  aero->bind(*structure, modes, *gust);

  const double time_scale = ref.timeScale();  // [s] per c/V
  ModalIntegrator integrator(coefficients, wf.time.phi, wf.time.dt * time_scale);
  CoupledTimeLoop loop(*aero, integrator, wf.time);

  // theta: the structure's pitch and any the aerodynamic model imposes (a forced oscillation);
  // alpha: the angle of attack the motion makes, alpha_cruise + theta - atan(zdot / V) (the
  // gust's w_g / V comes on top, in its own column).
  std::vector<std::string> columns = {"step",  "t [c/V]",     "t [s]",       "CL",
                                      "CD",    "Cm",          "dn [g]",      "z [m]",
                                      "z [c]", "theta [deg]", "alpha [deg]", "w_g [m/s]"};
  for (std::size_t i = 0; i < modes.size(); ++i)
    columns.push_back(fmt::format("q{} [{}]", i + 1, modes[i].q_unit));
  for (std::size_t i = 0; i < modes.size(); ++i)
    columns.push_back(fmt::format("F{} [{}]", i + 1, forceUnit(modes[i].q_unit)));
  const std::vector<std::string> extra = aero->extraLoadNames();
  for (const auto& name : extra) columns.push_back(name);
  // A checkpoint of a cruise that a stop request ended (its one section) continues the cruise;
  // any other resumes after its step.
  const std::string* unfinished_cruise = nullptr;
  if (control.resume)
    if (const auto it = control.resume->sections.find(kUnfinishedCruiseSection);
        it != control.resume->sections.end())
      unfinished_cruise = &it->second;
  const std::optional<long long> resume_after = control.resume && !unfinished_cruise
                                                    ? std::optional<long long>(control.resume->step)
                                                    : std::nullopt;
  HistoryWriter history(run_dir / (suffix.empty() ? std::string(kHistoryFile) : "history" + tail),
                        columns, resume_after);
  // The subiteration convergence of every step: how many, and the flow residual of Eq. 2 at
  // the first and the last (the fall in orders tells how well a step converged).
  HistoryWriter subiterations(
      run_dir / ("subiterations" + tail),
      {"step", "subiterations", "residual first", "residual last", "orders"}, resume_after);

  // The pitch of the history and the progress line [rad]: the structure's and any the
  // aerodynamic model imposes (a forced oscillation).
  auto pitchAngle = [&] {
    return (pitch >= 0 ? loop.structure().q()[std::size_t(pitch)] : 0.0) +
           loop.loads().prescribed_pitch;
  };
  RunSummary summary;
  if (resume_after) {
    // The summary is of the whole run: the peak so far is in the rows the history kept.
    const io::HistoryTable before = io::HistoryTable::read(history.file());
    const auto dn = before.column("dn [g]");
    const auto t = before.column("t [c/V]");
    for (std::size_t r = 0; r < dn.size(); ++r)
      if (std::abs(dn[r]) > std::abs(summary.peak_dn)) {
        summary.peak_dn = dn[r];
        summary.peak_dn_time = t[r];
      }
  }
  std::vector<double> row;
  auto record = [&] {
    const auto q = loop.structure().q();
    const auto qddot = loop.qddot();
    const double t = loop.time();
    const double z = plunge >= 0 ? q[plunge] : 0.0;
    const double theta = pitchAngle();
    const double zdot = plunge >= 0 ? loop.structure().qdot()[std::size_t(plunge)] : 0.0;
    const double alpha = ref.alpha_rad + theta - std::atan(zdot / ref.velocity);
    const double dn = plunge >= 0 ? qddot[plunge] / ref.g : 0.0;
    const double w_g = gust->velocityAt(t).z() * ref.velocity;
    if (std::abs(dn) > std::abs(summary.peak_dn)) {
      summary.peak_dn = dn;
      summary.peak_dn_time = t;
    }
    row = {double(loop.stepIndex()),
           t,
           t * time_scale,
           loop.loads().cl,
           loop.loads().cd,
           loop.loads().cm,
           dn,
           z,
           z / ref.chord,
           theta * 180.0 / std::numbers::pi,
           alpha * 180.0 / std::numbers::pi,
           w_g};
    for (double qi : q) row.push_back(qi);
    for (double F : loop.loads().generalized_force) row.push_back(F);
    for (std::size_t e = 0; e < extra.size(); ++e)
      row.push_back(e < loop.loads().extra.size() ? loop.loads().extra[e] : 0.0);
    return row;
  };

  RunSummary summary_out;
  // Under mpirun every rank makes the checkpoint (the flow's state is gathered from the blocks'
  // owners) and rank 0 writes it.
  const parallel::Ranks& ranks = parallel::Ranks::world();
  auto write = [&](io::Checkpoint c, const char* why) {
    if (ranks.rank() != 0) return;
    c.workflow_hash = control.workflow_hash;
    const auto t0 = std::chrono::steady_clock::now();
    summary_out.last_checkpoint = io::writeCheckpoint(run_dir, c, wf.output.checkpoints_kept);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    // The periodic ones go to the log file only (debug), the cruise's, the end's and a
    // signal's to the console too.
    log->log(std::string_view(why) == "due" ? spdlog::level::debug : spdlog::level::info,
             "checkpoint {} ({}): {} ({:.1f} MB, {:.0f} ms)", c.step, why,
             summary_out.last_checkpoint.filename().string(),
             double(std::filesystem::file_size(summary_out.last_checkpoint)) / 1e6, ms);
  };
  auto checkpoint = [&](const char* why) { write(loop.save(), why); };
  auto fields = [&] {
    if (!control.on_fields) return;
    OutputFrame frame;
    frame.step = loop.stepIndex();
    frame.t = loop.time();
    frame.t_s = loop.time() * time_scale;
    frame.loads = &loop.loads();
    frame.q = loop.structure().q();
    frame.modes = &modes;
    frame.aerodynamics = aero;
    control.on_fields(frame);
  };
  const auto start = std::chrono::steady_clock::now();
  auto last_progress = start;
  long long first_step = 1;
  // The run's stop request reaches the cruise too (aero/cfd_model.cpp).
  const ScopedStopRequest stop_request(control.stop);
  if (control.resume && !unfinished_cruise) {
    loop.restore(*control.resume);
    first_step = control.resume->step + 1;
    log->info("resumed at step {} (t = {:.4f} c/V) from its checkpoint", control.resume->step,
              control.resume->time);
  } else {
    try {
      if (unfinished_cruise)
        loop.continueCruise(*unfinished_cruise);
      else
        loop.initialize();
    } catch (const CruiseStopped& e) {
      // Every rank stopped after the same iteration; the model's state is gathered on rank 0.
      if (control.checkpoints) {
        io::Checkpoint c;
        c.workflow_hash = control.workflow_hash;
        c.sections[kUnfinishedCruiseSection] = e.state();
        write(std::move(c), "the unfinished cruise");
      }
      log->warn("stopped by a signal in {}; resume with: gustwb run {} --resume {}", e.what(),
                wf.file.string(), run_dir.string());
      summary.stopped = true;
      summary.last_checkpoint = summary_out.last_checkpoint;
      return summary;
    }
    history.write(record());
    fields();
    if (control.checkpoints) checkpoint("the cruise");
  }
  log->info("{} steps of dt = {} c/V ({:.4e} s), {} subiterations, phi = {}", wf.time.steps,
            wf.time.dt, wf.time.dt * time_scale, wf.time.subiterations, wf.time.phi);
  for (long long n = first_step; n <= wf.time.steps; ++n) {
    loop.step();
    const auto& sub = loop.lastSubiterations();
    const double orders =
        sub.first > 0.0 && sub.last > 0.0 ? std::log10(sub.first / sub.last) : 0.0;
    const double sub_row[5] = {double(n), double(sub.count), sub.first, sub.last, orders};
    subiterations.write(sub_row);
    const bool last = n == wf.time.steps;
    if (n % wf.output.history_every == 0 || last) history.write(record());
    if (last || (wf.output.fields_every > 0 && n % wf.output.fields_every == 0)) fields();
    // Every rank stops after the same step: a signal seen by any of them.
    const bool stop = ranks.any(control.stop && control.stop->load());
    if (control.checkpoints &&
        (last || stop || (wf.output.checkpoint_every > 0 && n % wf.output.checkpoint_every == 0)))
      checkpoint(stop ? "stopped by a signal" : last ? "the end" : "due");
    if (stop) {
      log->warn("stopped by a signal after step {} of {}; resume with: gustwb run {} --resume {}",
                n, wf.time.steps, wf.file.string(), run_dir.string());
      summary.stopped = true;
      summary.steps = n;
      summary.last_checkpoint = summary_out.last_checkpoint;
      return summary;
    }
    const auto now = std::chrono::steady_clock::now();
    if (last ||
        std::chrono::duration<double>(now - last_progress).count() >= wf.output.progress_every_s) {
      last_progress = now;
      const auto q = loop.structure().q();
      const double theta = pitchAngle();
      // Wall time so far, per step and left at that pace (of this run's steps, not a resumed
      // run's first part).
      const double elapsed = std::chrono::duration<double>(now - start).count();
      const double per_step = elapsed / double(n - first_step + 1);
      log->info(
          "step {}/{}  t = {:.3f} c/V ({:.4f} s)  CL = {:.5f}  z = {:.5g} m  theta = {:.5g} deg{}"
          "  [{} elapsed, {:.3g} s a step, {} left]",
          n, wf.time.steps, loop.time(), loop.time() * time_scale, loop.loads().cl,
          plunge >= 0 ? q[std::size_t(plunge)] : 0.0, theta * 180.0 / std::numbers::pi,
          sub.first > 0.0 ? fmt::format("  ({} subiterations, residual {:.2e} -> {:.2e})",
                                        sub.count, sub.first, sub.last)
                          : std::string(),
          wallTime(elapsed), per_step, wallTime(per_step * double(wf.time.steps - n)));
    }
  }
  summary.steps = wf.time.steps;
  summary.last_checkpoint = summary_out.last_checkpoint;
  summary.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace gustwb
