#include "params/validate.hpp"

#include <algorithm>
#include <charconv>

#include "params/suggest.hpp"

namespace gustwb {

void Diagnostics::error(const SourceLocation& where, const std::string& path,
                        const std::string& message) {
  std::string text = where.str();
  if (!text.empty()) text += ": ";
  text += "error: ";
  if (!path.empty()) text += path + ": ";
  messages.push_back(text + message);
}

void Diagnostics::throwIfAny() const {
  if (!messages.empty()) throw Error(messages);
}

namespace {

// A plain (unquoted) scalar that is a number of type T as a whole, an optional '+' allowed.
template <class T>
bool parseNumber(const io::YamlNode& node, T& x) {
  if (node.kind != io::YamlNode::Kind::Scalar || node.quoted || node.scalar.empty()) return false;
  const std::string& s = node.scalar;
  const char* begin = s.data();
  if (*begin == '+') ++begin;
  const auto result = std::from_chars(begin, s.data() + s.size(), x);
  return result.ec == std::errc() && result.ptr == s.data() + s.size();
}

}  // namespace

bool convertValue(const ParamSpec& spec, const io::YamlNode& node,
                  const std::filesystem::path& base_dir, ParamValue& value, std::string& why) {
  const std::string found = "found " + node.describe();
  switch (spec.type()) {
    case ParamType::Real: {
      double x = 0;
      if (!parseNumber(node, x)) {
        why = found;
        return false;
      }
      value = x;
      return true;
    }
    case ParamType::Integer: {
      long long n = 0;
      if (!parseNumber(node, n)) {
        why = found;
        return false;
      }
      value = n;
      return true;
    }
    case ParamType::Boolean:
      if (node.kind == io::YamlNode::Kind::Scalar && !node.quoted &&
          (node.scalar == "true" || node.scalar == "false")) {
        value = node.scalar == "true";
        return true;
      }
      why = found;
      return false;
    case ParamType::String:
    case ParamType::Choice:
      if (node.kind == io::YamlNode::Kind::Scalar) {
        value = node.scalar;
        return true;
      }
      why = found;
      return false;
    case ParamType::Path:
      if (node.kind == io::YamlNode::Kind::Scalar && !node.scalar.empty()) {
        std::filesystem::path p(node.scalar);
        if (p.is_relative()) p = base_dir / p;
        value = p.lexically_normal().string();
        return true;
      }
      why = found;
      return false;
    case ParamType::Section:
    case ParamType::Plugin:
      why = "found " + node.describe() + " (nested sections are validated by validateSection)";
      return false;
    case ParamType::RealList: {
      if (node.kind != io::YamlNode::Kind::Sequence) {
        why = found;
        return false;
      }
      std::vector<double> xs;
      for (std::size_t i = 0; i < node.items.size(); ++i) {
        double x = 0;
        if (!parseNumber(node.items[i], x)) {
          why = "found " + node.items[i].describe() + " at entry " + std::to_string(i + 1);
          return false;
        }
        xs.push_back(x);
      }
      value = std::move(xs);
      return true;
    }
  }
  why = found;
  return false;
}

namespace {

// A Plugin parameter's value: {plugin: NAME, ...} (or, for a default, just NAME) validated
// against that plugin's schema. Returns null after reporting what is wrong.
std::shared_ptr<const NestedParams> validatePlugin(
    const ParamSpec& spec, const io::YamlNode* node, const std::string& default_name,
    const std::string& path, const SourceLocation& where, const std::filesystem::path& base_dir,
    Diagnostics& diagnostics, const PluginLookup& lookup) {
  std::string name = default_name;
  SourceLocation name_at = where;
  if (node) {
    const io::YamlNode* plugin = node->isMap() ? node->find("plugin") : nullptr;
    if (!plugin || plugin->kind != io::YamlNode::Kind::Scalar) {
      diagnostics.error(node->where, path,
                        "expected " + spec.expected() + ", found " +
                            (plugin ? plugin->describe() + " as its plugin" : node->describe()));
      return nullptr;
    }
    name = plugin->scalar;
    name_at = plugin->where;
  }
  std::string error;
  const ParamSchema* schema = lookup ? lookup(spec.pluginKindName(), name, error) : nullptr;
  if (!schema) {
    diagnostics.error(name_at, path + ".plugin",
                      lookup ? error : "plugin parameters are not supported here");
    return nullptr;
  }
  auto nested = std::make_shared<NestedParams>();
  nested->plugin = name;
  nested->params = validateSection(
      *schema, node, SectionRef{path, spec.pluginKindName() + " plugin '" + name + "'", where},
      base_dir, diagnostics, {"plugin"}, lookup);
  return nested;
}

}  // namespace

ParamSet validateSection(const ParamSchema& schema, const io::YamlNode* map,
                         const SectionRef& section, const std::filesystem::path& base_dir,
                         Diagnostics& diagnostics, std::initializer_list<std::string_view> reserved,
                         const PluginLookup& lookup) {
  const SourceLocation& here = map ? map->where : section.where;
  ParamSet params(section.path, section.owner, here);
  const std::string owner_note = section.owner.empty() ? "" : " (" + section.owner + ")";
  auto keyPath = [&](const std::string& key) {
    return section.path.empty() ? key : section.path + "." + key;
  };

  if (map && map->kind != io::YamlNode::Kind::Map && map->kind != io::YamlNode::Kind::Null) {
    diagnostics.error(map->where, section.path,
                      "expected a mapping of parameters, found " + map->describe() + owner_note);
    return params;
  }

  if (map) {
    for (const auto& [key, value] : map->entries) {
      if (std::find(reserved.begin(), reserved.end(), key.scalar) != reserved.end()) continue;
      const ParamSpec* spec = schema.find(key.scalar);
      if (!spec) {
        std::string message = "unknown key";
        const std::string hint = suggest(key.scalar, schema.names());
        if (!hint.empty()) message += "; did you mean '" + hint + "'?";
        message += " (" + (section.owner.empty() ? section.path : section.owner) +
                   " takes: " + joinNames(schema.names()) + ")";
        diagnostics.error(key.where, keyPath(key.scalar), message);
        continue;
      }
      if (spec->type() == ParamType::Section) {
        if (!value.isMap() && value.kind != io::YamlNode::Kind::Null) {
          diagnostics.error(
              value.where, keyPath(key.scalar),
              "expected " + spec->expected() + ", found " + value.describe() + owner_note);
          continue;
        }
        auto nested = std::make_shared<NestedParams>();
        nested->params =
            validateSection(*spec->nestedSchema(), &value,
                            SectionRef{keyPath(key.scalar), section.owner, value.where}, base_dir,
                            diagnostics, {}, lookup);
        params.set(spec->name(), std::shared_ptr<const NestedParams>(nested), value.where, false);
        continue;
      }
      if (spec->type() == ParamType::Plugin) {
        if (auto nested = validatePlugin(*spec, &value, "", keyPath(key.scalar), value.where,
                                         base_dir, diagnostics, lookup))
          params.set(spec->name(), nested, value.where, false);
        continue;
      }
      ParamValue converted;
      std::string why;
      if (!convertValue(*spec, value, base_dir, converted, why)) {
        diagnostics.error(value.where, keyPath(key.scalar),
                          "expected " + spec->expected() + ", " + why + owner_note);
        continue;
      }
      if (auto violation = spec->violation(converted)) {
        diagnostics.error(value.where, keyPath(key.scalar),
                          formatValue(converted) + " " + *violation + ": expected " +
                              spec->expected() + owner_note);
        continue;
      }
      params.set(spec->name(), std::move(converted), value.where, false);
    }
  }

  // An absent key: its default (a Plugin default builds that plugin), or an error when required.
  auto setDefault = [&](const ParamSpec& spec) {
    if (spec.type() == ParamType::Plugin && spec.defaultValue()) {
      const std::string& name = std::get<std::string>(*spec.defaultValue());
      if (auto nested = validatePlugin(spec, nullptr, name, keyPath(spec.name()), here, base_dir,
                                       diagnostics, lookup))
        params.set(spec.name(), nested, here, true);
    } else if (spec.defaultValue()) {
      params.set(spec.name(), *spec.defaultValue(), here, true);
    } else if (spec.isRequired()) {
      std::string message = "missing required key: " + spec.expected();
      if (!spec.doc().empty()) message += " (" + spec.doc() + ")";
      if (!section.owner.empty()) message += ", for " + section.owner;
      diagnostics.error(here, keyPath(spec.name()), message);
    }
  };
  // Defaults: the keys that always apply first, so that a choice a condition reads (given or
  // defaulted) is settled before the keys it governs get theirs.
  for (const bool conditional : {false, true})
    for (const auto& spec : schema.specs()) {
      if (spec.conditions().empty() == conditional) continue;
      if (map && map->find(spec.name())) continue;
      if (!spec.appliesIn(params)) continue;
      setDefault(spec);
    }
  // A key given where it does not apply (a flat-plate key with a NACA generator).
  for (const auto& spec : schema.specs()) {
    if (!params.has(spec.name()) || params.isDefault(spec.name()) || spec.appliesIn(params))
      continue;
    std::string has;
    std::vector<std::string> named;
    for (const auto& c : spec.conditions()) {
      if (!params.has(c.key) || std::find(named.begin(), named.end(), c.key) != named.end())
        continue;
      named.push_back(c.key);
      has += (has.empty() ? "" : ", ") + c.key + " " + formatValue(params.value(c.key));
    }
    diagnostics.error(params.where(spec.name()), keyPath(spec.name()),
                      "applies only with " + spec.conditionText() + "; this section has " +
                          (has.empty() ? "none of them" : has) + owner_note);
  }
  return params;
}

}  // namespace gustwb
