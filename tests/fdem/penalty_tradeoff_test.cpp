// The joint-penalty trade-off (docs/fdem.md, "Penalty defaults"): the fully jointed elastic
// block of ElasticBlock.* (quarter block 6a, h_fine = a/4, p0 (1 - r^2/a^2) on top) at
// p / E = 10, 30, 100 against its continuum twin on the same mesh: centre deflection error and
// dt. A study, not in the suite (~10 s CPU): run with --gtest_also_run_disabled_tests.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "fdem/model_builder.hpp"
#include "fdem/run_model.hpp"

namespace jetgroove::fdem {
namespace {

constexpr double kE = 50e9, kNu = 0.25, kP0 = 20e6, kA = 1e-3, kLen = 6e-3;

double load(double r) { return r < kA ? kP0 * (1.0 - r * r / (kA * kA)) : 0.0; }

// Finite-depth reference: half-space deflection minus the Boussinesq displacement at the base.
double reference() {
  double w_base = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double r = (i + 0.5) * kA / 2000, R = std::hypot(r, kLen);
    w_base += load(r) * 2.0 * M_PI * r * kA / 2000 * (1.0 + kNu) / (2.0 * M_PI * kE * R) *
              (2.0 * (1.0 - kNu) + kLen * kLen / (R * R));
  }
  return (4.0 / 3.0) * (1 - kNu * kNu) * kP0 * kA / kE - w_base;
}

FdemSettings block(bool jointed, double p_factor) {
  FdemSettings s;
  s.mesh.box.domain = {{0, 0, -kLen}, {kLen, kLen, 0}};
  s.mesh.box.refined = {{0, 0, -1.5 * kA}, {1.5 * kA, 1.5 * kA, 0}};
  s.mesh.box.h_fine = kA / 4.0;
  s.mesh.box.h_coarse = 2.0 * kA;
  s.mesh.box.transition = 2.0 * kA;
  s.material = {2600.0, kE, kNu, 0.0};
  s.jointed = jointed;
  s.joints = {1e12, 2e12, 0.5, 1e6, 1e6, p_factor, p_factor};  // unbreakable
  s.end_time = 1e-12;
  s.solver.safety_factor = 2.0;
  s.solver.audit_interval = 200;
  s.solver.audit_tolerance = 0.05;
  s.solver.parallel_min = 1 << 28;
  s.equilibrium = {true, 0.0, 1e-7, 1.0, 0.0};
  s.loads.gravity = {0, 0, 0};
  s.loads.constraints = {{"xmin", "x"}, {"ymin", "y"}, {"zmin", "xyz"}};
  s.loads.jet = true;
  return s;
}

struct Point {
  double w = 0.0, dt = 0.0;  // [m], [s]
  std::string limiting;
};

Point run(const FdemSettings& s) {
  const TetMesh mesh = make_mesh(s.mesh);
  PressureField field = [](const double* xyz, std::size_t n, double, double* p) {
    for (std::size_t i = 0; i < n; ++i) p[i] = load(std::hypot(xyz[3 * i], xyz[3 * i + 1]));
  };
  Point pt;
  run_model(s, build_model(s, mesh, field), {}, [&](const Simulation& sim) {
    pt.w = axis_surface_deflection(sim);
    pt.dt = sim.dt();
    pt.limiting = sim.time_step().limiting;
  });
  return pt;
}

// Expectations from the series-layer estimate (docs/fdem.md): the joints' extra deflection
// falls as 1/p (ratio 10 between p = 10 E and 100 E, within a factor 1.5 for the changing share
// of the continuum error) and the joint-limited dt scales as sqrt(1/p) (exact by the formula, the
// same joint limiting).
TEST(PenaltyTradeOff, DISABLED_DeflectionErrorAndTimeStepAgainstPenalty) {
  const double ref = reference();
  const Point c = run(block(false, 10.0));
  std::printf("continuum: w = %.4e m, error %+.2f %% of the depth-corrected %.4e m, dt %.3e s (%s)\n",
              c.w, 100 * (c.w / ref - 1), ref, c.dt, c.limiting.c_str());
  double extra[3], dt[3];
  const double factors[3] = {10.0, 30.0, 100.0};
  for (int k = 0; k < 3; ++k) {
    const Point j = run(block(true, factors[k]));
    extra[k] = j.w / c.w - 1.0;
    dt[k] = j.dt;
    std::printf("p = %3.0f E: w = %.4e m, error %+.2f %% (vs continuum %+.2f %%), dt %.3e s = "
                "%.3f x continuum (%s)\n", factors[k], j.w, 100 * (j.w / ref - 1),
                100 * extra[k], j.dt, j.dt / c.dt, j.limiting.c_str());
  }
  EXPECT_NEAR(extra[0] / extra[2], 10.0, 5.0);
  // p = 10 E is still element-mass limited on this mesh; 30 E and 100 E are joint limited
  EXPECT_NEAR(dt[2] / dt[1], std::sqrt(0.3), 1e-6);
}

}  // namespace
}  // namespace jetgroove::fdem
