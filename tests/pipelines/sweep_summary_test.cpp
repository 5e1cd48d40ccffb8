// The sweep's seed summary (comparison_by_seed.*): mean, sample standard deviation, min and max
// over the seeds of each metric, per point of the other axis, computed from crater.yaml files
// written by hand (values chosen so the statistics are exact in decimal). Also the names of
// the runs of an axis whose value repeats with different linked values, `--status`, and a sweep
// stopped by a signal.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/interrupt.hpp"
#include "pipelines/stages.hpp"
#include "pipelines/sweep.hpp"

namespace fs = std::filesystem;
namespace jp = jetgroove::pipelines;

namespace {

// A sweep named `name` over max_depth_m in a fresh temporary runs directory; the test adds its
// axes, variants and their crater.yaml files (in runs / name / variant / fdem).
jp::Sweep depth_sweep(const std::string& name, const fs::path& runs) {
  fs::remove_all(runs);
  jp::Sweep s;
  s.name = name;
  s.runs_dir = runs;
  s.metrics = {"max_depth_m"};
  return s;
}

void write_depth(const jp::Sweep& s, const jp::SweepVariant& v, double depth) {
  jetgroove::common::write_file_atomic(s.runs_dir / s.name / v.name / "fdem" / "crater.yaml",
                                       "max_depth_m: " + std::to_string(depth) + "\n");
}

}  // namespace

TEST(SweepSummary, SeedAxisGivesMeanStdMinMaxPerPoint) {
  const fs::path runs = fs::temp_directory_path() / "jetgroove_sweep_summary";
  jp::Sweep s = depth_sweep("di", runs);
  s.parameters = {{"fdem.granite.defect_intensity", {"0.2", "0.3"}, {}}, {"fdem.granite.seed", {"1", "2", "3"}, {}}};
  // depth = DI x seed x 1 mm: at DI 0.2 the seeds give 0.2, 0.4, 0.6 mm (mean 0.4, std 0.2).
  for (const char* di : {"0.2", "0.3"})
    for (const char* seed : {"1", "2", "3"}) {
      jp::SweepVariant v;
      v.name = std::string("di-") + di + "_seed-" + seed;
      v.values = {{"fdem.granite.defect_intensity", di}, {"fdem.granite.seed", seed}};
      write_depth(s, v, std::stod(di) * std::stod(seed) * 1e-3);
      s.variants.push_back(v);
    }
  jp::write_comparison(s);
  const std::string csv = jetgroove::common::read_file(runs / "di" / "comparison_by_seed.csv");
  EXPECT_NE(csv.find("\"0.2\",max_depth_m,0.0004,0.0002,0.0002,0.0006,3"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\"0.3\",max_depth_m,0.0006,0.0003,0.0003,0.0009,3"), std::string::npos) << csv;
  EXPECT_TRUE(fs::exists(runs / "di" / "comparison_by_seed.png"));
  fs::remove_all(runs);
}

// Values with units (cases/sidobre-benchmark/resolution-seeds-sweep.yaml sweeps h_fine in mm):
// the plots take them in the key's SI unit. Before, the seed scatter plot got "0.5 mm" and its
// script failed after the whole campaign had run.
TEST(SweepSummary, AxisValuesWithUnitsArePlottedInSI) {
  const fs::path runs = fs::temp_directory_path() / "jetgroove_sweep_summary_units";
  jp::Sweep s = depth_sweep("res", runs);
  s.parameters = {{"fdem.mesh.h_fine", {"0.5 mm", "0.4 mm"}, {}}, {"fdem.granite.seed", {"1", "2"}, {}}};
  for (const char* h : {"0.5 mm", "0.4 mm"})
    for (const char* seed : {"1", "2"}) {
      jp::SweepVariant v;
      v.name = std::string("h-") + h + "_seed-" + seed;
      v.values = {{"fdem.mesh.h_fine", h}, {"fdem.granite.seed", seed}};
      write_depth(s, v, std::stod(seed) * 1e-3);
      s.variants.push_back(v);
    }
  jp::write_comparison(s);
  const std::string plot = jetgroove::common::read_file(runs / "res" / "comparison_by_seed_plot.csv");
  EXPECT_NE(plot.find("fdem.mesh.h_fine [m]\n"), std::string::npos) << plot;
  EXPECT_NE(plot.find("max_depth_m,0.0005,0.0015,"), std::string::npos) << plot;
  EXPECT_NE(plot.find("max_depth_m,0.0004,0.0015,"), std::string::npos) << plot;
  EXPECT_TRUE(fs::exists(runs / "res" / "comparison_by_seed.png"));
  EXPECT_TRUE(fs::exists(runs / "res" / "comparison.png"));
  fs::remove_all(runs);
}

