// What every plugin object is and how a plugin library registers what it provides.
//
// A plugin library exports one extern "C" entry point (see plugin_abi.hpp) whose register_all
// callback adds one or more (kind, name, summary, schema, factory) entries to the registrar.
// Kind and name come from here, never from the file name.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include <spdlog/logger.h>

#include "gustwb/export.hpp"
#include "gustwb/geometry.hpp"
#include "gustwb/params.hpp"
#include "gustwb/reference.hpp"

namespace gustwb {

enum class PluginKind { Flux, Turbulence, Structure, Gust, Aerodynamics };

GUSTWB_API std::string_view toString(PluginKind kind);

// Base of every object a factory makes; its virtual destructor is defined in the core, so the
// typeinfo of every interface lives in one place (dynamic_cast and catch work across plugins).
class GUSTWB_API PluginObject {
 public:
  virtual ~PluginObject();
};

// What the host hands a factory besides the validated parameters.
struct PluginContext {
  const ReferenceCondition* reference = nullptr;  // the flight condition, SI; never null
  std::shared_ptr<spdlog::logger> log;            // "gustwb.<kind>.<name>"; never null
  // Builds the plugin a Plugin parameter names (the flux scheme of a flow model, say); set by
  // the host, may be empty where nothing nests plugins.
  std::function<std::unique_ptr<PluginObject>(PluginKind, const NestedParams&)> create;
  std::filesystem::path output_dir;  // the run directory; empty when only checking
  // The workflow's geometry section (gustwb/geometry.hpp), the aircraft in the body frame [m];
  // null when the workflow has none.
  const AircraftGeometry* geometry = nullptr;
  // Threads the plugin may spread its own work over (the workflow's parallel.threads, >= 1);
  // its results must not depend on the number.
  int threads = 1;
};

// The plugin of kind Interface::kind that a Plugin parameter names.
template <class Interface>
std::unique_ptr<Interface> createPlugin(const PluginContext& context, const NestedParams& chosen) {
  if (!context.create)
    throw Error("cannot build " + std::string(toString(Interface::kind)) + " plugin '" +
                chosen.plugin + "': this host does not build nested plugins");
  std::unique_ptr<PluginObject> object = context.create(Interface::kind, chosen);
  auto* typed = dynamic_cast<Interface*>(object.get());
  if (!typed)
    throw Error(std::string(toString(Interface::kind)) + " plugin '" + chosen.plugin +
                "' made an object that does not implement its interface");
  object.release();
  return std::unique_ptr<Interface>(typed);
}

using PluginFactory =
    std::function<std::unique_ptr<PluginObject>(const ParamSet&, const PluginContext&)>;

class GUSTWB_API PluginRegistrar {
 public:
  virtual ~PluginRegistrar();
  virtual void add(PluginKind kind, std::string name, std::string summary, ParamSchema schema,
                   PluginFactory factory) = 0;

  // Registers Impl, which derives from one interface (that gives the kind), provides
  // `static ParamSchema schema()` and is constructible from (const ParamSet&, const
  // PluginContext&).
  template <class Impl>
  void add(std::string name, std::string summary) {
    add(Impl::kind, std::move(name), std::move(summary), Impl::schema(),
        [](const ParamSet& params, const PluginContext& context) -> std::unique_ptr<PluginObject> {
          return std::make_unique<Impl>(params, context);
        });
  }
};

}  // namespace gustwb
