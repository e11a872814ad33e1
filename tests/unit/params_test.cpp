// The parameter system: schemas, validation of a section, and the exact text of its messages.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "params/validate.hpp"
#include "support/test_support.hpp"

namespace gustwb {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

ParamSchema gustLikeSchema() {
  ParamSchema s;
  s.real("amplitude_m_s").unit("m/s").required().above(0.0).doc("Design gust velocity");
  s.real("gradient_chords").unit("c").byDefault(12.5).above(0.0).doc("Gradient distance H");
  s.integer("steps").byDefault(3).atLeast(1).atMost(10).doc("Steps");
  s.boolean("enabled").byDefault(true).doc("On or off");
  s.choice("sense").oneOf({"up", "down"}).byDefault("up").doc("Direction");
  s.realList("cg_m").unit("m").size(3).optional().doc("Centre of gravity");
  return s;
}

ParamSet check(const std::string& yaml, Diagnostics& d) {
  const io::YamlNode root = test::parse(yaml);
  return validateSection(gustLikeSchema(), root.find("gust"),
                         SectionRef{"gust", "gust plugin 'demo'", root.where}, "/tmp", d);
}

TEST(ParamSchema, ExpectedTextNamesTypeRangeAndUnit) {
  const ParamSchema s = gustLikeSchema();
  EXPECT_EQ(s.find("amplitude_m_s")->expected(), "a real number > 0 [m/s]");
  EXPECT_EQ(s.find("steps")->expected(), "an integer >= 1, <= 10");
  EXPECT_EQ(s.find("sense")->expected(), "one of: up, down");
  EXPECT_EQ(s.find("cg_m")->expected(), "a list of 3 real numbers [m]");
}

TEST(ParamSchema, SelfCheckFindsADefaultOutsideItsRangeAndMissingDocs) {
  ParamSchema s;
  s.real("a").byDefault(-1.0).above(0.0).doc("A");
  s.real("b").required();
  s.real("c").doc("C");
  EXPECT_THAT(
      s.selfCheck(),
      ElementsAre("default of parameter 'a' violates 'a > 0'", "parameter 'b' has no doc string",
                  "parameter 'c' must be exactly one of: required, optional, or with a "
                  "default"));
  EXPECT_TRUE(gustLikeSchema().selfCheck().empty());
}

TEST(ValidateSection, FillsDefaultsAndKeepsWhereEachValueCameFrom) {
  Diagnostics d;
  const ParamSet p = check("gust:\n  amplitude_m_s: 15.24\n  sense: down\n", d);
  ASSERT_TRUE(d.empty()) << d.messages.front();
  EXPECT_DOUBLE_EQ(p.real("amplitude_m_s"), 15.24);
  EXPECT_DOUBLE_EQ(p.real("gradient_chords"), 12.5);
  EXPECT_TRUE(p.isDefault("gradient_chords"));
  EXPECT_FALSE(p.isDefault("amplitude_m_s"));
  EXPECT_EQ(p.integer("steps"), 3);
  EXPECT_TRUE(p.boolean("enabled"));
  EXPECT_EQ(p.string("sense"), "down");
  EXPECT_FALSE(p.has("cg_m"));
  EXPECT_EQ(p.where("amplitude_m_s").line, 2);
  EXPECT_EQ(p.where("amplitude_m_s").column, 18);
}

TEST(ValidateSection, UnknownKeyGetsADidYouMeanAndTheListOfParameters) {
  Diagnostics d;
  check("gust:\n  amplitude_m_s: 1\n  gradient_chord: 3\n", d);
  EXPECT_THAT(d.messages,
              ElementsAre("test.yaml:3:3: error: gust.gradient_chord: unknown key; did you mean "
                          "'gradient_chords'? (gust plugin 'demo' takes: amplitude_m_s, "
                          "gradient_chords, steps, enabled, sense, cg_m)"));
}

TEST(ValidateSection, WrongTypeSaysWhatWasExpectedAndWhatWasFound) {
  Diagnostics d;
  check("gust:\n  amplitude_m_s: fast\n", d);
  EXPECT_THAT(d.messages,
              ElementsAre("test.yaml:2:18: error: gust.amplitude_m_s: expected a real number > 0 "
                          "[m/s], found 'fast' (gust plugin 'demo')"));
}

TEST(ValidateSection, QuotedNumberIsAStringNotANumber) {
  Diagnostics d;
  check("gust:\n  amplitude_m_s: \"15\"\n", d);
  ASSERT_EQ(d.messages.size(), 1u);
  EXPECT_THAT(d.messages[0], HasSubstr("found \"15\""));
}

TEST(ValidateSection, OutOfRangeNamesTheBound) {
  Diagnostics d;
  check("gust:\n  amplitude_m_s: -3\n  steps: 11\n", d);
  EXPECT_THAT(d.messages,
              ElementsAre("test.yaml:2:18: error: gust.amplitude_m_s: -3 violates 'amplitude_m_s "
                          "> 0': expected a real number > 0 [m/s] (gust plugin 'demo')",
                          "test.yaml:3:10: error: gust.steps: 11 violates 'steps >= 1, <= 10': "
                          "expected an integer >= 1, <= 10 (gust plugin 'demo')"));
}

TEST(ValidateSection, MissingRequiredKeyIsNamedWithItsDoc) {
  Diagnostics d;
  check("gust:\n  gradient_chords: 3\n", d);
  EXPECT_THAT(d.messages,
              ElementsAre("test.yaml:2:3: error: gust.amplitude_m_s: missing required key: a real "
                          "number > 0 [m/s] (Design gust velocity), for gust plugin 'demo'"));
}

TEST(ValidateSection, ListOfTheWrongSizeOrWithANonNumber) {
  Diagnostics d;
  check("gust:\n  amplitude_m_s: 1\n  cg_m: [1, 2]\n", d);
  check("gust:\n  amplitude_m_s: 1\n  cg_m: [1, x, 3]\n", d);
  ASSERT_EQ(d.messages.size(), 2u);
  EXPECT_THAT(d.messages[0], HasSubstr("[1, 2] has 2 entries, not 3"));
  EXPECT_THAT(d.messages[1], HasSubstr("found 'x' at entry 2"));
}

TEST(ValidateSection, NonFiniteNumbersAreRefused) {
  Diagnostics d;
  check("gust:\n  amplitude_m_s: .inf\n", d);
  check("gust:\n  amplitude_m_s: nan\n", d);
  EXPECT_EQ(d.messages.size(), 2u);
}

TEST(ValidateSection, EveryErrorOfASectionIsReportedAtOnce) {
  Diagnostics d;
  check("gust:\n  amplitud_m_s: 1\n  steps: 0\n  sense: sideways\n", d);
  EXPECT_EQ(d.messages.size(), 4u);  // unknown key, steps, sense, and amplitude_m_s missing
}

// One section for several sources (the grid's generators): a key applies with its source only.
ParamSet checkSources(const std::string& yaml, Diagnostics& d) {
  ParamSchema s;
  s.choice("generator").oneOf({"plate", "wing"}).optional().doc("Build it");
  s.path("file").optional().doc("Or read it");
  s.integer("points_plate").appliesWith("generator", {"plate"}).byDefault(9).doc("Plate");
  s.real("span").appliesWith("generator", {"wing"}).required().doc("Wing span");
  s.real("unit").appliesWith("file").appliesWith("generator", {"wing"}).byDefault(1.0).doc("U");
  const io::YamlNode root = test::parse(yaml);
  return validateSection(s, root.find("grid"), SectionRef{"grid", "", root.where}, "/tmp", d);
}

TEST(ValidateSection, AKeyOfAnotherSourceGetsNoDefaultAndIsRefusedWhenGiven) {
  Diagnostics d;
  const ParamSet plate = checkSources("grid:\n  generator: plate\n", d);
  EXPECT_TRUE(d.messages.empty());
  EXPECT_EQ(plate.integer("points_plate"), 9);  // its default
  EXPECT_FALSE(plate.has("span"));              // required, but for the wing only
  EXPECT_FALSE(plate.has("unit"));

  const ParamSet file = checkSources("grid:\n  file: g.xyz\n", d);
  EXPECT_TRUE(d.messages.empty());
  EXPECT_FALSE(file.has("points_plate"));
  EXPECT_EQ(file.real("unit"), 1.0);  // either condition makes it apply

  checkSources("grid:\n  generator: wing\n", d);
  ASSERT_EQ(d.messages.size(), 1u);
  EXPECT_THAT(d.messages[0], HasSubstr("grid.span: missing required key"));

  d = Diagnostics{};
  checkSources("grid:\n  points_plate: 5\n  generator: wing\n  span: 2\n  file: g.xyz\n", d);
  ASSERT_EQ(d.messages.size(), 1u);
  EXPECT_THAT(d.messages[0], HasSubstr("test.yaml:2:17: error: grid.points_plate: applies only "
                                       "with generator plate; this section has generator "
                                       "\"wing\""));
  d = Diagnostics{};
  checkSources("grid:\n  unit: 2\n", d);
  ASSERT_EQ(d.messages.size(), 1u);
  EXPECT_THAT(d.messages[0], HasSubstr("grid.unit: applies only with file or generator wing; "
                                       "this section has none of them"));
}

TEST(ParamSet, ReadingAnUndeclaredParameterIsAnError) {
  Diagnostics d;
  const ParamSet p = check("gust:\n  amplitude_m_s: 2\n", d);
  EXPECT_THAT([&] { p.real("nope"); },
              ThrowsMessage<Error>(HasSubstr("read parameter 'nope' (real) of section 'gust'")));
  EXPECT_THAT([&] { p.string("amplitude_m_s"); },
              ThrowsMessage<Error>(HasSubstr("read parameter 'amplitude_m_s' as a string")));
}

TEST(ParamSet, FailReportsAgainstOneKeyWithItsPlace) {
  Diagnostics d;
  const ParamSet p = check("gust:\n  amplitude_m_s: 2\n", d);
  EXPECT_THAT([&] { p.fail("amplitude_m_s", "is too strong for this aircraft"); },
              ThrowsMessage<Error>(
                  "test.yaml:2:18: error: gust.amplitude_m_s: is too strong for this aircraft "
                  "(gust plugin 'demo')"));
}

}  // namespace
}  // namespace gustwb

