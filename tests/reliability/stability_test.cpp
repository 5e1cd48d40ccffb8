// Stability stress tests (issue 10 point 1) on small meshes: the time-step safety-factor sweep
// (the default must be at most half the factor where the energy audit fails), extreme loads
// (Pc 400 MPa, Pb 50 MPa, confinement 125/125/110 MPa), very stiff and very soft joint
// penalties, a sliver element, DI 0.95, a long elastic run with its energy-drift bound, and a
// free tet spinning at 1e6 rad/s.
// Each case asserts its outcome: a stable run (audit residual under the default 2 %) or the
// typed error. Tables: docs/validation.md "Reliability"; longer variants via the variables
// JETGROOVE_SWEEP_FACTORS (comma list) and JETGROOVE_LONG_RUN_STEPS.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "common/config.hpp"
#include "common/error.hpp"
#include "fdem/run_model.hpp"
#include "tests/reliability/jet_block.hpp"

namespace jetgroove::fdem {
namespace {

using testing::block;
using testing::block_model;
using testing::make_jet;

struct Outcome {
  bool ok = false;
  std::string error;          // what() of the NumericsError that stopped the run
  double max_residual = 0.0;  // over the audits [-]
  int64_t steps = 0;
  int32_t broken = 0;
  double dt = 0.0;  // [s]
};

// Runs a model with the default audit tolerance (2 %); a NumericsError is the outcome "failed".
Outcome run(const FdemSettings& s, Model m) {
  Outcome o;
  try {
    const RunResult r = run_model(s, std::move(m), {});
    o = {true, "", r.max_relative_residual, r.steps, r.final_audit.broken_joints, r.time_step.dt};
  } catch (const common::NumericsError& e) {
    o.error = e.what();
  }
  return o;
}

// The block without equilibrium phase (the loads start at t = 0) and without removal, so the
// audit sees only integration error; default audit tolerance.
FdemSettings sweep_block(double factor, double end_time) {
  FdemSettings s = block();
  s.fracture_enabled = false;
  s.equilibrium.enabled = false;
  s.end_time = end_time;
  s.solver.safety_factor = factor;
  s.solver.audit_interval = 20;
  s.solver.audit_tolerance = SolverSettings{}.audit_tolerance;
  return s;
}

std::vector<double> sweep_factors() {
  std::vector<double> f = {1.0, 1.25, 1.5, 1.75, 2.0, 2.25, 2.5, 3.0, 4.0};
  if (const char* env = std::getenv("JETGROOVE_SWEEP_FACTORS")) {
    f.clear();
    std::stringstream ss(env);
    for (std::string item; std::getline(ss, item, ',');) f.push_back(std::stod(item));
  }
  return f;
}

TEST(Stability, SafetyFactorSweepDefaultIsAtMostHalfTheFailingFactor) {
  const double def = SolverSettings{}.safety_factor;
  double failing = 0.0;
  std::printf("| safety factor | dt [s] | steps | max audit residual | outcome |\n|---|---|---|---|---|\n");
  for (double f : sweep_factors()) {
    FdemSettings s = sweep_block(f, 1.0e-6);
    const Outcome o = run(s, block_model(s));
    const double dt = Simulation(block_model(s), s.solver).dt();
    if (o.ok)
      std::printf("| %.2f | %.3e | %lld | %.2e | stable |\n", f, dt, static_cast<long long>(o.steps), o.max_residual);
    else
      std::printf("| %.2f | %.3e | - | - | %s |\n", f, dt, o.error.substr(0, o.error.find(" (")).c_str());
    if (!o.ok && failing == 0.0) failing = f;
  }
  ASSERT_GT(failing, 0.0) << "no factor in the sweep made the audit fail: widen it";
  EXPECT_LE(def, 0.5 * failing) << "the default safety factor " << def << " is above half the failing factor " << failing;
}

// Pc 400 MPa: the benchmark jet increment scaled by (400 - 20) / (240 - 20).
TEST(Stability, NozzlePressure400MPaRunsStably) {
  const auto j = make_jet((400.0 - 20.0) / (240.0 - 20.0));
  FdemSettings s = block();
  s.end_time = 1.0e-6;
  s.solver.audit_tolerance = SolverSettings{}.audit_tolerance;
  const Outcome o = run(s, block_model(s, j));
  std::printf("Pc 400 MPa: steps %lld, broken joints %d, max residual %.2e\n", static_cast<long long>(o.steps), o.broken, o.max_residual);
  EXPECT_TRUE(o.ok) << o.error;
  EXPECT_GT(o.broken, 0);
}

// Deep well: Pb 50 MPa (jet increment (240 - 50) / (240 - 20) of the benchmark) under the
// anisotropic confinement 125/125/110 MPa, and Pc 400 MPa at the same depth.
TEST(Stability, BackPressure50MPaUnderConfinement125And110RunsStably) {
  for (double pc : {240.0, 400.0}) {
    const auto j = make_jet((pc - 50.0) / (240.0 - 20.0), 50e6);
    FdemSettings s = block();
    s.end_time = 1.0e-6;
    s.loads.confinement = {125e6, 125e6, 110e6};
    s.solver.audit_tolerance = SolverSettings{}.audit_tolerance;
    const Outcome o = run(s, block_model(s, j));
    std::printf("Pb 50 MPa, confinement 125/125/110 MPa, Pc %.0f MPa: steps %lld, broken joints %d, max residual %.2e\n",
                pc, static_cast<long long>(o.steps), o.broken, o.max_residual);
    EXPECT_TRUE(o.ok) << o.error;
  }
}

// Joint penalties 100x stiffer (p = 1000 E: the step shrinks ~10x with sqrt(1/p)) and 100x
// softer (p = 0.1 E) than the default 10 E.
TEST(Stability, VeryStiffAndVerySoftJointPenaltiesRunStably) {
  for (double p : {1000.0, 0.1}) {
    FdemSettings s = block();
    s.end_time = p > 10.0 ? 0.2e-6 : 1.0e-6;
    s.joints.normal_penalty_factor = s.joints.tangential_penalty_factor = p;
    s.solver.audit_tolerance = SolverSettings{}.audit_tolerance;
    const Outcome o = run(s, block_model(s));
    std::printf("penalty %g E: dt %.3e s, steps %lld, broken joints %d, max residual %.2e\n", p, o.dt,
                static_cast<long long>(o.steps), o.broken, o.max_residual);
    EXPECT_TRUE(o.ok) << o.error;
  }
}

// DI 0.95 (95 % of the microstructure joints are flaws) in a granite microstructure block
// (cases/materials/sidobre.yaml) under the benchmark jet with the crater chain.
TEST(Stability, DefectIntensity095GraniteRunsStably) {
  const std::string text = R"(fdem:
  mesh:
    source: box
    domain: [-2.5 mm, -2.5 mm, -2 mm, 2.5 mm, 2.5 mm, 0]
    h_coarse: 0.6 mm
    fracturable: [-2.2 mm, -2.2 mm, -1.8 mm, 2.2 mm, 2.2 mm, 0]
  material: {density: 2630 kg/m3, youngs_modulus: 67.3 GPa, poisson_ratio: 0.27, damping_ratio: 0.1}
  joints: {tensile_strength: 8.9 MPa, cohesion: 22.9 MPa, tan_phi: 1.08, g_ic: 0.1 N/m, g_iic: 1 N/m}
  time: {end_time: 1 us, audit_interval: 100}
  equilibrium: {max_time: 1e-4}
  loads:
    constraints: [{faces: zmin}]
    confinement: [20 MPa, 20 MPa, 20 MPa]
    jet: true
  fracture: {removal_policy: isolated, removal_interval: 20}
  granite:
    material_file: ../materials/sidobre.yaml
    region: {center: [0, 0, -0.75 mm], size: [3.6 mm, 3.6 mm, 1.5 mm]}
    seed: 3
    defect_intensity: 0.95
    jet_target: {location: feldspar_center}
    minerals:
      - {mineral: feldspar, fraction: 0.6, mean_size: 1.2 mm, min_size: 0.8 mm, max_size: 1.8 mm}
      - {mineral: quartz, fraction: 0.3, mean_size: 1 mm, min_size: 0.7 mm, max_size: 1.5 mm}
      - {mineral: biotite, fraction: 0.1, mean_size: 0.8 mm, min_size: 0.6 mm, max_size: 1.2 mm}
)";
  const common::KeySpec root = common::KeySpec::map("", "case", {fdem_schema()});
  const auto cfg = common::Config::parse(text, std::string(JETGROOVE_SOURCE_DIR) + "/cases/demo/case.yaml", root);
  FdemSettings s = parse_fdem_settings(cfg.root().map("fdem"));
  s.solver.parallel_min = 1 << 28;
  const auto axis = testing::jet().axis(0.0);
  s.crater.path_origin = {axis[0], axis[1], 0.0};
  const coupling::JetLoad* j = &testing::jet();
  PressureField field = [j](const double* xyz, std::size_t n, double t, double* p) { j->pressure_batch(xyz, n, t, p); };
  GraniteBuild gb;
  Model m = build_model(s, make_mesh(s.mesh), field, &gb);
  shift_crater_path(s, gb);
  ASSERT_TRUE(gb.enabled);
  const Outcome o = run(s, std::move(m));
  std::printf("DI 0.95: steps %lld, broken joints %d, max residual %.2e\n", static_cast<long long>(o.steps), o.broken,
              o.max_residual);
  EXPECT_TRUE(o.ok) << o.error;
}

// An elastic column of 2 x 2 x 4 Kuhn cubes (48 tets, continuum) fixed at the bottom under a
// constant top pressure, undamped. `node` (if >= 0) is squashed towards its neighbour plane
// to make slivers.
FdemSettings column(double end_time) {
  FdemSettings s;
  s.material = {2630.0, 67.3e9, 0.27, 0.0};
  s.jointed = false;
  s.end_time = end_time;
  s.solver.parallel_min = 1 << 28;
  s.solver.audit_interval = 100;
  s.loads.gravity = {0, 0, 0};
  s.loads.constraints = {{"zmin", "xyz"}};
  s.loads.pressures = {{"zmax", 10e6, {}, {}}};
  return s;
}

TEST(Stability, SliverElementIsRejectedOrRunsWithASmallerStep) {
  TetMesh mesh = fdem::testing::structured_box(2, 2, 2, 1e-3, 1e-3, 1e-3);
  // Move the centre node almost onto the plane z = 0.5 mm + 1e-3 h: its tets above become slivers.
  for (int32_t i = 0; i < mesh.node_count(); ++i)
    if (std::abs(mesh.x[3 * i] - 0.5e-3) < 1e-9 && std::abs(mesh.x[3 * i + 1] - 0.5e-3) < 1e-9 &&
        std::abs(mesh.x[3 * i + 2] - 0.5e-3) < 1e-9)
      mesh.x[3 * i + 2] = 0.999e-3;
  EXPECT_THROW(check_mesh_quality(mesh, MeshSettings{}.min_quality, "fdem.mesh"), common::ConfigError);
  const QualityReport q = mesh_quality(mesh, 0.0);
  ASSERT_EQ(q.inverted, 0);
  FdemSettings s = column(2e-6);
  const Model m = build_model(s, mesh);
  Simulation probe(m, s.solver);
  const double dt_sliver = probe.dt();
  const Outcome o = run(s, m);
  const double dt_regular = Simulation(build_model(s, fdem::testing::structured_box(2, 2, 2, 1e-3, 1e-3, 1e-3)), s.solver).dt();
  std::printf("sliver quality %.2e: dt %.3e s vs %.3e s regular, steps %lld, max residual %.2e\n", q.min_quality,
              dt_sliver, dt_regular, static_cast<long long>(o.steps), o.max_residual);
  EXPECT_LT(dt_sliver, 0.1 * dt_regular) << "the step estimate must see the sliver";
  EXPECT_TRUE(o.ok) << o.error;
}

// Long undamped elastic run: the audit residual must not drift. Central differences conserve
// a shadow energy, so the residual oscillates at the O(dt^2) quadrature level of the audit
// (~1e-4 of the energy scale here, set by the suddenly applied load) without a secular trend.
// Bound: the peak relative residual over the last tenth of the audits is at most 25 % above
// the first tenth's, and below 2e-4. JETGROOVE_LONG_RUN_STEPS=1000000 is the documented long
// variant (measured: +5 %, 1.21e-4 -> 1.28e-4; docs/validation.md "Reliability").
TEST(Stability, LongElasticRunHasNoEnergyDrift) {
  const char* env = std::getenv("JETGROOVE_LONG_RUN_STEPS");
  const double steps = env ? std::atof(env) : 20000.0;
  FdemSettings s = column(1.0);
  Simulation again(build_model(s, fdem::testing::structured_box(2, 2, 4, 1e-3, 1e-3, 2e-3)), s.solver);
  again.run((steps - 0.5) * again.dt());  // NumericsError (audit) fails the test
  const auto& a = again.audits();
  ASSERT_GE(a.size(), 20u);
  const size_t tenth = a.size() / 10;
  double early = 0.0, late = 0.0;
  for (size_t i = 0; i < tenth; ++i) early = std::max(early, a[i].relative);
  for (size_t i = a.size() - tenth; i < a.size(); ++i) late = std::max(late, a[i].relative);
  std::printf("%lld steps (%zu audits): max relative residual first tenth %.3e, last tenth %.3e, drift %.3e\n",
              static_cast<long long>(again.step_count()), a.size(), early, late, late - early);
  EXPECT_LE(late, 1.25 * early);
  EXPECT_LT(late, 2e-4);
}

// A loose fragment spinning fast (docs/reliability.md, "Open": the hinged fragment spins at
// ~1e5 rad/s): one free 0.6 mm biotite tet given a rigid rotation of 1e6 rad/s and a 1 %
// stretch, 20 000 steps (about 20 turns). The constant-strain tet with finite rotation is
// hyperelastic, so the audit sees only the central-difference energy error of its elastic
// modes: of order (omega_el dt)^2 / 8 <= 1e-2 of the elastic energy, itself ~1 % of the
// kinetic here, hence the 1e-4 bound (measured: at most 2.4e-5).
TEST(Stability, FreeTetSpinningAt1e6RadPerSecondKeepsItsEnergy) {
  TetMesh mesh;
  const double L = 6e-4, w = 1e6;
  mesh.x = {0, 0, 0, L, 0, 0, 0, L, 0, 0, 0, L};
  mesh.tets = {0, 1, 2, 3};
  mesh.tet_tag = {0};
  Model m;
  m.topo = build_topology(mesh, {});
  m.laws = {make_tet_law(3050.0, 23.62e9, 0.29)};
  m.damping_ratio = {0.0};
  m.tet_material = {0};
  finish_model(m);
  SolverSettings ss;
  ss.audit_interval = 100;
  ss.thermo_interval = 1e9;
  ss.audit_tolerance = 1.0;  // asserted below
  Simulation sim(std::move(m), ss);
  std::vector<double> v(12);
  const double om[3] = {w, 0.3 * w, 0.2 * w};
  for (int i = 0; i < 4; ++i) {
    const double* x = &sim.model().topo.x0[3 * i];
    const double r[3] = {x[0] - L / 4, x[1] - L / 4, x[2] - L / 4};
    v[3 * i] = om[1] * r[2] - om[2] * r[1] + 0.01 * w * r[0];
    v[3 * i + 1] = om[2] * r[0] - om[0] * r[2];
    v[3 * i + 2] = om[0] * r[1] - om[1] * r[0];
  }
  sim.set_velocities(v);
  for (int k = 0; k < 20000; ++k) sim.step();
  double worst = 0.0;
  for (const EnergyAudit& a : sim.audits()) worst = std::max(worst, a.relative);
  ASSERT_GT(sim.audits().size(), 100u);
  EXPECT_GT(sim.audits().back().kinetic, 0.99 * sim.audits().front().kinetic);  // still spinning
  EXPECT_LT(worst, 1e-4);
}

}  // namespace
}  // namespace jetgroove::fdem
