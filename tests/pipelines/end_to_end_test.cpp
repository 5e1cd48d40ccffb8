// The whole chain on the tiny case (imported profiles, small block): every stage's outputs,
// the report, stage skipping on a rerun, and a swapped CFD profile reaching the table.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>

#include "common/files.hpp"
#include "tests/support/run_binary.hpp"

namespace fs = std::filesystem;
using namespace jetgroove;
using jetgroove::test_support::Outcome;
using jetgroove::test_support::run_binary;

namespace {


// Each test runs in its own process (gtest_discover_tests), possibly concurrently: each uses
// its own runs directory.
fs::path fresh_runs(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("jetgroove_e2e_" + name);
  fs::remove_all(dir);
  return dir;
}

void expect_stage_outputs(const fs::path& run) {
  for (const char* f : {"cfd/pressure_profiles.h5", "coupling/boundary_table.h5", "fdem/energy.csv",
                        "fdem/fdem.pvd", "fdem/crater.yaml", "report/report.md", "report/report.html"})
    EXPECT_TRUE(fs::exists(run / f)) << f;
  // The crater metrics are a flat map of numbers (what reports and sweeps read).
  const YAML::Node crater = YAML::LoadFile((run / "fdem" / "crater.yaml").string());
  ASSERT_TRUE(crater.IsMap());
  for (const auto& kv : crater) EXPECT_NO_THROW(kv.second.as<double>()) << kv.first.as<std::string>();
  for (const char* k : {"max_depth_m", "width_m", "removed_volume_m3", "broken_joints"})
    EXPECT_TRUE(crater[k]) << k;
  for (const char* stage : {"cfd", "coupling", "fdem", "report"}) {
    const YAML::Node m = YAML::LoadFile((run / stage / "manifest.yaml").string());
    EXPECT_EQ(m["stage"].as<std::string>(), stage);
    EXPECT_EQ(m["status"].as<std::string>(), "complete");
    EXPECT_FALSE(m["versions"]["git_revision"].as<std::string>().empty());
  }
}

// Every image of report.md exists; every <img> of report.html is an embedded PNG.
void expect_report_images(const fs::path& dir) {
  const std::string md = common::read_file(dir / "report.md");
  int images = 0;
  for (size_t at = md.find("]("); at != std::string::npos; at = md.find("](", at + 2), ++images) {
    const std::string ref = md.substr(at + 2, md.find(')', at) - at - 2);
    EXPECT_TRUE(fs::exists(dir / ref)) << ref;
  }
  EXPECT_GE(images, 3);  // profile fits per standoff, decay, width
  const std::string html = common::read_file(dir / "report.html");
  int embedded = 0;
  for (size_t at = html.find("<img"); at != std::string::npos; at = html.find("<img", at + 4), ++embedded) {
    const size_t src = html.find("src=\"", at) + 5;
    EXPECT_EQ(html.compare(src, 22, "data:image/png;base64,"), 0) << "not self-contained";
    EXPECT_GT(html.find('"', src) - src, 1000u);
  }
  EXPECT_EQ(embedded, images);
}

// dir/case.yaml: the tiny case named `name`, importing dir/profiles.csv (written by the test).
void write_tiny_on_own_profiles(const fs::path& dir, const std::string& name) {
  std::string text = common::read_file("tests/pipelines/tiny/case.yaml");
  text.replace(text.find("../../data/pipelines/benchmark_profiles_3_4mm.csv"), 50, "profiles.csv");
  text.replace(text.find("  description:"), 0, "  name: " + name + "\n");
  common::write_file_atomic(dir / "case.yaml", text);
}

}  // namespace

TEST(EndToEnd, TinyCaseThroughEveryStageThenSkipsOnRerun) {
  const fs::path runs = fresh_runs("tiny");
  const Outcome first = run_binary("run tests/pipelines/tiny --runs-dir " + runs.string());
  ASSERT_EQ(first.status, 0) << first.output;
  expect_stage_outputs(runs / "tiny");
  expect_report_images(runs / "tiny" / "report");
  const Outcome again = run_binary("run tests/pipelines/tiny --runs-dir " + runs.string());
  ASSERT_EQ(again.status, 0) << again.output;
  for (const char* stage : {"cfd", "coupling", "fdem", "report"})
    EXPECT_NE(again.output.find(std::string("stage ") + stage + ": inputs unchanged, skipped"), std::string::npos)
        << again.output;
}

