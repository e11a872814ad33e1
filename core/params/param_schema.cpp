// ParamSpec and ParamSchema: declaring what a section accepts.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

#include "gustwb/params.hpp"

namespace gustwb {

std::string toString(ParamType type) {
  switch (type) {
    case ParamType::Real:
      return "real";
    case ParamType::Integer:
      return "integer";
    case ParamType::Boolean:
      return "boolean";
    case ParamType::String:
      return "string";
    case ParamType::Choice:
      return "choice";
    case ParamType::RealList:
      return "real list";
    case ParamType::Path:
      return "path";
    case ParamType::Section:
      return "section";
    case ParamType::Plugin:
      return "plugin";
  }
  return "unknown";
}

namespace {

std::string formatReal(double x) {
  // Whole numbers as integers ("100000000", not "1e+08"), the rest in the shortest form that
  // reads back to the same double.
  if (x == std::trunc(x) && std::abs(x) < 1e15) return std::to_string(static_cast<long long>(x));
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

}  // namespace

std::string formatValue(const ParamValue& value) {
  struct Visitor {
    std::string operator()(double x) const { return formatReal(x); }
    std::string operator()(long long x) const { return std::to_string(x); }
    std::string operator()(bool x) const { return x ? "true" : "false"; }
    std::string operator()(const std::string& x) const { return "\"" + x + "\""; }
    std::string operator()(const std::vector<double>& xs) const {
      std::string out = "[";
      for (std::size_t i = 0; i < xs.size(); ++i) out += (i ? ", " : "") + formatReal(xs[i]);
      return out + "]";
    }
    std::string operator()(const std::shared_ptr<const NestedParams>& n) const {
      std::string out = "{";
      bool first = true;
      if (n && !n->plugin.empty()) {
        out += "plugin: " + n->plugin;
        first = false;
      }
      if (n)
        for (const auto& e : n->params.entries()) {
          out += (first ? "" : ", ") + e.name + ": " + formatValue(e.value);
          first = false;
        }
      return out + "}";
    }
  };
  return std::visit(Visitor{}, value);
}

ParamSpec::ParamSpec(std::string name, ParamType type) : name_(std::move(name)), type_(type) {}

ParamSpec& ParamSpec::unit(std::string unit) {
  unit_ = std::move(unit);
  return *this;
}
ParamSpec& ParamSpec::doc(std::string doc) {
  doc_ = std::move(doc);
  return *this;
}
ParamSpec& ParamSpec::required() {
  required_ = true;
  return *this;
}
ParamSpec& ParamSpec::optional() {
  optional_ = true;
  return *this;
}
ParamSpec& ParamSpec::byDefault(double value) {
  default_ = value;
  return *this;
}
ParamSpec& ParamSpec::byDefault(int value) {
  return byDefault(static_cast<long long>(value));
}
ParamSpec& ParamSpec::byDefault(long long value) {
  if (type_ == ParamType::Real)
    default_ = static_cast<double>(value);
  else
    default_ = value;
  return *this;
}
ParamSpec& ParamSpec::byDefault(bool value) {
  default_ = value;
  return *this;
}
ParamSpec& ParamSpec::byDefault(const char* value) {
  return byDefault(std::string(value));
}
ParamSpec& ParamSpec::byDefault(std::string value) {
  default_ = std::move(value);
  return *this;
}
ParamSpec& ParamSpec::byDefault(std::vector<double> value) {
  default_ = std::move(value);
  return *this;
}
ParamSpec& ParamSpec::atLeast(double bound) {
  min_ = bound;
  min_inclusive_ = true;
  return *this;
}
ParamSpec& ParamSpec::above(double bound) {
  min_ = bound;
  min_inclusive_ = false;
  return *this;
}
ParamSpec& ParamSpec::atMost(double bound) {
  max_ = bound;
  max_inclusive_ = true;
  return *this;
}
ParamSpec& ParamSpec::below(double bound) {
  max_ = bound;
  max_inclusive_ = false;
  return *this;
}
ParamSpec& ParamSpec::oneOf(std::vector<std::string> choices) {
  choices_ = std::move(choices);
  return *this;
}
ParamSpec& ParamSpec::size(std::size_t n) {
  list_size_ = n;
  return *this;
}
ParamSpec& ParamSpec::nested(ParamSchema schema) {
  nested_ = std::make_shared<const ParamSchema>(std::move(schema));
  return *this;
}
ParamSpec& ParamSpec::pluginKind(std::string kind) {
  plugin_kind_ = std::move(kind);
  return *this;
}

ParamSpec& ParamSpec::appliesWith(std::string key, std::vector<std::string> values) {
  conditions_.push_back({std::move(key), std::move(values)});
  return *this;
}

std::string ParamSpec::conditionText() const {
  std::string out;
  for (const Condition& c : conditions_) {
    if (!out.empty()) out += " or ";
    out += c.key;
    for (std::size_t k = 0; k < c.values.size(); ++k)
      out += (k == 0 ? " " : k + 1 == c.values.size() ? " or " : ", ") + c.values[k];
  }
  return out;
}

bool ParamSpec::appliesIn(const ParamSet& section) const {
  if (conditions_.empty()) return true;
  for (const Condition& c : conditions_) {
    if (!section.has(c.key)) continue;
    if (c.values.empty()) return true;
    const ParamValue& v = section.value(c.key);
    if (const auto* text = std::get_if<std::string>(&v))
      if (std::find(c.values.begin(), c.values.end(), *text) != c.values.end()) return true;
  }
  return false;
}

std::string ParamSpec::rangeText() const {
  std::string out;
  if (min_) out += (min_inclusive_ ? ">= " : "> ") + formatReal(*min_);
  if (max_)
    out +=
        (out.empty() ? "" : ", ") + std::string(max_inclusive_ ? "<= " : "< ") + formatReal(*max_);
  return out;
}

std::string ParamSpec::expected() const {
  std::string out;
  switch (type_) {
    case ParamType::Real:
      out = "a real number";
      break;
    case ParamType::Integer:
      out = "an integer";
      break;
    case ParamType::Boolean:
      out = "true or false";
      break;
    case ParamType::String:
      out = "a string";
      break;
    case ParamType::Path:
      out = "a file path";
      break;
    case ParamType::Choice: {
      out = "one of: ";
      for (std::size_t i = 0; i < choices_.size(); ++i) out += (i ? ", " : "") + choices_[i];
      return out;
    }
    case ParamType::RealList:
      out = list_size_ ? "a list of " + std::to_string(list_size_) + " real numbers"
                       : "a list of real numbers";
      break;
    case ParamType::Section:
      return "a mapping (" + name_ + " section)";
    case ParamType::Plugin:
      return "a mapping {plugin: NAME, ...} naming a " + plugin_kind_ + " plugin";
  }
  const std::string range = rangeText();
  if (!range.empty()) out += (type_ == ParamType::RealList ? ", each " : " ") + range;
  if (!unit_.empty() && unit_ != "-") out += " [" + unit_ + "]";  // "-": dimensionless
  return out;
}

std::optional<std::string> ParamSpec::violation(const ParamValue& value) const {
  auto check = [this](double x) -> std::optional<std::string> {
    if (!std::isfinite(x)) return "is not a finite number";
    const bool low = min_ && (min_inclusive_ ? x < *min_ : x <= *min_);
    const bool high = max_ && (max_inclusive_ ? x > *max_ : x >= *max_);
    if (low || high) return "violates '" + name_ + " " + rangeText() + "'";
    return std::nullopt;
  };
  switch (type_) {
    case ParamType::Real:
      if (const auto* x = std::get_if<double>(&value)) return check(*x);
      return "is not a real number";
    case ParamType::Integer:
      if (const auto* x = std::get_if<long long>(&value)) return check(static_cast<double>(*x));
      return "is not an integer";
    case ParamType::Boolean:
      if (std::holds_alternative<bool>(value)) return std::nullopt;
      return "is not true or false";
    case ParamType::String:
    case ParamType::Path:
      if (const auto* x = std::get_if<std::string>(&value)) {
        if (x->empty()) return "is empty";
        return std::nullopt;
      }
      return "is not a string";
    case ParamType::Choice:
      if (const auto* x = std::get_if<std::string>(&value)) {
        for (const auto& c : choices_)
          if (c == *x) return std::nullopt;
        return "is not " + expected();
      }
      return "is not a string";
    case ParamType::RealList:
      if (const auto* xs = std::get_if<std::vector<double>>(&value)) {
        if (list_size_ && xs->size() != list_size_)
          return "has " + std::to_string(xs->size()) + " entries, not " +
                 std::to_string(list_size_);
        if (xs->empty()) return "is empty";
        for (double x : *xs)
          if (auto why = check(x)) return "has an entry that " + *why;
        return std::nullopt;
      }
      return "is not a list of real numbers";
    case ParamType::Section:
    case ParamType::Plugin:
      if (std::holds_alternative<std::shared_ptr<const NestedParams>>(value)) return std::nullopt;
      if (type_ == ParamType::Plugin && std::holds_alternative<std::string>(value))
        return std::nullopt;  // a default plugin name
      return "is not a mapping";
  }
  return "has an unknown type";
}

ParamSpec& ParamSchema::section(std::string name, ParamSchema schema) {
  return add(std::move(name), ParamType::Section).nested(std::move(schema));
}

ParamSpec& ParamSchema::plugin(std::string name, std::string kind) {
  return add(std::move(name), ParamType::Plugin).pluginKind(std::move(kind));
}

ParamSpec& ParamSchema::add(std::string name, ParamType type) {
  specs_.emplace_back(std::move(name), type);
  return specs_.back();
}

const ParamSpec* ParamSchema::find(std::string_view name) const {
  for (const auto& spec : specs_)
    if (spec.name() == name) return &spec;
  return nullptr;
}

std::vector<std::string> ParamSchema::names() const {
  std::vector<std::string> out;
  for (const auto& spec : specs_) out.push_back(spec.name());
  return out;
}

std::vector<std::string> ParamSchema::selfCheck() const {
  std::vector<std::string> problems;
  std::set<std::string> seen;
  for (const auto& spec : specs_) {
    const std::string& n = spec.name();
    if (!seen.insert(n).second) problems.push_back("parameter '" + n + "' is declared twice");
    if (spec.doc().empty()) problems.push_back("parameter '" + n + "' has no doc string");
    const int modes =
        int(spec.isRequired()) + int(spec.isOptional()) + int(spec.defaultValue().has_value());
    if (modes != 1)
      problems.push_back("parameter '" + n +
                         "' must be exactly one of: required, optional, or with a default");
    if (spec.type() == ParamType::Choice && spec.choices().empty())
      problems.push_back("choice parameter '" + n + "' has no choices");
    if (spec.type() == ParamType::Section) {
      if (!spec.nestedSchema())
        problems.push_back("section '" + n + "' has no schema");
      else
        for (const auto& p : spec.nestedSchema()->selfCheck()) problems.push_back(n + "." + p);
    }
    if (spec.type() == ParamType::Plugin && spec.pluginKindName().empty())
      problems.push_back("plugin parameter '" + n + "' names no kind");
    if (spec.defaultValue()) {
      if (auto why = spec.violation(*spec.defaultValue()))
        problems.push_back("default of parameter '" + n + "' " + *why);
    }
  }
  return problems;
}

}  // namespace gustwb
