#include "case/workflow.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "atmosphere/isa.hpp"
#include "io/yaml_tree.hpp"
#include "params/suggest.hpp"
#include "params/validate.hpp"

namespace gustwb {

ParamSchema referenceSchema() {
  ParamSchema s;
  s.real("mach").unit("-").required().above(0.0).atMost(10.0).doc("Flight Mach number M_inf");
  s.real("altitude_m")
      .unit("m")
      .optional()
      .atLeast(0.0)
      .atMost(20000.0)
      .doc(
          "Geopotential altitude; the ISA gives density, temperature and speed of sound (or "
          "density_kg_m3 and temperature_k instead)");
  s.real("density_kg_m3")
      .unit("kg/m^3")
      .optional()
      .above(0.0)
      .atMost(100.0)
      .doc(
          "A wind tunnel's static density rho_inf, with temperature_k, in place of altitude_m "
          "(air as the ISA's: R, gamma, Sutherland's law)");
  s.real("temperature_k")
      .unit("K")
      .optional()
      .above(0.0)
      .atMost(3000.0)
      .doc("A wind tunnel's static temperature T_inf, with density_kg_m3");
  s.real("alpha_deg")
      .unit("deg")
      .required()
      .atLeast(-30.0)
      .atMost(30.0)
      .doc("Cruise angle of attack");
  s.real("chord_m").unit("m").required().above(0.0).doc(
      "Mean aerodynamic chord c: the reference length of every nondimensional quantity");
  s.real("area_m2").unit("m^2").required().above(0.0).doc("Reference area S");
  s.realList("moment_point_m")
      .unit("m")
      .size(3)
      .required()
      .doc("Moment reference point, body frame (x aft from the nose, y to port, z up)");
  return s;
}

ParamSchema timeSchema() {
  ParamSchema s;
  s.real("dt").unit("c/V").required().above(0.0).doc("Time step, nondimensional (chords flown)");
  s.integer("steps").unit("-").required().atLeast(0).atMost(1e8).doc(
      "Number of time steps (0: the cruise solution only)");
  s.integer("subiterations")
      .unit("-")
      .byDefault(3)
      .atLeast(1)
      .atMost(1000)
      .doc(
          "Subiterations p per step of Eqs. 2 and 6 (the paper uses 3); with subiteration_orders "
          "the least number");
  s.real("subiteration_orders")
      .unit("orders")
      .byDefault(0.0)
      .atLeast(0.0)
      .atMost(16.0)
      .doc(
          "Go on subiterating until the flow's subiteration residual has fallen this many orders "
          "in the step (0: exactly `subiterations`)");
  s.integer("max_subiterations")
      .unit("-")
      .byDefault(50)
      .atLeast(1)
      .atMost(1000)
      .doc("The most subiterations a step takes with subiteration_orders");
  s.real("phi").unit("-").byDefault(0.5).atLeast(0.0).atMost(1.0).doc(
      "Time-differencing parameter of Eqs. 2 and 6: 0.5 second-order backward, 0 backward Euler");
  return s;
}

ParamSchema outputSchema() {
  ParamSchema s;
  s.integer("history_every")
      .unit("steps")
      .byDefault(1)
      .atLeast(1)
      .doc("Write a row of history.csv every N steps");
  s.real("progress_every_s")
      .unit("s")
      .byDefault(2.0)
      .atLeast(0.0)
      .doc("Wall-clock seconds between progress lines on the console (0: every step)");
  s.integer("checkpoint_every")
      .unit("steps")
      .byDefault(100)
      .atLeast(0)
      .doc("Write a checkpoint every N steps (0: only at the end and when stopped by a signal)");
  s.integer("checkpoints_kept")
      .unit("-")
      .byDefault(3)
      .atLeast(1)
      .atMost(1000)
      .doc("Keep the newest N checkpoints in RUN_DIR/checkpoints/");
  s.integer("fields_every")
      .unit("steps")
      .byDefault(0)
      .atLeast(0)
      .doc(
          "Write the flow fields (RUN_DIR/fields/, VTK) and their images every N steps; the cruise "
          "and the last step always (0: only those). Only a flow solver has fields");
  s.boolean("images").byDefault(true).doc(
      "Draw the pressure and deformation images of every field output and the time-history "
      "plots (PNG, off screen) into RUN_DIR/images/ and RUN_DIR/plots/");
  s.choice("camera")
      .oneOf({"top", "side", "front", "isometric"})
      .byDefault("isometric")
      .doc("Camera of the 3D surface images (a 2D section is always seen from its side)");
  s.real("deformation_scale")
      .unit("-")
      .byDefault(1.0)
      .above(0.0)
      .doc("Magnification of the displacement in the deformation images (stated in each image)");
  s.realList("cp_range")
      .unit("-")
      .size(2)
      .optional()
      .doc(
          "The Cp of the pressure images' colour bar, [lowest, highest], the same in every frame "
          "(default: the range of the first frame drawn, the cruise)");
  return s;
}

ParamSchema speedIndexSchema() {
  ParamSchema s;
  s.real("semichord_m")
      .unit("m")
      .required()
      .above(0.0)
      .doc("b_s, the speed index's reference semichord (the AGARD 445.6's: the root's)");
  s.integer("torsion_mode")
      .unit("-")
      .required()
      .atLeast(1)
      .atMost(1000)
      .doc(
          "The mode q_i whose circular frequency is omega_alpha (the first torsion), as each "
          "case's modes.csv gives it");
  s.real("panel_mass_kg")
      .unit("kg")
      .required()
      .above(0.0)
      .doc("m, the structure's mass in the mass ratio mu = m / (rho V_a)");
  s.real("air_volume_m3")
      .unit("m^3")
      .required()
      .above(0.0)
      .doc(
          "V_a, the volume of air in the mass ratio (the AGARD 445.6's: the frustum of a cone "
          "with the root and tip chords as diameters and the semispan as height)");
  return s;
}

ParamSchema sweepSchema() {
  ParamSchema s;
  s.string("key").required().doc(
      "The workflow key the sweep varies, as --set names it (gust.gradient_chords, "
      "reference.altitude_m, aerodynamics.cm_q_per_rad)");
  s.realList("values").required().doc("Its values, one case each (RUN_DIR/case_<n>/), in order");
  s.string("damping_column")
      .optional()
      .doc(
          "A history column whose least damped mode's frequency and damping ratio each case "
          "reports "
          "(matrix pencil), and where the damping changes sign between cases (flutter)");
  s.real("damping_from_chords")
      .unit("c/V")
      .byDefault(0.0)
      .atLeast(0.0)
      .doc("The damping fit's window starts at this time (after the excitation)");
  s.real("damping_floor")
      .unit("-")
      .byDefault(1e-3)
      .above(0.0)
      .below(1.0)
      .doc(
          "Fitted modes of less than this fraction of the largest one's amplitude are the fit's "
          "noise and never the least damped mode (a wing's several coupled modes: 0.01)");
  s.section("speed_index", speedIndexSchema())
      .optional()
      .doc(
          "With damping_column: each case's flutter speed index V / (b_s omega_alpha sqrt(mu)), "
          "mu = m / (rho V_a), in sweep.csv, at the zero-damping crossing (with omega / "
          "omega_alpha there) and as the x axis of the damping and frequency plots");
  s.integer("refine_cases")
      .unit("-")
      .byDefault(0)
      .atLeast(0)
      .atMost(50)
      .doc(
          "Golden-section cases after the scan, inside the bracket of its largest peak and the "
          "neighbouring values (which must then increase): the critical value found, not "
          "gridded");
  s.integer("confirm_neighbours")
      .unit("-")
      .byDefault(1)
      .atLeast(0)
      .atMost(5)
      .doc(
          "With confirm_with (one aerodynamics section, or a list: the models that confirm), the "
          "critical case and this many of the sweep's values either side of it run again with "
          "each, into RUN_DIR/confirm_<n>/; RUN_DIR/confirm.csv has their peaks against the "
          "search's");
  return s;
}

ParamSchema parallelSchema() {
  ParamSchema s;
  s.integer("threads").unit("-").byDefault(1).atLeast(1).atMost(256).doc(
      "Threads over the flow solver's blocks (each block on one thread, balanced by cells; "
      "split the grid with grid.max_block_cells to have blocks to spread): the results are "
      "the same bits at any count");
  return s;
}

namespace {

const std::vector<std::string> kTopKeys = {"case",         "reference", "geometry", "aerodynamics",
                                           "compare_with", "structure", "gust",     "time",
                                           "output",       "plugins",   "sweep",    "parallel"};

// The plugin a section names (node: the section, or nullptr when absent from parent).
PluginSelection selectPluginAt(const io::YamlNode* node, const io::YamlNode& parent,
                               const std::string& section, const std::string& key, PluginKind kind,
                               const PluginRegistry& registry,
                               const std::filesystem::path& base_dir, Diagnostics& diagnostics,
                               bool optional, const std::string& extra_key = "") {
  PluginSelection selection;
  const std::string kind_name(toString(kind));
  if (!node && optional) return selection;
  if (!node) {
    diagnostics.error(
        parent.where, section,
        "missing required section (" + key + ": one of " + joinNames(registry.names(kind)) + ")");
    return selection;
  }
  if (!node->isMap()) {
    diagnostics.error(node->where, section, "expected a mapping, found " + node->describe());
    return selection;
  }
  const io::YamlNode* name = node->find(key);
  if (!name) {
    diagnostics.error(node->where, section + "." + key,
                      "missing required key: the name of a " + kind_name +
                          " model, one of: " + joinNames(registry.names(kind)));
    return selection;
  }
  if (name->kind != io::YamlNode::Kind::Scalar) {
    diagnostics.error(name->where, section + "." + key,
                      "expected the name of a " + kind_name + " model, found " + name->describe());
    return selection;
  }
  selection.entry = registry.tryFind(kind, name->scalar);
  if (!selection.entry) {
    try {
      registry.find(kind, name->scalar);
    } catch (const Error& e) {
      diagnostics.error(name->where, section + "." + key, e.what());
    }
    return selection;
  }
  const std::string owner = kind_name + " plugin '" + name->scalar + "'";
  const SectionRef where{section, owner, node->where};
  selection.params = extra_key.empty()
                         ? validateSection(selection.entry->schema, node, where, base_dir,
                                           diagnostics, {key}, pluginLookup(registry))
                         : validateSection(selection.entry->schema, node, where, base_dir,
                                           diagnostics, {key, extra_key}, pluginLookup(registry));
  return selection;
}

PluginSelection selectPlugin(const io::YamlNode& root, const std::string& section,
                             const std::string& key, PluginKind kind,
                             const PluginRegistry& registry, const std::filesystem::path& base_dir,
                             Diagnostics& diagnostics, bool optional = false) {
  return selectPluginAt(root.find(section), root, section, key, kind, registry, base_dir,
                        diagnostics, optional);
}

// sweep.also: a mapping of workflow keys to lists of their values, each a scalar as --set takes
// it ("down", 3000).
std::vector<SweepSettings::Dimension> readSweepDimensions(const io::YamlNode& sweep,
                                                          Diagnostics& diagnostics) {
  std::vector<SweepSettings::Dimension> out;
  const io::YamlNode* node = sweep.find("also");
  if (!node) return out;
  if (!node->isMap()) {
    diagnostics.error(node->where, "sweep.also",
                      "expected a mapping of workflow keys to lists of values (gust.sense: [up, "
                      "down]), found " +
                          node->describe());
    return out;
  }
  for (const auto& [key, value] : node->entries) {
    const std::string path = "sweep.also." + key.scalar;
    if (key.scalar.rfind("sweep", 0) == 0 || key.scalar == "case") {
      diagnostics.error(key.where, path,
                        "expected a key of the case (gust.sense, reference.altitude_m, ...), "
                        "found '" +
                            key.scalar + "'");
      continue;
    }
    if (value.kind != io::YamlNode::Kind::Sequence || value.items.empty()) {
      diagnostics.error(value.where, path,
                        "expected a list of at least one value, found " + value.describe());
      continue;
    }
    SweepSettings::Dimension d{key.scalar, {}};
    for (const auto& item : value.items) {
      if (item.kind != io::YamlNode::Kind::Scalar) {
        diagnostics.error(item.where, path, "expected a scalar value, found " + item.describe());
        continue;
      }
      d.values.push_back(item.scalar);
    }
    out.push_back(std::move(d));
  }
  return out;
}

// sweep.monitor: one history column ("dn [g]") or a list of them, each with its peak in
// sweep.csv and its own search (the first the one the confirmation follows).
std::vector<std::string> readSweepMonitors(const io::YamlNode& sweep, Diagnostics& diagnostics) {
  std::vector<std::string> out;
  const io::YamlNode* node = sweep.find("monitor");
  const char* expected =
      "a history column whose peak |x| each case reports and searches (\"dn [g]\"), or a list "
      "of them (the first the one sweep.confirm_with follows)";
  if (!node) {
    diagnostics.error(sweep.where, "sweep.monitor",
                      std::string("missing required key: ") + expected);
    return out;
  }
  const bool list = node->kind == io::YamlNode::Kind::Sequence;
  if (!list && node->kind != io::YamlNode::Kind::Scalar) {
    diagnostics.error(node->where, "sweep.monitor",
                      std::string("expected ") + expected + ", found " + node->describe());
    return out;
  }
  if (list && node->items.empty())
    diagnostics.error(node->where, "sweep.monitor",
                      std::string("expected ") + expected + ", found an empty list");
  for (const io::YamlNode& item : list ? node->items : std::vector<io::YamlNode>{*node}) {
    if (item.kind != io::YamlNode::Kind::Scalar || item.scalar.empty()) {
      diagnostics.error(item.where, "sweep.monitor",
                        "expected a history column's name, found " + item.describe());
      continue;
    }
    if (std::find(out.begin(), out.end(), item.scalar) != out.end()) {
      diagnostics.error(item.where, "sweep.monitor",
                        "expected each column once, found '" + item.scalar + "' twice");
      continue;
    }
    out.push_back(item.scalar);
  }
  return out;
}

// An entry's `label`: letters, digits, '_', '-' and '.', as a file name's part; the model's name
// when the entry has none. section: the entry's path in messages.
void readModelLabel(const io::YamlNode* item, const std::string& section,
                    PluginSelection& selection, Diagnostics& diagnostics) {
  if (!selection.entry) return;
  selection.label = selection.entry->name;
  const io::YamlNode* node = item && item->isMap() ? item->find("label") : nullptr;
  if (!node) return;
  const bool name_like =
      node->kind == io::YamlNode::Kind::Scalar && !node->scalar.empty() &&
      std::all_of(node->scalar.begin(), node->scalar.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
      });
  if (!name_like) {
    diagnostics.error(node->where, section + ".label",
                      "expected a name of letters, digits, '_', '-' and '.' (its history is "
                      "history_<label>.csv), found " +
                          node->describe());
    return;
  }
  selection.label = node->scalar;
}

// parent.key (compare_with, sweep.confirm_with): one aerodynamic model (a mapping) or several
// (a list of them), each run through the same case: a ladder of fidelity in one run directory.
// A label once (the model's name unless the entry's `label` gives another): its history is
// history_<label>.csv. label: the key's path in messages.
std::vector<PluginSelection> selectModels(const io::YamlNode& parent, const std::string& key,
                                          const std::string& label, const PluginRegistry& registry,
                                          const std::filesystem::path& base_dir,
                                          Diagnostics& diagnostics) {
  std::vector<PluginSelection> out;
  const io::YamlNode* node = parent.find(key);
  if (!node) return out;
  if (node->kind != io::YamlNode::Kind::Sequence) {
    out.push_back(selectPluginAt(node, parent, label, "model", PluginKind::Aerodynamics, registry,
                                 base_dir, diagnostics, false, "label"));
    readModelLabel(node, label, out.back(), diagnostics);
    return out;
  }
  if (node->items.empty())
    diagnostics.error(node->where, label,
                      "expected one aerodynamic model or a list of them, found an empty list");
  for (std::size_t k = 0; k < node->items.size(); ++k) {
    const std::string section = fmt::format("{}[{}]", label, k + 1);
    out.push_back(selectPluginAt(&node->items[k], parent, section, "model",
                                 PluginKind::Aerodynamics, registry, base_dir, diagnostics, false,
                                 "label"));
    readModelLabel(&node->items[k], section, out.back(), diagnostics);
  }
  for (std::size_t k = 0; k < out.size(); ++k)
    for (std::size_t j = 0; j < k; ++j)
      if (out[k].entry && out[j].entry && out[k].label == out[j].label) {
        const io::YamlNode& item = node->items[k];
        const io::YamlNode* name = item.find("label");
        if (!name) name = item.find("model");
        diagnostics.error(
            name ? name->where : item.where,
            fmt::format("{}[{}].{}", label, k + 1, item.find("label") ? "label" : "model"),
            fmt::format("expected each label once (its history is history_{}.csv), found '{}' "
                        "again (it is {}[{}]'s too; a model taken twice needs a label)",
                        out[k].label, out[k].label, label, j + 1));
      }
  return out;
}

std::vector<std::filesystem::path> pluginPaths(const io::YamlNode& root,
                                               const std::filesystem::path& base_dir,
                                               Diagnostics& diagnostics) {
  std::vector<std::filesystem::path> out;
  const io::YamlNode* plugins = root.find("plugins");
  if (!plugins) return out;
  if (!plugins->isMap()) {
    diagnostics.error(plugins->where, "plugins",
                      "expected a mapping, found " + plugins->describe());
    return out;
  }
  for (const auto& [key, value] : plugins->entries) {
    if (key.scalar != "paths") {
      std::string message = "unknown key";
      if (suggest(key.scalar, {"paths"}) == "paths") message += "; did you mean 'paths'?";
      diagnostics.error(key.where, "plugins." + key.scalar, message + " (plugins takes: paths)");
      continue;
    }
    if (value.kind != io::YamlNode::Kind::Sequence) {
      diagnostics.error(value.where, "plugins.paths",
                        "expected a list of folders, found " + value.describe());
      continue;
    }
    for (const auto& item : value.items) {
      if (item.kind != io::YamlNode::Kind::Scalar || item.scalar.empty()) {
        diagnostics.error(item.where, "plugins.paths",
                          "expected a folder name, found " + item.describe());
        continue;
      }
      std::filesystem::path p(item.scalar);
      if (p.is_relative()) p = base_dir / p;
      out.push_back(p.lexically_normal());
    }
  }
  return out;
}

bool validCaseName(const std::string& name) {
  if (name.empty() || name.size() > 128 || name == "." || name == "..") return false;
  for (char ch : name) {
    const bool ok =
        std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.';
    if (!ok) return false;
  }
  return true;
}

}  // namespace

