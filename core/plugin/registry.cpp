#include "plugin/registry.hpp"

#include "plugin/elf_image.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include <spdlog/spdlog.h>

#include "params/suggest.hpp"

namespace gustwb {

void registerCoreBuiltins(PluginRegistrar& registrar);  // aero/builtins.cpp

namespace {

class CollectingRegistrar final : public PluginRegistrar {
 public:
  void add(PluginKind kind, std::string name, std::string summary, ParamSchema schema,
           PluginFactory factory) override {
    PluginEntry entry;
    entry.kind = kind;
    entry.name = std::move(name);
    entry.summary = std::move(summary);
    entry.schema = std::move(schema);
    entry.factory = std::move(factory);
    added.push_back(std::move(entry));
  }
  std::vector<PluginEntry> added;
};

const GustwbPluginInfo* builtinInfo() {
  static const GustwbPluginInfo info{GUSTWB_PLUGIN_ABI, sizeof(GustwbPluginInfo),
                                     GUSTWB_BUILD_TAG,  "gustwb-core",
                                     "0.1.0",           &registerCoreBuiltins};
  return &info;
}

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

}  // namespace

void PluginRegistry::addBuiltins() {
  addLibrary(builtinInfo(), "<built-in>");
}

void PluginRegistry::addLibrary(const GustwbPluginInfo* info, const std::string& label) {
  if (!info) throw Error("plugin " + quoted(label) + ": gustwb_plugin_info() returned nothing");
  if (info->abi != GUSTWB_PLUGIN_ABI)
    throw Error("plugin " + quoted(label) + " was built for plugin ABI " +
                std::to_string(info->abi) + ", but this gustwb supports ABI " +
                std::to_string(GUSTWB_PLUGIN_ABI) + ": rebuild the plugin against this gustwb");
  if (info->info_size < sizeof(GustwbPluginInfo))
    throw Error("plugin " + quoted(label) + " has a descriptor of " +
                std::to_string(info->info_size) + " bytes, expected at least " +
                std::to_string(sizeof(GustwbPluginInfo)));
  const std::string host_tag = GUSTWB_BUILD_TAG;
  const std::string tag = info->build_tag ? info->build_tag : "";
  if (tag != host_tag)
    throw Error("plugin " + quoted(label) + " has build tag '" + tag + "', expected '" + host_tag +
                "': rebuild the plugin with the same toolchain and headers as the core");
  const std::string library = info->library_name ? info->library_name : "";
  if (!info->register_all)
    throw Error("plugin " + quoted(label) + " (" + library + ") has no register_all callback");

  CollectingRegistrar registrar;
  try {
    info->register_all(registrar);
  } catch (const std::exception& e) {
    throw Error("plugin " + quoted(label) + " (" + library +
                ") threw while registering: " + e.what());
  } catch (...) {
    throw Error("plugin " + quoted(label) + " (" + library +
                ") threw a non-standard exception while registering");
  }
  if (registrar.added.empty())
    throw Error("plugin " + quoted(label) + " (" + library + ") registered nothing");

  for (auto& entry : registrar.added) {
    if (const PluginEntry* other = tryFind(entry.kind, entry.name))
      throw Error("duplicate " + std::string(toString(entry.kind)) + " plugin '" + entry.name +
                  "': registered by " + quoted(other->file) + " and by " + quoted(label));
    for (const auto& earlier : registrar.added) {
      if (&earlier == &entry) break;
      if (earlier.kind == entry.kind && earlier.name == entry.name)
        throw Error("duplicate " + std::string(toString(entry.kind)) + " plugin '" + entry.name +
                    "': registered twice by " + quoted(label));
    }
    const auto problems = entry.schema.selfCheck();
    if (!problems.empty())
      throw Error("plugin " + quoted(label) + ": " + std::string(toString(entry.kind)) + " '" +
                  entry.name + "' declares an invalid schema: " + joinNames(problems));
    entry.library_name = library;
    entry.library_version = info->library_version ? info->library_version : "";
    entry.file = label;
  }
  for (auto& entry : registrar.added) {
    spdlog::debug("registered {} plugin '{}' from {}", toString(entry.kind), entry.name, label);
    entries_.push_back(std::move(entry));
  }
}

void PluginRegistry::loadFile(const std::filesystem::path& file) {
  const std::string label = file.string();
  checkElfImage(file);  // a damaged file would crash the dynamic loader
  dlerror();
  void* handle = dlopen(label.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    throw Error("cannot load plugin library " + quoted(label) + ": " +
                (why ? why : "unknown dlopen error"));
  }
  // Never dlclose: objects made by the plugin may outlive any scope we could close it in.
  dlerror();
  void* symbol = dlsym(handle, GUSTWB_PLUGIN_ENTRY_NAME);
  if (!symbol)
    throw Error(quoted(label) + " is not a gustwb plugin: it has no entry point '" +
                GUSTWB_PLUGIN_ENTRY_NAME + "'");
  using Entry = const GustwbPluginInfo* (*)();
  Entry entry = nullptr;
  static_assert(sizeof(entry) == sizeof(symbol));
  std::memcpy(&entry, &symbol, sizeof entry);
  const GustwbPluginInfo* info = nullptr;
  try {
    info = entry();
  } catch (...) {
    throw Error("plugin " + quoted(label) + ": gustwb_plugin_info() threw");
  }
  addLibrary(info, label);
}

void PluginRegistry::loadFolders(const std::vector<std::filesystem::path>& folders) {
  for (const auto& folder : folders) {
    if (std::find(folders_.begin(), folders_.end(), folder) != folders_.end()) continue;
    folders_.push_back(folder);
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) {
      spdlog::warn("plugin folder {} does not exist (or is not a folder): nothing loaded from it",
                   folder.string());
      continue;
    }
    spdlog::debug("searching plugin folder {}", folder.string());
    std::vector<std::filesystem::path> files;
    for (const auto& item : std::filesystem::directory_iterator(folder, ec)) {
      const std::string name = item.path().filename().string();
      if (name.rfind("libgustwb_", 0) == 0 && item.path().extension() == ".so")
        files.push_back(item.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& file : files) loadFile(file);
  }
}

const PluginEntry* PluginRegistry::tryFind(PluginKind kind, std::string_view name) const {
  for (const auto& e : entries_)
    if (e.kind == kind && e.name == name) return &e;
  return nullptr;
}

std::vector<std::string> PluginRegistry::names(PluginKind kind) const {
  std::vector<std::string> out;
  for (const auto& e : entries_)
    if (e.kind == kind) out.push_back(e.name);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<const PluginEntry*> PluginRegistry::entries(PluginKind kind) const {
  std::vector<const PluginEntry*> out;
  for (const auto& e : entries_)
    if (e.kind == kind) out.push_back(&e);
  std::sort(out.begin(), out.end(), [](auto* a, auto* b) { return a->name < b->name; });
  return out;
}

const PluginEntry& PluginRegistry::find(PluginKind kind, std::string_view name) const {
  if (const PluginEntry* e = tryFind(kind, name)) return *e;
  const auto known = names(kind);
  std::string message =
      "no " + std::string(toString(kind)) + " plugin named '" + std::string(name) + "'";
  const std::string hint = suggest(name, known);
  if (!hint.empty()) message += "; did you mean '" + hint + "'?";
  message += " Registered " + std::string(toString(kind)) + " plugins: " + joinNames(known) + ".";
  std::vector<std::string> folders;
  for (const auto& f : folders_) folders.push_back(f.string());
  message += " Folders searched: " + joinNames(folders) +
             " (add folders with GUSTWB_PLUGIN_PATH or plugins.paths in the workflow).";
  throw Error(message);
}

std::unique_ptr<PluginObject> PluginRegistry::createObject(const PluginEntry& entry,
                                                           const ParamSet& params,
                                                           const PluginContext& context) const {
  try {
    auto object = entry.factory(params, context);
    if (!object)
      throw Error(std::string(toString(entry.kind)) + " plugin '" + entry.name + "' (" +
                  entry.file + ") made no object");
    return object;
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(std::string(toString(entry.kind)) + " plugin '" + entry.name + "' (" + entry.file +
                ") failed to construct: " + e.what());
  }
}

void PluginRegistry::throwWrongInterface(const PluginEntry& entry) const {
  throw Error(std::string(toString(entry.kind)) + " plugin '" + entry.name + "' (" + entry.file +
              ") made an object that does not implement the " + std::string(toString(entry.kind)) +
              " interface");
}

std::optional<PluginKind> pluginKindNamed(std::string_view name) {
  for (PluginKind k : {PluginKind::Flux, PluginKind::Turbulence, PluginKind::Structure,
                       PluginKind::Gust, PluginKind::Aerodynamics})
    if (toString(k) == name) return k;
  return std::nullopt;
}

std::function<const ParamSchema*(const std::string&, const std::string&, std::string&)>
pluginLookup(const PluginRegistry& registry) {
  return [&registry](const std::string& kind, const std::string& name,
                     std::string& error) -> const ParamSchema* {
    const auto k = pluginKindNamed(kind);
    if (!k) {
      error = "unknown plugin kind '" + kind + "'";
      return nullptr;
    }
    if (const PluginEntry* e = registry.tryFind(*k, name)) return &e->schema;
    try {
      registry.find(*k, name);
    } catch (const Error& e) {
      error = e.what();
    }
    return nullptr;
  };
}

std::filesystem::path corePluginFolder() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&corePluginFolder), &info) && info.dli_fname) {
    std::error_code ec;
    auto lib = std::filesystem::weakly_canonical(info.dli_fname, ec);
    if (!ec) return lib.parent_path() / "gustwb" / "plugins";
  }
  return {};
}

std::vector<std::filesystem::path> pluginSearchPath(
    const std::vector<std::filesystem::path>& workflow_folders) {
  std::vector<std::filesystem::path> out = workflow_folders;
  if (const char* env = std::getenv("GUSTWB_PLUGIN_PATH")) {
    std::string list = env;
    std::size_t start = 0;
    while (start <= list.size()) {
      const std::size_t end = std::min(list.find(':', start), list.size());
      if (end > start) out.emplace_back(list.substr(start, end - start));
      start = end + 1;
    }
  }
  const auto core = corePluginFolder();
  if (!core.empty()) out.push_back(core);
  return out;
}

}  // namespace gustwb
