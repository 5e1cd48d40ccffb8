// The fdem stage resumes an interrupted run (issue 8 point 5): a forked child runs the stage
// with fdem.checkpoint.interval_steps and is SIGKILLed after a checkpoint past the start; the
// stage rerun with ctx.resume (what the runner sets when it keeps an interrupted stage
// directory) continues from it and writes the same energy.csv, crater.csv and crater.yaml as
// an uninterrupted run, notes the resume in its manifest and removes its checkpoints.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "common/files.hpp"
#include "common/h5.hpp"
#include "common/manifest.hpp"
#include "coupling/table/boundary_table.hpp"
#include "fdem/checkpoint.hpp"
#include "fdem/settings.hpp"
#include "fdem/stage.hpp"
#include "tests/reliability/child_watch.hpp"

namespace jetgroove::fdem {
namespace {

namespace fs = std::filesystem;

const char* kCase = R"(fdem:
  mesh:
    source: box
    domain: [-2e-3, -2e-3, -2e-3, 2e-3, 2e-3, 0]
    h_coarse: 0.7 mm
  material: {density: 2630, youngs_modulus: 67.3 GPa, poisson_ratio: 0.27, damping_ratio: 0.1}
  joints: {tensile_strength: 8.9 MPa, cohesion: 22.9 MPa, tan_phi: 1.08, g_ic: 0.1, g_iic: 1}
  time: {end_time: 1e-6}
  equilibrium: {max_time: 2e-5}
  loads:
    constraints: [{faces: zmin}]
    confinement: [20 MPa, 20 MPa, 20 MPa]
    jet: true
  output: {crater_interval: 1e-7, vtu_interval: 5e-7}
  fracture: {removal_policy: isolated, removal_interval: 20}
  contact: {enabled: false}  # the stage path; contact state is covered by CheckpointResume
  checkpoint: {interval_steps: 40}
)";

common::KeySpec root() { return common::KeySpec::map("case", "test case", {fdem_schema()}); }

// A run folder with a synthetic boundary table (a 200 MPa jet 1 mm wide, Pb 20 MPa).
fs::path make_run(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  coupling::BoundaryTable t;
  t.r = {0.0, 0.5e-3, 1e-3, 2e-3};
  t.s = {1e-3, 10e-3};
  t.dp = {200e6, 150e6, 0.0, 0.0, 50e6, 30e6, 0.0, 0.0};
  t.back_pressure = 20e6;
  t.nozzle_height = 3e-3;
  t.nozzle_diameter = 1e-3;
  t.time.t_ramp = 2e-7;
  t.fit.shape = "synthetic";
  coupling::write_boundary_table(dir / "coupling" / "boundary_table.h5", t);
  return dir;
}

void run(const fs::path& dir, const common::Config& cfg, bool resume) {
  common::StageContext ctx;
  ctx.case_name = "test";
  ctx.run_dir = dir;
  ctx.config = &cfg;
  ctx.resume = resume;
  run_stage(ctx);
}

int64_t step_of(const fs::path& f) { return std::stoll(f.stem().string().substr(11)); }

TEST(FdemStageResume, InterruptedStageContinuesFromItsCheckpoint) {
  const auto cfg = common::Config::parse(kCase, "case.yaml", root());
  const fs::path a = make_run("jetgroove_stage_resume_ref"), b = make_run("jetgroove_stage_resume_killed");
  const fs::path ck = b / "fdem" / "checkpoints";
  const pid_t pid = fork();
  if (pid == 0) {
    try {
      run(b, cfg, false);
    } catch (...) {
      _exit(3);
    }
    _exit(0);
  }
  int64_t first = -1;
  int status = 0;
  // Stopped on its own progress (a checkpoint 200 steps past the first), not on a wall-clock
  // deadline: a loaded machine only makes the wait longer; the safety limit catches a hang.
  const test_support::ChildWatch w = test_support::watch_child(
      pid,
      [&] {
        const auto files = list_checkpoints(ck);
        if (!files.empty() && first < 0) first = step_of(files.back());
        return !files.empty() && step_of(files.front()) >= first + 200;
      },
      status);
  ASSERT_NE(w, test_support::ChildWatch::Hung) << test_support::hung_message("a checkpoint 200 steps past the first");
  ASSERT_EQ(w, test_support::ChildWatch::Due) << "the child finished before a checkpoint 200 steps past the first";
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the child must be killed mid-way";
  ASSERT_FALSE(fs::exists(b / "fdem" / "manifest.yaml")) << "an interrupted stage claims no success";
  const int64_t at = step_of(list_checkpoints(ck).front());
  // The wall time the killed invocation had spent up to that checkpoint, stored in it.
  const double earlier = common::h5::attr_double(common::h5::open_read(list_checkpoints(ck).front().string()).openGroup("runner"), "wall_s");
  run(a, cfg, false);
  run(b, cfg, true);
  const auto man = common::Manifest::read(b / "fdem");
  ASSERT_TRUE(man.has_value());
  EXPECT_EQ(man->notes.at("resumed_from_step"), std::to_string(at));
  EXPECT_EQ(common::Manifest::read(a / "fdem")->notes.count("resumed_from_step"), 0u);
  EXPECT_EQ(man->notes.at("steps"), common::Manifest::read(a / "fdem")->notes.at("steps"));
  // The manifest's total wall time covers both invocations: the resumed one's own plus the
  // earlier one's up to the checkpoint (manifest doubles round-trip: 1e-9 relative).
  EXPECT_GT(earlier, 0.0);
  const double total = man->timings_s.at("total"), own = man->timings_s.at("this_invocation");
  EXPECT_NEAR(total, own + earlier, 1e-9 * total);
  EXPECT_EQ(common::Manifest::read(a / "fdem")->timings_s.count("this_invocation"), 0u);
  EXPECT_FALSE(fs::exists(ck)) << "a complete stage removes its checkpoints";
  for (const char* f : {"energy.csv", "crater.csv", "crater.yaml", "crater_profile.csv", "fdem.pvd", "fdem_00002.vtu"})
    EXPECT_EQ(common::read_file(a / "fdem" / f), common::read_file(b / "fdem" / f)) << f;
  std::printf("killed after the checkpoint at step %lld of %s\n", static_cast<long long>(at), man->notes.at("steps").c_str());
  fs::remove_all(a);
  fs::remove_all(b);
}

}  // namespace
}  // namespace jetgroove::fdem
