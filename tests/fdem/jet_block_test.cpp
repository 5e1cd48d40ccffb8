// Homogeneous Macro-granite block under the committed benchmark jet table (issue 5, acceptance
// 7): joints crack under the jet and the damage envelope is rotationally symmetric to the mesh
// resolution (fdem/crack_symmetry.hpp; the metric and its figures are in docs/fdem.md).
// Knobs for the documented studies: JETGROOVE_FDEM_JET_H (h_fine [m]), JETGROOVE_FDEM_JET_AXIS
// ("x,y" jet axis [m], a shifted mesh sampling), JETGROOVE_FDEM_JET_AXIS_H (finer size [m] near
// the axis), JETGROOVE_FDEM_JET_TURNS (quarter turns of the mesh), JETGROOVE_FDEM_JET_END (end
// time [s]),
// JETGROOVE_FDEM_JET_DUMP (CSV of the damaged joints: x, y, z [m], damage).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "coupling/table/boundary_table.hpp"
#include "coupling/table/jet_load.hpp"
#include "fdem/crack_symmetry.hpp"
#include "fdem/model_builder.hpp"
#include "fdem/run_model.hpp"
#include "fdem_test_util.hpp"

namespace jetgroove::fdem {
namespace {

// The golden benchmark table, held on a fixed axis, ramp shortened to 2 us (test time) and no
// water-hammer spike (as the crater block test).
coupling::BoundaryTable benchmark_table(std::array<double, 2> axis) {
  coupling::BoundaryTable t = coupling::read_boundary_table(
      std::filesystem::path(JETGROOVE_SOURCE_DIR) /
      "tests/regression/benchmark_nozzle/golden/boundary_table.h5");
  t.time.t_start = 0.0;
  t.time.t_ramp = 2e-6;
  t.time.spike_factor = 0.0;
  t.path = {};
  t.path.x0 = axis[0];
  t.path.y0 = axis[1];
  return t;
}

std::array<double, 2> jet_axis() {
  const char* a = std::getenv("JETGROOVE_FDEM_JET_AXIS");
  if (!a) return {0.0, 0.0};
  double x = 0, y = 0;
  if (std::sscanf(a, "%lf,%lf", &x, &y) != 2) ADD_FAILURE() << "JETGROOVE_FDEM_JET_AXIS=x,y";
  return {x, y};
}

// h_fine 0.3 mm in the fracturable zone unless set; JETGROOVE_FDEM_JET_AXIS_H refines a cylinder
// of radius 1.5 mm about the jet axis through the zone's depth to that size.
FdemSettings macro_block(std::array<double, 2> axis) {
  const char* end = std::getenv("JETGROOVE_FDEM_JET_END");
  FdemSettings s = testing::macro_jet_block("JETGROOVE_FDEM_JET_H", end ? std::atof(end) : 2.5e-6);
  if (const char* h = std::getenv("JETGROOVE_FDEM_JET_AXIS_H"))
    s.mesh.box.cylinder = {axis[0], axis[1], 1.5e-3, -1.6e-3, 0.0, std::atof(h), 0.5e-3};
  return s;
}

// JETGROOVE_FDEM_JET_TURNS = k turns the mesh by k quarter turns about the z axis (the block
// and its loads are invariant, the mesh's own features turn with it) and re-sorts it, so the
// tet order, and with it each joint's A/B side, is that of the turned mesh.
void turn_mesh(TetMesh& m) {
  const char* k = std::getenv("JETGROOVE_FDEM_JET_TURNS");
  if (!k) return;
  for (int turn = 0; turn < std::atoi(k) % 4; ++turn)
    for (int32_t i = 0; i < m.node_count(); ++i) {
      const double x = m.x[3 * i];
      m.x[3 * i] = -m.x[3 * i + 1];
      m.x[3 * i + 1] = x;
    }
  sort_tets_spatially(m);
}

void dump(const Topology& t, const std::vector<double>& d) {
  const char* path = std::getenv("JETGROOVE_FDEM_JET_DUMP");
  if (!path) return;
  std::FILE* f = std::fopen(path, "w");
  ASSERT_NE(f, nullptr) << path;
  const std::vector<double> c = joint_centroids(t);
  std::fprintf(f, "x_m,y_m,z_m,damage\n");
  for (std::size_t j = 0; j < d.size(); ++j)
    if (d[j] > 0.0) std::fprintf(f, "%.6e,%.6e,%.6e,%.6f\n", c[3 * j], c[3 * j + 1], c[3 * j + 2], d[j]);
  std::fclose(f);
}

void print(const char* name, const SymmetryMeasures& m, double h) {
  std::printf("  %-13s centroid %.3f h, |m1| %.3f |m2| %.3f |m3| %.3f, sector radius mean %.3f mm, "
              "spread %.2f h, rms %.2f h; sectors [mm]:",
              name, m.centroid_offset / h, m.harmonic[1], m.harmonic[2], m.harmonic[3],
              1e3 * m.radius_mean, m.radius_spread / h, m.radius_rms / h);
  for (double r : m.sector_radius) std::printf(" %.2f", 1e3 * r);
  std::printf("\n");
}

void print_table(const coupling::JetLoad& jet) {
  const double s0 = jet.nozzle_height();
  std::printf("benchmark table: Pb %.1f MPa, dp on the axis %.1f MPa, at r = 0.5 / 1.0 mm %.1f / "
              "%.1f MPa (z = 0, standoff %.1f mm)\n", 1e-6 * jet.back_pressure(),
              1e-6 * jet.increment(0, s0), 1e-6 * jet.increment(0.5e-3, s0),
              1e-6 * jet.increment(1e-3, s0), 1e3 * s0);
}

TEST(JetBlock, MacroGraniteCracksSymmetricallyUnderTheBenchmarkJet) {
  const std::array<double, 2> axis = jet_axis();
  const coupling::JetLoad jet = coupling::JetLoad::from_table(benchmark_table(axis));
  print_table(jet);
  PressureField field = [&jet](const double* xyz, std::size_t n, double t, double* p) {
    jet.pressure_batch(xyz, n, t, p);
  };
  const FdemSettings s = macro_block(axis);
  const double h = s.mesh.box.cylinder.radius > 0 ? s.mesh.box.cylinder.h : s.mesh.box.h_fine;
  TetMesh mesh = make_mesh(s.mesh);
  turn_mesh(mesh);
  CrackSymmetrySpec spec;
  spec.axis = axis;
  spec.ring_width = h;
  spec.layer_depth = h;
  CrackSymmetry cs;
  int32_t joints = 0;
  const RunResult r = run_model(s, build_model(s, mesh, field), {}, [&](const Simulation& sim) {
    const std::vector<double> d = sim.joint_damage();
    joints = sim.model().topo.joint_count();
    cs = crack_symmetry(sim.model().topo, d, spec);
    dump(sim.model().topo, d);
  });
  std::printf("jet block h = %.3f mm: %d joints, %d damaged, %d broken, audit residual %.2e\n",
              1e3 * h, joints, cs.damaged, cs.broken, r.max_relative_residual);
  print("measured", cs.measured, h);
  print("axisymmetric", cs.axisymmetric, h);
  ASSERT_GT(cs.broken, 0) << "the jet must crack the block";
  // Centred on the jet: the damage centroid within 2 h of the axis (joint centroids sample the
  // field at ~h, and the damage is carried by a few discrete cracks).
  EXPECT_LT(cs.measured.centroid_offset, 2.0 * h);
  // The metric resolves a symmetric field on this mesh: the axisymmetrised damage's sector
  // radii agree to well below one element.
  EXPECT_LT(cs.axisymmetric.radius_spread, 0.5 * h);
  // Acceptance 7, "rotationally symmetric to the mesh resolution": every sector's damage front
  // (90 % radius) lies in an annulus of width 2 h, i.e. within one element of a circle.
  EXPECT_LT(cs.measured.radius_spread, 2.0 * h);
  EXPECT_LT(r.max_relative_residual, 0.05);
}

}  // namespace
}  // namespace jetgroove::fdem
