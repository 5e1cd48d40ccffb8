// Failure detection of the OpenFOAM runner against stand-in programs (shell scripts that
// print what OpenFOAM prints): missing installation, program failure, failed mesh check,
// divergence, non-convergence; plus the log parser. No OpenFOAM needed.
#include "cfd/case_runner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "cfd/residual_log.hpp"
#include "common/error.hpp"
#include "common/files.hpp"

namespace fs = std::filesystem;
using namespace jetgroove;

namespace {

common::NozzleSetting nozzle() { return {1e-3, 2e-3, 240e6, 20e6, 1007, 1.0e-3}; }

const char* kHeader = "echo 'Build  : OPENFOAM=1912 patch=200626'\necho \"WM_PROJECT_DIR=$WM_PROJECT_DIR\"\n";

class FakeOpenFoam : public ::testing::Test {
protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("jetgroove_fake_foam_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "bin");
    fs::create_directories(root_ / "case");
    common::write_file_atomic(root_ / "foam" / "etc" / "controlDict", "// fake\n");
    settings_.openfoam_bin_dir = (root_ / "bin").string();
    settings_.openfoam_dir = (root_ / "foam").string();
    settings_.iterations = 3;
    settings_.converged_window = 2;
    for (const char* p : {"blockMesh", "extrudeMesh"}) program(p, "exit 0\n");
    program("checkMesh", "echo '    cells:            10'\necho 'Mesh OK.'\n");
    program("simpleFoam", "exit 0\n");
  }
  void program(const std::string& name, const std::string& body) {
    const fs::path p = root_ / "bin" / name;
    common::write_file_atomic(p, std::string("#!/bin/sh\n") + kHeader + body);
    fs::permissions(p, fs::perms::owner_all);
  }
  std::string run_error() {
    try {
      cfd::run_case(root_ / "case", nozzle(), settings_, cfd::plan_mesh(nozzle(), settings_, 3e-3));
    } catch (const common::ExternalToolError& e) {
      return e.what();
    }
    return "(no error)";
  }
  fs::path root_;
  cfd::CfdSettings settings_;
};

std::string iteration(int n, const char* r) {
  return "echo 'Time = " + std::to_string(n) + "'\necho 'smoothSolver:  Solving for Ux, Initial residual = " + r +
         ", Final residual = 1e-9, No Iterations 1'\necho 'GAMG:  Solving for p, Initial residual = " + r +
         ", Final residual = 1e-9, No Iterations 2'\n";
}

}  // namespace

TEST_F(FakeOpenFoam, MissingInstallationIsReported) {
  settings_.openfoam_bin_dir = "/nonexistent/openfoam/bin";
  const std::string msg = run_error();
  EXPECT_NE(msg.find("OpenFOAM not found"), std::string::npos) << msg;
  EXPECT_NE(msg.find("/nonexistent/openfoam/bin/blockMesh"), std::string::npos) << msg;
}

TEST_F(FakeOpenFoam, ProgramFailureQuotesItsLogAndGetsWmProjectDir) {
  program("blockMesh", "echo '--> FOAM FATAL IO ERROR: Wrong token type'\nexit 1\n");
  const std::string msg = run_error();
  EXPECT_NE(msg.find("blockMesh failed (exit code 1)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Wrong token type"), std::string::npos) << msg;
  EXPECT_NE(msg.find("WM_PROJECT_DIR=" + settings_.openfoam_dir), std::string::npos) << msg;
}

TEST_F(FakeOpenFoam, FailedMeshCheckIsReported) {
  program("checkMesh", "echo ' ***High aspect ratio cells found'\necho 'Failed 1 mesh checks.'\n");
  const std::string msg = run_error();
  EXPECT_NE(msg.find("mesh check failed"), std::string::npos) << msg;
  EXPECT_NE(msg.find("High aspect ratio"), std::string::npos) << msg;
}

