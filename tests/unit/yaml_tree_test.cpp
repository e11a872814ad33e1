// The YAML tree: places of keys and values, duplicate keys, and limits on hostile input.
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "io/yaml_tree.hpp"
#include "support/test_support.hpp"

namespace gustwb {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(YamlTree, KeepsOneBasedLinesAndColumns) {
  const io::YamlNode root = test::parse("a: 1\nb:\n  c: [1, 2]\n");
  ASSERT_TRUE(root.isMap());
  const io::YamlNode* c = root.find("b")->find("c");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->kind, io::YamlNode::Kind::Sequence);
  EXPECT_EQ(c->where.line, 3);
  EXPECT_EQ(c->where.column, 6);
  EXPECT_EQ(c->items[1].scalar, "2");
  EXPECT_EQ(root.entries[1].first.where.line, 2);
}

TEST(YamlTree, DuplicateKeysAreReportedWithBothPlaces) {
  std::vector<std::string> diagnostics;
  test::parse("time:\n  dt: 0.1\n  steps: 3\n  dt: 0.2\n", &diagnostics);
  EXPECT_THAT(diagnostics, ElementsAre("test.yaml:4:3: error: duplicate key 'dt' (first given at "
                                       "line 2, column 3)"));
}

TEST(YamlTree, QuotedScalarsAreMarked) {
  const io::YamlNode root = test::parse("a: \"1\"\nb: 1\n");
  EXPECT_TRUE(root.find("a")->quoted);
  EXPECT_FALSE(root.find("b")->quoted);
}

TEST(YamlTree, AnAliasCopiesItsAnchor) {
  const io::YamlNode root = test::parse("a: &p [1, 2, 3]\nb: *p\n");
  EXPECT_EQ(root.find("b")->items.size(), 3u);
}

TEST(YamlTree, SyntaxErrorNamesItsPlace) {
  EXPECT_THAT([] { test::parse("a: [1, 2\nb: 3\n"); },
              ThrowsMessage<Error>(HasSubstr("error: YAML syntax")));
}

TEST(YamlTree, TooDeepANestingIsRefused) {
  std::string deep;
  for (int i = 0; i < 100; ++i) deep += "[";
  for (int i = 0; i < 100; ++i) deep += "]";
  EXPECT_THAT([&] { test::parse(deep); },
              ThrowsMessage<Error>(HasSubstr("nesting deeper than 64 levels")));
}

TEST(YamlTree, AliasesAreCopiesAndTheirExpansionIsBounded) {
  const io::YamlNode ok = test::parse("d: &d {mach: 0.8}\na: *d\nb: [*d, *d]\n");
  ASSERT_NE(ok.find("b"), nullptr);
  EXPECT_EQ(ok.find("b")->items.at(1).find("mach")->scalar, "0.8");
  // Twelve levels of ten aliases: 10^13 scalars were it expanded; refused at the alias that
  // crosses the bound, with its place: a5's second (a4 is 7.4 MB expanded, and the aliases
  // before it had added 8.2 MB).
  std::ostringstream bomb;
  bomb << "a0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (int n = 1; n <= 12; ++n) {
    bomb << "a" << n << ": &a" << n << " [";
    for (int m = 0; m < 10; ++m) bomb << (m ? ", *a" : "*a") << n - 1;
    bomb << "]\n";
  }
  EXPECT_THAT([&] { test::parse(bomb.str()); },
              ThrowsMessage<Error>(AllOf(HasSubstr("test.yaml:6:15:"),
                                         HasSubstr("the aliases expand the document to more "
                                                   "than 16777216 bytes"))));
}

TEST(YamlTree, ASecondDocumentIsRefusedWhereItStarts) {
  EXPECT_THAT([] { test::parse("a: 1\n---\nb: 2\n"); },
              ThrowsMessage<Error>(HasSubstr(":3:1: error: a second YAML document starts here")));
  // An indented line above the first key at the margin (a comment's continuation that lost its
  // '#'): the indented mapping is a document of its own.
  EXPECT_THAT([] { test::parse("# a comment\n  stray: line\ncase: x\n"); },
              ThrowsMessage<Error>(AllOf(HasSubstr(":3:1: error: a second YAML document"),
                                         HasSubstr("the first began at"), HasSubstr(":2:3"))));
}

TEST(YamlTree, MissingFileIsAClearError) {
  std::vector<std::string> d;
  EXPECT_THAT([&] { io::loadYamlFile("/nonexistent/wf.yaml", d); },
              ThrowsMessage<Error>("/nonexistent/wf.yaml: error: no such file (expected a YAML "
                                   "workflow file)"));
}

}  // namespace
}  // namespace gustwb
