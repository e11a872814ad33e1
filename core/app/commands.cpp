#include "app/commands.hpp"
#include "app/peak_memory.hpp"
#include "app/run_log.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/dist_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "aero/cfd_model.hpp"
#include "case/resume_compatibility.hpp"
#include "case/workflow.hpp"
#include "coupling/coupled_run.hpp"
#include "coupling/turbulence_response.hpp"
#include "dynamics/frequency_response.hpp"
#include "dynamics/pratt_walker.hpp"
#include "io/atomic_file.hpp"
#include "io/byte_stream.hpp"
#include "io/checkpoint.hpp"
#include "io/run_directory.hpp"
#include "io/write_error.hpp"
#include "parallel/ranks.hpp"
#include "params/suggest.hpp"
#include "plugin/registry.hpp"
#include "render/run_renderer.hpp"

namespace gustwb::app {

namespace {

void printError(const Error& e) {
  for (const auto& d : e.diagnostics()) std::cerr << d << "\n";
}

const std::vector<std::pair<std::string, PluginKind>> kKinds = {
    {"aerodynamics", PluginKind::Aerodynamics},
    {"flux", PluginKind::Flux},
    {"gust", PluginKind::Gust},
    {"structure", PluginKind::Structure},
    {"turbulence", PluginKind::Turbulence}};

std::string describeDefault(const ParamSpec& spec) {
  if (spec.isRequired()) return "required";
  if (spec.isOptional()) return "optional";
  if (!spec.defaultValue()) return "optional";
  return "default " + formatValue(*spec.defaultValue());
}

// Every key of a schema with its type, unit, default and doc, and the keys of its nested
// sections below it, indented.
void printSchema(const ParamSchema& schema, int indent) {
  const std::string pad(std::size_t(indent), ' ');
  for (const auto& spec : schema.specs()) {
    // expected() carries the unit: "a real number > 0 [kg]".
    std::cout << fmt::format("{}{:<22} {}; {}\n{}  {}\n", pad, spec.name(), spec.expected(),
                             describeDefault(spec), pad, spec.doc());
    if (!spec.conditions().empty())
      std::cout << fmt::format("{}  (only with {})\n", pad, spec.conditionText());
    if (spec.type() == ParamType::Section && spec.nestedSchema())
      printSchema(*spec.nestedSchema(), indent + 4);
  }
}

}  // namespace

namespace {

// SIGINT, SIGTERM and SIGHUP (a dropped ssh session), and SIGUSR1 and SIGUSR2: the first asks the
// run to stop after the current step (with a checkpoint); a second stops at once, saying so on
// the console and in the log (write(2) to a descriptor of the log opened for this: a handler may
// not use the logger). The user signals are the ones to send under mpirun: Open MPI's mpirun
// forwards them to every rank and waits for the ranks, where after SIGTERM it kills them within
// about a second (odls_base_sigkill_timeout), so that a longer step never ends; batch systems
// send one ahead of a time limit (Slurm's --signal=USR1@seconds).
std::atomic<bool> g_stop{false};
std::atomic<int> g_log_fd{-1};

extern "C" void onStopSignal(int) {
  if (!g_stop.exchange(true)) return;
  static const char kMessage[] =
      "error a second stop signal: gustwb stops at once, without a checkpoint of this step (the "
      "last one written stands)\n";
  if (::write(STDERR_FILENO, kMessage, sizeof kMessage - 1) < 0) {
  }
  if (const int fd = g_log_fd.load(); fd >= 0 && ::write(fd, kMessage, sizeof kMessage - 1) < 0) {
  }
  std::_Exit(kExitSignal);
}

// The Pratt-Walker gust load factor of the case (dynamics/pratt_walker.hpp), beside the run's
// own: for an aircraft with a plunge mode, a linear aerodynamic model (its CL_alpha) and a
// discrete gust frozen in the air (its peak as U). The formula is for a plunging aircraft in a
// 1-cos gust of H = 12.5 c; for other cases it is an order of magnitude.
void prattWalkerCheck(const Workflow& wf, const CaseModels& models,
                      const std::shared_ptr<spdlog::logger>& log) {
  const auto* linear = dynamic_cast<const dynamics::LinearAerodynamics*>(models.aerodynamics.get());
  if (!linear || models.gust->spectrum() || !wf.gust.entry) return;
  const GustExtent gust = models.gust->extent();
  if (!gust.frozen || !(gust.peak > 0.0)) return;
  const std::vector<Mode> modes = models.structure->modes();
  const auto plunge = std::find_if(modes.begin(), modes.end(),
                                   [](const Mode& m) { return m.kind == ModeKind::Plunge; });
  if (plunge == modes.end()) return;
  const ReferenceCondition& r = wf.reference;
  const auto p =
      dynamics::prattWalker(plunge->generalized_mass, r.density, r.chord, r.area,
                            linear->liftSlope(), gust.peak * r.velocity, r.velocity, r.g);
  log->info(
      "Pratt-Walker check (a plunging aircraft, 1-cos gust of H = 12.5 c, U = {:.4g} m/s): "
      "mu_g = {:.4g}, K_g = {:.4f}, dn = {:.5g} g",
      gust.peak * r.velocity, p.mu_g, p.K_g, p.dn);
}

}  // namespace

namespace {

// Under mpirun, a rank but the first writes into a directory of its own, removed at the end:
// every rank runs the same steps (the collective ones among them in the same order), and only
// rank 0's files are the run's. A rank that was killed could not remove its own: the next rank
// to start on the machine removes those whose process is gone.
struct RankScratch {
  std::filesystem::path path;
  explicit RankScratch(int rank) {
    if (rank == 0) return;
    const std::filesystem::path tmp = std::filesystem::temp_directory_path();
    removeLeftovers(tmp);
    path = tmp / fmt::format("gustwb-rank{}-{}", rank, static_cast<long>(::getpid()));
    std::filesystem::create_directories(path);
  }
  // gustwb-rank<R>-<PID> of a process that no longer runs (kill(PID, 0): no such process).
  static void removeLeftovers(const std::filesystem::path& tmp) {
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(tmp, ec)) {
      const std::string name = e.path().filename().string();
      long rank = 0, pid = 0;
      int used = 0;
      if (std::sscanf(name.c_str(), "gustwb-rank%ld-%ld%n", &rank, &pid, &used) != 2 ||
          used != int(name.size()) || pid <= 0)
        continue;
      if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
        std::filesystem::remove_all(e.path(), ec);
    }
  }
  ~RankScratch() {
    std::error_code ignored;
    if (!path.empty()) std::filesystem::remove_all(path, ignored);
  }
  RankScratch(const RankScratch&) = delete;
  RankScratch& operator=(const RankScratch&) = delete;
};

int runOnThisRank(const RunOptions& options);

}  // namespace

