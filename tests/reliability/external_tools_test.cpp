// External tool and disk failures through the real `jetgroove run` (issue 10 point 4): OpenFOAM
// missing, a diverging solver and a failed checkMesh (stand-in scripts, as in
// tests/cfd/case_runner_test.cpp, which checks the messages at the runner level), a full disk
// (file-size limit) and a read-only run directory. Each must exit with a clear message, leave
// no file claiming success (manifest.yaml, inputs.sha256, the stage's main output) and keep the
// earlier completed stages byte for byte.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include "common/files.hpp"
#include "tests/support/run_binary.hpp"

namespace fs = std::filesystem;
using namespace jetgroove;

namespace {

using test_support::Outcome;
Outcome run(const std::string& args, const std::string& prefix = ":") { return test_support::run_binary(args, prefix); }

const fs::path kSource = JETGROOVE_SOURCE_DIR;

// tests/pipelines/tiny (imported profiles) with its cfd block replaced by `cfd` (if given).
fs::path make_case(const std::string& name, const std::string& cfd = "") {
  const fs::path dir = fs::temp_directory_path() / ("jetgroove_ext_" + name + "_" + std::to_string(::getpid()));
  std::string text = common::read_file(kSource / "tests/pipelines/tiny/case.yaml");
  const std::string import = "../../data/pipelines/benchmark_profiles_3_4mm.csv";
  text.replace(text.find(import), import.size(), (kSource / "tests/data/pipelines/benchmark_profiles_3_4mm.csv").string());
  if (!cfd.empty()) {
    const size_t a = text.find("\ncfd:\n"), b = text.find("\ncoupling:\n");
    text.replace(a + 1, b - a, cfd);
  }
  common::write_file_atomic(dir / "case" / "case.yaml", text);
  return dir;
}

std::string run_args(const fs::path& dir, const std::string& extra = "") {
  return (dir / "case" / "case.yaml").string() + " --runs-dir " + (dir / "runs").string() + " " + extra;
}

// A stand-in OpenFOAM under dir/foam: programs print what OpenFOAM prints.
std::string fake_openfoam(const fs::path& dir, const std::map<std::string, std::string>& body) {
  common::write_file_atomic(dir / "foam" / "etc" / "controlDict", "// fake\n");
  std::map<std::string, std::string> prog = {{"blockMesh", "exit 0\n"},
                                             {"extrudeMesh", "exit 0\n"},
                                             {"checkMesh", "echo '    cells:            10'\necho 'Mesh OK.'\n"},
                                             {"simpleFoam", "exit 0\n"}};
  for (const auto& [k, v] : body) prog[k] = v;
  for (const auto& [name, text] : prog) {
    const fs::path p = dir / "foam" / "bin" / name;
    common::write_file_atomic(p, "#!/bin/sh\necho 'Build  : OPENFOAM=1912'\n" + text);
    fs::permissions(p, fs::perms::owner_all);
  }
  return "cfd:\n  source: openfoam\n  standoffs: [3 mm, 4 mm]\n  mesh: {level: coarse}\n  iterations: 3\n"
         "  converged_window: 2\n  openfoam_dir: " + (dir / "foam").string() + "\n  openfoam_bin_dir: " +
         (dir / "foam" / "bin").string() + "\n";
}

// Nothing in the stage directory claims success.
void expect_no_success(const fs::path& stage, const char* main_output) {
  EXPECT_FALSE(fs::exists(stage / "manifest.yaml")) << stage;
  EXPECT_FALSE(fs::exists(stage / "inputs.sha256")) << stage;
  EXPECT_FALSE(fs::exists(stage / main_output)) << stage / main_output;
}

// Every file below dir with its content.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = common::read_file(e.path());
  return out;
}

