// Elastic block under a quadratic surface load (issue 5, acceptance 3): centre deflection
// against the half-space value (4/3)(1 - nu^2) p0 a / E corrected for the finite depth, for a
// continuum and a fully jointed block, and convergence of the continuum with refinement.
#include "fdem/model_builder.hpp"
#include "fdem/run_model.hpp"
#include "fdem/time_step.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace jetgroove::fdem {
namespace {

constexpr double kE = 50e9, kNu = 0.25, kRho = 2600.0, kP0 = 20e6, kA = 1e-3;

double load(double r) { return r < kA ? kP0 * (1.0 - r * r / (kA * kA)) : 0.0; }

// Half-space vertical displacement on the axis at depth z under the load (Boussinesq point
// load w = P (1 + nu) / (2 pi E R) [2 (1 - nu) + z^2 / R^2] integrated over the load disc).
double halfspace_w(double z) {
  const int n = 2000;
  double w = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * kA / n, R = std::sqrt(r * r + z * z);
    const double dP = load(r) * 2.0 * M_PI * r * kA / n;
    w += dP * (1.0 + kNu) / (2.0 * M_PI * kE * R) * (2.0 * (1.0 - kNu) + z * z / (R * R));
  }
  return w;
}

// Quarter block [0, L] x [0, L] x [-L, 0]: symmetry rollers on xmin and ymin, base fixed.
FdemSettings block_settings(double len, double h_fine, double h_coarse, bool jointed, double pen_factor) {
  FdemSettings s;
  s.mesh.source = MeshSource::Box;
  s.mesh.box.domain = {{0, 0, -len}, {len, len, 0}};
  s.mesh.box.refined = {{0, 0, -1.5 * kA}, {1.5 * kA, 1.5 * kA, 0}};
  s.mesh.box.h_fine = h_fine;
  s.mesh.box.h_coarse = h_coarse;
  s.mesh.box.transition = 2.0 * kA;
  s.material = {kRho, kE, kNu, 0.0};
  s.jointed = jointed;
  s.joints = {1e12, 2e12, 0.5, 1e6, 1e6, pen_factor, pen_factor};  // unbreakable: elastic test
  s.end_time = 1e-12;
  s.solver.safety_factor = 2.0;
  s.solver.audit_interval = 200;
  s.solver.audit_tolerance = 0.05;
  s.solver.parallel_min = 1 << 28;  // serial: same result (bitwise test), robust timing
  s.equilibrium = {true, 0.0, 1e-7, 1.0, 0.0};
  s.loads.gravity = {0, 0, 0};
  s.loads.constraints = {{"xmin", "x"}, {"ymin", "y"}, {"zmin", "xyz"}};
  s.loads.jet = true;
  return s;
}

struct Deflection {
  double w = 0.0;  // centre deflection (downward positive) [m]
  int32_t tets = 0;
};

Deflection centre_deflection(const FdemSettings& s) {
  const TetMesh mesh = make_mesh(s.mesh);
  PressureField field = [](const double* xyz, std::size_t n, double, double* p) {
    for (std::size_t i = 0; i < n; ++i) p[i] = load(std::hypot(xyz[3 * i], xyz[3 * i + 1]));
  };
  Deflection d;
  d.tets = mesh.tet_count();
  run_model(s, build_model(s, mesh, field), {}, [&](const Simulation& sim) {
    d.w = axis_surface_deflection(sim);
    ASSERT_FALSE(std::isnan(d.w)) << "no surface node on the axis";
  });
  return d;
}

double reference(double depth) { return (4.0 / 3.0) * (1 - kNu * kNu) * kP0 * kA / kE - halfspace_w(depth); }

TEST(ElasticBlock, ContinuumCentreDeflectionMatchesHalfSpaceAndConverges) {
  const double len = 6 * kA, ref = reference(len), w0 = (4.0 / 3.0) * (1 - kNu * kNu) * kP0 * kA / kE;
  double err_prev = 1e9;
  for (double hf : {kA / 2.0, kA / 4.0, kA / 6.0}) {
    const Deflection d = centre_deflection(block_settings(len, hf, 2 * kA, false, 10.0));
    const double err = std::abs(d.w / ref - 1.0);
    std::printf("continuum block h_fine = a/%.0f (%d tets): w = %.4e m, half-space %.4e m, "
                "depth-corrected %.4e m, error %.2f %%\n", kA / hf, d.tets, d.w, w0, ref, 100 * err);
    EXPECT_LT(err, err_prev) << "must converge with refinement";
    err_prev = err;
  }
  EXPECT_LT(err_prev, 0.05);
}

// Fully jointed: every interior face carries a joint of penalty p = 100 E. The joints add an
// interface compliance of order E / p per element layer (docs/fdem.md), which the 5 % band
// absorbs at this penalty.
TEST(ElasticBlock, JointedCentreDeflectionMatchesHalfSpace) {
  const double len = 6 * kA, ref = reference(len);
  const Deflection d = centre_deflection(block_settings(len, kA / 4.0, 2 * kA, true, 100.0));
  const double err = d.w / ref - 1.0;
  std::printf("jointed block h_fine = a/4 (%d tets), p = 100 E: w = %.4e m, depth-corrected "
              "half-space %.4e m, error %+.2f %%\n", d.tets, d.w, ref, 100 * err);
  EXPECT_LT(std::abs(err), 0.05);
}

