#include "case/resume_compatibility.hpp"

#include <fstream>
#include <iterator>
#include <map>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "case/workflow.hpp"
#include "gustwb/error.hpp"
#include "io/byte_stream.hpp"
#include "io/run_directory.hpp"
#include "io/yaml_tree.hpp"

namespace gustwb {

namespace {

// What a run may be resumed with changed: the steps still to come, the output, and how the work
// is spread over threads (which never changes the bits).
bool mayChange(const std::string& path) {
  for (const char* section : {"output", "parallel"})
    if (path == section || path.rfind(std::string(section) + ".", 0) == 0) return true;
  return path == "time.steps";
}

void flatten(const io::YamlNode& node, const std::string& path,
             std::vector<std::pair<std::string, std::string>>& out) {
  if (mayChange(path)) return;
  switch (node.kind) {
    case io::YamlNode::Kind::Map:
      for (const auto& e : node.entries)
        flatten(e.second, path.empty() ? e.first.scalar : path + "." + e.first.scalar, out);
      return;
    case io::YamlNode::Kind::Sequence:
      for (std::size_t n = 0; n < node.items.size(); ++n)
        flatten(node.items[n], path + "[" + std::to_string(n) + "]", out);
      return;
    case io::YamlNode::Kind::Scalar:
      out.emplace_back(path, node.scalar);
      return;
    case io::YamlNode::Kind::Null:
      out.emplace_back(path, "~");
      return;
  }
}

std::vector<std::pair<std::string, std::string>> flattened(const std::string& yaml,
                                                           const std::string& label) {
  std::vector<std::string> diagnostics;
  const io::YamlNode root = io::parseYaml(yaml, label, diagnostics);
  std::vector<std::pair<std::string, std::string>> out;
  flatten(root, "", out);
  return out;
}

}  // namespace

std::uint64_t pastHash(const std::string& resolved_yaml) {
  std::string text;
  for (const auto& [path, value] : flattened(resolved_yaml, "the resolved workflow"))
    text += path + ": " + value + "\n";
  return io::fnv1a(text);
}

std::vector<std::string> pastDifferences(const std::string& run_yaml,
                                         const std::string& given_yaml) {
  const auto run = flattened(run_yaml, "the run's workflow.resolved.yaml");
  const auto given = flattened(given_yaml, "the workflow given");
  const std::map<std::string, std::string> in_run(run.begin(), run.end()),
      in_given(given.begin(), given.end());
  std::vector<std::string> out;
  for (const auto& [path, value] : run) {
    const auto it = in_given.find(path);
    if (it == in_given.end())
      out.push_back(path + ": " + value + " in the run, not given");
    else if (it->second != value)
      out.push_back(path + ": " + value + " in the run, " + it->second + " given");
  }
  for (const auto& [path, value] : given)
    if (!in_run.count(path)) out.push_back(path + ": " + value + " given, not in the run");
  return out;
}

ResumableRun checkResumable(const std::filesystem::path& dir, const std::string& given_yaml,
                            const std::string& what, PluginRegistry& registry) {
  const std::filesystem::path file = dir / kResolvedWorkflowFile;
  std::ifstream in(file);
  if (!std::filesystem::exists(file) || !in)
    throw Error(fmt::format("--resume {}: not a gustwb run directory (it has no {})", dir.string(),
                            kResolvedWorkflowFile));
  ResumableRun past;
  past.stored.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  // Only what does not change the past may differ: the number of steps and the output settings.
  std::vector<std::string> differ = pastDifferences(past.stored, given_yaml);
  if (differ.empty()) return past;
  // The run's workflow as this build reads it: the keys its build did not have, at their
  // defaults. If that is the workflow given, only those keys differed.
  std::string now, unreadable;
  try {
    now = resolvedYaml(loadWorkflow(file, registry));
  } catch (const Error& e) {
    unreadable = fmt::format(
        "; nor does this build read that file (was the {} begun by another "
        "build?): {}",
        what, e.what());
  }
  if (!now.empty()) {
    const std::vector<std::string> still = pastDifferences(now, given_yaml);
    if (still.empty()) {
      const auto then = flattened(past.stored, "the run's workflow.resolved.yaml");
      const std::map<std::string, std::string> in_run(then.begin(), then.end());
      for (const auto& [path, value] : flattened(now, "the run's workflow as this build reads it"))
        if (!in_run.count(path)) past.added.push_back(path + ": " + value);
      return past;
    }
    differ = still;
  }
  throw Error(
      fmt::format("--resume {}: the workflow differs from the {}'s ({}) in {} that shaped what was "
                  "computed: {}; a resume may change only time.steps and the output and parallel "
                  "sections{}",
                  dir.string(), what, file.string(),
                  differ.size() == 1 ? "a key" : std::to_string(differ.size()) + " keys",
                  fmt::join(differ, "; "), unreadable));
}

}  // namespace gustwb
