// Build-time provenance: cmake/build_info.cmake on a throwaway git repository (clean, a
// tracked edit, the same in a linked worktree, an untracked file), and `jetgroove --version`
// reporting the revision compiled into the binary.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>

#include "common/files.hpp"
#include "jetgroove/build_info.hpp"
#include "tests/support/run_binary.hpp"

namespace fs = std::filesystem;
using jetgroove::test_support::run_binary;

namespace {

// Runs a shell command; its output (stdout + stderr) and whether it exited 0.
std::pair<bool, std::string> sh(const std::string& cmd) {
  std::FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  std::string out;
  std::array<char, 512> buf{};
  while (p && std::fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int rc = p ? ::pclose(p) : -1;
  return {rc == 0, out};
}

// The kGitRevision that cmake/build_info.cmake writes for source tree `src`.
std::string script_revision(const fs::path& src, const fs::path& scratch) {
  const fs::path out = scratch / "build_info.hpp";
  const auto [ok, log] = sh(std::string(JETGROOVE_CMAKE) + " -DSRC=" + src.string() + " -DOUT=" + out.string() +
                            " -DBUILD=test -P " + JETGROOVE_SOURCE_DIR + "/cmake/build_info.cmake");
  EXPECT_TRUE(ok) << log;
  const std::string text = jetgroove::common::read_file(out);
  const auto at = text.find("kGitRevision = \"");
  if (at == std::string::npos) return "(no kGitRevision in " + out.string() + ")";
  const auto from = at + 16;
  return text.substr(from, text.find('"', from) - from);
}

class BuildInfoScript : public ::testing::Test {
protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("jetgroove_build_info_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "repo");
    jetgroove::common::write_file_atomic(root_ / "repo" / "CMakeLists.txt", "project(x)\n");
    const auto [ok, log] = sh("cd " + repo().string() +
                              " && git init -q && git add CMakeLists.txt && git -c user.name=t -c user.email=t@t"
                              " commit -q -m one && git rev-parse --short HEAD");
    ASSERT_TRUE(ok) << log;
    rev_ = log.substr(0, log.find('\n'));
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path repo() const { return root_ / "repo"; }

  fs::path root_;
  std::string rev_;
};

TEST_F(BuildInfoScript, CleanTreeGivesTheRevisionAlone) {
  EXPECT_EQ(script_revision(repo(), root_), rev_);
}

TEST_F(BuildInfoScript, TrackedEditMarksTheRevisionDirty) {
  jetgroove::common::write_file_atomic(repo() / "CMakeLists.txt", "project(y)\n");
  EXPECT_EQ(script_revision(repo(), root_), rev_ + "-dirty");
}

// The case of the session-5 note: a linked worktree (.git is a file) with an edit.
TEST_F(BuildInfoScript, TrackedEditInALinkedWorktreeMarksItDirty) {
  const fs::path wt = root_ / "wt";
  const auto [ok, log] = sh("git -C " + repo().string() + " worktree add -q " + wt.string() + " HEAD");
  ASSERT_TRUE(ok) << log;
  EXPECT_EQ(script_revision(wt, root_), rev_);
  jetgroove::common::write_file_atomic(wt / "CMakeLists.txt", "project(z)\n");
  EXPECT_EQ(script_revision(wt, root_), rev_ + "-dirty");
}

// An untracked file alone is not "dirty": nothing the build reads changed unless a tracked
// build file names it (which then is a tracked edit); the module fingerprints see it anyway.
TEST_F(BuildInfoScript, UntrackedFileAloneIsNotDirty) {
  jetgroove::common::write_file_atomic(repo() / "notes.txt", "scratch\n");
  EXPECT_EQ(script_revision(repo(), root_), rev_);
}

TEST(BuildInfo, VersionPrintsTheRevisionCompiledIn) {
  const auto r = run_binary("--version");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output, std::string("jetgroove ") + JETGROOVE_VERSION + " (git " +
                          jetgroove::build_info::kGitRevision + ")\n");
}

}  // namespace
