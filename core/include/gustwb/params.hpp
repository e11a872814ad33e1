// Typed parameter schemas (what a plugin or a core section accepts) and validated parameter
// sets (what a workflow gave, with where it was given). A schema is data: the core validates a
// workflow against it before anything is built, so a constructor only reads valid values.
//
//   static gustwb::ParamSchema schema() {
//     gustwb::ParamSchema s;
//     s.real("amplitude_m_s").unit("m/s").required().above(0).doc("Design gust velocity W0");
//     s.real("gradient_chords").unit("c").byDefault(12.5).above(0).doc("Gradient distance H");
//     return s;
//   }
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "gustwb/error.hpp"
#include "gustwb/export.hpp"

namespace gustwb {

// Section: a nested mapping with a schema of its own. Plugin: a nested mapping
// {plugin: NAME, ...} whose keys are validated against that plugin's schema (of a given kind).
enum class ParamType { Real, Integer, Boolean, String, Choice, RealList, Path, Section, Plugin };

GUSTWB_API std::string toString(ParamType type);

class ParamSchema;
class ParamSet;
struct NestedParams;

// Integer parameters are stored as long long, real lists as std::vector<double>; Choice, String
// and Path are strings (a Path is made absolute against the workflow file's folder); Section and
// Plugin values are the nested, validated parameters.
using ParamValue = std::variant<double, long long, bool, std::string, std::vector<double>,
                                std::shared_ptr<const NestedParams>>;

// A value as a workflow would spell it: 12.5, 3, true, "hllew", [6.05, 0, 0].
GUSTWB_API std::string formatValue(const ParamValue& value);

class GUSTWB_API ParamSpec {
 public:
  ParamSpec(std::string name, ParamType type);

  ParamSpec& unit(std::string unit);
  ParamSpec& doc(std::string doc);
  ParamSpec& required();
  // Neither required nor defaulted: the owner asks has() before reading it.
  ParamSpec& optional();
  ParamSpec& byDefault(double value);
  ParamSpec& byDefault(int value);
  ParamSpec& byDefault(long long value);
  ParamSpec& byDefault(bool value);
  ParamSpec& byDefault(const char* value);
  ParamSpec& byDefault(std::string value);
  ParamSpec& byDefault(std::vector<double> value);
  ParamSpec& atLeast(double bound);  // value >= bound
  ParamSpec& above(double bound);    // value >  bound
  ParamSpec& atMost(double bound);   // value <= bound
  ParamSpec& below(double bound);    // value <  bound
  ParamSpec& oneOf(std::vector<std::string> choices);
  ParamSpec& size(std::size_t n);  // RealList: exactly n entries (0: any number, at least one)
  // Section: the nested schema. Plugin: the kind ("flux", "turbulence", ...); a Plugin default
  // (byDefault("hllew")) is the plugin used, with its defaults, when the key is absent.
  ParamSpec& nested(ParamSchema schema);
  ParamSpec& pluginKind(std::string kind);
  // The key applies only when the section's `key` is given with one of `values` (with any value
  // when `values` is empty); with several calls, when any of them holds. A key that does not
  // apply gets no default, is not printed in the resolved workflow, and giving it is an error
  // that says what it is for (the grid generators' keys, one section for all of them).
  ParamSpec& appliesWith(std::string key, std::vector<std::string> values = {});

  struct Condition {
    std::string key;
    std::vector<std::string> values;  // empty: any value
  };

  const std::string& name() const { return name_; }
  ParamType type() const { return type_; }
  const std::string& unit() const { return unit_; }
  const std::string& doc() const { return doc_; }
  bool isRequired() const { return required_; }
  bool isOptional() const { return optional_; }
  const std::optional<ParamValue>& defaultValue() const { return default_; }
  const std::vector<std::string>& choices() const { return choices_; }
  std::size_t listSize() const { return list_size_; }
  const ParamSchema* nestedSchema() const { return nested_.get(); }
  const std::string& pluginKindName() const { return plugin_kind_; }
  const std::vector<Condition>& conditions() const { return conditions_; }
  // The conditions as a reader says them: "generator naca_c_grid or airfoil_c_grid, or plot3d"
  // ("" when the key always applies).
  std::string conditionText() const;
  // Whether the key applies among the section's values (true when it has no conditions).
  bool appliesIn(const ParamSet& section) const;

