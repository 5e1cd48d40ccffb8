// Issue 11 groundwork: the equilibrium phase applies its loads quasi-statically (a confined
// jointed block with flaw-weak joints stays intact, the same load applied suddenly breaks it),
// and the `mobile` removal policy keeps a large fragment clamped in its pit while it removes a
// small loose one (where `exposed` removes both). Small structured blocks, ~1 s each.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "fdem/crater.hpp"
#include "fdem/node_kernel.hpp"
#include "fdem/run_model.hpp"
#include "fdem/simulation.hpp"
#include "fdem_test_util.hpp"

namespace jetgroove::fdem {
namespace {

constexpr double kH = 1e-3;    // cell size [m]
constexpr double kE = 67.3e9;  // [Pa]
constexpr double kRho = 2630;  // [kg/m3]
constexpr double kPb = 20e6;   // [Pa]

PressureLoad uniform(const std::string& name, std::vector<int32_t> faces, double p) {
  PressureLoad l;
  l.name = name;
  l.faces = std::move(faces);
  l.pressure = p;
  return l;
}

// n^3 cells of kH, every tet face jointed with joints of the given row, the base held in z
// only (the side pressures balance exactly; mass damping holds the rigid drift), pressure `side` on the four sides
// and the load "water" on the top (uniform kPb or the field).
Model block(int n, const JointProps& joint, double side, const PressureField& field = {}) {
  TetMesh mesh = testing::structured_box(n, n, n, n * kH, n * kH, n * kH);
  Model m;
  m.topo = build_topology(mesh, {});
  m.laws = {make_tet_law(kRho, kE, 0.27)};
  m.damping_ratio = {0.0};
  // Joints touching the base get the Macro row: the base is held in z node by node, which the
  // joint layer's normal compliance cannot follow there (a constraint artefact, not the load).
  m.joint_props = {joint, {8.9e6, 22.9e6, 1.08, 0.1, 1.0, 10 * kE, 10 * kE}};
  m.joint_prop.assign(m.topo.joint_count(), 0);
  for (int32_t j = 0; j < m.topo.joint_count(); ++j)
    for (int k = 0; k < 3; ++k)
      if (m.topo.x0[3 * m.topo.joint_nodes[6 * j + k] + 2] == 0.0) m.joint_prop[j] = 1;
  PressureLoad w = uniform("water", faces_on_plane(m.topo, 2, n * kH, 1e-12), kPb);
  w.field = field;
  m.loads.push_back(w);
  for (int axis = 0; axis < 2; ++axis)
    for (double at : {0.0, n * kH})
      m.loads.push_back(uniform("side", faces_on_plane(m.topo, axis, at, 1e-12), side));
  finish_model(m);
  for (int32_t i : nodes_of_faces(m.topo, faces_on_plane(m.topo, 2, 0.0, 1e-12))) m.fixed[i] = kFixZ;
  return m;
}

SolverSettings solver() { return testing::quiet_solver(); }

// Joints with at least one point not intact (softening or broken).
int damaged_joints(const Simulation& sim) {
  int n = 0;
  for (int32_t j = 0; j < sim.model().topo.joint_count(); ++j) {
    bool d = false;
    for (int g = 0; g < kJointPoints; ++g)
      d = d || sim.joint_state()[kJointPoints * j + g].status != JointStatus::Intact;
    n += d;
  }
  return n;
}

// Flaw-like joints (the Sidobre quartz-feldspar microcrack row: T 0.12 MPa, c 0.78 MPa,
// tan phi 0.343) in a homogeneous block under 20 MPa on every loaded face: the static state is
// a uniform hydrostatic compression (sides, top and the base reaction all 20 MPa; the base is
// held in z only), so no joint sees tension or shear at equilibrium. The sudden-load control
// (same damping, same number of steps, full load from the first step) shows the dynamic
// overshoot that damaged and broke flaws in the benchmark's equilibrium phase.
TEST(EquilibriumRamp, HydrostaticFlawJointedBlockStaysIntactWhileASuddenLoadBreaksIt) {
  const JointProps flaw{0.1245e6, 0.775e6, 0.343, 0.0305, 0.183, 10 * kE, 10 * kE};
  EquilibriumSettings eq{true, 0.0, 1e-6, 1e-3, 0.0};
  Simulation ramped(block(3, flaw, kPb), solver());
  const int64_t steps = ramped.equilibrate(eq);
  const EnergyAudit a = ramped.audits().back();
  std::printf("ramped: %lld steps, %d damaged joints, %d broken, residual %.2e\n",
              static_cast<long long>(steps), damaged_joints(ramped), a.broken_joints, a.relative);
  EXPECT_EQ(damaged_joints(ramped), 0);
  EXPECT_EQ(a.broken_joints, 0);
  // Uniform compression: every surface node moved by (20 MPa / 3K) x its distance from the
  // held corner; checked on the top corner opposite it (K = E / (3 (1 - 2 nu))).
  const double strain = kPb * 3 * (1 - 2 * 0.27) / (3 * kE);
  const Topology& t = ramped.model().topo;
  for (int32_t i = 0; i < t.n_nodes; ++i) {
    if (t.x0[3 * i] == 3 * kH && t.x0[3 * i + 1] == 3 * kH && t.x0[3 * i + 2] == 3 * kH) {
      EXPECT_NEAR(t.x0[3 * i + 2] - ramped.x()[3 * i + 2], strain * 3 * kH, 0.05 * strain * 3 * kH);
    }
  }

  // Control: the full load from step 1 under the same mass damping (the automatic value,
  // pi c / L), for the same number of steps.
  Simulation sudden(block(3, flaw, kPb), solver());
  sudden.set_mass_damping(M_PI * std::sqrt(kE / kRho) / (3 * kH));
  for (int64_t s = 0; s < steps; ++s) sudden.step();
  std::printf("sudden: %d damaged joints, %d broken\n", damaged_joints(sudden), sudden.audits().back().broken_joints);
  EXPECT_GT(damaged_joints(sudden), 0);
  EXPECT_GT(sudden.audits().back().broken_joints, 0);
}

// Joints with exactly one tet inside the cell box [lo, hi) (cell units): cutting them frees it.
std::vector<int32_t> box_boundary_joints(const Topology& t, const int lo[3], const int hi[3]) {
  const auto inside = [&](int32_t tet) {
    bool in = true;
    for (int k = 0; k < 3; ++k) {
      double c = 0.0;
      for (int a = 0; a < 4; ++a) c += 0.25 * t.x0[3 * t.tet_nodes[4 * tet + a] + k] / kH;
      in = in && c > lo[k] && c < hi[k];
    }
    return in;
  };
  std::vector<int32_t> out;
  for (int32_t j = 0; j < t.joint_count(); ++j)
    if (inside(t.joint_tets[2 * j]) != inside(t.joint_tets[2 * j + 1])) out.push_back(j);
  return out;
}

struct CutRun {
  CraterRecord record;
  double max_relative = 0.0;
};

// A 4^3-cell block with unbreakable joints under 40 MPa side confinement and a narrow jet on
// the top (Pb + 150 MPa Gaussian of 0.5 kH radius around (cx, cy) kH); the cell box [lo, hi)
// is cut free at step 0, loads applied by the (ramped, damped) equilibrium phase, then the chain
// runs for 8 more refreshes with the given policy.
CutRun run_cut(RemovalPolicy p, const int lo[3], const int hi[3], double cx, double cy) {
  const PressureField jet = [cx, cy](const double* xyz, std::size_t n, double, double* out) {
    for (std::size_t i = 0; i < n; ++i) {
      const double dx = xyz[3 * i] - cx * kH, dy = xyz[3 * i + 1] - cy * kH;
      out[i] = kPb + 150e6 * std::exp(-(dx * dx + dy * dy) / (0.25 * kH * kH));
    }
  };
  const JointProps strong{1e9, 3e9, 1.08, 100.0, 1000.0, 10 * kE, 10 * kE};
  Simulation sim(block(4, strong, 40e6, jet), solver());
  sim.precut_joints(box_boundary_joints(sim.model().topo, lo, hi));
  FractureSettings fs;
  fs.removal.policy = p;
  fs.removal_interval = 10;
  CraterSettings cs;
  cs.surface_z = 4 * kH;
  sim.enable_fracture(fs, cs, "water");
  sim.equilibrate(EquilibriumSettings{true, 0.0, 1e-6, 1e-3, 0.0});
  for (int s = 0; s < 80; ++s) sim.step();
  CutRun r;
  r.record = sim.crater()->record(sim.model(), sim.x(), sim.joint_state(), sim.time());
  for (const auto& a : sim.audits()) r.max_relative = std::max(r.max_relative, a.relative);
  return r;
}

// A 2 x 2 x 2-cell block cut free under the jet axis, its five cut faces against the rock:
// water fills its cracks (they reach the top), but the 40 MPa confinement keeps the side cracks
// closed, so it is held and `mobile` keeps it, while `exposed` (wetted and detached) removes
// it. A one-cell cube on the axis, whose cracks the 150 MPa jet pressure opens, is removed by
// both. Counts and depths are exact geometry (cells of kH).
TEST(MobileRemoval, LargeFragmentClampedInItsPitStaysASmallLooseOneGoes) {
  const int big_lo[3] = {1, 1, 2}, big_hi[3] = {3, 3, 4};
  const int small_lo[3] = {1, 1, 3}, small_hi[3] = {2, 2, 4};
  const CutRun big_mobile = run_cut(RemovalPolicy::Mobile, big_lo, big_hi, 2.0, 2.0);
  const CutRun big_exposed = run_cut(RemovalPolicy::Exposed, big_lo, big_hi, 2.0, 2.0);
  const CutRun small_mobile = run_cut(RemovalPolicy::Mobile, small_lo, small_hi, 1.5, 1.5);
  std::printf("big: mobile removed %d tets (detached %d), exposed %d; small: mobile %d, depth %.3e m\n",
              big_mobile.record.metrics.removed_tets, big_mobile.record.fragments.detached,
              big_exposed.record.metrics.removed_tets, small_mobile.record.metrics.removed_tets,
              small_mobile.record.metrics.max_depth);
  EXPECT_EQ(big_mobile.record.metrics.removed_tets, 0);
  EXPECT_EQ(big_mobile.record.fragments.detached, 1);  // kept as a body in its pit
  EXPECT_EQ(big_exposed.record.metrics.removed_tets, 48);
  EXPECT_EQ(small_mobile.record.metrics.removed_tets, 6);
  EXPECT_NEAR(small_mobile.record.metrics.max_depth, kH, 1e-12 * kH);
  for (const CutRun* r : {&big_mobile, &big_exposed, &small_mobile}) EXPECT_LT(r->max_relative, 0.02);
}

struct StopRun {
  RunResult result;
  int32_t removed_tets = 0, broken = 0;
  double volume = 0.0, time = 0.0;  // removed volume [m3], end time [s]
  size_t wetted = 0;                // active wetted faces at the end
};

// The one-cell cube on the jet axis held by weak joints (T 0.01 MPa, c 0.05 MPa, tan phi 0;
// the rest unbreakable),
// the jet and confinement applied at t = 0 (no equilibrium phase; mass damping, pi c / L, so
// the block settles): most weak joints break within ~0.5 us (8; the rest stay softening under
// the jet's compression, so the cube stays attached), then nothing changes. end_time 30 us.
struct CubeRun {
  bool early_stop = false;
  double window = 1e-6;         // early stop's [s]
  double fill_aperture = 0.0;   // [m] 0 = instant wetting
  double end_time = 30e-6;      // [s]
  FastForwardSettings fast_forward;
  std::filesystem::path out;    // crater.csv here (every 0.1 us) when set
};

CubeRun stopping(double window, double fill_aperture = 0.0) {
  CubeRun o;
  o.early_stop = true;
  o.window = window;
  o.fill_aperture = fill_aperture;
  return o;
}

CubeRun filling(double fill_aperture) {
  CubeRun o;
  o.fill_aperture = fill_aperture;
  return o;
}

StopRun run_weak_cube(const CubeRun& o) {
  const PressureField jet = [](const double* xyz, std::size_t n, double, double* out) {
    for (std::size_t i = 0; i < n; ++i) {
      const double dx = xyz[3 * i] - 1.5 * kH, dy = xyz[3 * i + 1] - 1.5 * kH;
      out[i] = kPb + 150e6 * std::exp(-(dx * dx + dy * dy) / (0.25 * kH * kH));
    }
  };
  const JointProps strong{1e9, 3e9, 1.08, 100.0, 1000.0, 10 * kE, 10 * kE};
  Model m = block(4, strong, 40e6, jet);
  m.loads[0].name = "jet";
  m.joint_props.push_back({0.01e6, 0.05e6, 0.0, 0.003, 0.018, 10 * kE, 10 * kE});
  const int lo[3] = {1, 1, 3}, hi[3] = {2, 2, 4};
  for (int32_t j : box_boundary_joints(m.topo, lo, hi)) m.joint_prop[j] = static_cast<int32_t>(m.joint_props.size()) - 1;
  FdemSettings s;
  s.solver = solver();
  s.solver.mass_damping = M_PI * std::sqrt(kE / kRho) / (4 * kH);  // settles after the sudden load
  s.end_time = o.end_time;
  s.fracture_enabled = true;
  s.fracture.removal.policy = RemovalPolicy::Mobile;
  s.fracture.removal_interval = 10;
  s.early_stop = {o.early_stop, o.window, 0.0};
  s.fast_forward = o.fast_forward;
  s.fracture.still_pressure = kPb;
  s.fracture.fill_aperture = o.fill_aperture;
  s.output.crater_interval = 0.1e-6;
  StopRun r;
  r.result = run_model(s, std::move(m), o.out, [&](const Simulation& sim) {
    r.removed_tets = sim.crater()->removed_books().tets;
    r.broken = sim.crater()->broken_joints();
    r.time = sim.time();
    r.volume = sim.crater()->removed_books().volume;
    r.wetted = sim.crater()->active_faces().size();
  });
  return r;
}

// Early stop (issue 9 point 5): the run ends one window after the last change, well before
// end_time, with the state of the full run (same broken joints, same removed tets and volume:
// nothing changes after the stop in the full run either); a window longer than the quiet
// time left never stops.
TEST(EarlyStop, EndsOneWindowAfterTheLastChangeWithTheFullRunsCrater) {
  const StopRun full = run_weak_cube({});
  const StopRun early = run_weak_cube(stopping(2e-6));
  const StopRun never = run_weak_cube(stopping(40e-6));
  std::printf("full: t %.3e s, %lld steps, removed %d tets, %d broken; early: stop %.3e s, %lld steps, removed %d, %d broken\n",
              full.time, static_cast<long long>(full.result.steps), full.removed_tets, full.broken,
              early.result.early_stop_time, static_cast<long long>(early.result.steps), early.removed_tets, early.broken);
  EXPECT_EQ(full.result.early_stop_time, -1.0);
  EXPECT_NEAR(full.time, 30e-6, full.result.time_step.dt);
  ASSERT_GT(full.broken, 0);
  EXPECT_GT(early.result.early_stop_time, 2e-6);
  EXPECT_LT(early.result.early_stop_time, 0.5 * 30e-6);
  EXPECT_EQ(early.time, early.result.early_stop_time);
  EXPECT_EQ(early.removed_tets, full.removed_tets);
  EXPECT_EQ(early.broken, full.broken);
  EXPECT_EQ(early.volume, full.volume);
  EXPECT_EQ(never.result.early_stop_time, -1.0);
  EXPECT_NEAR(never.time, 30e-6, never.result.time_step.dt);
}

// With crack filling (fdem.fracture.fill_aperture), a crack due to be wetted before end_time
// holds the early stop: the filling time of the cube's cracks (~12 mu L^2 / (w^2 dp), a few us
// per joint at w 4 um) is longer than the window, so a stop on breaks, removals and wetted
// faces alone ends the run before the water enters them; the run instead stops with the full
// run's state.
TEST(EarlyStop, WaitsForWaterStillFillingACrack) {
  const StopRun full = run_weak_cube(filling(4e-6));
  const StopRun early = run_weak_cube(stopping(2e-6, 4e-6));
  std::printf("filling, full: %d removed, %d broken, %zu wetted; early: stop %.3e s, %d removed, %d broken, %zu wetted\n",
              full.removed_tets, full.broken, full.wetted, early.result.early_stop_time, early.removed_tets, early.broken,
              early.wetted);
  EXPECT_GT(early.result.early_stop_time, 0.0);
  EXPECT_EQ(early.removed_tets, full.removed_tets);
  EXPECT_EQ(early.broken, full.broken);
  EXPECT_EQ(early.wetted, full.wetted);
}

std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
  return f;
}

// A run's crater.csv: each row's time and the named column.
std::vector<std::pair<double, double>> crater_column(const std::filesystem::path& dir, const std::string& name) {
  std::ifstream in(dir / "crater.csv");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> names = csv_fields(line);
  const size_t col = std::find(names.begin(), names.end(), name) - names.begin();
  std::vector<std::pair<double, double>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = csv_fields(line);
    rows.emplace_back(std::stod(f.at(0)), std::stod(f.at(col)));
  }
  return rows;
}