// A seed axis whose values repeat with a linked jet target (cases/sidobre-deep-zone/targets-sweep.yaml):
// before, comparison.* had no column for the target and the seed summary pooled all targets.
TEST(SweepSummary, LinkedKeysGetColumnsAndTheirOwnSeedPoints) {
  const fs::path runs = fs::temp_directory_path() / "jetgroove_sweep_summary_linked";
  jp::Sweep s = depth_sweep("targets", runs);
  const std::string loc = "fdem.granite.jet_target.location";
  s.parameters = {{"fdem.granite.seed", {"1", "3", "1", "3"}, {{loc, {"a", "a", "b", "b"}}}},
                  {"fdem.time.end_time", {"100e-6"}, {}}};
  // depth = seed x 1 mm on target a, seed x 2 mm on b: a gives 1 and 3 mm, b 2 and 6 mm.
  for (int i = 0; i < 4; ++i) {
    jp::SweepVariant v;
    const std::string seed = s.parameters[0].values[i], target = s.parameters[0].linked[0].second[i];
    v.name = "seed-" + seed + "_location-" + target;
    v.values = {{"fdem.granite.seed", seed}, {"fdem.time.end_time", "100e-6"}};
    v.linked = {{loc, target}};
    write_depth(s, v, std::stod(seed) * (target == "a" ? 1e-3 : 2e-3));
    s.variants.push_back(v);
  }
  jp::write_comparison(s);
  const std::string table = jetgroove::common::read_file(runs / "targets" / "comparison.csv");
  // The linked key's column follows its axis's, before the next axis.
  EXPECT_NE(table.find("variant,fdem.granite.seed," + loc + ",fdem.time.end_time,max_depth_m\n"), std::string::npos) << table;
  EXPECT_NE(table.find("seed-3_location-b,3,b,100e-6,0.006\n"), std::string::npos) << table;
  const std::string md = jetgroove::common::read_file(runs / "targets" / "comparison.md");
  EXPECT_NE(md.find("\n|---|---|---|---|---|\n"), std::string::npos) << md;
  const std::string csv = jetgroove::common::read_file(runs / "targets" / "comparison_by_seed.csv");
  EXPECT_NE(csv.find("\"100e-6,a\",max_depth_m,0.002,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",0.001,0.003,2\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\"100e-6,b\",max_depth_m,0.004,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",0.002,0.006,2\n"), std::string::npos) << csv;
  fs::remove_all(runs);
}

namespace {

// A sweep over the tiny case: mass_scaling with vtu_interval linked, written to runs/sweep.yaml.
jp::Sweep tiny_sweep(const fs::path& runs, const std::string& linked_values) {
  fs::remove_all(runs);
  jetgroove::common::write_file_atomic(
      runs / "sweep.yaml",
      "sweep:\n  name: names\n  base: " JETGROOVE_SOURCE_DIR "/tests/pipelines/tiny\n  parameters:\n"
      "    - key: fdem.time.mass_scaling\n      values: [1, 4, 1]\n      linked:\n"
      "        - key: fdem.output.vtu_interval\n          values: " + linked_values + "\n"
      "  metrics: [max_depth_m]\n");
  return jp::load_sweep(runs / "sweep.yaml", runs);
}

}  // namespace

// Before, both runs with mass_scaling 1 were named mass_scaling-1 and shared one directory.
TEST(SweepNames, ARepeatedValueIsToldApartByItsLinkedValues) {
  const fs::path runs = fs::temp_directory_path() / "jetgroove_sweep_names";
  jp::Sweep s = tiny_sweep(runs, "[1 us, 1 us, 2 us]");
  jp::expand_sweep(s);
  ASSERT_EQ(s.variants.size(), 3u);
  EXPECT_EQ(s.variants[0].name, "mass_scaling-1_vtu_interval-1_us");
  EXPECT_EQ(s.variants[1].name, "mass_scaling-4");
  EXPECT_EQ(s.variants[2].name, "mass_scaling-1_vtu_interval-2_us");
  for (const auto& v : s.variants) EXPECT_TRUE(fs::exists(v.case_file)) << v.case_file;
  fs::remove_all(runs);
}

TEST(SweepNames, TheSameRunTwiceIsRefusedNamingTheFileAndTheValues) {
  const fs::path runs = fs::temp_directory_path() / "jetgroove_sweep_names_same";
  try {
    tiny_sweep(runs, "[1 us, 2 us, 1 us]");
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const jetgroove::common::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("sweep.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("values 1 and 3 (1)"), std::string::npos) << m;
  }
  fs::remove_all(runs);
}

// jetgroove sweep --status on run directories made by hand: a run whose stages are all complete
// (inputs.sha256), one cut in fdem (cfd and coupling complete, crater.csv rows up to t 0.05 s at
// 2.5 mm, two checkpoints, the newest step 250), one never started, and one whose fdem stage
// reruns (its marker dropped, as after a rebuild) while the last stage still holds its old one.
TEST(SweepStatus, DoneStartedAndPendingRunsWithTheCutRunsTimeDepthAndCheckpoint) {
  namespace jc = jetgroove::common;
  const fs::path runs = fs::temp_directory_path() / "jetgroove_sweep_status";
  jp::Sweep s = depth_sweep("st", runs);
  for (const char* n : {"a", "b", "c", "d"}) s.variants.push_back({n, {}, {}, {}});
  const fs::path a = runs / "st" / "a", b = runs / "st" / "b", d = runs / "st" / "d";
  for (const fs::path& r : {a, d}) {
    jc::write_file_atomic(r / "run.log", "");
    for (const auto& st : jp::stages()) jc::write_file_atomic(r / st.name / "inputs.sha256", "key\n");
  }
  fs::remove(d / "fdem" / "inputs.sha256");
  jc::write_file_atomic(b / "run.log", "");
  for (const char* st : {"cfd", "coupling"}) jc::write_file_atomic(b / st / "inputs.sha256", "key\n");
  jc::write_file_atomic(b / "fdem" / "crater.csv", "time_s,max_depth_m,width_m\n0,0,0\n0.05,0.0025,0.001\n");
  for (const char* cp : {"checkpoint_000000000100.h5", "checkpoint_000000000250.h5"})
    jc::write_file_atomic(b / "fdem" / "checkpoints" / cp, "");
  std::ostringstream os;
  jp::print_status(s, os);
  const std::string out = os.str();
  EXPECT_NE(out.find("4 runs, 1 done, 2 started"), std::string::npos) << out;
  EXPECT_NE(out.find("| d | started | fdem |"), std::string::npos) << out;
  EXPECT_NE(out.find("1 pending"), std::string::npos) << out;
  EXPECT_NE(out.find("| a | done | - |"), std::string::npos) << out;
  EXPECT_NE(out.find("| b | started | fdem: t 0.05 s, depth 2.5 mm, newest checkpoint step 250 |"), std::string::npos) << out;
  EXPECT_NE(out.find("| c | pending | - |"), std::string::npos) << out;
  fs::remove_all(runs);
}

// --only: the runs whose names match one of the comma-separated globs, in grid order; only they
// start (a stand-in binary that just says it ran) and only they are in the status table; the
// comparison still covers the whole grid (here with no run finished: no seed plot is tried,
// which once failed on an empty figure). A glob matching nothing is refused, naming it.
TEST(SweepOnly, GlobsPickTheRunsThatStartAndThoseTheStatusShows) {
  namespace jc = jetgroove::common;
  const fs::path runs = fs::temp_directory_path() / "jetgroove_sweep_only";
  jp::Sweep s = depth_sweep("only", runs);
  s.file = "only-sweep.yaml";
  s.parameters = {{"fdem.granite.seed", {"2", "3"}, {}}, {"fdem.granite.defect_intensity", {"0.2", "0.25"}, {}}};
  for (const char* seed : {"2", "3"})
    for (const char* di : {"0.2", "0.25"})
      s.variants.push_back({std::string("seed-") + seed + "_di-" + di,
                            {{"fdem.granite.seed", seed}, {"fdem.granite.defect_intensity", di}}, {}, runs / "unused.yaml"});
  EXPECT_EQ(jp::select_variants(s, ""), (std::vector<size_t>{0, 1, 2, 3}));
  EXPECT_EQ(jp::select_variants(s, "seed-3_*"), (std::vector<size_t>{2, 3}));
  EXPECT_EQ(jp::select_variants(s, "*-0.25,seed-2_di-0.2"), (std::vector<size_t>{0, 1, 3}));
  EXPECT_EQ(jp::select_variants(s, "seed-2_di-0.2,seed-2_*"), (std::vector<size_t>{0, 1}));  // each once
  try {
    jp::select_variants(s, "seed-3_*,seed-9_*");
    ADD_FAILURE() << "a glob matching no run was accepted";
  } catch (const jc::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("only-sweep.yaml: --only 'seed-9_*' matches none of the sweep's 4 run names"),
              std::string::npos) << e.what();
  }
  const fs::path fake = runs / "fake-jetgroove";
  jc::write_file_atomic(fake, "#!/bin/sh\necho ran\n");
  fs::permissions(fake, fs::perms::owner_all);
  jp::run_sweep_local(s, 2, fake.string(), "*_di-0.2");
  for (const auto& v : s.variants)
    EXPECT_EQ(fs::exists(runs / "only" / v.name / "run.log"), v.name.ends_with("_di-0.2")) << v.name;
  std::ostringstream os;
  jp::print_status(s, os, "seed-3_*");
  const std::string out = os.str();
  EXPECT_NE(out.find("2 runs of 4 (--only), 0 done, 1 started"), std::string::npos) << out;
  EXPECT_NE(out.find("| seed-3_di-0.25 | pending | - |"), std::string::npos) << out;
  EXPECT_EQ(out.find("seed-2"), std::string::npos) << out;
  const std::string table = jc::read_file(runs / "only" / "comparison.csv");
  for (const auto& v : s.variants) EXPECT_NE(table.find("\n" + v.name + ","), std::string::npos) << table;
  fs::remove_all(runs);
}

// SIGTERM to the sweep process alone (not its group) while two of three runs are running: the
// sweep passes it on to both, starts no third run, writes no comparison and throws
// InterruptedError (exit code 143); a run's log is appended to, each invocation under a header.
// The runs are a shell script standing in for `jetgroove run`
// that, like an fdem run, exits 143 on SIGTERM. Last in the file: the signal flag stays set for
// the rest of the process (ctest runs each test in its own).
TEST(SweepSignal, SigtermToTheSweepAloneStopsItsRunsAndStartsNoMore) {
  namespace jc = jetgroove::common;
  jc::install_interrupt_handlers();
  auto file_text = [](const fs::path& p) { return fs::exists(p) ? jc::read_file(p) : std::string(); };
  const fs::path runs = fs::temp_directory_path() / "jetgroove_sweep_signal";
  jp::Sweep s = depth_sweep("sig", runs);
  for (const char* n : {"a", "b", "c"}) s.variants.push_back({n, {}, {}, runs / "unused.yaml"});
  const fs::path fake = runs / "fake-jetgroove";
  jc::write_file_atomic(fake, "#!/bin/sh\ntrap 'echo stopped by TERM; kill $!; exit 143' TERM\n"
                              "echo started\nsleep 30 &\nwait $!\necho ran to the end\n");
  fs::permissions(fake, fs::perms::owner_all);
  jc::write_file_atomic(runs / "sig" / "a" / "run.log", "log of an earlier invocation\n");  // kept: appended to
  std::thread signaller([&] {
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    auto started = [&](const char* n) { return file_text(runs / "sig" / n / "run.log").find("started") != std::string::npos; };
    while (!(started("a") && started("b")) && std::chrono::steady_clock::now() < give_up)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ::kill(::getpid(), SIGTERM);  // the process survives: the sweep holds an InterruptScope
  });
  int signal_seen = 0;
  std::string what;
  try {
    jp::run_sweep_local(s, 2, fake.string());
  } catch (const jc::InterruptedError& e) {
    signal_seen = e.signal();
    what = e.what();
  }
  signaller.join();
  EXPECT_EQ(signal_seen, SIGTERM) << what;
  EXPECT_NE(what.find("3 of 3 runs not finished (2 cut, they resume; 1 not started)"), std::string::npos) << what;
  for (const char* n : {"a", "b"}) {
    const std::string log = file_text(runs / "sig" / n / "run.log");
    EXPECT_NE(log.find("stopped by TERM"), std::string::npos) << n << ": the signal was not passed on:\n" << log;
    EXPECT_EQ(log.find("ran to the end"), std::string::npos) << n << ":\n" << log;
    EXPECT_NE(log.find("jetgroove sweep sig starts this run ===\nstarted"), std::string::npos) << n << ":\n" << log;
  }
  EXPECT_EQ(file_text(runs / "sig" / "a" / "run.log").rfind("log of an earlier invocation\n=== ", 0), 0u);
  EXPECT_FALSE(fs::exists(runs / "sig" / "c")) << "a run started after the signal";
  EXPECT_FALSE(fs::exists(runs / "sig" / "comparison.csv"));
  fs::remove_all(runs);
}
