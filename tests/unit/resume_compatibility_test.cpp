// What --resume takes (case/resume_compatibility.hpp): a run begun by an earlier build, whose
// resolved workflow lacks a key this build has, resumes when the key is at its default, with the
// checkpoints' hash of the run's own file; at another value, or with a key this build does not
// know, it is refused by key.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "case/resume_compatibility.hpp"
#include "case/workflow.hpp"
#include "gustwb/error.hpp"
#include "io/run_directory.hpp"
#include "support/sst_quasi_steady_case.hpp"
#include "support/test_support.hpp"

namespace gustwb {
namespace {

constexpr const char* kGust = "{plugin: harmonic, amplitude_m_s: 1, reduced_frequency: 0.1}";

struct ResumeCase {
  test::TempDir folder;
  std::filesystem::path run = folder.path() / "run";
  std::string resolved;  // this build's resolved workflow of the case
  ResumeCase() {
    std::filesystem::create_directories(run);
    resolved =
        resolvedYaml(loadWorkflow(test::writeSstQuasiSteadyCase(folder.path(), test::kSstPlunge,
                                                                kGust, "{dt: 0.1, steps: 10}"),
                                  test::registry()));
  }
  // Writes the run's workflow.resolved.yaml; without(line): this build's with that text taken out.
  void writeRun(const std::string& text) const {
    std::ofstream(run / kResolvedWorkflowFile) << text;
  }
  std::string without(const std::string& line) const {
    std::string s = resolved;
    const auto at = s.find(line);
    EXPECT_NE(at, std::string::npos) << line << " is not in\n" << s;
    if (at != std::string::npos) s.erase(at, line.size());
    return s;
  }
  std::string given(const std::string& override_) const {
    return resolvedYaml(
        loadWorkflow(folder.path() / "sst_quasi_steady.yaml", test::registry(), {override_}));
  }
};

// The harmonic gust's phase, a key with a default (0): as a build without it would write the run.
const std::string kPhaseLine = "  phase_deg: 0  # [deg], default";

TEST(ResumeCompatibility, ARunOfThisBuildResumesWithNothingAdded) {
  const ResumeCase c;
  c.writeRun(c.resolved);
  const ResumableRun past = checkResumable(c.run, c.resolved, "run", test::registry());
  EXPECT_EQ(past.stored, c.resolved);
  EXPECT_TRUE(past.added.empty());
}

TEST(ResumeCompatibility, ARunWithoutAKeyAtItsDefaultResumesWithTheRunsOwnHash) {
  const ResumeCase c;
  const std::string then = c.without(kPhaseLine + "\n");
  ASSERT_EQ(then.find("phase_deg"), std::string::npos);
  c.writeRun(then);
  const ResumableRun past = checkResumable(c.run, c.resolved, "run", test::registry());
  EXPECT_EQ(past.stored, then);
  ASSERT_EQ(past.added.size(), 1u);
  EXPECT_EQ(past.added[0], "gust.phase_deg: 0");
  // The run's checkpoints carry the hash of its own file, which is not this build's.
  EXPECT_NE(pastHash(past.stored), pastHash(c.resolved));
}

TEST(ResumeCompatibility, ARunWithoutAKeyGivenAnotherValueIsRefusedByThatKey) {
  const ResumeCase c;
  c.writeRun(c.without(kPhaseLine + "\n"));
  try {
    checkResumable(c.run, c.given("gust.phase_deg=30"), "run", test::registry());
    FAIL() << "a resume with a key the run lacks at another value than its default was taken";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("in a key that shaped what was computed: "
                                         "gust.phase_deg: 0 in the run, 30 given"),
              std::string::npos)
        << e.what();
  }
}

TEST(ResumeCompatibility, ARunWithAKeyThisBuildDoesNotKnowIsRefusedSayingSo) {
  const ResumeCase c;
  std::string then = c.resolved;
  then.insert(then.find(kPhaseLine), "  retired_key: 1\n");
  c.writeRun(then);
  try {
    checkResumable(c.run, c.resolved, "run", test::registry());
    FAIL() << "a resume of a run with a key this build does not know was taken";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("gust.retired_key: 1 in the run, not given"), std::string::npos) << what;
    EXPECT_NE(what.find("nor does this build read that file (was the run begun by another "
                        "build?)"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("workflow.resolved.yaml:"), std::string::npos) << what;  // its place
    EXPECT_NE(what.find("gust.retired_key: unknown key"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace gustwb
