// gustwb run FILE of a workflow with a sweep section: the case once a value of sweep.key, each
// into RUN_DIR/case_<n>/ (a whole run directory: its log, history, checkpoints, plots), then
// RUN_DIR/sweep.csv (rewritten after every case, so that what is done is never lost), the
// sweep's plots and, with a damping column, where the damping crosses zero (a case that diverges
// there, beyond a flutter boundary, is fitted from what it wrote and the sweep goes on). Every
// case's workflow is checked before the first runs. `--resume RUN_DIR` continues a stopped sweep:
// the cases in sweep.csv are done, the next one resumes from its checkpoint (or starts), the rest
// run.
//
// Under mpirun every rank runs the sweep, and each case over all of them: the cases' collective
// steps in the same order on every rank. Rank 0 writes the sweep's files; what it reads back
// from them (the cases done, whether a case resumes, a case's peaks, which steer the
// golden-section search) it broadcasts, so that every rank runs the same cases, whatever the
// others' scratch folders hold.
#include <algorithm>
#include <fstream>
#include <numeric>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/run_log.hpp"
#include "case/resume_compatibility.hpp"
#include "coupling/sweep.hpp"
#include "gustwb/error.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/run_directory.hpp"
#include "parallel/ranks.hpp"
#include "render/run_renderer.hpp"