// The wetted-face count after each change and when it happened, from a run's crater.csv.
std::vector<std::pair<double, int>> wetting_history(const std::filesystem::path& dir) {
  std::vector<std::pair<double, int>> h;
  for (const auto& [t, w] : crater_column(dir, "wetted_faces"))
    if (h.empty() || int(w) != h.back().second) h.emplace_back(t, int(w));
  return h;
}

// fdem.time.fast_forward: the weak cube's cracks fill slowly (w 2 um: the first wetting comes
// after ~97 us, the next pair ~96 us later; the cube settles within a few us of each wetting
// under its mass damping), so most of the 300 us is a quiet wait for the water. Jumping the
// clock to each crack's filling gives the step-by-step run's crater: the same broken joints,
// removed tets and wetted faces, each wetting at the same time to within a refresh interval
// (10 steps) plus the 0.1 us between crater rows (the rates at the jump are those the quiet
// rock keeps), in a fraction of the steps.
TEST(FastForward, SameWettingsAsTheStepByStepRunInAFractionOfTheSteps) {
  const auto dir = std::filesystem::temp_directory_path() / ("jetgroove_fast_forward_test_" + std::to_string(getpid()));
  CubeRun o = filling(2e-6);
  o.end_time = 300e-6;
  o.out = dir / "full";
  const StopRun full = run_weak_cube(o);
  o.fast_forward = {true, 3e-6, 1e-6};
  o.out = dir / "ff";
  const StopRun ff = run_weak_cube(o);
  const auto hf = wetting_history(dir / "full"), hj = wetting_history(dir / "ff");
  std::printf("full: %lld steps, %d removed, %d broken, %zu wetted; fast forward: %lld steps, %lld jumps over %.3e s, "
              "%d removed, %d broken, %zu wetted\n",
              static_cast<long long>(full.result.steps), full.removed_tets, full.broken, full.wetted,
              static_cast<long long>(ff.result.steps), static_cast<long long>(ff.result.fast_forward_jumps),
              ff.result.fast_forward_skipped, ff.removed_tets, ff.broken, ff.wetted);
  for (size_t k = 0; k < std::max(hf.size(), hj.size()); ++k)
    std::printf("  wetting %zu: full %.4e s %d faces, fast forward %.4e s %d faces\n", k, k < hf.size() ? hf[k].first : -1.0,
                k < hf.size() ? hf[k].second : -1, k < hj.size() ? hj[k].first : -1.0, k < hj.size() ? hj[k].second : -1);
  EXPECT_EQ(ff.broken, full.broken);
  EXPECT_EQ(ff.removed_tets, full.removed_tets);
  EXPECT_EQ(ff.wetted, full.wetted);
  EXPECT_NEAR(ff.time, full.time, full.result.time_step.dt);
  ASSERT_GE(hf.size(), 3u);  // at least two wettings after the start
  ASSERT_EQ(hj.size(), hf.size());
  const double tol = 10 * full.result.time_step.dt + 0.1e-6;
  for (size_t k = 0; k < hf.size(); ++k) {
    EXPECT_EQ(hj[k].second, hf[k].second) << "wetting " << k;
    EXPECT_NEAR(hj[k].first, hf[k].first, tol) << "wetting " << k;
  }
  EXPECT_GT(ff.result.fast_forward_jumps, 0);
  EXPECT_LT(ff.result.steps, full.result.steps / 3);
  std::filesystem::remove_all(dir);
}

