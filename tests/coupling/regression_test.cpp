// `jetgroove regress` on the benchmark-nozzle golden set (tests/regression/benchmark_nozzle):
// an unchanged rerun passes; a 1 % peak change, a 0.1 mm radial shift of the profile and a
// 0.1 mm shift of the jet axis fail with the default tolerances; --update-golden rewrites.
#include "coupling/regression.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include "common/error.hpp"
#include "common/files.hpp"
#include "coupling_fixture.hpp"

namespace jetgroove::coupling {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kReference = "tests/regression/benchmark_nozzle";
const fs::path kProfiles = kReference / "input/pressure_profiles.h5";  // OpenFOAM, 3 and 4 mm

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("jetgroove_regress_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Runs the golden case on `profiles` (optionally with a modified case text) into a new run.
fs::path rerun(const std::string& name, const fs::path& profiles, const std::string& from = "",
               const std::string& to = "") {
  const fs::path dir = fresh_dir(name);
  std::string text = common::read_file(kReference / "case.yaml");
  if (!from.empty()) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  common::write_file_atomic(dir / "case.yaml", text);
  testing::run_coupling_case(dir / "case.yaml", profiles, dir / "run");
  return dir / "run";
}

// Writes the benchmark profiles with every increment passed through `edit`.
fs::path perturbed_profiles(const std::string& name, void (*edit)(cfd::Profile&, double pb)) {
  cfd::ProfileSet set = cfd::read_profiles(kProfiles);
  for (cfd::Profile& p : set.profiles) {
    edit(p, set.nozzle.back_pressure);
    p.force = cfd::force_integral(p.r, p.p, set.nozzle.back_pressure);
  }
  const fs::path file = fresh_dir(name) / "profiles.h5";
  cfd::write_profiles(file, set);
  return file;
}

bool failed(const RegressReport& rep, const std::string& name) {
  return std::any_of(rep.checks.begin(), rep.checks.end(),
                     [&](const QuantityCheck& c) { return c.name == name && !c.passed(); });
}

TEST(Regress, UnchangedRerunPasses) {
  const fs::path run = rerun("unchanged", kProfiles);
  const RegressReport rep = regress(run, kReference, false);
  EXPECT_TRUE(rep.passed()) << rep.text();
  EXPECT_GT(rep.checks.size(), 20u);
  EXPECT_EQ(rep.difference_files.size(), 4u);  // one per golden map
  for (const fs::path& f : rep.difference_files) EXPECT_TRUE(fs::exists(f)) << f;
  fs::remove_all(run.parent_path());
}

TEST(Regress, CatchesOnePercentPeakChange) {
  const fs::path profiles = perturbed_profiles("peak_in", [](cfd::Profile& p, double pb) {
    for (double& v : p.p) v = pb + 1.01 * (v - pb);
  });
  const fs::path run = rerun("peak", profiles);
  const RegressReport rep = regress(run, kReference, false);
  std::fputs(rep.text().c_str(), stdout);  // what `jetgroove regress` prints
  EXPECT_FALSE(rep.passed());
  EXPECT_TRUE(failed(rep, "fit_p0")) << rep.text();
  EXPECT_TRUE(failed(rep, "profile_s0.increment")) << rep.text();
  EXPECT_TRUE(failed(rep, "map_t01_d00.peak")) << rep.text();
  EXPECT_TRUE(failed(rep, "map_t01_d00.pressure")) << rep.text();
  EXPECT_THAT(rep.text(), HasSubstr("FAILED"));
  fs::remove_all(run.parent_path());
  fs::remove_all(profiles.parent_path());
}

TEST(Regress, CatchesTenthMillimetreRadialShiftOfTheProfile) {
  const fs::path profiles = perturbed_profiles("shift_in", [](cfd::Profile& p, double) {
    for (double& r : p.r) r += 0.1e-3;
  });
  const fs::path run = rerun("shift", profiles);
  const RegressReport rep = regress(run, kReference, false);
  EXPECT_FALSE(rep.passed());
  EXPECT_TRUE(failed(rep, "fit_width")) << rep.text();
  EXPECT_TRUE(failed(rep, "profile_s0.increment")) << rep.text();
  EXPECT_TRUE(failed(rep, "map_t01_d00.force")) << rep.text();
  fs::remove_all(run.parent_path());
  fs::remove_all(profiles.parent_path());
}

TEST(Regress, CatchesTenthMillimetreShiftOfTheJetAxis) {
  const fs::path run = rerun("axis", kProfiles, "kind: fixed", "kind: fixed\n    start: [0.1 mm, 0]");
  const RegressReport rep = regress(run, kReference, false);
  EXPECT_FALSE(rep.passed());
  EXPECT_TRUE(failed(rep, "map_t01_d00.centre")) << rep.text();
  EXPECT_TRUE(failed(rep, "map_t01_d00.peak_location")) << rep.text();
  EXPECT_FALSE(failed(rep, "fit_p0"));  // the fits themselves did not change
  fs::remove_all(run.parent_path());
}

TEST(Regress, UpdateGoldenRewritesTheSetAndKeepsTolerances) {
  const fs::path ref = fresh_dir("golden_copy");
  fs::copy(kReference, ref, fs::copy_options::recursive);
  // A custom tolerance must survive the update.
  std::string yaml = common::read_file(ref / "reference.yaml");
  const std::string from = "map_force: {atol: 0, rtol: 0.001}";
  ASSERT_NE(yaml.find(from), std::string::npos);
  yaml.replace(yaml.find(from), from.size(), "map_force: {atol: 0, rtol: 0.02}");
  common::write_file_atomic(ref / "reference.yaml", yaml);
  const fs::path profiles = perturbed_profiles("update_in", [](cfd::Profile& p, double pb) {
    for (double& v : p.p) v = pb + 1.01 * (v - pb);
  });
  const fs::path run = rerun("update", profiles);
  EXPECT_FALSE(regress(run, ref, false).passed());
  const RegressReport up = regress(run, ref, true);
  EXPECT_TRUE(up.updated);
  EXPECT_THAT(up.text(), HasSubstr("rewritten"));
  EXPECT_TRUE(regress(run, ref, false).passed());
  EXPECT_THAT(common::read_file(ref / "reference.yaml"), HasSubstr("map_force: {atol: 0, rtol: 0.02}"));
  fs::remove_all(ref);
  fs::remove_all(run.parent_path());
  fs::remove_all(profiles.parent_path());
}

TEST(Regress, BadReferenceFilesAreLocatedErrors) {
  const fs::path ref = fresh_dir("bad_ref");
  const fs::path run = fresh_dir("bad_ref_run");
  EXPECT_THROW(regress(run, ref, false), common::IoError);  // no reference.yaml
  common::write_file_atomic(ref / "reference.yaml", "schema: jetgroove.other\nschema_version: 1\n");
  try {
    regress(run, ref, false);
    FAIL() << "expected ConfigError";
  } catch (const common::ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("reference.yaml:1:9: schema: expected \"jetgroove.regression\""));
  }
  common::write_file_atomic(ref / "reference.yaml", "schema: jetgroove.regression\nschema_version: 1\n"
                                                    "tolerances: {fit_p0: {rtol: 1e-3, atoll: 1}}\n");
  EXPECT_THROW(regress(run, ref, false), common::ConfigError);  // unknown key "atoll"
  fs::remove_all(ref);
  fs::remove_all(run);
}

}  // namespace
}  // namespace jetgroove::coupling