namespace gustwb::app {

namespace {

std::string overrideOf(const SweepSettings& sweep, double value) {
  return fmt::format("{}={:.17g}", sweep.key, value);
}

const parallel::Ranks& ranks() {
  return parallel::Ranks::world();
}
bool root() {
  return ranks().rank() == 0;
}

// Rank 0's answer on every rank.
bool rootSays(bool yes) {
  std::vector<double> v{yes ? 1.0 : 0.0};
  ranks().broadcast(v);
  return v[0] != 0.0;
}

// A case's row as rank 0 reads it from its run directory, on every rank.
// With unfitted (a diverged case's logger): a history too short for the damping fit gives the row
// without its damping, and a warning, rather than an error.
SweepRow summarized(const SweepSettings& sweep, double value, const std::filesystem::path& case_dir,
                    const ReferenceCondition& reference, spdlog::logger* unfitted = nullptr) {
  SweepRow row;
  row.value = value;
  if (root()) {
    try {
      row = summarizeSweepCase(sweep, value, case_dir, &reference);
    } catch (const Error& e) {
      if (!unfitted || sweep.damping_column.empty()) throw;
      unfitted->warn("{}: no damping fit of what it wrote ({})", case_dir.string(), e.what());
      SweepSettings peaks_only = sweep;
      peaks_only.damping_column.clear();
      peaks_only.speed_index.present = false;
      row = summarizeSweepCase(peaks_only, value, case_dir);
    }
  }
  row.peaks.resize(sweep.monitors.size());
  std::vector<double> v{row.has_damping ? 1.0 : 0.0,
                        row.frequency_hz,
                        row.reduced_frequency,
                        row.damping,
                        row.residual,
                        row.has_speed_index ? 1.0 : 0.0,
                        row.speed_index,
                        row.mass_ratio,
                        row.omega_alpha};
  const std::size_t first_peak = v.size();
  for (const SweepRow::Peak& p : row.peaks) v.insert(v.end(), {p.value, p.at, p.time});
  ranks().broadcast(v);
  row.has_damping = v[0] != 0.0;
  row.frequency_hz = v[1];
  row.reduced_frequency = v[2];
  row.damping = v[3];
  row.residual = v[4];
  row.has_speed_index = v[5] != 0.0;
  row.speed_index = v[6];
  row.mass_ratio = v[7];
  row.omega_alpha = v[8];
  for (std::size_t m = 0; m < row.peaks.size(); ++m)
    row.peaks[m] = {v[first_peak + 3 * m], v[first_peak + 1 + 3 * m], v[first_peak + 2 + 3 * m]};
  return row;
}

// A case's flight condition, for its speed index: the workflow loaded with the case's overrides
// (its density and speed). Without sweep.speed_index nothing needs it, and nothing is loaded.
ReferenceCondition caseReference(const RunOptions& options, PluginRegistry& registry,
                                 const SweepSettings& sweep, const std::vector<std::string>& more) {
  if (!sweep.speed_index.present) return {};
  std::vector<std::string> overrides = options.overrides;
  overrides.insert(overrides.end(), more.begin(), more.end());
  return loadWorkflow(options.workflow, registry, overrides).reference;
}

void writeTable(const std::filesystem::path& file, const std::string& text, const char* what) {
  if (root()) io::writeFileAtomically(file, text, what);
}

// One case of the sweep into case_dir, the sweep's overrides and these: resumed from its
// checkpoint when it is the stopped case of a resumed sweep and has one (a case stopped in its
// cruise has that of the unfinished cruise; one killed before any checkpoint has none), else
// afresh. (Under mpirun the ranks but the first read a resumed case's checkpoint from case_dir and
// write into their own scratch.)
int runCase(const RunOptions& options, const std::vector<std::string>& more,
            const std::filesystem::path& case_dir, bool resume_it) {
  RunOptions one;
  one.workflow = options.workflow;
  one.overrides = options.overrides;
  one.overrides.insert(one.overrides.end(), more.begin(), more.end());
  one.sweep_case = true;
  std::error_code ec;
  const bool begun = std::filesystem::exists(case_dir / kResolvedWorkflowFile, ec) &&
                     !std::filesystem::is_empty(case_dir / io::kCheckpointFolder, ec) && !ec;
  if (rootSays(resume_it && begun)) {
    one.resume = case_dir;
  } else {
    one.output = case_dir;
    one.force = true;
  }
  return run(one);
}

// Cases already done by a stopped sweep: the rows of its sweep.csv (rank 0's, on every rank).
std::size_t casesDone(const std::filesystem::path& table) {
  std::vector<double> lines{0.0};
  if (root()) {
    std::ifstream in(table);
    for (std::string line; std::getline(in, line);) lines[0] += line.empty() ? 0 : 1;
  }
  ranks().broadcast(lines);
  return lines[0] > 0 ? std::size_t(lines[0]) - 1 : 0;
}

// The confirmation stage (SweepSettings::confirm): the critical value and confirm_neighbours
// of the scan's values (sweep.values) either side of it, in increasing order, run again with each
// confirming model in place of the workflow's aerodynamics, into RUN_DIR/confirm_<n>/;
// RUN_DIR/confirm.csv (rewritten after each) puts their peaks beside the search's. A resumed sweep
// takes the rows of confirm.csv as done.
int confirmCritical(const RunOptions& options, PluginRegistry& registry, const Workflow& wf,
                    const std::vector<SweepRow>& rows, std::size_t critical,
                    const std::filesystem::path& dir, const std::shared_ptr<spdlog::logger>& log,
                    std::vector<render::SweepHistory>& critical_histories) {
  const SweepSettings& sweep = wf.sweep;
  // The critical row, and the scan's rows (not the refinement's) either side of its value, of
  // its combination of sweep.also.
  std::vector<const SweepRow*> scan;
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (k != critical && !rows[k].refined && rows[k].also == rows[critical].also)
      scan.push_back(&rows[k]);
  std::stable_sort(scan.begin(), scan.end(),
                   [](const SweepRow* a, const SweepRow* b) { return a->value < b->value; });
  const auto n = std::size_t(sweep.confirm_neighbours);
  std::vector<const SweepRow*> below, above;
  for (const SweepRow* r : scan) (r->value < rows[critical].value ? below : above).push_back(r);
  std::vector<const SweepRow*> sorted(below.end() - std::ptrdiff_t(std::min(n, below.size())),
                                      below.end());
  sorted.push_back(&rows[critical]);
  sorted.insert(sorted.end(), above.begin(),
                above.begin() + std::ptrdiff_t(std::min(n, above.size())));
  const std::size_t total = sweep.confirm.size() * sorted.size();
  const std::size_t done = options.resume ? casesDone(dir / "confirm.csv") : 0;
  // The first monitor's peaks and ratio, then each other monitor's.
  std::string table = fmt::format("case,model,{}", sweep.key);
  for (const std::string& m : sweep.monitors)
    table += fmt::format(",peak |{}| search,peak |{}| confirmed,ratio", m, m);
  table += "\n";
  std::size_t k = 0;
  log->info("confirming the critical {} = {:.9g} and {} value(s) either side with {} model(s)",
            sweep.key, rows[critical].value, n, sweep.confirm.size());
  for (const PluginSelection& model : sweep.confirm)
    for (std::size_t i = 0; i < sorted.size(); ++i, ++k) {
      const double value = sorted[i]->value;
      const int digits = int(std::to_string(total).size());
      const std::string name = fmt::format("confirm_{:0{}d}", k + 1, digits);
      const std::filesystem::path case_dir = dir / name;
      std::vector<std::string> overrides = {overrideOf(sweep, value),
                                            "aerodynamics=" + flowYaml(model, "model")};
      for (std::size_t d = 0; d < sweep.also.size(); ++d)
        overrides.push_back(sweep.also[d].key + "=" + rows[critical].also[d]);
      if (k >= done) {
        log->info("confirmation {} of {}: {} = {:.9g} with aerodynamics '{}', into {}", k + 1,
                  total, sweep.key, value, model.label, case_dir.string());
        if (const int status = runCase(options, overrides, case_dir, k == done && options.resume);
            status != kExitOk) {
          log->error(
              "the sweep stopped in confirmation {} ({} = {:.9g}, '{}', exit {}); `gustwb run {} "
              "--resume {}` continues it",
              k + 1, sweep.key, value, model.label, status, options.workflow.string(),
              dir.string());
          return status;
        }
      }
      const SweepRow confirmed =
          summarized(sweep, value, case_dir, caseReference(options, registry, sweep, overrides));
      if (sorted[i] == &rows[critical])
        critical_histories.push_back(
            {fmt::format("{} ({})", model.label, name), case_dir / kHistoryFile});
      table += fmt::format("{},{},{:.9g}", name, model.label, value);
      for (std::size_t m = 0; m < sweep.monitors.size(); ++m) {
        const double searched = sorted[i]->peak(m), peak = confirmed.peak(m);
        const double ratio = searched > 0.0 ? peak / searched : 0.0;
        table += fmt::format(",{:.9g},{:.9g},{:.6g}", searched, peak, ratio);
        log->info(
            "  {} = {:.6g}: peak |{}| {:.6g} with '{}' against {:.6g} searched (ratio {:.4f})",
            sweep.key, value, sweep.monitors[m], peak, model.label, searched, ratio);
      }
      table += "\n";
      if (k >= done) writeTable(dir / "confirm.csv", table, "the confirmation table");
    }
  writeTable(dir / "confirm.csv", table, "the confirmation table");
  log->info("wrote {}", (dir / "confirm.csv").string());
  return kExitOk;
}

}  // namespace

int runSweep(const RunOptions& options, const Workflow& wf, PluginRegistry& registry) {
  const SweepSettings& sweep = wf.sweep;
  RunLog run_log;
  if (!root()) run_log.silentRank();
  const auto& log = run_log.log;
  // Every case checked first: a value the key cannot take stops the sweep before it starts.
  for (std::size_t k = 0; k < sweep.values.size(); ++k) {
    std::vector<std::string> overrides = options.overrides;
    overrides.push_back(overrideOf(sweep, sweep.values[k]));
    try {
      loadWorkflow(options.workflow, registry, overrides);
    } catch (const Error& e) {
      std::vector<std::string> said;
      for (const auto& d : e.diagnostics())
        said.push_back(fmt::format("sweep case {} of {} ({}): {}", k + 1, sweep.values.size(),
                                   overrideOf(sweep, sweep.values[k]), d));
      throw Error(said);
    }
  }
  // And each value of sweep.also's keys (with the first value of the key).
  for (const auto& d : sweep.also)
    for (const auto& v : d.values) {
      std::vector<std::string> overrides = options.overrides;
      if (!sweep.values.empty()) overrides.push_back(overrideOf(sweep, sweep.values.front()));
      overrides.push_back(d.key + "=" + v);
      try {
        loadWorkflow(options.workflow, registry, overrides);
      } catch (const Error& e) {
        std::vector<std::string> said;
        for (const auto& m : e.diagnostics())
          said.push_back(fmt::format("sweep.also {} = {}: {}", d.key, v, m));
        throw Error(said);
      }
    }
  // And each confirming model as its cases will be given it.
  for (std::size_t m = 0; m < sweep.confirm.size() && !sweep.values.empty(); ++m) {
    std::vector<std::string> overrides = options.overrides;
    overrides.push_back(overrideOf(sweep, sweep.values.front()));
    overrides.push_back("aerodynamics=" + flowYaml(sweep.confirm[m], "model"));
    try {
      loadWorkflow(options.workflow, registry, overrides);
    } catch (const Error& e) {
      std::vector<std::string> said;
      for (const auto& d : e.diagnostics())
        said.push_back(fmt::format("sweep.confirm_with[{}] ('{}') as a case's aerodynamics: {}",
                                   m + 1, sweep.confirm[m].label, d));
      throw Error(said);
    }
  }
  const std::string resolved = resolvedYaml(wf);
  std::filesystem::path dir;
  RunDirectoryLock lock;
  std::size_t done = 0;
  std::vector<std::string> added;  // keys the sweep's build did not have (checkResumable)
  if (options.resume) {
    if (options.force || options.output)
      throw Error(
          "--resume continues a sweep in its own directory: give it without --output "
          "and --force");
    dir = std::filesystem::absolute(*options.resume);
    added = checkResumable(dir, resolved, "sweep", registry).added;
    if (root()) lock = RunDirectoryLock(dir);
    done = casesDone(dir / "sweep.csv");
  } else if (root()) {
    const std::filesystem::path planned = std::filesystem::absolute(
        options.output.value_or(std::filesystem::path("runs") / wf.case_name));
    PreparedRunDirectory prepared = prepareRunDirectory(planned, options.force);
    dir = prepared.path;
    lock = std::move(prepared.lock);
    io::writeFileAtomically(dir / kResolvedWorkflowFile, resolved, "the resolved workflow");
  }
  if (root()) run_log.addFile(dir / kLogFile, !options.resume);
  if (!added.empty())
    log->warn(
        "the sweep was begun by a build without {} of this build's keys, taken at their "
        "defaults: {}",
        added.size(), fmt::join(added, "; "));
  log->info("sweep of '{}' over {} values: {}", sweep.key, sweep.values.size(),
            fmt::join(sweep.values, ", "));
  std::vector<SweepRow> rows;
  const auto combinations = sweep.combinations();
  const std::size_t per_combination =
      sweep.values.size() + std::size_t(sweep.refine_cases) * sweep.monitors.size();
  const std::size_t total = combinations.size() * per_combination;
  // Case k at value, in combination c of sweep.also: run it (or resume it, or take it as done),
  // then its row; a status other than kExitOk stops the sweep.
  const auto runScanCase = [&](std::size_t k, std::size_t c, double value, bool refined) {
    const std::filesystem::path case_dir = dir / sweepCaseName(k, total);
    std::vector<std::string> overrides = {overrideOf(sweep, value)};
    std::string also_text;
    for (std::size_t d = 0; d < sweep.also.size(); ++d) {
      overrides.push_back(sweep.also[d].key + "=" + combinations[c][d]);
      also_text += fmt::format(", {} = {}", sweep.also[d].key, combinations[c][d]);
    }
    bool diverged = false;
    if (k >= done) {
      log->info("sweep case {} of {}: {} = {:.9g}{}, into {}", k + 1, total, sweep.key, value,
                also_text, case_dir.string());
      const int status = runCase(options, overrides, case_dir, k == done && options.resume);
      // A flutter sweep's case beyond the boundary may diverge (the flow, or the grid folding
      // under the growing motion): its history so far is its answer, fitted like the others'.
      diverged = status == kExitStopped && !sweep.damping_column.empty();
      if (diverged)
        log->warn(
            "sweep case {} ({} = {:.9g}{}) stopped: its history so far is fitted for the "
            "damping of '{}', and the sweep goes on",
            k + 1, sweep.key, value, also_text, sweep.damping_column);
      if (status != kExitOk && !diverged) {
        log->error(
            "the sweep stopped in case {} ({} = {:.9g}{}, exit {}); cases 1 to {} are in {}; "
            "`gustwb run {} --resume {}` continues it",
            k + 1, sweep.key, value, also_text, status, k, (dir / "sweep.csv").string(),
            options.workflow.string(), dir.string());
        return status;
      }
    }
    // A case that diverged (now, or before a resume: k < done) may be too short to fit.
    rows.push_back(summarized(sweep, value, case_dir,
                              caseReference(options, registry, sweep, overrides),
                              diverged || k < done ? log.get() : nullptr));
    rows.back().also = combinations[c];
    rows.back().refined = refined;
    rows.back().case_name = case_dir.filename().string();
    if (k >= done) writeTable(dir / "sweep.csv", sweepTable(sweep, rows), "the sweep table");
    return kExitOk;
  };
  for (std::size_t c = 0; c < combinations.size(); ++c) {
    const std::size_t first = rows.size();  // this combination's scan: rows first ..
    std::string also_text;
    for (std::size_t d = 0; d < sweep.also.size(); ++d)
      also_text += fmt::format(" ({} = {})", sweep.also[d].key, combinations[c][d]);
    for (std::size_t k = 0; k < sweep.values.size(); ++k)
      if (const int status = runScanCase(rows.size(), c, sweep.values[k], false); status != kExitOk)
        return status;
    if (sweep.refine_cases <= 0) continue;
    // The critical value found, not gridded, for each monitor in turn: golden-section steps
    // inside the bracket of the largest peak so far of this combination's cases (the scan's, and
    // the searches' before: with one monitor, the scan's) and its neighbours by value (a < m < b,
    // the peak at m the largest): the larger side is split 0.381966 of its length from m; the
    // larger of the new point and m is the bracket's middle after.
    for (std::size_t mi = 0; mi < sweep.monitors.size(); ++mi) {
      const std::string& monitor = sweep.monitors[mi];
      std::vector<std::size_t> by_value(rows.size() - first);
      std::iota(by_value.begin(), by_value.end(), first);
      std::stable_sort(by_value.begin(), by_value.end(),
                       [&](std::size_t p, std::size_t q) { return rows[p].value < rows[q].value; });
      std::size_t k = 0;
      for (std::size_t i = 0; i < by_value.size(); ++i)
        if (rows[by_value[i]].peak(mi) > rows[by_value[k]].peak(mi)) k = i;
      if (k == 0 || k + 1 == by_value.size()) {
        log->warn(
            "the largest peak |{}|{} is at the scan's end ({} = {:.9g}): no bracket to refine; "
            "widen sweep.values",
            monitor, also_text, sweep.key, rows[by_value[k]].value);
        continue;
      }
      double a = rows[by_value[k - 1]].value, m = rows[by_value[k]].value,
             b = rows[by_value[k + 1]].value;
      double peak = rows[by_value[k]].peak(mi);
      for (long r = 0; r < sweep.refine_cases; ++r) {
        const bool right = b - m > m - a;
        const double x = right ? m + 0.381966 * (b - m) : m - 0.381966 * (m - a);
        if (const int status = runScanCase(rows.size(), c, x, true); status != kExitOk)
          return status;
        if (rows.back().peak(mi) > peak) {
          (right ? a : b) = m;
          m = x;
          peak = rows.back().peak(mi);
        } else {
          (right ? b : a) = x;
        }
      }
      log->info(
          "refined{}: the largest peak |{}| = {:.6g} at {} = {:.6g}, bracketed in [{:.6g}, "
          "{:.6g}]",
          also_text, monitor, peak, sweep.key, m, a, b);
    }
  }
  writeTable(dir / "sweep.csv", sweepTable(sweep, rows), "the sweep table");
  // Each monitor's critical case over the whole sweep; the first monitor's is confirmed.
  std::size_t critical = 0;
  for (std::size_t mi = 0; mi < sweep.monitors.size(); ++mi) {
    std::size_t top = 0;
    for (std::size_t k = 0; k < rows.size(); ++k)
      if (rows[k].peak(mi) > rows[top].peak(mi)) top = k;
    std::string top_also;
    for (std::size_t d = 0; d < sweep.also.size(); ++d)
      top_also += fmt::format(", {} = {}", sweep.also[d].key, rows[top].also[d]);
    log->info("sweep done: the largest peak |{}| = {:.6g} at {} = {:.9g}{} (case {}); wrote {}",
              sweep.monitors[mi], rows[top].peak(mi), sweep.key, rows[top].value, top_also, top + 1,
              (dir / "sweep.csv").string());
    if (mi == 0) critical = top;
  }
  if (!sweep.damping_column.empty()) {
    if (const auto zero = zeroDampingCrossing(rows)) {
      log->info(
          "the damping of '{}' crosses zero at {} = {:.6g} (between cases {} and {}), "
          "frequency {:.6g} Hz",
          sweep.damping_column, sweep.key, zero->value, zero->before + 1, zero->before + 2,
          zero->frequency_hz);
      if (zero->has_speed_index)
        log->info(
            "the flutter point: speed index V/(b_s omega_alpha sqrt(mu)) = {:.4f}, "
            "omega/omega_alpha = {:.4f}",
            zero->speed_index, zero->frequency_ratio);
    } else
      log->info("the damping of '{}' does not go from positive to negative between cases",
                sweep.damping_column);
  }
  // The critical case of each combination of sweep.also, then its confirmations: their
  // histories in one plot.
  std::vector<render::SweepHistory> critical_histories;
  for (const auto& combination : combinations) {
    const SweepRow* top = nullptr;
    for (const SweepRow& r : rows)
      if (r.also == combination && (!top || r.peak() > top->peak())) top = &r;
    if (!top) continue;
    std::string label = fmt::format("{} ({}, {} = {:.6g}", wf.aerodynamics.entry->name,
                                    top->case_name, sweep.key, top->value);
    for (std::size_t d = 0; d < sweep.also.size(); ++d)
      label += fmt::format(", {} = {}", sweep.also[d].key, combination[d]);
    critical_histories.push_back({label + ")", dir / top->case_name / kHistoryFile});
  }
  if (!sweep.confirm.empty())
    if (const int status =
            confirmCritical(options, registry, wf, rows, critical, dir, log, critical_histories);
        status != kExitOk)
      return status;
  if (!root()) return kExitOk;
  render::RunRenderer renderer(wf, dir, log, std::nullopt);
  renderer.drawSweep(sweep, rows, critical_histories);
  renderer.report();
  return kExitOk;
}

}  // namespace gustwb::app
