#include "support/test_support.hpp"

#include <fstream>
#include <map>
#include <random>

#include <spdlog/sinks/null_sink.h>

#include "atmosphere/isa.hpp"
#include "expected_plugins.hpp"

namespace gustwb::test {

const ReferenceCondition& sstReference() {
  static const ReferenceCondition r = isa::flightCondition(
      0.9, 9000.0, 2.14 * 3.14159265358979323846 / 180.0, 2.754, 10.12, {6.05266, 0.0, 0.0});
  return r;
}

PluginContext quietContext() {
  static auto log = std::make_shared<spdlog::logger>(
      "gustwb.test", std::make_shared<spdlog::sinks::null_sink_mt>());
  PluginContext context;
  context.reference = &sstReference();
  context.log = log;
  context.create = [](PluginKind kind, const NestedParams& chosen) {
    const PluginEntry& entry = registry().find(kind, chosen.plugin);
    return registry().createObject(entry, chosen.params, quietContext());
  };
  return context;
}

PluginRegistry& registry() {
  static PluginRegistry* r = [] {
    auto* reg = new PluginRegistry();  // lives as long as the process, like the libraries
    reg->addBuiltins();
    reg->loadFolders(pluginSearchPath());
    return reg;
  }();
  return *r;
}

euler::Conserved faceFlux(const FluxScheme& s, const euler::Primitive& l, const euler::Primitive& r,
                          const euler::Face& f, const GasModel& gas) {
  const double area = 1.0;
  double m, mx, my, mz, e;
  const FaceStates in{1,    &l.rho, &l.u, &l.v,  &l.w,  &l.p,  &r.rho, &r.u,
                      &r.v, &r.w,   &r.p, &f.nx, &f.ny, &f.nz, &area,  &f.v_g};
  s.flux(gas, in, FaceFluxes{&m, &mx, &my, &mz, &e});
  return {m, mx, my, mz, e};
}

std::vector<std::string> discover(PluginKind kind) {
  return registry().names(kind);
}

std::string gtestName(const std::string& name) {
  std::string out;
  bool upper = true;
  for (char ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) {
      upper = true;
      continue;
    }
    out += upper ? char(std::toupper(static_cast<unsigned char>(ch))) : ch;
    upper = false;
  }
  return out;
}

std::string exampleFileOf(const PluginEntry& entry) {
  if (entry.file.empty() || entry.file.front() == '<') return {};  // "<built-in>"
  std::ifstream in(std::filesystem::path(entry.file).replace_extension(".example"));
  std::string line;
  std::getline(in, line);
  return line;
}

Example example(PluginKind kind, const std::string& name) {
  Example ex;
  ex.file = exampleFileOf(registry().find(kind, name));
  if (ex.file.empty() || !std::filesystem::exists(ex.file)) {
    ex.file.clear();
    return ex;
  }
  std::vector<std::string> diagnostics;
  const io::YamlNode root = io::loadYamlFile(ex.file, diagnostics);
  if (const io::YamlNode* section = root.find(toString(kind))) ex.section = *section;
  ex.dir = std::filesystem::path(ex.file).parent_path();
  return ex;
}

ParamSet validate(const PluginEntry& entry, const io::YamlNode& section,
                  const std::filesystem::path& dir, Diagnostics& diagnostics) {
  const std::string owner = std::string(toString(entry.kind)) + " plugin '" + entry.name + "'";
  return validateSection(entry.schema, &section,
                         SectionRef{std::string(toString(entry.kind)), owner, section.where}, dir,
                         diagnostics, {"plugin", "model"});
}

const FluxScheme& fluxScheme(const std::string& name) {
  static std::map<std::string, std::unique_ptr<FluxScheme>> made;
  auto& f = made[name];
  if (!f) {
    const PluginEntry& e = registry().find(PluginKind::Flux, name);
    Diagnostics d;
    io::YamlNode empty;
    empty.kind = io::YamlNode::Kind::Map;
    f = registry().create<FluxScheme>(e, validate(e, empty, ".", d), quietContext());
  }
  return *f;
}

io::YamlNode parse(const std::string& text, std::vector<std::string>* diagnostics) {
  std::vector<std::string> local;
  return io::parseYaml(text, "test.yaml", diagnostics ? *diagnostics : local);
}

TempDir::TempDir() {
  std::random_device device;
  path_ = std::filesystem::temp_directory_path() /
          ("gustwb-test-" + std::to_string(device()) + std::to_string(device()));
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

}  // namespace gustwb::test