int run(const RunOptions& options) {
  const parallel::Ranks& ranks = parallel::Ranks::world();
  const int status = runOnThisRank(options);
  // An error on one rank stops all of them (they may be waiting for its messages): mpirun ends
  // with its status, never hangs.
  if (ranks.distributed() && status != kExitOk && status != kExitSignal) ranks.abort(status);
  return status;
}

namespace {

int runOnThisRank(const RunOptions& options) {
  const parallel::Ranks& ranks = parallel::Ranks::world();
  const bool root = ranks.rank() == 0;
  // The message seconds of this run (a sweep runs its cases in one process).
  const double halo_before = ranks.haloSeconds(), shared_before = ranks.sharedSeconds();
  try {
    PluginRegistry registry;
    registry.addBuiltins();
    Workflow wf = loadWorkflow(options.workflow, registry, options.overrides);
    if (wf.sweep.present && !options.sweep_case) return runSweep(options, wf, registry);
    wf.sweep.present = false;  // a case of a sweep is one run
    const std::string resolved = resolvedYaml(wf);
    RunLog run_log;
    if (!root) run_log.quietRank(ranks.rank());
    const RankScratch scratch(ranks.rank());
    std::optional<io::Checkpoint> resume;
    std::filesystem::path dir;
    // The hash of the past the run's checkpoints carry: of the run's own resolved workflow on a
    // resume (a run begun by an earlier build has it without the keys added since).
    std::uint64_t past_hash = pastHash(resolved);
    ResumableRun past;
    if (options.resume) {
      if (options.force || options.output)
        throw Error(
            "--resume continues a run in its own directory: give it without --output "
            "and --force");
      dir = std::filesystem::absolute(*options.resume);
      past = checkResumable(dir, resolved, "run", registry);
      past_hash = pastHash(past.stored);
      resume = io::newestCheckpoint(
          dir, past_hash, [&](const std::filesystem::path& file, const std::string& why) {
            run_log.log->warn("checkpoint {} refused: {}; trying the one before", file.string(),
                              why);
          });
      if (!resume)
        throw Error(fmt::format("--resume {}: no valid checkpoint of this workflow in {}/{}",
                                dir.string(), dir.string(), io::kCheckpointFolder));
    }
    if (!root && resume) {
      // The run's tables so far, which a resumed history continues.
      for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.is_regular_file() && e.path().extension() == ".csv")
          std::filesystem::copy_file(e.path(), scratch.path / e.path().filename());
    }
    const std::filesystem::path planned =
        !root    ? scratch.path
        : resume ? dir
                 : std::filesystem::absolute(
                       options.output.value_or(std::filesystem::path("runs") / wf.case_name));
    RunDirectoryLock lock;
    std::vector<std::string> kept;
    if (resume && root) lock = RunDirectoryLock(dir);  // not into a run that is still going
    CaseModels models = buildModels(wf, registry, run_log.log, planned);
    if (!root) {
      dir = scratch.path;
    } else if (!resume) {
      PreparedRunDirectory prepared = prepareRunDirectory(planned, options.force);
      dir = prepared.path;
      lock = std::move(prepared.lock);
      kept = std::move(prepared.kept);
      std::ofstream out(dir / kResolvedWorkflowFile);
      out << resolved;
      if (!out) throw io::WriteError((dir / kResolvedWorkflowFile).string() + ": write failed");
    } else if (past.added.empty()) {
      // A resume that goes on further or writes otherwise: the run directory says so.
      io::writeFileAtomically(dir / kResolvedWorkflowFile, resolved, "the resolved workflow");
    }  // else the run's build's file stays: its hash is the checkpoints' (past_hash)
    // The run directory rank 0 chose: the others write their blocks' field files there.
    std::string run_dir = dir.string();
    ranks.broadcast(run_dir);
    if (root) run_log.addFile(dir / kLogFile, !resume);
    const auto& log = run_log.log;
    if (resume) log->info("==================== resumed ====================");
    log->info("gustwb {} case '{}' from {}", "0.1.0", wf.case_name, wf.file.string());
    log->info("run directory {}", dir.string());
    if (!kept.empty())
      log->warn("--force cleared only gustwb's own outputs; kept what it did not write: {}",
                fmt::join(kept, ", "));
    if (resume && resume->sections.count(kUnfinishedCruiseSection))
      log->info("resuming from the checkpoint of the unfinished cruise");
    else if (resume)
      log->info("resuming from checkpoint step {} (t = {:.4f} c/V)", resume->step, resume->time);
    if (!past.added.empty())
      log->warn(
          "the run was begun by a build without {} of this build's keys, taken at their "
          "defaults: {}; its {} stays as that build wrote it",
          past.added.size(), fmt::join(past.added, "; "), kResolvedWorkflowFile);
    for (const auto* selection : {&wf.aerodynamics, &wf.structure, &wf.gust}) {
      if (!selection->entry) continue;
      const PluginEntry& e = *selection->entry;
      log->info("{} '{}': {} {} ({})", toString(e.kind), e.name, e.library_name, e.library_version,
                e.file);
    }
    g_stop = false;
    if (root) g_log_fd = ::open((dir / kLogFile).c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    std::signal(SIGINT, onStopSignal);
    std::signal(SIGTERM, onStopSignal);
    std::signal(SIGHUP, onStopSignal);
    std::signal(SIGUSR1, onStopSignal);
    std::signal(SIGUSR2, onStopSignal);
    // The renderer is rank 0's; every other rank writes its own blocks of a field output.
    std::optional<render::RunRenderer> renderer;
    std::optional<render::RankFieldPieces> pieces;
    if (root)
      renderer.emplace(wf, dir, log,
                       resume ? std::optional<long long>(resume->step) : std::nullopt);
    else
      pieces.emplace(std::filesystem::path(run_dir), wf.case_name);
    if (!resume && models.structure && renderer) renderer->drawModes(wf, *models.structure);
    RunControl control;
    control.on_fields = [&renderer, &pieces](const OutputFrame& frame) {
      if (renderer) renderer->onFields(frame);
      if (pieces) pieces->onFields(frame);
    };
    control.resume = resume ? &*resume : nullptr;
    control.stop = &g_stop;
    control.workflow_hash = past_hash;
    control.checkpoints = true;
    // One run of the case with an aerodynamic model; 0 when it went through, else the exit
    // status it stopped with.
    std::vector<std::pair<std::string, RunSummary>> ladder;  // each model's run, in order
    auto runWith = [&](AerodynamicModel& aero, const std::string& suffix, const RunControl& how) {
      const std::filesystem::path history =
          dir / (suffix.empty() ? std::string(kHistoryFile) : "history_" + suffix + ".csv");
      RunSummary summary;
      try {
        summary = runWorkflow(wf, models, aero, suffix, dir, log, how);
      } catch (const io::WriteError& e) {
        // The disk, not the numerics: what was written before stands.
        for (const auto& d : e.diagnostics()) log->error("{}", d);
        log->error(
            "the run stopped: it could not write its output (exit {}); what it wrote "
            "before is in {}",
            kExitWriteFailed, dir.string());
        return kExitWriteFailed;
      } catch (const InputError& e) {
        // A mistake in the workflow that only the bound models could see (at its key).
        for (const auto& d : e.diagnostics()) log->error("{}", d);
        log->error("the run stopped: the workflow has the error above");
        return kExitBadInput;
      } catch (const Error& e) {
        // The run had started: what stops it now is the numerics (a diverged flow, a force
        // that is not finite) or the disk, not the input. Keep it in the log too.
        for (const auto& d : e.diagnostics()) log->error("{}", d);
        if (!root) return kExitStopped;  // rank 0 keeps the run directory and says so
        log->error("the run stopped; what it wrote so far is in {}", dir.string());
        const auto kept = io::newestCheckpoint(dir, past_hash, [](auto&&, auto&&) {});
        if (kept && how.checkpoints)
          log->error("its last checkpoint is step {} (t = {:.4f} c/V), in {}/{}", kept->step,
                     kept->time, dir.string(), io::kCheckpointFolder);
        return kExitStopped;
      }
      if (summary.stopped) {
        log->info("wrote {}{}", history.string(),
                  summary.last_checkpoint.empty()
                      ? std::string()
                      : " and checkpoint " + summary.last_checkpoint.string());
        return kExitSignal;
      }
      log->info("done: {} steps in {:.3f} s; peak dn = {:.5g} g at t = {:.4g} c/V", summary.steps,
                summary.wall_seconds, summary.peak_dn, summary.peak_dn_time);
      if (ranks.distributed() && suffix.empty()) {
        // Per rank: the seconds in halo messages and in shared block data (loads, norms, outputs),
        // waiting for the slowest included, since the run began.
        // And the most memory each has held (its share of the grid's storage) [MiB].
        const auto halo = ranks.gather(ranks.haloSeconds() - halo_before);
        const auto shared = ranks.gather(ranks.sharedSeconds() - shared_before);
        const auto memory = ranks.gather(double(peakResidentBytes()) / (1024.0 * 1024.0));
        for (int r = 0; r < ranks.size(); ++r)
          log->info(
              "rank {}: {:.3f} s in halo messages, {:.3f} s in shared block data, peak memory "
              "{:.0f} MiB",
              r, halo[std::size_t(r)], shared[std::size_t(r)], memory[std::size_t(r)]);
      }
      ladder.emplace_back(suffix.empty() ? wf.aerodynamics.entry->name : suffix, summary);
      log->info("wrote {}", history.string());
      return kExitOk;
    };
    if (const int status = runWith(*models.aerodynamics, "", control); status != kExitOk)
      return status;
    for (std::size_t k = 0; k < models.comparisons.size(); ++k) {
      const std::string name = wf.comparisons[k].label;
      log->info("the same case with aerodynamics model '{}' (compare_with)", name);
      RunControl comparison;
      comparison.stop = &g_stop;
      if (const int status = runWith(*models.comparisons[k], name, comparison); status != kExitOk)
        return status;
    }
    prattWalkerCheck(wf, models, log);
    if (ladder.size() > 1) {
      // The ladder of fidelity: each compared model's peak against the main model's.
      const RunSummary& first = ladder.front().second;
      log->info("peak dn by model: {} {:.5g} g at t = {:.4g} c/V", ladder.front().first,
                first.peak_dn, first.peak_dn_time);
      for (std::size_t k = 1; k < ladder.size(); ++k) {
        const RunSummary& r = ladder[k].second;
        log->info("  {} {:.5g} g at t = {:.4g} c/V: {:.4f} of {}'s", ladder[k].first, r.peak_dn,
                  r.peak_dn_time, first.peak_dn != 0.0 ? r.peak_dn / first.peak_dn : 0.0,
                  ladder.front().first);
      }
    }
    if (models.gust->spectrum()) {
      // Continuous turbulence: the statistics of each run, and the frequency domain's.
      std::vector<TurbulenceRun> runs = {
          {wf.aerodynamics.entry->name, models.aerodynamics.get(), dir / kHistoryFile}};
      for (std::size_t k = 0; k < models.comparisons.size(); ++k)
        runs.push_back({wf.comparisons[k].label, models.comparisons[k].get(),
                        dir / ("history_" + wf.comparisons[k].label + ".csv")});
      writeTurbulenceResponse(wf, *models.gust, models.structure->modes(), runs, dir, log);
      log->info("wrote {} and {}", (dir / "turbulence.csv").string(),
                (dir / "spectra.csv").string());
    }
    if (renderer) {
      renderer->drawPlots(render::runLabel(wf));
      renderer->report();
    }
    return kExitOk;
  } catch (const io::WriteError& e) {
    printError(e);
    return kExitWriteFailed;
  } catch (const Error& e) {
    printError(e);
    return kExitBadInput;
  }
}

}  // namespace