// The stand-in keeps running after printing NaN: the watcher must stop it (the test would
// otherwise wait the 20 s of the sleep; it only checks the outcome, not the time).
TEST_F(FakeOpenFoam, DivergenceIsDetectedAndTheSolverStopped) {
  program("simpleFoam", iteration(1, "0.5") + iteration(2, "nan") + "exec sleep 20\n");
  const std::string msg = run_error();
  EXPECT_NE(msg.find("simpleFoam diverged"), std::string::npos) << msg;
  EXPECT_NE(msg.find("NaN"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Initial residual = nan"), std::string::npos) << msg;
  EXPECT_NE(msg.find("killed by signal 15"), std::string::npos) << msg;
}

TEST_F(FakeOpenFoam, CrashWithFloatingPointExceptionIsDivergence) {
  program("simpleFoam", iteration(1, "0.5") + "echo '#1  Foam::sigFpe::sigHandler(int) at ??:?'\nkill -8 $$\n");
  const std::string msg = run_error();
  EXPECT_NE(msg.find("simpleFoam diverged"), std::string::npos) << msg;
  EXPECT_NE(msg.find("sigFpe"), std::string::npos) << msg;
}

TEST_F(FakeOpenFoam, NonConvergenceWithinTheIterationLimit) {
  program("simpleFoam", iteration(1, "0.5") + iteration(2, "0.2") + iteration(3, "0.1") + "echo End\n");
  const std::string msg = run_error();
  EXPECT_NE(msg.find("did not converge within 3 iterations"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Ux: last initial residual 0.1"), std::string::npos) << msg;
}

TEST(ResidualLog, ParsesIterationsAcrossChunks) {
  cfd::ResidualLog log;
  const std::string text =
      "trapFpe: Floating point exception trapping enabled (FOAM_SIGFPE).\nTime = 1\n\n"
      "smoothSolver:  Solving for Ux, Initial residual = 1, Final residual = 0.01, No Iterations 2\n"
      "GAMG:  Solving for p, Initial residual = 0.5, Final residual = 0.001, No Iterations 3\nTime = 2\n"
      "smoothSolver:  Solving for Ux, Initial residual = 0.25, Final residual = 0.01, No Iterations 2\n"
      "smoothSolver:  Solving for k, Initial residual = 0.125, Final";
  log.feed(text.substr(0, 50));
  log.feed(text.substr(50));
  EXPECT_EQ(log.iterations(), 2);
  EXPECT_DOUBLE_EQ(log.last("Ux"), 0.25);
  EXPECT_DOUBLE_EQ(log.history().at("p")[0], 0.5);
  EXPECT_TRUE(std::isnan(log.history().at("p")[1]));
  EXPECT_TRUE(std::isnan(log.last("k")));  // its line is incomplete
  EXPECT_FALSE(log.saw_nan());
  EXPECT_FALSE(log.saw_fatal());  // the trapFpe banner is not a crash
  log.feed(" residual = 0.01, No Iterations 1\n");
  EXPECT_DOUBLE_EQ(log.last("k"), 0.125);
}

TEST(ResidualLog, VersionFromLogHeader) {
  const fs::path f = fs::temp_directory_path() / "jetgroove_log.simpleFoam";
  common::write_file_atomic(f, "Build  : OPENFOAM=1912 patch=200626\nArch   : x\n");
  EXPECT_EQ(cfd::openfoam_version_from_log(f), "v1912 patch 200626");
}

namespace {

// A stand-in simpleFoam: `n` iterations, residuals 0.5 up to `settle` and 1e-6 after, a
// constant probe and force row per iteration, a time directory (fields + sampled surfaces)
// every `k` iterations, `pause` seconds between iterations.
std::string converging_solver(int n, int settle, int k, const char* pause) {
  std::string s = "mkdir -p postProcessing/stagnation/0 postProcessing/targetForce/0\n";
  for (int i = 1; i <= n; ++i) {
    s += iteration(i, i <= settle ? "0.5" : "1e-6");
    s += "echo '" + std::to_string(i) + " 100' >> postProcessing/stagnation/0/p\n";
    s += "echo '" + std::to_string(i) + " 5' >> postProcessing/targetForce/0/surfaceFieldValue.dat\n";
    if (i % k == 0) s += "mkdir -p " + std::to_string(i) + " postProcessing/targetPressure/" + std::to_string(i) + "\n";
    s += std::string("sleep ") + pause + "\n";
  }
  return s + "echo End\n";
}

std::vector<std::string> time_dirs(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory() && std::isdigit(static_cast<unsigned char>(e.path().filename().string()[0])))
      out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end(), [](const std::string& a, const std::string& b) { return std::stoi(a) < std::stoi(b); });
  return out;
}

}  // namespace

// The converged iteration is the first check (every 5 iterations) whose window of 3 meets the
// targets: 15 for residuals that drop after iteration 11 - whether the solver finishes before
// the first poll (pause 0) or the watcher is slower than the solver and stops it mid-way.
TEST_F(FakeOpenFoam, ConvergedIterationDoesNotDependOnTiming) {
  settings_.iterations = 40;
  settings_.converged_window = 3;
  settings_.check_interval = 5;
  for (const char* pause : {"0", "0.02"}) {
    fs::remove_all(root_ / "case");
    fs::create_directories(root_ / "case");
    program("simpleFoam", converging_solver(40, 11, 5, pause));
    cfd::CaseResult out;
    cfd::run_solver(root_ / "case", nozzle(), settings_, {}, out);
    EXPECT_EQ(out.stop_reason, "converged") << pause;
    EXPECT_EQ(out.iterations, 15) << pause;
    EXPECT_EQ(time_dirs(root_ / "case"), (std::vector<std::string>{"5", "10", "15"})) << pause;
    EXPECT_EQ(time_dirs(root_ / "case" / "postProcessing" / "targetPressure"),
              (std::vector<std::string>{"5", "10", "15"})) << pause;
  }
}