// Equilibrium phase under anisotropic confinement and gravity: a 1 m cube on rollers (xmin,
// ymin, zmin), sigma_x, sigma_y on the opposite sides, sigma_z on top. Without gravity the
// static field is uniform, -diag(sigma_x, sigma_y, sigma_z), which linear tets represent
// exactly (1e-4: the equilibrium stop tolerance). With a strong gravity (1000 g, so rho g H is
// comparable with the confinement) the volume average of sigma_zz must be -sigma_z - rho g H/2:
// the average-stress theorem holds exactly for the discrete equilibrium (lumped gravity puts
// the exact first moment of the mass on the nodes; the sides' pressures and the top's fix the
// normal components); 1e-3 allows the stop tolerance and the
// finite-strain terms (strain ~ 1e-3).
FdemSettings confined_cube(double g) {
  FdemSettings s;
  s.mesh.source = MeshSource::Box;
  s.mesh.box.domain = {{0, 0, -1}, {1, 1, 0}};
  s.mesh.box.h_coarse = 0.25;
  s.material = {kRho, kE, kNu, 0.0};
  s.jointed = false;
  s.joints = {1e12, 2e12, 0.5, 1e6, 1e6, 10.0, 10.0};
  s.end_time = 1e-12;
  s.solver.audit_interval = 100;
  s.equilibrium = {true, 0.0, 1e-10, 1.0, 0.0};
  s.loads.gravity = {0, 0, -g};
  s.loads.constraints = {{"xmin", "x"}, {"ymin", "y"}, {"zmin", "z"}};
  s.loads.has_confinement = true;
  s.loads.confinement = {20e6, 10e6, 5e6};
  s.loads.pressures = {{"zmax", 5e6, {}, {}}};
  return s;
}

struct StaticError {
  double worst = 0.0;  // largest per-tet stress error [Pa]
  double average = 0.0;  // largest error of the volume-averaged normal stresses [Pa]
};

// Equilibrium of the confined cube against the static field -confinement - rho g depth.
StaticError static_error(const FdemSettings& s, double g) {
  const TetMesh mesh = make_mesh(s.mesh);
  const double ref[6] = {-20e6, -10e6, -5e6 - 0.5 * kRho * g, 0, 0, 0};
  StaticError r;
  double avg[6] = {0, 0, 0, 0, 0, 0}, vol = 0;
  run_model(s, build_model(s, mesh), {}, [&](const Simulation& sim) {
    const std::vector<double> st = sim.tet_stress();
    const Model& m = sim.model();
    for (int32_t e = 0; e < m.topo.tet_count(); ++e) {
      // current volume = J V0; the average is over the deformed body
      double F[9];
      tet_deformation_gradient(sim.x().data(), &m.topo.tet_nodes[4 * e], &m.geom.dm_inv[9 * e], F);
      const double v = m.geom.volume[e] * (F[0] * (F[4] * F[8] - F[5] * F[7]) -
                                           F[1] * (F[3] * F[8] - F[5] * F[6]) +
                                           F[2] * (F[3] * F[7] - F[4] * F[6]));
      vol += v;
      for (int c = 0; c < 6; ++c) {
        avg[c] += v * st[6 * e + c];
        r.worst = std::max(r.worst, std::abs(st[6 * e + c] - ref[c]));
      }
    }
  });
  // normal components only: the mean shear depends on how the rollers' reactions vary
  // along the faces, which the average-stress theorem does not fix when nu > 0
  for (int c = 0; c < 3; ++c) r.average = std::max(r.average, std::abs(avg[c] / vol - ref[c]));
  std::printf("confined cube, g = %.0f m/s2, mass scaling %g: per-tet worst error %.3e Pa, "
              "average error %.3e Pa (relative %.2e)\n", g, s.mass_scaling, r.worst, r.average,
              r.average / 20e6);
  return r;
}

TEST(Equilibrium, ConfinementAndGravityGiveTheStaticStressField) {
  EXPECT_LT(static_error(confined_cube(0.0), 0.0).worst / 20e6, 1e-4);
  EXPECT_LT(static_error(confined_cube(9810.0), 9810.0).average / 20e6, 1e-3);
}

// Mass scaling (fdem.time.mass_scaling) changes inertia only: masses x f, the stable step x
// sqrt(f) (exact for f = 4: scaling by a power of 4 is exact in floating point), and the static
// state under confinement and gravity keeps the true weight, to the same tolerance as above.
TEST(MassScaling, ScalesInertiaNotTheStaticState) {
  FdemSettings s = confined_cube(9810.0);
  const TetMesh mesh = make_mesh(s.mesh);
  const Model m1 = build_model(s, mesh);
  s.mass_scaling = 4.0;
  const Model m4 = build_model(s, mesh);
  ASSERT_EQ(m1.mass.size(), m4.mass.size());
  for (size_t i = 0; i < m1.mass.size(); ++i) EXPECT_DOUBLE_EQ(m4.mass[i], 4.0 * m1.mass[i]);
  EXPECT_DOUBLE_EQ(estimate_time_step(m4, 1.0).dt, 2.0 * estimate_time_step(m1, 1.0).dt);
  EXPECT_DOUBLE_EQ(m4.gravity[2], 0.25 * m1.gravity[2]);
  EXPECT_LT(static_error(s, 9810.0).average / 20e6, 1e-3);
}

}  // namespace
}  // namespace jetgroove::fdem