// The filling cube (w 2 um) to end_time under the fast forward, without and with the early stop
// (2 us window); their outputs in dir/ff and dir/stop.
std::pair<StopRun, StopRun> fast_forward_without_and_with_stop(double end_time, const std::filesystem::path& dir) {
  CubeRun o = filling(2e-6);
  o.end_time = end_time;
  o.fast_forward = {true, 3e-6, 1e-6};
  o.out = dir / "ff";
  const StopRun ff = run_weak_cube(o);
  o.early_stop = true;
  o.window = 2e-6;
  o.out = dir / "stop";
  return {ff, run_weak_cube(o)};
}

// The early stop beside the fast forward: once nothing is due before end_time the stop jumps the
// held state to end_time (a 40 us run of the filling cube: its first wetting, ~97 us, is after
// it, so the quiet rock stops one early-stop window after it settles), with the fast-forward-only
// run's crater, and crater.csv's times strictly increasing (no row twice at the stop).
TEST(FastForward, AnEarlyStopJumpsToEndTimeWithTheSameCrater) {
  const auto dir = std::filesystem::temp_directory_path() / ("jetgroove_ff_stop_test_" + std::to_string(getpid()));
  const auto [ff, stop] = fast_forward_without_and_with_stop(40e-6, dir);
  std::printf("fast forward: %lld steps, %lld jumps, end %.4e s; with early stop: stop %.4e s, %lld steps, %lld jumps, "
              "end %.4e s\n",
              static_cast<long long>(ff.result.steps), static_cast<long long>(ff.result.fast_forward_jumps), ff.time,
              stop.result.early_stop_time, static_cast<long long>(stop.result.steps),
              static_cast<long long>(stop.result.fast_forward_jumps), stop.time);
  EXPECT_GT(stop.result.early_stop_time, 0.0);
  EXPECT_LT(stop.result.early_stop_time, 20e-6);
  EXPECT_EQ(stop.time, 40e-6);
  EXPECT_EQ(stop.result.fast_forward_jumps, 1);
  EXPECT_EQ(stop.broken, ff.broken);
  EXPECT_EQ(stop.removed_tets, ff.removed_tets);
  EXPECT_EQ(stop.wetted, ff.wetted);
  for (const auto& d : {dir / "ff", dir / "stop"}) {
    std::vector<double> t;
    for (const auto& row : crater_column(d, "time_s")) t.push_back(row.first);
    ASSERT_GE(t.size(), 2u);
    for (size_t k = 1; k < t.size(); ++k) EXPECT_GT(t[k], t[k - 1]) << d << " row " << k;
    EXPECT_DOUBLE_EQ(t.back(), 40e-6) << d;
  }
  std::filesystem::remove_all(dir);
}

