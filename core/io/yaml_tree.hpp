// A YAML document as a tree that keeps the place of every key and value, built from
// yaml-cpp's event parser rather than YAML::Node: yaml-cpp keeps one of two duplicate keys
// silently (jbeder/yaml-cpp#60), and every message we print must name file:line:column.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gustwb/error.hpp"

namespace gustwb::io {

struct YamlEntry;

struct YamlNode {
  enum class Kind { Null, Scalar, Sequence, Map };

  Kind kind = Kind::Null;
  std::string scalar;           // Scalar: the text as written
  bool quoted = false;          // Scalar: written in quotes (so never a number or a boolean)
  std::vector<YamlNode> items;  // Sequence
  // Map: key (a scalar) and value. A struct of its own, not std::pair: a pair of the class being
  // defined is an incomplete type inside it (accepted by GCC, refused by clang).
  std::vector<YamlEntry> entries;
  SourceLocation where;

  bool isMap() const { return kind == Kind::Map; }
  const YamlNode* find(std::string_view key) const;
  // How the node reads in a message: "12.5", "\"abc\"", "a mapping", "a list", "nothing".
  std::string describe() const;
};

struct YamlEntry {
  YamlEntry(YamlNode key, YamlNode value) : first(std::move(key)), second(std::move(value)) {}
  YamlNode first;   // the key
  YamlNode second;  // the value
};

// Limits that keep hostile input from costing unbounded time or memory.
inline constexpr std::size_t kMaxYamlBytes = 4u << 20;
inline constexpr std::size_t kMaxYamlDepth = 64;
// What aliases may add to a document (each alias a copy of its anchor's tree, counted as its
// scalars' text and 64 bytes a node): four times the largest text.
inline constexpr std::size_t kMaxYamlExpandedBytes = 4 * kMaxYamlBytes;

// Parses text (label names it in messages). Duplicate keys are appended to diagnostics; a
// syntax error, a second document, too deep a nesting, too large a text or aliases that expand
// it beyond kMaxYamlExpandedBytes throw gustwb::Error.
YamlNode parseYaml(const std::string& text, const std::string& label,
                   std::vector<std::string>& diagnostics);
YamlNode loadYamlFile(const std::filesystem::path& file, std::vector<std::string>& diagnostics);

}  // namespace gustwb::io