int render(const RenderOptions& options) {
  try {
    const std::filesystem::path dir = std::filesystem::absolute(options.run_dir);
    const std::filesystem::path resolved = dir / kResolvedWorkflowFile;
    if (!std::filesystem::exists(resolved))
      throw Error(fmt::format("{}: not a gustwb run directory (it has no {})", dir.string(),
                              kResolvedWorkflowFile));
    PluginRegistry registry;
    registry.addBuiltins();
    const Workflow wf = loadWorkflow(resolved, registry);
    render::ImageSettings settings;
    settings.camera = options.camera.value_or(wf.output.camera);
    settings.deformation_scale = options.deformation_scale.value_or(wf.output.deformation_scale);
    settings.cp_range = wf.output.cp_range;
    RunLog run_log;
    render::renderRunDirectory(dir, wf, settings, !options.plots_only, run_log.log);
    return kExitOk;
  } catch (const Error& e) {
    printError(e);
    return kExitBadInput;
  }
}

int check(const std::filesystem::path& workflow, const std::vector<std::string>& overrides) {
  try {
    PluginRegistry registry;
    registry.addBuiltins();
    const Workflow wf = loadWorkflow(workflow, registry, overrides);
    auto quiet = std::make_shared<spdlog::logger>("gustwb.check");
    buildModels(wf, registry, quiet);
    std::cout << resolvedYaml(wf);
    return kExitOk;
  } catch (const Error& e) {
    printError(e);
    return kExitBadInput;
  }
}

