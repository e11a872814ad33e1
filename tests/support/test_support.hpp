// What the tests share: the SST flight condition, one registry of every plugin found, the
// example configuration of each plugin, and gtest-friendly names.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gustwb/euler_flux.hpp"
#include "gustwb/flux_scheme.hpp"
#include "gustwb/plugin.hpp"
#include "io/yaml_tree.hpp"
#include "params/validate.hpp"
#include "plugin/registry.hpp"

namespace gustwb::test {

// M 0.9 at 9000 m ISA, the paper's SST reference geometry.
const ReferenceCondition& sstReference();
// A context with the SST reference and a logger that writes nowhere.
PluginContext quietContext();
// Built-ins plus every plugin in the default search path; loaded once.
PluginRegistry& registry();
// Names of the plugins of a kind in registry(); evaluated when gtest instantiates suites.
std::vector<std::string> discover(PluginKind kind);
// "one_minus_cosine" -> "OneMinusCosine" (gtest names are alphanumeric).
std::string gtestName(const std::string& name);

// One face through a flux plugin's batched interface, per unit area.
euler::Conserved faceFlux(const FluxScheme& s, const euler::Primitive& l, const euler::Primitive& r,
                          const euler::Face& f, const GasModel& gas);

// The example configuration of a plugin: its section of example.yaml (beside its sources).
struct Example {
  std::string file;           // "" when the plugin has none
  io::YamlNode section;       // the kind's section
  std::filesystem::path dir;  // resolves relative paths
};
// gustwb_add_plugin writes lib<target>.example beside each library it builds (in gustwb's tree or
// outside it): the path of the example.yaml next to the plugin's sources, "" if none.
std::string exampleFileOf(const PluginEntry& entry);
Example example(PluginKind kind, const std::string& name);

// Validates a section for a plugin; diagnostics collects what is wrong.
ParamSet validate(const PluginEntry& entry, const io::YamlNode& section,
                  const std::filesystem::path& dir, Diagnostics& diagnostics);

// A flux plugin built with its defaults, kept for the life of the process.
const FluxScheme& fluxScheme(const std::string& name);

// Parses YAML text (for tests that write their input inline).
io::YamlNode parse(const std::string& text, std::vector<std::string>* diagnostics = nullptr);

// A plugin of interface I built from inline YAML parameters (its section's body), with the
// quiet context; a test fails (gtest ADD_FAILURE) if the parameters do not validate.
template <class I>
std::unique_ptr<I> makePlugin(const std::string& name, const std::string& yaml) {
  PluginRegistry& r = registry();
  const PluginEntry& e = r.find(I::kind, name);
  Diagnostics d;
  const ParamSet p = validate(e, parse(yaml), ".", d);
  if (!d.empty()) ADD_FAILURE() << name << ": " << d.messages.front();
  return r.create<I>(e, p, quietContext());
}

// A temporary folder removed when the object goes.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace gustwb::test
