// Checkpoint/restart (issue 10 point 3): a small jointed block under the benchmark jet with
// the crater chain on (contact off, then on), run to the end in one go, and run in a forked
// child that is SIGKILLed after its first checkpoint past step 0 (or SIGTERMed: it then
// checkpoints the step it was at and exits 143; or stops itself so on a chosen step, the one
// before a fast-forward jump) and then resumed, must end bitwise identical (x, v, joint states,
// crater metrics, contact state) with byte-identical outputs (frames, .pvd, energy.csv,
// crater.csv, crater.yaml). Also: refusal of another case's checkpoint, a truncated newest
// checkpoint, and the non-finite guard naming the kernel and writing the last good state.
#include <H5Cpp.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/h5.hpp"
#include "common/interrupt.hpp"
#include "coupling/table/boundary_table.hpp"
#include "coupling/table/jet_load.hpp"
#include "fdem/checkpoint.hpp"
#include "fdem/model_builder.hpp"
#include "fdem/run_model.hpp"
#include "tests/reliability/child_watch.hpp"
#include "tests/reliability/jet_block.hpp"

namespace jetgroove::fdem {
namespace {

namespace fs = std::filesystem;
using testing::block;
using testing::block_model;
using testing::jet;

[[maybe_unused]] const bool kHdf5Quiet = [] {
  H5::Exception::dontPrint();
  return true;
}();

struct Final {
  std::vector<double> x, v, damage, shear;
  std::vector<int> status;
  std::string crater_row;
  int32_t removal_events = 0;
  // contact (when on): dissipation, work, hand-overs, detections, pairs, friction history
  std::vector<double> contact_sums, friction;
  std::vector<int32_t> pairs;
};

Final capture(const Simulation& sim) {
  Final f{sim.x(), sim.v(), {}, {}, {}, {}, 0, {}, {}, {}};
  for (const auto& p : sim.joint_state()) {
    f.damage.push_back(p.damage);
    f.shear.push_back(p.shear_strength);
    f.status.push_back(static_cast<int>(p.status) * 4 + static_cast<int>(p.mode));
  }
  Crater* c = const_cast<Simulation&>(sim).crater();
  f.crater_row = crater_csv_row(c->record(sim.model(), sim.x(), sim.joint_state(), sim.time()));
  f.removal_events = c->removal_events();
  if (const ContactForces* cf = c->contact_forces_state()) {
    const ContactDetector* d = c->contact_detector();
    f.contact_sums = {c->contact_dissipated(), c->contact_damping_dissipated(), c->contact_work_at_audit(),
                      static_cast<double>(c->handed_over()), static_cast<double>(d->detection_count()),
                      d->max_displacement()};
    f.friction = cf->friction_history();
    f.pairs = cf->pairs();
  }
  return f;
}

template <class T>
bool bitwise_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

CheckpointOptions options(const fs::path& out, ResumeMode mode) {
  CheckpointOptions ck;
  ck.dir = out / "checkpoints";
  ck.identity = {"case-hash", "table-hash"};
  ck.settings.interval_steps = 50;
  ck.settings.wall_interval = 0.0;
  ck.resume = mode;
  return ck;
}

int64_t step_of(const fs::path& file) { return std::stoll(file.stem().string().substr(11)); }

// Forks a child that runs body() with the interrupt handlers installed and exits 0 when it returns,
// 128 + the signal when it stops on one (InterruptedError), 3 on any other error; body may _exit
// with codes of its own. Returns the child's pid to the parent.
pid_t fork_run(const std::function<void()>& body) {
  const pid_t pid = fork();
  if (pid != 0) return pid;
  common::install_interrupt_handlers();
  try {
    body();
  } catch (const common::InterruptedError& e) {
    _exit(static_cast<int>(e.exit_code()));
  } catch (...) {
    _exit(3);
  }
  _exit(0);
}

// Forks a child that runs the block with checkpoints and stops it with `sig` once a
// checkpoint `after` steps past the first one (the start of the loading phase) exists.
// SIGKILL: the newest periodic checkpoint is what is left. SIGTERM: periodic checkpoints are
// off after the first, the child must write the step it is at and exit with 128 + sig.
// Returns the step of the newest checkpoint left behind (-1 if the child was not stopped).
int64_t run_and_kill(const FdemSettings& s, const fs::path& out, int64_t after, int sig) {
  CheckpointOptions ck = options(out, ResumeMode::Never);
  if (sig != SIGKILL) ck.settings.interval_steps = std::numeric_limits<int32_t>::max();
  // Exit 0: finished before the kill, the parent reports it.
  const pid_t pid = fork_run([&] { run_model(s, block_model(s), out, {}, ck); });
  int status = 0;
  int64_t first = -1;
  // No wall-clock deadline: the child is stopped on its own progress (checkpoint files), so a
  // slow or loaded machine only makes this wait longer; the safety limit catches a hang.
  const auto due = [&] {
    const auto files = list_checkpoints(out / "checkpoints");
    if (!files.empty() && first < 0) first = step_of(files.back());
    // SIGTERM: once the loading phase has written its second frame (t = vtu_interval), a
    // third of the way through, so the signal lands mid-run whatever the machine's speed.
    return sig == SIGKILL ? !files.empty() && step_of(files.front()) >= first + after
                          : first >= 0 && fs::exists(out / (s.output.prefix + "_00001.vtu"));
  };
  const test_support::ChildWatch w = test_support::watch_child(pid, due, status);
  if (w == test_support::ChildWatch::Hung) {
    const std::string awaited = sig == SIGKILL ? "a checkpoint " + std::to_string(after) + " steps past the first"
                                               : "its second frame";
    ADD_FAILURE() << test_support::hung_message(awaited);
    return -1;
  }
  if (w == test_support::ChildWatch::Exited) return -1;  // finished before the signal
  kill(pid, sig);
  waitpid(pid, &status, 0);
  if (sig == SIGKILL ? !WIFSIGNALED(status) : !(WIFEXITED(status) && WEXITSTATUS(status) == 128 + sig)) return -1;
  const auto files = list_checkpoints(out / "checkpoints");
  if (files.empty()) return -1;
  if (sig != SIGKILL && step_of(files.front()) <= first) return -1;  // nothing written on the signal
  return step_of(files.front());
}

std::vector<std::string> output_files(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

struct KillReport {
  long long events_at_kill = 0, pairs_at_kill = 0, paired_at_kill = 0, handed_over_at_kill = 0;
  int32_t events_at_end = 0;
  int64_t jumps_at_kill = 0, jumps_at_end = 0;  // fdem.time.fast_forward
};

using ModelFn = std::function<Model(const FdemSettings&)>;

// Runs s to the end in one go and resumes the checkpoint a stopped run (base / "resumed", its
// newest at step killed_at) left; everything must match bitwise and every output byte for byte.
KillReport resume_and_compare(const FdemSettings& s, const fs::path& base, int64_t killed_at,
                              const ModelFn& model) {
  KillReport k;
  {
    const H5::H5File f(list_checkpoints(base / "resumed" / "checkpoints").front().string(), H5F_ACC_RDONLY);
    const H5::Group cg = f.openGroup("simulation/crater");
    k.events_at_kill = common::h5::attr_int(cg, "events");
    k.jumps_at_kill = static_cast<int64_t>(ckpt::read_f64(f.openGroup("runner"), "fast_forward", 6)[4]);
    if (cg.nameExists("contact")) {
      const H5::Group g = cg.openGroup("contact");
      k.pairs_at_kill = static_cast<long long>(common::h5::read_ints(g, "pairs").size() / 2);
      k.paired_at_kill = static_cast<long long>(common::h5::read_ints(g, "paired").size());
      k.handed_over_at_kill = common::h5::attr_int(g, "handed_over");
    }
  }
  Final ref, res;
  const RunResult rr = run_model(s, model(s), base / "reference", [&](const Simulation& sim) { ref = capture(sim); });
  const RunResult r2 = run_model(s, model(s), base / "resumed", [&](const Simulation& sim) { res = capture(sim); },
                                 options(base / "resumed", ResumeMode::Required));
  std::printf("killed after the checkpoint at step %lld of %lld; resumed from step %lld; removal events %lld "
              "before, %d at the end; broken joints %d; contact pairs %lld, paired joints %lld, handed over %lld "
              "at the checkpoint\n", static_cast<long long>(killed_at), static_cast<long long>(rr.steps),
              static_cast<long long>(r2.resumed_from_step), k.events_at_kill, ref.removal_events,
              rr.final_audit.broken_joints, k.pairs_at_kill, k.paired_at_kill, k.handed_over_at_kill);
  k.events_at_end = ref.removal_events;
  k.jumps_at_end = rr.fast_forward_jumps;
  EXPECT_EQ(r2.fast_forward_jumps, rr.fast_forward_jumps);
  EXPECT_EQ(r2.fast_forward_skipped, rr.fast_forward_skipped);
  EXPECT_EQ(r2.resumed_from_step, killed_at);
  EXPECT_LT(killed_at, rr.steps) << "the kill must come before the end";
  EXPECT_EQ(rr.steps, r2.steps);
  EXPECT_TRUE(bitwise_equal(ref.x, res.x));
  EXPECT_TRUE(bitwise_equal(ref.v, res.v));
  EXPECT_TRUE(bitwise_equal(ref.damage, res.damage));
  EXPECT_TRUE(bitwise_equal(ref.shear, res.shear));
  EXPECT_TRUE(bitwise_equal(ref.status, res.status));
  EXPECT_EQ(ref.crater_row, res.crater_row);
  EXPECT_EQ(ref.removal_events, res.removal_events);
  EXPECT_TRUE(bitwise_equal(ref.contact_sums, res.contact_sums));
  EXPECT_TRUE(bitwise_equal(ref.friction, res.friction));
  EXPECT_EQ(ref.pairs, res.pairs);
  // Outputs continue as if uninterrupted: same files, byte for byte.
  fs::remove_all(base / "resumed" / "checkpoints");
  const auto files = output_files(base / "reference");
  EXPECT_EQ(files, output_files(base / "resumed"));
  for (const auto& f : files)
    EXPECT_EQ(common::read_file(base / "reference" / f), common::read_file(base / "resumed" / f)) << f;
  fs::remove_all(base);
  return k;
}

// Runs s to the end in one go and in a child killed `after` steps past its first checkpoint,
// then resumed (resume_and_compare).
KillReport kill_and_resume(const FdemSettings& s, const std::string& name, int64_t after, int sig = SIGKILL) {
  const fs::path base = fs::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  fs::remove_all(base);
  // Fork first: the parent has not started OpenMP yet.
  const int64_t killed_at = run_and_kill(s, base / "resumed", after, sig);
  EXPECT_GT(killed_at, 0) << "the child must be stopped after a checkpoint past the start (and, for "
                             "SIGTERM, exit 128 + 15 after checkpointing the step it was at)";
  if (killed_at <= 0) return {};
  return resume_and_compare(s, base, killed_at, [](const FdemSettings& t) { return block_model(t); });
}

TEST(CheckpointResume, KilledRunResumesBitwiseIdentical) {
  const KillReport k = kill_and_resume(block(), "jetgroove_checkpoint", 450);
  EXPECT_GT(k.events_at_kill, 0) << "fragments removed before the checkpoint";
  EXPECT_GT(k.events_at_end, k.events_at_kill) << "and after it";
}

// The same with contact on: the pair list, friction history, bonded entries and their anchors
// and the detector's Verlet reference must survive the restart (issue 10, checkpoints with
// contact): contact pairs and paired broken joints active at the checkpoint, fragments removed
// before and after it.
TEST(CheckpointResume, KilledRunWithContactResumesBitwiseIdentical) {
  FdemSettings s = block();
  s.contact = true;
  const KillReport k = kill_and_resume(s, "jetgroove_checkpoint_contact", 450);
  EXPECT_GT(k.pairs_at_kill, 0) << "contact pairs at the checkpoint";
  EXPECT_GT(k.paired_at_kill + k.handed_over_at_kill, 0) << "broken joints in the hand-over";
  EXPECT_GT(k.events_at_kill, 0) << "fragments removed before the checkpoint";
  EXPECT_GT(k.events_at_end, k.events_at_kill) << "and after it";
}

// The block with fdem.time.fast_forward and crack filling (w 3 um; its cracks fill within
// ~0.1-3 us of each other, so over 20 us it jumps ~15 times over the quiet waits, ~7 us in all).
FdemSettings fast_forward_block() {
  FdemSettings s = block();
  s.end_time = 20e-6;
  s.fracture.fill_aperture = 3e-6;
  s.fracture.still_pressure = jet().back_pressure();
  s.fast_forward = {true, 0.5e-6, 0.1e-6};
  s.load_steady_from = jet().steady_interval()[0];
  return s;
}

// The quiet test's state is in the checkpoint and tested at absolute step numbers, so a run
// killed between jumps and resumed jumps where the uninterrupted one does and ends bitwise the same.
TEST(CheckpointResume, KilledFastForwardRunResumesBitwiseIdentical) {
  const KillReport k = kill_and_resume(fast_forward_block(), "jetgroove_checkpoint_fast_forward", 3000);
  EXPECT_GT(k.jumps_at_kill, 0) << "jumps before the checkpoint";
  EXPECT_GT(k.jumps_at_end, k.jumps_at_kill) << "and after it";
}

// The block's model plus a zero-pressure load on one face whose field, evaluated once per step
// (equilibrium and loading, outside the parallel region: loads.cpp), records the step's time;
// at its call `raise_at` (0-based: call c is step c + 1's) it raises SIGTERM, which the run
// defers to the end of that step and checkpoints there: a stop at a chosen step.
struct Tripwire {
  int64_t raise_at = -1;
  std::shared_ptr<std::vector<double>> times = std::make_shared<std::vector<double>>();
};

Model tripwired_model(const FdemSettings& s, const Tripwire& w) {
  Model m = block_model(s);
  PressureLoad l;
  l.name = "tripwire";
  l.faces = {m.loads.at(0).faces.back()};
  l.field = [w](const double*, std::size_t n, double t, double* p) {
    if (static_cast<int64_t>(w.times->size()) == w.raise_at) raise(SIGTERM);
    w.times->push_back(t);
    std::fill(p, p + n, 0.0);
  };
  l.prepare();
  m.loads.push_back(std::move(l));
  return m;
}

// The steps J after which a run's clock jumped (fdem.time.fast_forward), from its tripwire's
// times: step J + 1 starts more than one time step after step J.
std::vector<int64_t> jump_steps(const std::vector<double>& times, double dt) {
  std::vector<int64_t> j;
  for (size_t c = 1; c < times.size(); ++c)
    if (times[c] - times[c - 1] > 1.5 * dt) j.push_back(static_cast<int64_t>(c));
  return j;
}

// The killed fast-forward run above resumes from a periodic checkpoint, with crater refreshes
// (every removal_interval steps: cracks filled, next wetting time recomputed) between it and
// the next jump, which rebuild part of the state the jump reads. Here the run stops on the step
// just before a jump whose step has no refresh, so that jump reads only what the checkpoint
// restored (the quiet clock and progress, the filling's next wetting time, the broken and
// wetted counts): the resumed run must jump there too and end bitwise the same.
TEST(CheckpointResume, RunStoppedTheStepBeforeAJumpResumesBitwiseIdentical) {
  const FdemSettings s = fast_forward_block();
  const fs::path base = fs::temp_directory_path() / ("jetgroove_checkpoint_before_jump_" + std::to_string(getpid()));
  fs::remove_all(base);
  fs::create_directories(base);
  // Fork first (the parent has not started OpenMP yet); the child runs s once to find the jumps,
  // picks one, writes its step to `chosen` and runs s again with the tripwire set on the step before.
  const pid_t pid = fork_run([&] {
    const Tripwire probe;
    const RunResult r = run_model(s, tripwired_model(s, probe), {});
    if (static_cast<int64_t>(probe.times->size()) != r.steps) _exit(4);  // not once per step
    const int64_t ff_every = std::max<int64_t>(1, std::lround(s.fast_forward.window / 20.0 / r.time_step.dt));
    std::vector<int64_t> picked;
    for (int64_t j : jump_steps(*probe.times, r.time_step.dt)) {
      if (j % ff_every != 0) _exit(5);  // jumps are tested every ff_every steps only
      if (j % s.fracture.removal_interval != 0 && j - 1 > r.equilibrium_steps) picked.push_back(j);
    }
    if (picked.size() < 3) _exit(6);
    const int64_t j = picked[picked.size() / 2];  // jumps before and after it
    common::write_file_atomic(base / "chosen", std::to_string(j));
    CheckpointOptions ck = options(base / "resumed", ResumeMode::Never);
    ck.settings.interval_steps = std::numeric_limits<int32_t>::max();  // the first and the stop's only
    run_model(s, tripwired_model(s, Tripwire{j - 2}), base / "resumed", {}, ck);  // exit 0: not stopped
  });
  int status = 0;
  const test_support::ChildWatch w = test_support::watch_child(pid, [] { return false; }, status);
  ASSERT_NE(w, test_support::ChildWatch::Hung) << test_support::hung_message("its end");
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGTERM)
      << "the child must stop on its tripwire and exit 143; exit " << WEXITSTATUS(status)
      << " (4: the load is not evaluated once per step, 5: a jump off the test's steps, 6: fewer "
         "than 3 jumps on steps without a refresh, 0: not stopped, 3: another error)";
  const int64_t jump = std::stoll(common::read_file(base / "chosen"));
  const int64_t killed_at = step_of(list_checkpoints(base / "resumed" / "checkpoints").front());
  EXPECT_EQ(killed_at, jump - 1) << "checkpointed on the step before the jump";
  std::printf("stopped at step %lld, the step before the jump after step %lld\n", static_cast<long long>(killed_at),
              static_cast<long long>(jump));
  const KillReport k = resume_and_compare(s, base, killed_at, [](const FdemSettings& t) {
    return tripwired_model(t, Tripwire{});
  });
  EXPECT_GT(k.jumps_at_kill, 0) << "jumps before the checkpoint";
  EXPECT_GT(k.jumps_at_end, k.jumps_at_kill + 1) << "the jump right after it, and more";
}

// SIGTERM (a job scheduler's stop, Ctrl-C is SIGINT alike) is deferred to the end of the step
// in progress, which is checkpointed: the resumed run loses no step and ends bitwise identical.
TEST(CheckpointResume, TerminatedRunCheckpointsTheStepItWasAtAndResumesBitwiseIdentical) {
  const KillReport k = kill_and_resume(block(), "jetgroove_checkpoint_term", 0, SIGTERM);
  EXPECT_GE(k.events_at_end, k.events_at_kill);
}

// A short run with checkpoints that leaves them behind for the refusal tests.
fs::path short_run(const std::string& name) {
  FdemSettings s = block();
  s.end_time = 0.1e-6;
  s.fracture_enabled = false;
  s.loads.jet = false;
  s.loads.pressures = {};
  const fs::path out = fs::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  fs::remove_all(out);
  run_model(s, build_model(s, make_mesh(s.mesh), {}), out, {}, options(out, ResumeMode::Never));
  return out;
}

FdemSettings short_settings() {
  FdemSettings s = block();
  s.end_time = 0.1e-6;
  s.fracture_enabled = false;
  s.loads.jet = false;
  return s;
}

TEST(CheckpointResume, AnotherCaseIsRefusedWithResumeAndReplacedWithout) {
  const fs::path out = short_run("jetgroove_checkpoint_refuse");
  const FdemSettings s = short_settings();
  ASSERT_EQ(list_checkpoints(out / "checkpoints").size(), 2u) << "the newest two are kept";
  CheckpointOptions ck = options(out, ResumeMode::Required);
  ck.identity.config_sha256 = "another-case";
  try {
    run_model(s, build_model(s, make_mesh(s.mesh), {}), out, {}, ck);
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const common::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("checkpoint of another case"), std::string::npos) << m;
    EXPECT_NE(m.find("checkpoint_"), std::string::npos) << m;
  }
  ck.identity = {"case-hash", "another-table"};
  EXPECT_THROW(run_model(s, build_model(s, make_mesh(s.mesh), {}), out, {}, ck), common::ConfigError);
  ck.resume = ResumeMode::Auto;  // a rerun without --resume starts afresh
  const RunResult r = run_model(s, build_model(s, make_mesh(s.mesh), {}), out, {}, ck);
  EXPECT_EQ(r.resumed_from_step, -1);
  fs::remove_all(out);
}

TEST(CheckpointResume, TruncatedNewestFallsBackToTheOlderOne) {
  const fs::path out = short_run("jetgroove_checkpoint_truncated");
  const FdemSettings s = short_settings();
  const auto files = list_checkpoints(out / "checkpoints");
  ASSERT_EQ(files.size(), 2u);
  const std::string bytes = common::read_file(files[0]);
  common::write_file_atomic(files[0], bytes.substr(0, bytes.size() / 3));
  const int64_t older = step_of(files[1]);
  const RunResult r = run_model(s, build_model(s, make_mesh(s.mesh), {}), out, {}, options(out, ResumeMode::Required));
  EXPECT_EQ(r.resumed_from_step, older);
  fs::remove_all(out);
}

// A load whose pressure turns NaN on one face after t_bad: the guard (every step) must name the
// loads kernel and the face, and the error the last good checkpoint, which must be readable.
TEST(NonFiniteGuard, NamesKernelFaceAndLastGoodCheckpoint) {
  FdemSettings s = short_settings();
  s.end_time = 0.2e-6;
  const fs::path out = fs::temp_directory_path() / ("jetgroove_nonfinite_" + std::to_string(getpid()));
  fs::remove_all(out);
  Model m = build_model(s, make_mesh(s.mesh), {});
  PressureLoad bad;
  bad.name = "injected";
  bad.faces = {m.loads.at(0).faces.back()};
  const int32_t face = bad.faces[0];
  bad.field = [](const double*, std::size_t n, double t, double* p) {
    for (std::size_t i = 0; i < n; ++i) p[i] = t > 0.1e-6 ? std::numeric_limits<double>::quiet_NaN() : 1e6;
  };
  bad.prepare();
  m.loads.push_back(bad);
  try {
    run_model(s, std::move(m), out, {}, options(out, ResumeMode::Never));
    ADD_FAILURE() << "expected a NumericsError";
  } catch (const common::NumericsError& e) {
    const std::string msg = e.what();
    std::printf("%s\n", msg.c_str());
    EXPECT_NE(msg.find("non-finite state at step"), std::string::npos) << msg;
    EXPECT_NE(msg.find("kernel loads, boundary face " + std::to_string(face) + " "), std::string::npos) << msg;
    EXPECT_NE(msg.find("last good state: "), std::string::npos) << msg;
    EXPECT_NE(msg.find("the energy audits so far: " + (out / "energy.csv").string()), std::string::npos) << msg;
  }
  // The audits up to the failure are kept for its diagnosis: every row before the NaN.
  const std::string energy = common::read_file(out / "energy.csv");
  ASSERT_EQ(energy.rfind("time_s,step,", 0), 0u) << energy;
  const size_t last = energy.rfind('\n', energy.size() - 2);
  ASSERT_NE(last, std::string::npos) << "no audit row: " << energy;
  EXPECT_LE(std::stod(energy.substr(last + 1)), 0.1e-6) << energy.substr(last + 1);
  const auto files = list_checkpoints(out / "checkpoints");
  ASSERT_FALSE(files.empty());
  Simulation sim(build_model(s, make_mesh(s.mesh), {}), s.solver);
  read_checkpoint(files[0], {"case-hash", "table-hash"}, sim);
  EXPECT_TRUE(sim.state_finite());
  EXPECT_GT(sim.step_count(), 0);
  EXPECT_LE(sim.time(), 0.1e-6 + sim.dt());
  fs::remove_all(out);
}

// An infinite initial velocity on one node, no viscous damping: the tet kernel reads only x,
// so the first non-finite value comes from the node update, and the guard names the node.
TEST(NonFiniteGuard, NamesTheNodeOfAnInfiniteVelocity) {
  FdemSettings s = short_settings();
  s.material.damping_ratio = 0.0;  // else the tet kernel's viscous term meets the velocity first
  Simulation sim(build_model(s, make_mesh(s.mesh), {}), s.solver);
  int32_t node = 0;  // a node on the free top surface
  for (int32_t i = 0; i < sim.model().topo.n_nodes; ++i)
    if (sim.x()[3 * i + 2] > sim.x()[3 * node + 2]) node = i;
  std::vector<double> v(sim.v().size(), 0.0);
  v[3 * node + 1] = std::numeric_limits<double>::infinity();
  sim.set_velocities(v);
  try {
    sim.run(s.end_time);
    ADD_FAILURE() << "expected a NonFiniteError";
  } catch (const NonFiniteError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("at step 1,"), std::string::npos) << msg;
    EXPECT_NE(msg.find("kernel nodes, node (velocity) " + std::to_string(node) + " "), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace jetgroove::fdem
