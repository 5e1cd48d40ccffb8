// Sweeps through the emitted Snakemake workflow against the local worker pool, a sweep with a
// failed run, report.html in headless Chromium, and the runner's resume / cache-key rules, on
// the tiny case.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdio>
#include <filesystem>

#include "cfd/profiles/pressure_profiles.hpp"
#include "common/files.hpp"
#include "coupling/table/boundary_table.hpp"
#include "tests/support/run_binary.hpp"

namespace fs = std::filesystem;
using namespace jetgroove;
using jetgroove::test_support::Outcome;
using jetgroove::test_support::run_binary;

namespace {

Outcome run_shell(const std::string& cmd) {
  std::FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  std::string out;
  std::array<char, 512> buf{};
  while (p && std::fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int rc = p ? ::pclose(p) : -1;
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, out};
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("jetgroove_workflow_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Two standoffs of the tiny case: both share one cfd result, each has its own table and crater.
fs::path write_tiny_sweep(const fs::path& dir) {
  const fs::path file = dir / "sweep.yaml";
  common::write_file_atomic(file, "sweep:\n  name: snk\n  base: " + fs::absolute("tests/pipelines/tiny").string() +
                                      "\n  parameters:\n    - key: coupling.standoff\n      values: [3 mm, 4 mm]\n");
  return file;
}

const std::vector<std::string> kVariants = {"standoff-3_mm", "standoff-4_mm"};

// What an interrupted run leaves in its stage directory: inputs.pending with its key, no
// inputs.sha256.
void interrupted(const fs::path& stage_dir, const std::string& key) {
  fs::remove(stage_dir / "inputs.sha256");
  common::write_file_atomic(stage_dir / "inputs.pending", key + "\n");
}

}  // namespace

// Acceptance 4 on the tiny case: the same sweep run by `jetgroove sweep --jobs 2` and by
// `snakemake --cores 2` on the emitted workflow gives byte-identical metrics and results.
TEST(Snakemake, EmittedWorkflowMatchesTheLocalPoolBitwise) {
  const fs::path dir = fresh_dir("snakemake");
  const fs::path sweep = write_tiny_sweep(dir);
  const Outcome local = run_binary("sweep " + sweep.string() + " --jobs 2 --runs-dir " + (dir / "local").string());
  ASSERT_EQ(local.status, 0) << local.output;
  // The two concurrent runs have the same cfd inputs: one computes the stage, the other waits
  // on the cache lock and reuses it (issue 8 point 4: cached CFD shared between runs).
  int computed = 0, reused = 0;
  for (const auto& v : kVariants) {
    const std::string log = common::read_file(dir / "local" / "snk" / v / "run.log");
    computed += log.find("stage cfd done in") != std::string::npos;
    reused += log.find("stage cfd: same inputs as a cached run, reused") != std::string::npos;
  }
  EXPECT_EQ(computed, 1);
  EXPECT_EQ(reused, 1);
  const fs::path wf = dir / "workflow";
  const Outcome emit = run_binary("sweep " + sweep.string() + " --emit-snakemake " + wf.string() + " --runs-dir " +
                                  (dir / "snake").string());
  ASSERT_EQ(emit.status, 0) << emit.output;
  ASSERT_TRUE(fs::exists(wf / "Snakefile"));
  const Outcome snake = run_shell("snakemake --cores 2 --snakefile " + (wf / "Snakefile").string() + " --directory " +
                                  wf.string());
  ASSERT_EQ(snake.status, 0) << snake.output;
  for (const auto& v : kVariants) {
    const fs::path a = dir / "local" / "snk" / v, b = dir / "snake" / "snk" / v;
    for (const char* f : {"fdem/crater.yaml", "fdem/crater.csv", "fdem/crater_profile.csv", "fdem/energy.csv"}) {
      ASSERT_TRUE(fs::exists(a / f) && fs::exists(b / f)) << v << "/" << f;
      EXPECT_EQ(common::sha256_file(a / f), common::sha256_file(b / f)) << v << "/" << f;
    }
    // HDF5 stores object modification times, so the files differ byte-wise: compare content.
    const auto ta = coupling::read_boundary_table(a / "coupling/boundary_table.h5");
    const auto tb = coupling::read_boundary_table(b / "coupling/boundary_table.h5");
    EXPECT_TRUE(ta.r == tb.r && ta.s == tb.s && ta.dp == tb.dp) << v;
    EXPECT_EQ(ta.fit.p_core, tb.fit.p_core) << v;
    const auto pa = cfd::read_profiles(a / "cfd/pressure_profiles.h5");
    const auto pb = cfd::read_profiles(b / "cfd/pressure_profiles.h5");
    ASSERT_EQ(pa.profiles.size(), pb.profiles.size());
    for (size_t i = 0; i < pa.profiles.size(); ++i)
      EXPECT_TRUE(pa.profiles[i].r == pb.profiles[i].r && pa.profiles[i].p == pb.profiles[i].p) << v;
  }
  EXPECT_EQ(common::read_file(dir / "local" / "snk" / "comparison.csv"),
            common::read_file(dir / "snake" / "snk" / "comparison.csv"));
  // The two standoffs are different runs (the sweep is not comparing a run with itself).
  EXPECT_NE(common::read_file(dir / "local/snk/standoff-3_mm/fdem/energy.csv"),
            common::read_file(dir / "local/snk/standoff-4_mm/fdem/energy.csv"));
  EXPECT_NE(coupling::read_boundary_table(dir / "local/snk/standoff-3_mm/coupling/boundary_table.h5").nozzle_height,
            coupling::read_boundary_table(dir / "local/snk/standoff-4_mm/coupling/boundary_table.h5").nozzle_height);
  fs::remove_all(dir);
}

// A sweep with a run that fails (here the energy audit at a tolerance no run can meet) exits
// with the numerical-error status, and still writes the comparison of the runs that finished,
// the failed one without metrics (empty in the .csv, "-" in the .md).
TEST(Sweep, FailedRunStillGetsTheComparisonOfTheOthers) {
  const fs::path dir = fresh_dir("failed_run");
  const fs::path file = dir / "sweep.yaml";
  common::write_file_atomic(file, "sweep:\n  name: part\n  base: " + fs::absolute("tests/pipelines/tiny").string() +
                                      "\n  parameters:\n    - key: fdem.time.audit_tolerance\n      values: [0.02, 1e-300]\n"
                                      "  metrics: [max_depth_m]\n");
  const Outcome o = run_binary("sweep " + file.string() + " --jobs 1 --runs-dir " + (dir / "runs").string());
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("1 of 2 runs failed"), std::string::npos) << o.output;
  const fs::path table = dir / "runs" / "part" / "comparison.csv";
  ASSERT_TRUE(fs::exists(table)) << o.output;
  const std::string csv = common::read_file(table);
  EXPECT_NE(csv.find("audit_tolerance-0.02"), std::string::npos) << csv;
  EXPECT_NE(csv.find("audit_tolerance-1e-300,1e-300,\n"), std::string::npos) << csv;  // no metrics
  EXPECT_NE(common::read_file(dir / "runs" / "part" / "comparison.md").find("| 1e-300 | - |"), std::string::npos);
  // The failed run's fdem directory says what it ran with and why it stopped; the good run's does not.
  const fs::path fdem_dir = dir / "runs" / "part" / "audit_tolerance-1e-300" / "fdem";
  EXPECT_FALSE(fs::exists(fdem_dir / "manifest.yaml"));
  ASSERT_TRUE(fs::exists(fdem_dir / "manifest.failed.yaml")) << o.output;
  const std::string failed = common::read_file(fdem_dir / "manifest.failed.yaml");
  EXPECT_NE(failed.find("status: failed"), std::string::npos) << failed;
  EXPECT_NE(failed.find("energy audit"), std::string::npos) << failed;
  EXPECT_NE(failed.find("audit_tolerance: 1e-300"), std::string::npos) << failed;
  EXPECT_NE(failed.find("model_tets:"), std::string::npos) << failed;
  EXPECT_FALSE(fs::exists(dir / "runs" / "part" / "audit_tolerance-0.02" / "fdem" / "manifest.failed.yaml"));
  fs::remove_all(dir);
}

// Acceptance 6: every image of a produced report.html decodes in a real browser and nothing
// points outside the file; the probe itself flags a broken image and an external reference.
TEST(ReportHtml, EveryImageLoadsInHeadlessChromium) {
  const fs::path runs = fresh_dir("chromium");
  const Outcome run = run_binary("run tests/pipelines/tiny --runs-dir " + runs.string());
  ASSERT_EQ(run.status, 0) << run.output;
  const fs::path html = runs / "tiny" / "report" / "report.html";
  const Outcome ok = run_shell("pipelines/check_report_html.sh " + html.string());
  ASSERT_EQ(ok.status, 0) << ok.output;
  EXPECT_NE(ok.output.find("broken 0 external 0"), std::string::npos) << ok.output;
  EXPECT_EQ(ok.output.find("images 0 "), std::string::npos) << ok.output;  // the report has images

  std::string text = common::read_file(html);
  const size_t body = text.rfind("</body>");
  ASSERT_NE(body, std::string::npos);
  text.insert(body, "<img src=\"data:image/png;base64,AAAA\"><img src=\"profile.png\">");
  common::write_file_atomic(runs / "broken.html", text);
  const Outcome bad = run_shell("pipelines/check_report_html.sh " + (runs / "broken.html").string());
  EXPECT_EQ(bad.status, 1) << bad.output;
  EXPECT_NE(bad.output.find("broken 2 external 1"), std::string::npos) << bad.output;
  fs::remove_all(runs);
}

// Point 5: a stage interrupted with the same inputs keeps its directory (the fdem stage
// continues from its checkpoints there); changed inputs start from an empty directory.
TEST(Runner, InterruptedStageKeepsItsDirectoryChangedInputsDoNot) {
  const fs::path runs = fresh_dir("resume");
  ASSERT_EQ(run_binary("run tests/pipelines/tiny --runs-dir " + runs.string()).status, 0);
  const fs::path fdem = runs / "tiny" / "fdem";
  const std::string marker = common::read_file(fdem / "inputs.sha256");
  const std::string key = marker.substr(0, marker.find('\n'));
  // The code of the stage's modules is part of every stage's key.
  EXPECT_NE(marker.find("\njetgroove "), std::string::npos);
  EXPECT_NE(marker.find(" code "), std::string::npos);
  interrupted(fdem, key);
  common::write_file_atomic(fdem / "left_by_the_interrupted_run", "x");
  const Outcome again = run_binary("run tests/pipelines/tiny --runs-dir " + runs.string());
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("stage fdem: FDEM"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("its directory is kept"), std::string::npos) << again.output;
  EXPECT_TRUE(fs::exists(fdem / "left_by_the_interrupted_run"));
  EXPECT_TRUE(fs::exists(fdem / "inputs.sha256"));
  EXPECT_FALSE(fs::exists(fdem / "inputs.pending"));
  // The same through the fdem stage alone, with --resume (docs/reliability.md).
  interrupted(fdem, key);
  const Outcome alone = run_binary("fdem tests/pipelines/tiny --resume --runs-dir " + runs.string());
  ASSERT_EQ(alone.status, 0) << alone.output;
  EXPECT_NE(alone.output.find("its directory is kept"), std::string::npos) << alone.output;
  EXPECT_TRUE(fs::exists(fdem / "left_by_the_interrupted_run"));
  // An interrupted run of other inputs is not continued: its files are gone.
  interrupted(fdem, std::string(64, '0'));
  const Outcome other = run_binary("run tests/pipelines/tiny --runs-dir " + runs.string());
  ASSERT_EQ(other.status, 0) << other.output;
  EXPECT_EQ(other.output.find("its directory is kept"), std::string::npos) << other.output;
  EXPECT_FALSE(fs::exists(fdem / "left_by_the_interrupted_run"));
  EXPECT_TRUE(fs::exists(fdem / "crater.yaml"));
  fs::remove_all(runs);
}

// A complete stage result that a rerun replaces (other inputs, or --force) is moved to
// <stage>.previous, one generation deep, instead of being deleted.
TEST(Runner, ReplacedCompleteResultIsKeptOneGeneration) {
  const fs::path runs = fresh_dir("previous");
  ASSERT_EQ(run_binary("run tests/pipelines/tiny --runs-dir " + runs.string()).status, 0);
  const fs::path fdem = runs / "tiny" / "fdem", previous = runs / "tiny" / "fdem.previous";
  EXPECT_FALSE(fs::exists(previous));
  const std::string first = common::read_file(fdem / "crater.yaml");
  common::write_file_atomic(fdem / "from_the_first_run", "x");
  const Outcome forced = run_binary("run tests/pipelines/tiny --force --runs-dir " + runs.string());
  ASSERT_EQ(forced.status, 0) << forced.output;
  EXPECT_NE(forced.output.find("moved to " + previous.string()), std::string::npos) << forced.output;
  EXPECT_TRUE(fs::exists(previous / "from_the_first_run"));
  EXPECT_EQ(common::read_file(previous / "crater.yaml"), first);
  EXPECT_TRUE(fs::exists(previous / "inputs.sha256"));
  EXPECT_FALSE(fs::exists(fdem / "from_the_first_run"));
  EXPECT_TRUE(fs::exists(fdem / "crater.yaml"));
  // The next replacement drops the older generation.
  const Outcome again = run_binary("run tests/pipelines/tiny --force --runs-dir " + runs.string());
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_FALSE(fs::exists(previous / "from_the_first_run"));
  EXPECT_TRUE(fs::exists(previous / "crater.yaml"));
  // An interrupted run (no inputs.sha256) of other inputs is not complete: it is removed, and
  // the kept generation stays as it was.
  common::write_file_atomic(previous / "kept", "x");
  interrupted(fdem, std::string(64, '0'));
  const Outcome other = run_binary("run tests/pipelines/tiny --runs-dir " + runs.string());
  ASSERT_EQ(other.status, 0) << other.output;
  EXPECT_TRUE(fs::exists(previous / "kept"));
  fs::remove_all(runs);
}

// Every case of the library validates, and every sweep (sweep.yaml, *-sweep.yaml) expands
// into valid cases.
TEST(CaseLibrary, EveryCaseChecksAndEverySweepExpands) {
  const fs::path dir = fresh_dir("library");
  int cases = 0, sweeps = 0;
  for (const auto& e : fs::directory_iterator("cases")) {
    if (e.path().filename() == "materials") continue;
    if (fs::exists(e.path() / "case.yaml")) {
      ++cases;
      const Outcome o = run_binary("check " + e.path().string());
      EXPECT_EQ(o.status, 0) << e.path() << "\n" << o.output;
    }
    for (const auto& f : fs::directory_iterator(e.path())) {
      const std::string name = f.path().filename().string();
      if (name != "sweep.yaml" && !name.ends_with("-sweep.yaml")) continue;
      ++sweeps;
      const Outcome o = run_binary("sweep " + f.path().string() + " --emit-snakemake " +
                                   (dir / e.path().filename() / name).string() + " --runs-dir " + dir.string());
      EXPECT_EQ(o.status, 0) << f.path() << "\n" << o.output;
    }
    EXPECT_TRUE(fs::exists(e.path() / "README.md")) << e.path();
  }
  EXPECT_GE(cases, 3);   // demo, sidobre-benchmark, deep-5km
  EXPECT_GE(sweeps, 6);  // jet location, DI, traverse, confinement; demo DI and standoffs
  fs::remove_all(dir);
}
