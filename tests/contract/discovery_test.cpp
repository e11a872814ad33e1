// A plugin that the build made but the loader does not find must fail a test, not vanish from
// the contract suites' lists.
#include <algorithm>

#include <gtest/gtest.h>

#include "expected_plugins.hpp"
#include "support/test_support.hpp"

namespace gustwb {
namespace {

TEST(PluginDiscovery, FindsEveryBuiltPlugin) {
  std::vector<std::string> found;
  for (PluginKind kind :
       {PluginKind::Flux, PluginKind::Turbulence, PluginKind::Structure, PluginKind::Gust})
    for (const auto& name : test::registry().names(kind))
      found.push_back(std::string(toString(kind)) + "/" + name);
  ASSERT_GT(std::size(test::kExpectedPlugins), 0u);
  for (const auto& expected : test::kExpectedPlugins)
    EXPECT_NE(std::find(found.begin(), found.end(), expected.id), found.end())
        << expected.id << " was built but not discovered";
}

TEST(PluginDiscovery, BuiltPluginsComeFromTheFolderBesideTheCore) {
  const auto folder = corePluginFolder();
  for (const auto& expected : test::kExpectedPlugins) {
    const std::string id = expected.id;
    const auto slash = id.find('/');
    for (PluginKind kind :
         {PluginKind::Structure, PluginKind::Gust, PluginKind::Flux, PluginKind::Turbulence}) {
      if (id.substr(0, slash) != toString(kind)) continue;
      const PluginEntry& e = test::registry().find(kind, id.substr(slash + 1));
      EXPECT_EQ(std::filesystem::path(e.file).parent_path(), folder) << id;
    }
  }
}

// Every plugin the registry found (this build's and any on GUSTWB_PLUGIN_PATH) names, beside its
// library, an example.yaml that exists.
TEST(PluginDiscovery, EveryPluginFoundShipsAnExample) {
  std::size_t plugins = 0;
  for (PluginKind kind :
       {PluginKind::Flux, PluginKind::Turbulence, PluginKind::Structure, PluginKind::Gust})
    for (const auto& name : test::registry().names(kind)) {
      const PluginEntry& e = test::registry().find(kind, name);
      const std::string example = test::exampleFileOf(e);
      ++plugins;
      EXPECT_FALSE(example.empty()) << e.file << " has no .example file beside it";
      if (!example.empty()) {
        EXPECT_TRUE(std::filesystem::exists(example)) << e.file << " names " << example;
      }
    }
  EXPECT_GE(plugins, std::size(test::kExpectedPlugins));
}

}  // namespace
}  // namespace gustwb
