// Homogeneous Macro-granite block under a jet load (issue 5, acceptance 7): joints crack under
// the jet and the crack pattern is centred on the jet axis to the mesh resolution (the
// damage-weighted centroid lies within 2 h of the axis); its angular harmonics are reported
// (they fall with refinement, docs/fdem.md). The boundary table is synthetic (built here with the
// coupling_table contract): the coupling stage has not committed a benchmark table yet.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>

#include "coupling/table/jet_load.hpp"
#include "fdem/model_builder.hpp"
#include "fdem_test_util.hpp"

namespace jetgroove::fdem {
namespace {

// Force-matched quadratic of the benchmark nozzle (PHYSICS.md 2): p_core 210 MPa over
// a = 1.07 mm inside the core (x_c = 6.2 mm), decaying as (x_c / s)^2 beyond; Pb 20 MPa;
// nozzle 3 mm above the surface. Short ramp (2 us) so the test stays fast.
coupling::BoundaryTable synthetic_table() {
  coupling::BoundaryTable t;
  for (int i = 0; i <= 40; ++i) t.r.push_back(2.5e-3 * i / 40);
  for (int i = 0; i <= 20; ++i) t.s.push_back(1e-3 + 14e-3 * i / 20);
  const double p_core = 210e6, x_c = 6.2e-3, a = 1.07e-3;
  for (double s : t.s) {
    const double p0 = p_core * std::min(1.0, (x_c / s) * (x_c / s));
    for (double r : t.r) t.dp.push_back(r < a ? p0 * (1 - r * r / (a * a)) : 0.0);
  }
  t.back_pressure = 20e6;
  t.nozzle_height = 3e-3;
  t.nozzle_diameter = 1e-3;
  t.time.t_ramp = 2e-6;
  t.fit.shape = "quadratic_force";
  return t;
}

// The refinement study (docs/fdem.md) reruns this test with a finer zone from the environment.
FdemSettings macro_block() { return testing::macro_jet_block("JETGROOVE_FDEM_JET_H", 2.5e-6); }

TEST(JetBlock, MacroGraniteCracksCentredOnTheJetAxis) {
  const coupling::JetLoad jet = coupling::JetLoad::from_table(synthetic_table());
  PressureField field = [&jet](const double* xyz, std::size_t n, double t, double* p) {
    jet.pressure_batch(xyz, n, t, p);
  };
  const FdemSettings s = macro_block();
  const TetMesh mesh = make_mesh(s.mesh);
  std::complex<double> harm[4], centroid;
  double wsum = 0, w2 = 0, rmean = 0, rmax = 0;
  int32_t joints = 0;
  int broken = 0, cracked = 0;
  RunResult r = run_model(s, build_model(s, mesh, field), {}, [&](const Simulation& sim) {
    const Topology& t = sim.model().topo;
    const std::vector<double> d = sim.joint_damage();
    joints = t.joint_count();
    for (int32_t j = 0; j < t.joint_count(); ++j) {
      if (d[j] <= 0.0) continue;
      ++cracked;
      broken += d[j] >= 1.0;
      double c[3] = {0, 0, 0};
      for (int i = 0; i < 6; ++i)
        for (int k = 0; k < 3; ++k) c[k] += t.x0[3 * t.joint_nodes[6 * j + i] + k] / 6.0;
      const double th = std::atan2(c[1], c[0]);
      for (int k = 1; k <= 3; ++k) harm[k] += d[j] * std::polar(1.0, k * th);
      centroid += d[j] * std::complex<double>(c[0], c[1]);
      wsum += d[j];
      w2 += d[j] * d[j];
      rmean += d[j] * std::hypot(c[0], c[1]);
      if (d[j] >= 1.0) rmax = std::max(rmax, std::hypot(c[0], c[1]));
    }
  });
  ASSERT_GT(cracked, 50) << "the jet must crack the block";
  // Random phases would give |sum w e^{ik theta}| / sum w ~ sqrt(sum w^2) / sum w.
  const double noise = std::sqrt(w2) / wsum;
  const double offset = std::abs(centroid) / wsum;
  std::printf("jet block: %d joints, %d damaged, %d broken, broken out to r = %.3f mm; "
              "damage-weighted mean radius %.3f mm, "
              "angular harmonics |m1| %.4f |m2| %.4f |m3| %.4f, noise level %.4f, centroid offset %.3f mm = %.2f h, residual %.2e\n",
              joints, cracked, broken, 1e3 * rmax, 1e3 * rmean / wsum, std::abs(harm[1]) / wsum,
              std::abs(harm[2]) / wsum, std::abs(harm[3]) / wsum, noise, 1e3 * offset,
              offset / s.mesh.box.h_fine, r.max_relative_residual);
  EXPECT_LT(offset, 2.0 * s.mesh.box.h_fine);
  EXPECT_GT(broken, 0);
  EXPECT_LT(r.max_relative_residual, 0.05);
}

}  // namespace
}  // namespace jetgroove::fdem