  // What a valid value looks like: "a real number > 0 [m/s]", "one of: roe, hlle".
  std::string expected() const;
  // The bounds alone, as "> 0, <= 1" ("" when unbounded).
  std::string rangeText() const;
  // Why a value of the right type violates the range or choices; nullopt when it is valid.
  std::optional<std::string> violation(const ParamValue& value) const;

 private:
  std::string name_;
  ParamType type_;
  std::string unit_;
  std::string doc_;
  bool required_ = false;
  bool optional_ = false;
  std::optional<ParamValue> default_;
  std::optional<double> min_, max_;
  bool min_inclusive_ = true, max_inclusive_ = true;
  std::vector<std::string> choices_;
  std::size_t list_size_ = 0;
  std::shared_ptr<const ParamSchema> nested_;
  std::string plugin_kind_;
  std::vector<Condition> conditions_;
};

class GUSTWB_API ParamSchema {
 public:
  ParamSpec& real(std::string name) { return add(std::move(name), ParamType::Real); }
  ParamSpec& integer(std::string name) { return add(std::move(name), ParamType::Integer); }
  ParamSpec& boolean(std::string name) { return add(std::move(name), ParamType::Boolean); }
  ParamSpec& string(std::string name) { return add(std::move(name), ParamType::String); }
  ParamSpec& choice(std::string name) { return add(std::move(name), ParamType::Choice); }
  ParamSpec& realList(std::string name) { return add(std::move(name), ParamType::RealList); }
  ParamSpec& path(std::string name) { return add(std::move(name), ParamType::Path); }
  ParamSpec& section(std::string name, ParamSchema schema);
  ParamSpec& plugin(std::string name, std::string kind);

  const std::vector<ParamSpec>& specs() const { return specs_; }
  const ParamSpec* find(std::string_view name) const;
  std::vector<std::string> names() const;
  // A schema that is wrong in itself (a default outside its own range, a spec that is neither
  // required, defaulted nor optional, a name given twice): the messages, empty when sound.
  std::vector<std::string> selfCheck() const;

 private:
  ParamSpec& add(std::string name, ParamType type);
  std::vector<ParamSpec> specs_;
};

// Validated values of one section (a plugin's parameters, or a core section), each with the
// place in the workflow that gave it. Reading an undeclared name is a programming error and
// throws gustwb::Error naming the section.
class GUSTWB_API ParamSet {
 public:
  struct Entry {
    std::string name;
    ParamValue value;
    SourceLocation where;
    bool from_default = false;
  };

  ParamSet() = default;
  // section: the workflow path of the section ("gust"); owner: who reads it ("gust plugin
  // 'one_minus_cosine'"), both used in messages.
  ParamSet(std::string section, std::string owner, SourceLocation where = {});

  void set(std::string name, ParamValue value, SourceLocation where, bool from_default);

  bool has(std::string_view name) const;
  double real(std::string_view name) const;
  long long integer(std::string_view name) const;
  bool boolean(std::string_view name) const;
  const std::string& string(std::string_view name) const;
  const std::vector<double>& realList(std::string_view name) const;
  const ParamSet& section(std::string_view name) const;
  const NestedParams& plugin(std::string_view name) const;
  const ParamValue& value(std::string_view name) const;
  const SourceLocation& where(std::string_view name) const;
  bool isDefault(std::string_view name) const;

  const std::string& section() const { return section_; }
  const std::string& owner() const { return owner_; }
  const SourceLocation& location() const { return where_; }
  const std::vector<Entry>& entries() const { return entries_; }

  // A check that spans parameters, or that only the owner can make, reported against one key
  // with its place in the file: "wf.yaml:12:5: gust.k: <message> (gust plugin 'harmonic')".
  [[noreturn]] void fail(std::string_view name, const std::string& message) const;

 private:
  const Entry& entry(std::string_view name, const char* type) const;
  std::string section_;
  std::string owner_;
  SourceLocation where_;
  std::vector<Entry> entries_;
};

// The value of a Section (plugin empty) or Plugin parameter.
struct NestedParams {
  std::string plugin;  // the plugin's name, for Plugin parameters
  ParamSet params;
};

}  // namespace gustwb