void expect_cfd_failure(const std::string& name, const std::map<std::string, std::string>& programs,
                        const std::string& fragment) {
  const fs::path dir = fs::temp_directory_path() / ("jetgroove_ext_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string cfd = fake_openfoam(dir, programs);
  make_case(name, cfd);
  const Outcome o = run("run " + run_args(dir));
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("external tool error"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find(fragment), std::string::npos) << o.output;
  expect_no_success(dir / "runs" / "case" / "cfd", "pressure_profiles.h5");
  EXPECT_FALSE(fs::exists(dir / "runs" / "case" / "coupling")) << "no later stage runs";
  fs::remove_all(dir);
}

TEST(ExternalTools, OpenFoamMissingIsAClearErrorAndNothingClaimsSuccess) {
  const fs::path dir = fs::temp_directory_path() / ("jetgroove_ext_missing_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  std::string cfd = fake_openfoam(dir, {});
  fs::remove_all(dir / "foam" / "bin");
  make_case("missing", cfd);
  const Outcome o = run("run " + run_args(dir));
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("OpenFOAM not found"), std::string::npos) << o.output;
  expect_no_success(dir / "runs" / "case" / "cfd", "pressure_profiles.h5");
  fs::remove_all(dir);
}

TEST(ExternalTools, DivergingSolverIsAClearErrorAndNothingClaimsSuccess) {
  expect_cfd_failure("diverging",
                     {{"simpleFoam", "echo 'Time = 1'\necho 'smoothSolver:  Solving for Ux, Initial residual = nan, "
                                     "Final residual = nan, No Iterations 1'\nexec sleep 20\n"}},
                     "diverged");
}

TEST(ExternalTools, FailedCheckMeshIsAClearErrorAndNothingClaimsSuccess) {
  expect_cfd_failure("checkmesh", {{"checkMesh", "echo ' ***High aspect ratio cells found'\necho 'Failed 1 mesh checks.'\n"}},
                     "mesh check failed");
}

// A read-only run directory (immutable: root ignores permission bits) when the fdem stage
// starts, then a full disk while it writes (a file-size limit with SIGXFSZ ignored, so writes
// fail with EFBIG): each a clear error, nothing claiming success, cfd and coupling (complete
// before) byte for byte intact. One test, so the earlier stages are computed once.
TEST(ExternalTools, ReadOnlyAndFullDiskInTheFdemStageKeepTheEarlierStages) {
  fs::remove_all(fs::temp_directory_path() / ("jetgroove_ext_disk_" + std::to_string(::getpid())));
  const fs::path dir = make_case("disk");
  ASSERT_EQ(run("run " + run_args(dir, "--only cfd")).status, 0);
  ASSERT_EQ(run("run " + run_args(dir, "--only coupling")).status, 0);
  const fs::path runs = dir / "runs" / "case";
  const auto cfd = snapshot(runs / "cfd"), coupling = snapshot(runs / "coupling");
  if (std::system(("chattr +i " + runs.string() + " 2>/dev/null").c_str()) == 0) {
    const Outcome o = run("run " + run_args(dir, "--from fdem"));
    EXPECT_EQ(std::system(("chattr -i " + runs.string()).c_str()), 0);
    EXPECT_NE(o.status, 0) << o.output;
    EXPECT_FALSE(fs::exists(runs / "fdem"));
    EXPECT_EQ(snapshot(runs / "cfd"), cfd);
    EXPECT_EQ(snapshot(runs / "coupling"), coupling);
    EXPECT_EQ(o.status, 1) << o.output;
    EXPECT_NE(o.output.find("input/output error"), std::string::npos) << o.output;
    EXPECT_NE(o.output.find((runs / "fdem").string()), std::string::npos) << o.output;
  }
  const Outcome o = run("run " + run_args(dir, "--from fdem"), "ulimit -f 16; trap '' XFSZ");
  EXPECT_EQ(o.status, 1) << o.output;
  EXPECT_NE(o.output.find("input/output error"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("write failed: File too large"), std::string::npos) << o.output;
  expect_no_success(runs / "fdem", "crater.yaml");
  EXPECT_EQ(snapshot(runs / "cfd"), cfd);
  EXPECT_EQ(snapshot(runs / "coupling"), coupling);
  fs::remove_all(dir);
}

}  // namespace