namespace gustwb {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// A schema with a nested section and a plugin-valued key, validated with a lookup that knows
// one flux plugin ("roe", with one key).
ParamSchema nestedSchema() {
  ParamSchema grid;
  grid.integer("points").byDefault(65).atLeast(9).doc("Points");
  grid.path("file").optional().doc("A grid file");
  ParamSchema s;
  s.section("grid", grid).required().doc("The grid");
  s.plugin("flux", "flux").byDefault("roe").doc("The flux scheme");
  return s;
}

const ParamSchema* lookupRoe(const std::string& kind, const std::string& name, std::string& error) {
  static const ParamSchema roe = [] {
    ParamSchema r;
    r.real("entropy_fix").byDefault(0.1).atLeast(0.0).unit("-").doc("Harten's fix");
    return r;
  }();
  if (kind == "flux" && name == "roe") return &roe;
  error = "no flux plugin named '" + name + "'";
  return nullptr;
}

ParamSet checkNested(const std::string& yaml, Diagnostics& d) {
  const io::YamlNode root = test::parse(yaml);
  return validateSection(nestedSchema(), root.find("aero"), SectionRef{"aero", "", root.where},
                         "/base", d, {}, lookupRoe);
}

TEST(NestedParams, SectionsAndPluginsAreValidatedWithTheirPlaces) {
  Diagnostics d;
  const ParamSet p = checkNested(
      "aero:\n  grid: {points: 129, file: g.x}\n  flux: {plugin: roe, entropy_fix: 0.2}\n", d);
  ASSERT_TRUE(d.empty()) << d.messages.front();
  EXPECT_EQ(p.section("grid").integer("points"), 129);
  EXPECT_EQ(p.section("grid").string("file"), "/base/g.x");
  EXPECT_EQ(p.plugin("flux").plugin, "roe");
  EXPECT_DOUBLE_EQ(p.plugin("flux").params.real("entropy_fix"), 0.2);
}

TEST(NestedParams, ADefaultPluginIsBuiltWithItsDefaults) {
  Diagnostics d;
  const ParamSet p = checkNested("aero:\n  grid: {}\n", d);
  ASSERT_TRUE(d.empty()) << d.messages.front();
  EXPECT_EQ(p.plugin("flux").plugin, "roe");
  EXPECT_TRUE(p.isDefault("flux"));
  EXPECT_DOUBLE_EQ(p.plugin("flux").params.real("entropy_fix"), 0.1);
  EXPECT_EQ(p.section("grid").integer("points"), 65);
}

TEST(NestedParams, ErrorsInsideNestedMappingsNameTheFullPath) {
  Diagnostics d;
  checkNested("aero:\n  grid: {points: 3, pionts: 5}\n  flux: {plugin: roe, entropy_fx: 1}\n", d);
  EXPECT_THAT(d.messages,
              ElementsAre(HasSubstr("test.yaml:2:18: error: aero.grid.points: 3 violates"),
                          HasSubstr("aero.grid.pionts: unknown key; did you mean 'points'?"),
                          HasSubstr("aero.flux.entropy_fx: unknown key; did you mean "
                                    "'entropy_fix'? (flux plugin 'roe' takes: entropy_fix)")));
}

TEST(NestedParams, AnUnknownPluginAndAMissingSectionAreReported) {
  Diagnostics d;
  checkNested("aero:\n  flux: {plugin: hlle}\n", d);
  EXPECT_THAT(d.messages,
              ElementsAre("test.yaml:2:18: error: aero.flux.plugin: no flux plugin named 'hlle'",
                          HasSubstr("aero.grid: missing required key: a mapping (grid section)")));
}

}  // namespace
}  // namespace gustwb
