// One clear message for each way a plugin library can fail to load, asserted word for word.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "expected_plugins.hpp"
#include "gustwb/plugin_abi.hpp"
#include "support/test_support.hpp"

namespace gustwb {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using ::testing::ThrowsMessage;

std::string fixture(const std::string& name) {
  return std::string(test::kFixtureDir) + "/" + name + "/libgustwb_fixture_" + name + ".so";
}

TEST(PluginLoader, NotASharedLibrary) {
  PluginRegistry r;
  const std::string f = fixture("not_a_library");
  EXPECT_THAT([&] { r.loadFile(f); },
              ThrowsMessage<Error>(StartsWith("cannot load plugin library '" + f + "': ")));
}

TEST(PluginLoader, NoEntryPoint) {
  PluginRegistry r;
  const std::string f = fixture("no_entry");
  EXPECT_THAT([&] { r.loadFile(f); },
              ThrowsMessage<Error>("'" + f +
                                   "' is not a gustwb plugin: it has no entry point "
                                   "'gustwb_plugin_info'"));
}

TEST(PluginLoader, WrongAbi) {
  PluginRegistry r;
  const std::string f = fixture("wrong_abi");
  EXPECT_THAT([&] { r.loadFile(f); },
              ThrowsMessage<Error>(
                  "plugin '" + f + "' was built for plugin ABI 999, but this gustwb supports ABI " +
                  std::to_string(GUSTWB_PLUGIN_ABI) + ": rebuild the plugin against this gustwb"));
}

TEST(PluginLoader, WrongBuildTag) {
  PluginRegistry r;
  const std::string f = fixture("wrong_tag");
  EXPECT_THAT([&] { r.loadFile(f); },
              ThrowsMessage<Error>("plugin '" + f + "' has build tag 'bogus', expected '" +
                                   GUSTWB_BUILD_TAG +
                                   "': rebuild the plugin with the same toolchain and headers as "
                                   "the core"));
}

TEST(PluginLoader, RegistersNothing) {
  PluginRegistry r;
  const std::string f = fixture("registers_nothing");
  EXPECT_THAT([&] { r.loadFile(f); },
              ThrowsMessage<Error>("plugin '" + f + "' (fixture-nothing) registered nothing"));
}

TEST(PluginLoader, ThrowsWhileRegistering) {
  PluginRegistry r;
  const std::string f = fixture("throws");
  EXPECT_THAT(
      [&] { r.loadFile(f); },
      ThrowsMessage<Error>("plugin '" + f + "' (fixture-throws) threw while registering: boom"));
}

TEST(PluginLoader, DuplicateKindAndNameNamesBothFiles) {
  PluginRegistry r;
  r.loadFolders({corePluginFolder()});
  const std::string real = r.find(PluginKind::Gust, "one_minus_cosine").file;
  const std::string f = fixture("duplicate");
  EXPECT_THAT([&] { r.loadFile(f); },
              ThrowsMessage<Error>("duplicate gust plugin 'one_minus_cosine': registered by '" +
                                   real + "' and by '" + f + "'"));
}

TEST(PluginLoader, OneNameTwiceInOneLibrary) {
  PluginRegistry r;
  const std::string f = fixture("registers_twice");
  EXPECT_THAT(
      [&] { r.loadFile(f); },
      ThrowsMessage<Error>("duplicate gust plugin 'twin': registered twice by '" + f + "'"));
}

TEST(PluginLoader, ASchemaThatContradictsItself) {
  PluginRegistry r;
  const std::string f = fixture("bad_schema");
  EXPECT_THAT([&] { r.loadFile(f); },
              ThrowsMessage<Error>("plugin '" + f +
                                   "': gust 'bad_schema' declares an invalid schema: default of "
                                   "parameter 'x' violates 'x > 0'"));
}

TEST(PluginLoader, UnknownNameListsTheRegisteredNamesAndTheFoldersSearched) {
  PluginRegistry r;
  const auto folder = corePluginFolder();
  r.loadFolders({folder, "/nonexistent/plugins"});
  EXPECT_THAT([&] { r.find(PluginKind::Gust, "one_minus_cosin"); },
              ThrowsMessage<Error>(
                  "no gust plugin named 'one_minus_cosin'; did you mean 'one_minus_cosine'? "
                  "Registered gust plugins: cs25_discrete, gust_file, harmonic, indicial_step, "
                  "one_minus_cosine, "
                  "sharp_edged, von_karman. Folders "
                  "searched: " +
                  folder.string() +
                  ", /nonexistent/plugins (add folders with GUSTWB_PLUGIN_PATH or plugins.paths "
                  "in the workflow)."));
}

TEST(PluginLoader, ATruncatedLibraryIsRefusedBeforeTheDynamicLoaderTouchesIt) {
  // A real plugin cut to half its length (a copy interrupted, a full disk): dlopen would map its
  // segments and die of SIGBUS; the ELF check names the file and the segment beyond its end.
  const test::TempDir dir;
  const std::string whole = fixture("no_entry");
  const auto size = std::filesystem::file_size(whole);
  const std::filesystem::path cut = dir.path() / "libgustwb_cut.so";
  {
    std::ifstream in(whole, std::ios::binary);
    std::vector<char> bytes(size / 2);
    in.read(bytes.data(), std::streamsize(bytes.size()));
    std::ofstream(cut, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
  }
  PluginRegistry r;
  EXPECT_THAT(
      [&] { r.loadFolders({dir.path()}); },
      ThrowsMessage<Error>(AllOf(StartsWith("cannot load plugin library '" + cut.string() +
                                            "': damaged or "
                                            "truncated: its "),
                                 HasSubstr("beyond its " + std::to_string(size / 2) + " bytes"))));
  // Shorter than an ELF header.
  std::ofstream(cut, std::ios::binary | std::ios::trunc)
      .write(
          "\x7f"
          "ELF",
          4);
  EXPECT_THAT([&] { PluginRegistry().loadFile(cut); },
              ThrowsMessage<Error>("cannot load plugin library '" + cut.string() +
                                   "': not a shared library: 4 bytes, shorter than an ELF "
                                   "header"));
}

TEST(PluginLoader, ABrokenLibraryOnTheSearchPathIsAHardError) {
  PluginRegistry r;
  EXPECT_THAT([&] { r.loadFolders({std::string(test::kFixtureDir) + "/wrong_abi"}); },
              ThrowsMessage<Error>(HasSubstr("was built for plugin ABI 999")));
}

TEST(PluginLoader, SearchPathPutsTheWorkflowFirstThenTheEnvironmentThenTheCore) {
  ::setenv("GUSTWB_PLUGIN_PATH", "/env/a::/env/b", 1);
  const auto path = pluginSearchPath({"/workflow/plugins"});
  ::unsetenv("GUSTWB_PLUGIN_PATH");
  ASSERT_EQ(path.size(), 4u);
  EXPECT_EQ(path[0], "/workflow/plugins");
  EXPECT_EQ(path[1], "/env/a");
  EXPECT_EQ(path[2], "/env/b");
  EXPECT_EQ(path[3], corePluginFolder());
}

}  // namespace
}  // namespace gustwb