namespace {

// Applies one "PATH=VALUE" to the tree (loadWorkflow's overrides).
void applyOverride(io::YamlNode& root, const std::string& text, Diagnostics& diagnostics) {
  const auto equals = text.find('=');
  const SourceLocation at{"--set " + text, 0, 0};  // no line: the option names the place
  if (equals == std::string::npos || equals == 0 || equals + 1 > text.size()) {
    diagnostics.error(
        at, "", "expected PATH=VALUE (as aerodynamics.grid.level=coarse), found '" + text + "'");
    return;
  }
  const std::string path = text.substr(0, equals), value = text.substr(equals + 1);
  std::vector<std::string> keys;
  for (std::size_t start = 0;;) {
    const auto dot = path.find('.', start);
    keys.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  for (const auto& k : keys)
    if (k.empty()) {
      diagnostics.error(at, path, "a key path has no empty parts (as aerodynamics.grid.level)");
      return;
    }
  std::vector<std::string> messages;
  io::YamlNode parsed;
  try {
    parsed = io::parseYaml(value, "--set " + path, messages);
  } catch (const Error& e) {
    diagnostics.error(at, path, e.what());
    return;
  }
  for (const auto& m : messages) diagnostics.messages.push_back(m);
  io::YamlNode* node = &root;
  std::string walked;
  for (std::size_t n = 0; n < keys.size(); ++n) {
    if (node->kind == io::YamlNode::Kind::Null) {
      node->kind = io::YamlNode::Kind::Map;
      node->where = at;
    }
    if (!node->isMap()) {
      diagnostics.error(at, walked,
                        "--set " + path + ": " + walked + " is " + node->describe() +
                            ", not a section with keys");
      return;
    }
    io::YamlNode* next = nullptr;
    for (auto& e : node->entries)
      if (e.first.scalar == keys[n]) next = &e.second;
    if (!next) {
      io::YamlNode key;
      key.kind = io::YamlNode::Kind::Scalar;
      key.scalar = keys[n];
      key.where = at;
      node->entries.emplace_back(std::move(key), io::YamlNode{});
      next = &node->entries.back().second;
      next->where = at;
    }
    walked += (walked.empty() ? "" : ".") + keys[n];
    node = next;
  }
  *node = std::move(parsed);
  // Every node of the value is placed at the option.
  std::vector<io::YamlNode*> todo{node};
  while (!todo.empty()) {
    io::YamlNode* v = todo.back();
    todo.pop_back();
    v->where = at;
    for (auto& item : v->items) todo.push_back(&item);
    for (auto& e : v->entries) {
      e.first.where = at;
      todo.push_back(&e.second);
    }
  }
}

}  // namespace

Workflow loadWorkflow(const std::filesystem::path& file, PluginRegistry& registry,
                      const std::vector<std::string>& overrides) {
  Workflow wf;
  wf.file = std::filesystem::absolute(file).lexically_normal();
  const std::filesystem::path base_dir = wf.file.parent_path();
  Diagnostics diagnostics;
  io::YamlNode root = io::loadYamlFile(file, diagnostics.messages);
  const SourceLocation top{file.string(), 1, 1};
  if (root.isMap())
    for (const auto& o : overrides) applyOverride(root, o, diagnostics);
  diagnostics.throwIfAny();
  if (!root.isMap()) {
    diagnostics.error(root.kind == io::YamlNode::Kind::Null ? top : root.where, "",
                      "expected a workflow (a mapping with case, reference, aerodynamics, "
                      "structure, gust, time), found " +
                          root.describe());
    diagnostics.throwIfAny();
  }

  wf.plugin_paths = pluginPaths(root, base_dir, diagnostics);
  diagnostics.throwIfAny();  // the plugins must load before their sections can be checked
  registry.loadFolders(pluginSearchPath(wf.plugin_paths));

  for (const auto& [key, value] : root.entries) {
    if (std::find(kTopKeys.begin(), kTopKeys.end(), key.scalar) != kTopKeys.end()) continue;
    std::string message = "unknown section";
    const std::string hint = suggest(key.scalar, kTopKeys);
    if (!hint.empty()) message += "; did you mean '" + hint + "'?";
    diagnostics.error(key.where, key.scalar,
                      message + " (a workflow has: " + joinNames(kTopKeys) + ")");
  }

  if (const io::YamlNode* name = root.find("case")) {
    if (name->kind == io::YamlNode::Kind::Scalar && validCaseName(name->scalar))
      wf.case_name = name->scalar;
    else
      diagnostics.error(name->where, "case",
                        "expected a case name of letters, digits, '_', '-' and '.' (it names the "
                        "run directory), found " +
                            name->describe());
  } else {
    diagnostics.error(root.where, "case", "missing required key: the case name");
  }

  auto section = [&](const char* name, const ParamSchema& schema) {
    const io::YamlNode* node = root.find(name);
    return validateSection(schema, node, SectionRef{name, "", node ? node->where : root.where},
                           base_dir, diagnostics);
  };
  wf.reference_params = section("reference", referenceSchema());
  wf.geometry = readGeometry(root.find("geometry"), base_dir, diagnostics);
  wf.time_params = section("time", timeSchema());
  wf.output_params = section("output", outputSchema());
  wf.parallel_params = section("parallel", parallelSchema());
  if (const io::YamlNode* sweep_node = root.find("sweep")) {
    wf.sweep_params =
        validateSection(sweepSchema(), sweep_node, SectionRef{"sweep", "", sweep_node->where},
                        base_dir, diagnostics, {"confirm_with", "also", "monitor"});
    if (sweep_node->isMap()) wf.sweep.also = readSweepDimensions(*sweep_node, diagnostics);
    if (sweep_node->isMap()) wf.sweep.monitors = readSweepMonitors(*sweep_node, diagnostics);
    if (sweep_node->isMap())
      wf.sweep.confirm = selectModels(*sweep_node, "confirm_with", "sweep.confirm_with", registry,
                                      base_dir, diagnostics);
    wf.sweep.confirm_neighbours = wf.sweep_params.has("confirm_neighbours")
                                      ? wf.sweep_params.integer("confirm_neighbours")
                                      : 1;
    if (wf.sweep_params.has("key")) {
      wf.sweep.present = true;
      wf.sweep.key = wf.sweep_params.string("key");
      wf.sweep.values = wf.sweep_params.realList("values");
      if (wf.sweep_params.has("damping_column"))
        wf.sweep.damping_column = wf.sweep_params.string("damping_column");
      wf.sweep.damping_from = wf.sweep_params.real("damping_from_chords");
      wf.sweep.damping_floor = wf.sweep_params.real("damping_floor");
      if (wf.sweep_params.has("speed_index")) {
        const ParamSet& v = wf.sweep_params.section("speed_index");
        if (wf.sweep.damping_column.empty())
          diagnostics.error(wf.sweep_params.where("speed_index"), "sweep.speed_index",
                            "the speed index is reported with the damping of each case: give "
                            "damping_column too");
        wf.sweep.speed_index = {true, v.real("semichord_m"), v.integer("torsion_mode"),
                                v.real("panel_mass_kg"), v.real("air_volume_m3")};
      }
      wf.sweep.refine_cases = wf.sweep_params.integer("refine_cases");
      if (wf.sweep.refine_cases > 0)
        for (std::size_t k = 1; k < wf.sweep.values.size(); ++k)
          if (!(wf.sweep.values[k] > wf.sweep.values[k - 1])) {
            diagnostics.error(wf.sweep_params.where("values"), "sweep.values",
                              "expected increasing values with refine_cases (the bracket of the "
                              "largest peak is between neighbours), found " +
                                  formatValue(wf.sweep.values));
            break;
          }
      if (wf.sweep.key.rfind("sweep", 0) == 0 || wf.sweep.key == "case")
        diagnostics.error(wf.sweep_params.where("key"), "sweep.key",
                          "expected a key of the case (reference, aerodynamics, structure, "
                          "gust, time...), found '" +
                              wf.sweep.key + "'");
      if (wf.sweep.values.size() > 1000)
        diagnostics.error(
            wf.sweep_params.where("values"), "sweep.values",
            "expected at most 1000 cases, found " + std::to_string(wf.sweep.values.size()));
    }
  }

  wf.aerodynamics = selectPlugin(root, "aerodynamics", "model", PluginKind::Aerodynamics, registry,
                                 base_dir, diagnostics);
  // Other aerodynamic models run through the same case after the first (quasi-steady and the
  // strip model against direct coupling, say), their histories beside the first one's.
  wf.comparisons =
      selectModels(root, "compare_with", "compare_with", registry, base_dir, diagnostics);
  // Without a structure the aircraft is held fixed; without a gust the air is still.
  wf.structure = selectPlugin(root, "structure", "plugin", PluginKind::Structure, registry,
                              base_dir, diagnostics, true);
  wf.gust =
      selectPlugin(root, "gust", "plugin", PluginKind::Gust, registry, base_dir, diagnostics, true);
  diagnostics.throwIfAny();

  const ParamSet& r = wf.reference_params;
  const auto& mp = r.realList("moment_point_m");
  // The free stream's state: the ISA at altitude_m, or a tunnel's density and temperature.
  const bool tunnel = r.has("density_kg_m3") || r.has("temperature_k");
  if (tunnel && r.has("altitude_m"))
    r.fail(r.has("density_kg_m3") ? "density_kg_m3" : "temperature_k",
           "give either altitude_m (the ISA) or density_kg_m3 and temperature_k (a tunnel's "
           "static state), not both");
  if (!tunnel && !r.has("altitude_m"))
    r.fail("altitude_m",
           "missing required key: the free stream's state, altitude_m (the ISA) or "
           "density_kg_m3 and temperature_k (a tunnel's static state)");
  for (const char* key : {"density_kg_m3", "temperature_k"})
    if (tunnel && !r.has(key))
      r.fail(key, std::string("missing required key: a tunnel's static state needs both "
                              "density_kg_m3 and temperature_k; ") +
                      key + " is missing");
  const isa::State air = tunnel ? isa::tunnel(r.real("density_kg_m3"), r.real("temperature_k"))
                                : isa::at(r.real("altitude_m"));
  wf.reference = isa::flightCondition(
      r.real("mach"), air, r.real("alpha_deg") * std::numbers::pi / 180.0, r.real("chord_m"),
      r.real("area_m2"), Eigen::Vector3d(mp[0], mp[1], mp[2]));
  if (!tunnel) wf.reference.altitude_m = r.real("altitude_m");
  wf.reference.has_altitude = !tunnel;
  wf.threads = int(wf.parallel_params.integer("threads"));
  wf.time.dt = wf.time_params.real("dt");
  wf.time.steps = wf.time_params.integer("steps");
  wf.time.subiterations = wf.time_params.integer("subiterations");
  wf.time.phi = wf.time_params.real("phi");
  wf.time.subiteration_orders = wf.time_params.real("subiteration_orders");
  wf.output.checkpoint_every = wf.output_params.integer("checkpoint_every");
  wf.output.checkpoints_kept = int(wf.output_params.integer("checkpoints_kept"));
  wf.time.max_subiterations = wf.time_params.integer("max_subiterations");
  wf.output.history_every = wf.output_params.integer("history_every");
  wf.output.fields_every = wf.output_params.integer("fields_every");
  wf.output.images = wf.output_params.boolean("images");
  wf.output.camera = wf.output_params.string("camera");
  wf.output.deformation_scale = wf.output_params.real("deformation_scale");
  if (wf.output_params.has("cp_range")) {
    const auto& cp = wf.output_params.realList("cp_range");
    if (!(cp[0] < cp[1]))
      wf.output_params.fail("cp_range",
                            fmt::format("expected [lowest, highest] with lowest < highest, found "
                                        "[{}, {}]",
                                        cp[0], cp[1]));
    wf.output.cp_range = std::array<double, 2>{cp[0], cp[1]};
  }
  wf.output.progress_every_s = wf.output_params.real("progress_every_s");
  // What the run would write is bounded too, not only what it reads (issue 21): at most
  // kMaxHistoryRows rows of history.csv (about 3 GB at 15 columns) and kMaxFieldOutputs field
  // outputs.
  const long long rows = wf.time.steps / std::max(1LL, wf.output.history_every);
  if (rows > kMaxHistoryRows)
    wf.output_params.fail(
        "history_every",
        fmt::format("time.steps = {} with a row every {} steps makes {} rows of history.csv; "
                    "at most {}: give history_every >= {}",
                    wf.time.steps, wf.output.history_every, rows, kMaxHistoryRows,
                    (wf.time.steps + kMaxHistoryRows - 1) / kMaxHistoryRows));
  if (wf.output.fields_every > 0 && wf.time.steps / wf.output.fields_every > kMaxFieldOutputs)
    wf.output_params.fail(
        "fields_every",
        fmt::format("time.steps = {} with fields every {} steps makes {} field outputs; at most "
                    "{}: give fields_every >= {}",
                    wf.time.steps, wf.output.fields_every, wf.time.steps / wf.output.fields_every,
                    kMaxFieldOutputs, (wf.time.steps + kMaxFieldOutputs - 1) / kMaxFieldOutputs));
  return wf;
}

namespace {

// item: as an item of the list `name` (its first line "  - "), for a list of sections.
void writeSection(std::ostringstream& out, const std::string& name, const ParamSchema& schema,
                  const ParamSet& params, const std::string& selector_key = "",
                  const std::string& selector_value = "", bool item = false,
                  const std::string& label = "") {
  const char* indent = item ? "    " : "  ";
  bool first = true;
  // The first line of an item opens it with "- ".
  auto lead = [&] {
    const char* l = item && first ? "  - " : indent;
    first = false;
    return l;
  };
  if (!item) out << name << ":\n";
  if (!selector_key.empty()) out << lead() << selector_key << ": " << selector_value << "\n";
  if (!label.empty() && label != selector_value) out << lead() << "label: " << label << "\n";
  for (const auto& spec : schema.specs()) {
    if (!params.has(spec.name())) continue;
    const std::string value = formatValue(params.value(spec.name()));
    std::string comment = spec.unit().empty() || spec.unit() == "-" ? "" : "[" + spec.unit() + "]";
    if (params.isDefault(spec.name())) comment += comment.empty() ? "default" : ", default";
    out << lead() << spec.name() << ": " << value;
    if (!comment.empty()) out << "  # " << comment;
    out << "\n";
  }
}

}  // namespace

std::vector<std::vector<std::string>> SweepSettings::combinations() const {
  std::vector<std::vector<std::string>> out = {{}};
  for (const Dimension& d : also) {
    std::vector<std::vector<std::string>> next;
    for (const auto& prefix : out)
      for (const auto& v : d.values) {
        next.push_back(prefix);
        next.back().push_back(v);
      }
    out = std::move(next);
  }
  return out;
}

std::string flowYaml(const PluginSelection& selection, const std::string& selector_key,
                     bool with_label) {
  std::string out = "{" + selector_key + ": " + (selection.entry ? selection.entry->name : "");
  if (with_label && selection.entry && selection.label != selection.entry->name)
    out += ", label: " + selection.label;
  for (const auto& e : selection.params.entries())
    out += ", " + e.name + ": " + formatValue(e.value);
  return out + "}";
}

std::string resolvedYaml(const Workflow& wf) {
  std::ostringstream out;
  const ReferenceCondition& r = wf.reference;
  out << "# gustwb resolved workflow: every default filled in\n";
  out << "# source: " << wf.file.string() << "\n";
  out << "case: " << wf.case_name << "\n";
  writeSection(out, "reference", referenceSchema(), wf.reference_params);
  out << fmt::format(
      "  # ISA: T = {:.2f} K, p = {:.1f} Pa, rho = {:.5f} kg/m^3, a = {:.2f} m/s, "
      "mu = {:.4e} Pa s\n"
      "  # V = {:.2f} m/s, q = {:.1f} Pa, Re = {:.4e}, c/V = {:.6f} s\n",
      r.temperature, r.pressure, r.density, r.speed_of_sound, r.dynamic_viscosity, r.velocity,
      r.dynamicPressure(), r.reynolds(), r.timeScale());
  out << geometryYaml(wf.geometry);
  writeSection(out, "aerodynamics", wf.aerodynamics.entry->schema, wf.aerodynamics.params, "model",
               wf.aerodynamics.entry->name);
  if (wf.comparisons.size() == 1 && wf.comparisons.front().entry) {
    const PluginSelection& c = wf.comparisons.front();
    writeSection(out, "compare_with", c.entry->schema, c.params, "model", c.entry->name, false,
                 c.label);
  } else if (!wf.comparisons.empty()) {
    out << "compare_with:\n";
    for (const PluginSelection& c : wf.comparisons)
      if (c.entry)
        writeSection(out, "compare_with", c.entry->schema, c.params, "model", c.entry->name, true,
                     c.label);
  }
  if (wf.structure.entry)
    writeSection(out, "structure", wf.structure.entry->schema, wf.structure.params, "plugin",
                 wf.structure.entry->name);
  else
    out << "# structure: none, the aircraft is held fixed\n";
  if (wf.gust.entry)
    writeSection(out, "gust", wf.gust.entry->schema, wf.gust.params, "plugin", wf.gust.entry->name);
  else
    out << "# gust: none, the air is still\n";
  writeSection(out, "time", timeSchema(), wf.time_params);
  out << fmt::format("  # dt = {:.6e} s, duration = {:.4f} c/V = {:.4f} s\n",
                     wf.time.dt * r.timeScale(), wf.time.dt * double(wf.time.steps),
                     wf.time.dt * double(wf.time.steps) * r.timeScale());
  writeSection(out, "output", outputSchema(), wf.output_params);
  writeSection(out, "parallel", parallelSchema(), wf.parallel_params);
  if (wf.sweep.present) {
    writeSection(out, "sweep", sweepSchema(), wf.sweep_params);
    out << "  monitor: [";
    for (std::size_t k = 0; k < wf.sweep.monitors.size(); ++k)
      out << (k ? ", " : "") << formatValue(wf.sweep.monitors[k]);
    out << "]\n";
    if (!wf.sweep.also.empty()) {
      out << "  also:\n";
      for (const auto& d : wf.sweep.also) {
        out << "    " << d.key << ": [";
        for (std::size_t k = 0; k < d.values.size(); ++k) out << (k ? ", " : "") << d.values[k];
        out << "]\n";
      }
    }
    if (!wf.sweep.confirm.empty()) {
      out << "  confirm_with:\n";
      for (const PluginSelection& c : wf.sweep.confirm)
        out << "    - " << flowYaml(c, "model", true) << "\n";
    }
  }
  if (!wf.plugin_paths.empty()) {
    out << "plugins:\n  paths:\n";
    for (const auto& p : wf.plugin_paths) out << "    - " << formatValue(p.string()) << "\n";
  }
  return out.str();
}

}  // namespace gustwb
