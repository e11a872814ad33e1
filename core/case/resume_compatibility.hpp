// What a --resume may change. A resumed run continues from a checkpoint, so every key that
// shaped what was computed up to it must be as it was; the keys that only say how long to go on
// and what to write (time.steps and the whole output section) may change, so that a finished
// 80-step run can be taken on to 120 steps (issue 21).
//
// Both work on resolved workflows (case/workflow.hpp's resolvedYaml: every key written out), read
// back as YAML and flattened to "section.key: value" lines in file order.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace gustwb {

class PluginRegistry;

// The checkpoints' workflow hash: FNV-1a of the flattened keys a resume may not change.
std::uint64_t pastHash(const std::string& resolved_yaml);

// The keys a resume may not change that differ between the run's resolved workflow and the one
// given: "time.dt: 0.05 in the run, 0.1 given" (a key only in one: "... not in the run").
std::vector<std::string> pastDifferences(const std::string& run_yaml,
                                         const std::string& given_yaml);

// What a resume continues. A run begun by an earlier build lacks the keys added since (a new
// plugin parameter, a new grid key). Read back through this build's parameters its workflow has
// them at their defaults, and a new key's default is, by this project's rule, what the code
// did before the key (the same-bits check of every stop shows it): so such a run resumes.
struct ResumableRun {
  std::string stored;  // the run's workflow.resolved.yaml, as its build wrote it
  // "path: value" of each key this build has that the run's did not, at this build's default
  // (empty for a run this build began)
  std::vector<std::string> added;
};

// The check of `--resume DIR` that every resumed thing (a run, a sweep) makes: DIR holds a
// resolved workflow (workflow.resolved.yaml) and it differs from `given_yaml` only where a resume
// may, or in keys it lacks that are at their defaults in `given_yaml`. Throws gustwb::Error
// naming DIR and every key that differs. what: "run" or "sweep", for the message. registry: the
// plugins, to read the run's workflow as this build would.
ResumableRun checkResumable(const std::filesystem::path& dir, const std::string& given_yaml,
                            const std::string& what, PluginRegistry& registry);

}  // namespace gustwb