std::string versionText() {
  return fmt::format("gustwb 0.1.0 (build tag {}, plugin ABI {})", GUSTWB_BUILD_TAG,
                     GUSTWB_PLUGIN_ABI);
}

int plugins(const std::string& kind, const std::string& name, const std::string& section) {
  try {
    PluginRegistry registry;
    registry.addBuiltins();
    registry.loadFolders(pluginSearchPath());
    std::vector<std::string> kind_names;
    for (const auto& [k, v] : kKinds) kind_names.push_back(k);
    std::optional<PluginKind> only;
    if (!kind.empty()) {
      for (const auto& [k, v] : kKinds)
        if (k == kind) only = v;
      if (!only) {
        std::string message = "no plugin kind '" + kind + "'";
        const std::string hint = suggest(kind, kind_names);
        if (!hint.empty()) message += "; did you mean '" + hint + "'?";
        throw Error(message + " (kinds: " + joinNames(kind_names) + ")");
      }
    }
    if (!name.empty()) {
      const PluginEntry& e = registry.find(*only, name);
      // One nested section of the schema (a dotted path: "grid", "viscous"), or all of it.
      const ParamSchema* schema = &e.schema;
      std::string where = "parameters";
      if (!section.empty()) {
        std::string rest = section;
        while (!rest.empty()) {
          const std::string part = rest.substr(0, rest.find('.'));
          rest = rest.find('.') == std::string::npos ? "" : rest.substr(rest.find('.') + 1);
          const ParamSpec* spec = nullptr;
          std::vector<std::string> sections;
          for (const auto& s : schema->specs())
            if (s.type() == ParamType::Section && s.nestedSchema()) {
              sections.push_back(s.name());
              if (s.name() == part) spec = &s;
            }
          if (!spec) {
            std::string message = fmt::format("{} plugin '{}' has no section '{}'",
                                              toString(e.kind), e.name, section);
            const std::string hint = suggest(part, sections);
            if (!hint.empty()) message += "; did you mean '" + hint + "'?";
            throw Error(message + " (its sections: " + joinNames(sections) + ")");
          }
          schema = spec->nestedSchema();
        }
        where = "section " + section;
      }
      std::cout << fmt::format("{}/{}: {}\n  library: {} {} ({})\n  {}:\n", toString(e.kind),
                               e.name, e.summary, e.library_name, e.library_version, e.file, where);
      printSchema(*schema, 4);
      return kExitOk;
    }
    for (const auto& [kind_name, k] : kKinds) {
      if (only && *only != k) continue;
      const auto entries = registry.entries(k);
      std::cout << kind_name << " (" << entries.size() << "):\n";
      for (const PluginEntry* e : entries) {
        std::string params;
        for (const auto& spec : e->schema.specs())
          params += (params.empty() ? "" : ", ") + spec.name();
        std::cout << fmt::format("  {:<20} {}\n  {:<20} parameters: {}\n  {:<20} {}\n", e->name,
                                 e->summary, "", params.empty() ? "(none)" : params, "", e->file);
      }
    }
    std::vector<std::string> folders;
    for (const auto& f : registry.searchedFolders()) folders.push_back(f.string());
    std::cout << "folders searched: " << joinNames(folders) << "\n";
    return kExitOk;
  } catch (const Error& e) {
    printError(e);
    return kExitBadInput;
  }
}

}  // namespace gustwb::app
