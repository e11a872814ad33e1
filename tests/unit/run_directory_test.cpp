// The run directory: created, refused without --force, cleared with it of gustwb's own outputs
// only, never cleared when it is not a run, and locked while a run owns it.
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "io/run_directory.hpp"
#include "support/test_support.hpp"

namespace gustwb {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// What a run leaves: its resolved workflow and a history.
void writeRunFiles(const std::filesystem::path& run) {
  std::ofstream(run / kResolvedWorkflowFile) << "case: x\n";
  std::ofstream(run / kHistoryFile) << "step\n";
}

// A run directory prepared, written and let go (its lock released), as a finished run leaves it.
std::filesystem::path finishedRun(const std::filesystem::path& dir) {
  const auto run = prepareRunDirectory(dir, false);
  writeRunFiles(run.path);
  return run.path;
}

TEST(RunDirectory, ANewOneIsCreated) {
  test::TempDir dir;
  const auto run = prepareRunDirectory(dir.path() / "runs" / "case", false);
  EXPECT_TRUE(std::filesystem::is_directory(run.path));
  EXPECT_TRUE(run.kept.empty());
}

TEST(RunDirectory, AnExistingRunIsRefusedWithoutForceAndClearedWithIt) {
  test::TempDir dir;
  const std::filesystem::path run = finishedRun(dir.path() / "case");
  std::filesystem::create_directories(run / "checkpoints");
  std::ofstream(run / "checkpoints" / "step_0000000001.ckpt") << "x";
  std::ofstream(run / "history_quasi_steady.csv") << "step\n";
  EXPECT_THAT([&] { prepareRunDirectory(run, false); },
              ThrowsMessage<Error>(HasSubstr("exists already; use --force to replace it")));
  const auto again = prepareRunDirectory(run, true);
  EXPECT_FALSE(std::filesystem::exists(run / kHistoryFile));
  EXPECT_FALSE(std::filesystem::exists(run / "checkpoints"));
  EXPECT_FALSE(std::filesystem::exists(run / "history_quasi_steady.csv"));
  EXPECT_TRUE(again.kept.empty());
}

TEST(RunDirectory, ForceNeverClearsAFolderThatIsNotARun) {
  test::TempDir dir;
  std::ofstream(dir.path() / "thesis.tex") << "precious\n";
  EXPECT_THAT([&] { prepareRunDirectory(dir.path(), true); },
              ThrowsMessage<Error>(HasSubstr("it is not a gustwb run, so --force will not clear")));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "thesis.tex"));
}

TEST(RunDirectory, ForceRemovesOnlyWhatGustwbWrites) {
  // A user's folder that merely holds a workflow.resolved.yaml (the case): the user's
  // files and folders stay, named in `kept`.
  test::TempDir dir;
  std::ofstream(dir.path() / kResolvedWorkflowFile) << "case: x\n";
  std::ofstream(dir.path() / kLogFile) << "old log\n";
  std::ofstream(dir.path() / "thesis.tex") << "precious\n";
  std::filesystem::create_directories(dir.path() / "data");
  std::ofstream(dir.path() / "history.csv.bak") << "mine\n";
  const auto run = prepareRunDirectory(dir.path(), true);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / kResolvedWorkflowFile));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / kLogFile));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "thesis.tex"));
  EXPECT_TRUE(std::filesystem::is_directory(dir.path() / "data"));
  EXPECT_THAT(run.kept, ElementsAre("data", "history.csv.bak", "thesis.tex"));
  EXPECT_TRUE(isRunOutput("history_cfd.csv"));
  EXPECT_FALSE(isRunOutput("history_.csv"));
  EXPECT_FALSE(isRunOutput("notes.csv"));
}

TEST(RunDirectory, ALiveRunsDirectoryIsLockedAgainstASecondRun) {
  test::TempDir dir;
  const auto run = prepareRunDirectory(dir.path() / "case", false);
  writeRunFiles(run.path);
  // Another process (flock is per open file: a second open in this one would conflict too, but
  // a run is another process): --force into it is refused, nothing removed, and its message
  // names this process.
  const pid_t child = ::fork();
  if (child == 0) {
    int status = 3;
    try {
      prepareRunDirectory(run.path, true);
      status = 1;
    } catch (const Error& e) {
      status = std::string(e.what()).find("is in use by a running gustwb (pid " +
                                          std::to_string(::getppid())) != std::string::npos
                   ? 0
                   : 2;
    }
    ::_exit(status);
  }
  int status = -1;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: the second run got in; 2: another message";
  EXPECT_TRUE(std::filesystem::exists(run.path / kHistoryFile));
}

TEST(RunDirectory, TheLockGoesWithTheRun) {
  test::TempDir dir;
  EXPECT_NO_THROW(prepareRunDirectory(finishedRun(dir.path() / "case"), true));
}

}  // namespace
}  // namespace gustwb