// The early stop right after a fast-forward jump longer than the time left: a 150 us run of the
// filling cube jumps from ~7 us to its first wetting (~97 us), with 53 us left; that wetting is
// due at once and must be made before the stop, so the run has the fast-forward-only run's
// crater. (The stop once compared the time to the wetting counted from the last refresh, ~90 us
// here, with the time left, and held the state without the wetting.)
TEST(FastForward, AnEarlyStopAfterALongJumpStillMakesTheWettingDueThen) {
  const auto dir = std::filesystem::temp_directory_path() / ("jetgroove_ff_long_jump_test_" + std::to_string(getpid()));
  const auto [ff, stop] = fast_forward_without_and_with_stop(150e-6, dir);
  const auto hf = wetting_history(dir / "ff"), hs = wetting_history(dir / "stop");
  std::printf("fast forward: %zu wettings, %zu wetted, %lld jumps; with early stop: stop %.4e s, %zu wettings, %zu wetted, "
              "%lld jumps\n",
              hf.size(), ff.wetted, static_cast<long long>(ff.result.fast_forward_jumps), stop.result.early_stop_time,
              hs.size(), stop.wetted, static_cast<long long>(stop.result.fast_forward_jumps));
  ASSERT_GE(hf.size(), 2u);  // the wetting at ~97 us happened in the fast-forward-only run
  EXPECT_GT(hf[1].first, 80e-6);
  EXPECT_LT(hf[1].first, 150e-6);
  EXPECT_GT(stop.result.early_stop_time, hf[1].first);
  EXPECT_EQ(stop.time, 150e-6);
  EXPECT_EQ(stop.wetted, ff.wetted);
  EXPECT_EQ(stop.broken, ff.broken);
  EXPECT_EQ(stop.removed_tets, ff.removed_tets);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace jetgroove::fdem
