#include "io/yaml_tree.hpp"

#include <fstream>
#include <map>
#include <sstream>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

namespace gustwb::io {

const YamlNode* YamlNode::find(std::string_view key) const {
  for (const auto& [k, v] : entries)
    if (k.scalar == key) return &v;
  return nullptr;
}

std::string YamlNode::describe() const {
  switch (kind) {
    case Kind::Null:
      return "nothing";
    case Kind::Scalar:
      return quoted ? "\"" + scalar + "\"" : "'" + scalar + "'";
    case Kind::Sequence:
      return "a list";
    case Kind::Map:
      return "a mapping";
  }
  return "?";
}

namespace {

SourceLocation locate(const YAML::Mark& mark, const std::string& label) {
  return SourceLocation{label, mark.line + 1, mark.column + 1};
}

class TreeBuilder : public YAML::EventHandler {
 public:
  TreeBuilder(std::string label, std::vector<std::string>& diagnostics)
      : label_(std::move(label)), diagnostics_(diagnostics) {}

  bool done() const { return root_set_; }
  YamlNode take() { return std::move(root_); }

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    YamlNode node;
    node.where = locate(mark, label_);
    emit(std::move(node), anchor);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    auto it = anchors_.find(anchor);
    if (it == anchors_.end()) throw Error(locate(mark, label_).str() + ": error: unknown alias");
    // Each alias copies its anchor's tree: bound what the copies add up to before making one
    // (a dozen aliases of aliases double a few bytes into gigabytes).
    expanded_ += anchor_size_.at(anchor);
    if (expanded_ > kMaxYamlExpandedBytes)
      throw Error(locate(mark, label_).str() +
                  ": error: the aliases expand the document to more "
                  "than " +
                  std::to_string(kMaxYamlExpandedBytes) +
                  " bytes (nodes and text); a workflow may have at most that");
    YamlNode node = it->second;
    node.where = locate(mark, label_);
    emit(std::move(node), 0);
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    YamlNode node;
    node.kind = YamlNode::Kind::Scalar;
    node.scalar = value;
    node.quoted = (tag == "!");
    node.where = locate(mark, label_);
    emit(std::move(node), anchor);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(YamlNode::Kind::Sequence, mark, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(YamlNode::Kind::Map, mark, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    YamlNode node;
    YAML::anchor_t anchor = 0;
    bool has_key = false;
    YamlNode key;
  };

  void open(YamlNode::Kind kind, const YAML::Mark& mark, YAML::anchor_t anchor) {
    if (stack_.size() >= kMaxYamlDepth)
      throw Error(locate(mark, label_).str() + ": error: nesting deeper than " +
                  std::to_string(kMaxYamlDepth) + " levels");
    Frame frame;
    frame.node.kind = kind;
    frame.node.where = locate(mark, label_);
    frame.anchor = anchor;
    stack_.push_back(std::move(frame));
  }

  void close() {
    Frame frame = std::move(stack_.back());
    stack_.pop_back();
    emit(std::move(frame.node), frame.anchor);
  }

  void emit(YamlNode node, YAML::anchor_t anchor) {
    if (anchor != 0) {
      anchors_[anchor] = node;
      anchor_size_[anchor] = sizeOf(node);
    }
    if (stack_.empty()) {
      root_ = std::move(node);
      root_set_ = true;
      return;
    }
    Frame& top = stack_.back();
    if (top.node.kind == YamlNode::Kind::Sequence) {
      top.node.items.push_back(std::move(node));
      return;
    }
    if (!top.has_key) {
      if (node.kind != YamlNode::Kind::Scalar)
        diagnostics_.push_back(node.where.str() + ": error: a key must be a plain name, found " +
                               node.describe());
      top.key = std::move(node);
      top.has_key = true;
      return;
    }
    for (const auto& [k, v] : top.node.entries) {
      if (k.scalar == top.key.scalar) {
        diagnostics_.push_back(top.key.where.str() + ": error: duplicate key '" + k.scalar +
                               "' (first given at line " + std::to_string(k.where.line) +
                               ", column " + std::to_string(k.where.column) + ")");
        break;
      }
    }
    top.node.entries.emplace_back(std::move(top.key), std::move(node));
    top.key = YamlNode{};
    top.has_key = false;
  }

  std::string label_;
  std::vector<std::string>& diagnostics_;
  std::vector<Frame> stack_;
  // What a node costs once expanded: its scalars' text and kNodeBytes a node [bytes].
  static std::size_t sizeOf(const YamlNode& n) {
    std::size_t size = kNodeBytes + n.scalar.size();
    for (const auto& item : n.items) size += sizeOf(item);
    for (const auto& [k, v] : n.entries) size += sizeOf(k) + sizeOf(v);
    return size;
  }
  static constexpr std::size_t kNodeBytes = 64;

  std::map<YAML::anchor_t, YamlNode> anchors_;
  std::map<YAML::anchor_t, std::size_t> anchor_size_;
  std::size_t expanded_ = 0;  // what the aliases have added [bytes]
  YamlNode root_;
  bool root_set_ = false;
};

}  // namespace

YamlNode parseYaml(const std::string& text, const std::string& label,
                   std::vector<std::string>& diagnostics) {
  if (text.size() > kMaxYamlBytes)
    throw Error(label + ": error: the file has " + std::to_string(text.size()) +
                " bytes; a workflow may have at most " + std::to_string(kMaxYamlBytes));
  if (text.find('\0') != std::string::npos)
    throw Error(label + ": error: the file contains a NUL byte: not a YAML text file");
  std::istringstream in(text);
  TreeBuilder builder(label, diagnostics);
  try {
    YAML::Parser parser(in);
    if (!parser.HandleNextDocument(builder) || !builder.done()) {
      YamlNode empty;
      empty.where = SourceLocation{label, 1, 1};
      return empty;
    }
    YamlNode root = builder.take();
    TreeBuilder rest(label, diagnostics);
    if (parser.HandleNextDocument(rest)) {
      // Where the second one starts: after a "---", or where a line indented less than the
      // first document's first line began a new one.
      const SourceLocation second = rest.done() ? rest.take().where : SourceLocation{label, 0, 0};
      throw Error((second.known() ? second.str() : label) +
                  ": error: a second YAML document starts here; a workflow is one document "
                  "(the first began at " +
                  root.where.str() +
                  "; a line indented less than the first one's key ends a document)");
    }
    return root;
  } catch (const YAML::Exception& e) {
    throw Error(locate(e.mark, label).str() + ": error: YAML syntax: " + e.msg);
  }
}

YamlNode loadYamlFile(const std::filesystem::path& file, std::vector<std::string>& diagnostics) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw Error(file.string() + ": error: no such file (expected a YAML workflow file)");
  const auto size = std::filesystem::file_size(file, ec);
  if (!ec && size > kMaxYamlBytes)
    throw Error(file.string() + ": error: the file has " + std::to_string(size) +
                " bytes; a workflow may have at most " + std::to_string(kMaxYamlBytes));
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": error: cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return parseYaml(text.str(), file.string(), diagnostics);
}

}  // namespace gustwb::io
