// ParamSet: validated values of one section, with where each came from.
#include "gustwb/params.hpp"

namespace gustwb {

ParamSet::ParamSet(std::string section, std::string owner, SourceLocation where)
    : section_(std::move(section)), owner_(std::move(owner)), where_(std::move(where)) {}

void ParamSet::set(std::string name, ParamValue value, SourceLocation where, bool from_default) {
  for (auto& e : entries_) {
    if (e.name == name) {
      e = Entry{std::move(name), std::move(value), std::move(where), from_default};
      return;
    }
  }
  entries_.push_back(Entry{std::move(name), std::move(value), std::move(where), from_default});
}

bool ParamSet::has(std::string_view name) const {
  for (const auto& e : entries_)
    if (e.name == name) return true;
  return false;
}

const ParamSet::Entry& ParamSet::entry(std::string_view name, const char* type) const {
  for (const auto& e : entries_)
    if (e.name == name) return e;
  throw Error(owner_ + " read parameter '" + std::string(name) + "' (" + type + ") of section '" +
              section_ + "', which it did not declare or which was not given");
}

namespace {
template <class T>
const T& as(const ParamSet::Entry& e, const std::string& owner, const char* type) {
  if (const T* x = std::get_if<T>(&e.value)) return *x;
  throw Error(owner + " read parameter '" + e.name + "' as " + type + ", but it holds " +
              formatValue(e.value));
}
}  // namespace

double ParamSet::real(std::string_view name) const {
  return as<double>(entry(name, "real"), owner_, "a real number");
}
long long ParamSet::integer(std::string_view name) const {
  return as<long long>(entry(name, "integer"), owner_, "an integer");
}
bool ParamSet::boolean(std::string_view name) const {
  return as<bool>(entry(name, "boolean"), owner_, "a boolean");
}
const std::string& ParamSet::string(std::string_view name) const {
  return as<std::string>(entry(name, "string"), owner_, "a string");
}
const std::vector<double>& ParamSet::realList(std::string_view name) const {
  return as<std::vector<double>>(entry(name, "real list"), owner_, "a list of reals");
}
const ParamSet& ParamSet::section(std::string_view name) const {
  return as<std::shared_ptr<const NestedParams>>(entry(name, "section"), owner_, "a section")
      ->params;
}
const NestedParams& ParamSet::plugin(std::string_view name) const {
  return *as<std::shared_ptr<const NestedParams>>(entry(name, "plugin"), owner_, "a plugin");
}

const ParamValue& ParamSet::value(std::string_view name) const {
  return entry(name, "value").value;
}

const SourceLocation& ParamSet::where(std::string_view name) const {
  for (const auto& e : entries_)
    if (e.name == name) return e.where;
  return where_;
}
bool ParamSet::isDefault(std::string_view name) const {
  for (const auto& e : entries_)
    if (e.name == name) return e.from_default;
  return false;
}

void ParamSet::fail(std::string_view name, const std::string& message) const {
  const SourceLocation& at = where(name);
  std::string text = at.str();
  if (!text.empty()) text += ": ";
  text += "error: " + (section_.empty() ? "" : section_ + ".") + std::string(name) + ": " + message;
  if (!owner_.empty()) text += " (" + owner_ + ")";
  throw InputError(text);
}

}  // namespace gustwb