// A stage that fails at run time (here cfd on an imported profile with a malformed row) exits
// non-zero and leaves manifest.failed.yaml: which stage, the error with its place, the
// configuration and the input's hash, and no manifest.yaml; a later good run removes it.
TEST(EndToEnd, FailedStageRecordsWhatItRanWithAndWhy) {
  const fs::path runs = fresh_runs("failed_stage");
  const fs::path dir = runs / "case";
  fs::create_directories(dir);
  const std::string good = common::read_file("tests/data/pipelines/benchmark_profiles_3_4mm.csv");
  common::write_file_atomic(dir / "profiles.csv", good.substr(0, good.find("\n3,0.048611111")) + "\n3,0.048611111,abc\n");
  write_tiny_on_own_profiles(dir, "failing");
  const Outcome o = run_binary("run " + (dir / "case.yaml").string() + " --runs-dir " + runs.string());
  EXPECT_NE(o.status, 0) << o.output;
  const fs::path cfd = runs / "failing" / "cfd";
  EXPECT_FALSE(fs::exists(cfd / "manifest.yaml"));
  ASSERT_TRUE(fs::exists(cfd / "manifest.failed.yaml")) << o.output;
  const YAML::Node m = YAML::LoadFile((cfd / "manifest.failed.yaml").string());
  EXPECT_EQ(m["stage"].as<std::string>(), "cfd");
  EXPECT_EQ(m["status"].as<std::string>(), "failed");
  const std::string error = m["notes"]["error"].as<std::string>();
  EXPECT_NE(error.find("profiles.csv:"), std::string::npos) << error;
  EXPECT_NE(error.find("abc"), std::string::npos) << error;
  EXPECT_EQ(m["inputs"]["profiles.csv"].as<std::string>(), common::sha256_file(dir / "profiles.csv"));
  EXPECT_NE(m["config"].as<std::string>().find("source: import"), std::string::npos);
  EXPECT_FALSE(fs::exists(runs / "failing" / "coupling"));  // nothing after the failed stage ran
  common::write_file_atomic(dir / "profiles.csv", good);
  const Outcome again = run_binary("run " + (dir / "case.yaml").string() + " --only cfd --runs-dir " + runs.string());
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_TRUE(fs::exists(cfd / "manifest.yaml"));
  EXPECT_FALSE(fs::exists(cfd / "manifest.failed.yaml"));
  fs::remove_all(runs);
}

TEST(EndToEnd, SwappedProfileChangesTheTableWithoutOpenFoam) {
  const fs::path kRuns = fresh_runs("swap");
  const Outcome base = run_binary("run tests/pipelines/tiny --only cfd --runs-dir " + kRuns.string());
  ASSERT_EQ(base.status, 0) << base.output;
  ASSERT_EQ(run_binary("run tests/pipelines/tiny --only coupling --runs-dir " + kRuns.string()).status, 0);
  // Same case, profile pressures scaled by 0.9 above Pb: a different boundary table.
  const fs::path dir = kRuns / "swap-case";
  fs::create_directories(dir);
  std::ifstream in("tests/data/pipelines/benchmark_profiles_3_4mm.csv");
  std::ofstream out(dir / "profiles.csv");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 's') {
      out << line << "\n";
      continue;
    }
    const auto c2 = line.rfind(',');
    const double p = std::stod(line.substr(c2 + 1));
    out << line.substr(0, c2 + 1) << 20.0 + 0.9 * (p - 20.0) << "\n";
  }
  out.close();
  write_tiny_on_own_profiles(dir, "swap");
  const Outcome o = run_binary("run " + (dir / "case.yaml").string() + " --runs-dir " + kRuns.string());
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_EQ(o.output.find("simpleFoam"), std::string::npos);
  EXPECT_EQ(o.output.find("blockMesh"), std::string::npos);
  EXPECT_NE(common::sha256_file(kRuns / "swap" / "coupling" / "boundary_table.h5"),
            common::sha256_file(kRuns / "tiny" / "coupling" / "boundary_table.h5"));
}
