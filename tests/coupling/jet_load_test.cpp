// JetLoad: exact bilinear reproduction, r/s limits, time factor, jet path, batched == scalar.
#include "coupling/table/jet_load.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/error.hpp"

namespace jetgroove::coupling {
namespace {

// f(r, s) = a + b r + c s + d r s is reproduced exactly by bilinear interpolation on any grid.
double bilinear_f(double r, double s) { return 3e6 - 2e8 * r + 5e8 * s + 4e10 * r * s; }

// Non-uniform grids exercise the binary-search lookup, uniform ones the direct index.
BoundaryTable bilinear_table(bool uniform = false) {
  BoundaryTable t;
  t.r = {0.0, 0.2e-3, 0.5e-3, 0.6e-3, 1.1e-3, 2.0e-3, 3.5e-3};
  t.s = {1e-3, 2.5e-3, 3e-3, 6e-3, 10e-3};
  if (uniform) {
    t.r.clear();
    t.s.clear();
    for (int j = 0; j <= 70; ++j) t.r.push_back(3.5e-3 * j / 70);
    for (int i = 0; i <= 9; ++i) t.s.push_back(1e-3 + 1e-3 * i);
  }
  for (double s : t.s)
    for (double r : t.r) t.dp.push_back(bilinear_f(r, s));
  t.back_pressure = 20e6;
  t.nozzle_height = 3e-3;
  t.nozzle_diameter = 1e-3;
  return t;
}

// A quadratic row p0 (1 - (r/a)^2) on a fine r grid at two standoffs.
BoundaryTable quadratic_table(double p0, double a, double tail_n) {
  BoundaryTable t;
  for (int j = 0; j <= 400; ++j) t.r.push_back(a * 1.25 * j / 400.0);
  t.s = {2e-3, 5e-3};
  for (std::size_t i = 0; i < t.s.size(); ++i)
    for (double r : t.r) t.dp.push_back(r < a ? p0 * (1 - (r / a) * (r / a)) : 0.0);
  t.back_pressure = 20e6;
  t.nozzle_height = 3e-3;
  t.tail_exponent = tail_n;
  return t;
}

TEST(JetLoad, ReproducesBilinearFunctionExactly) {
  for (bool uniform : {false, true}) {
    const BoundaryTable t = bilinear_table(uniform);
    const JetLoad load = JetLoad::from_table(t);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> ur(0.0, 3.5e-3), us(1e-3, 10e-3);
    double worst = 0;
    for (int k = 0; k < 5000; ++k) {
      const double r = ur(rng), s = us(rng);
      worst = std::max(worst, std::abs(load.increment(r, s) - bilinear_f(r, s)) / 3e6);
    }
    // Tolerance: rounding of a handful of flops on values ~1e6 (relative 1e-12 is ~1e4 ulp).
    EXPECT_LE(worst, 1e-12) << uniform;
    // Grid nodes themselves are returned exactly.
    for (std::size_t i = 0; i < t.s.size(); ++i)
      for (std::size_t j = 0; j < t.r.size(); ++j)
        ASSERT_EQ(load.increment(t.r[j], t.s[i]), t.dp[i * t.r.size() + j]) << uniform;
  }
}

TEST(JetLoad, ZeroIncrementBeyondRadialTable) {
  const JetLoad load = JetLoad::from_table(bilinear_table());
  EXPECT_EQ(load.increment(3.5e-3 + 1e-9, 3e-3), 0.0);
  EXPECT_EQ(load.increment(1.0, 5e-3), 0.0);
  EXPECT_NE(load.increment(3.5e-3, 3e-3), 0.0);  // the last node still belongs to the table
}

TEST(JetLoad, StandoffBelowTableHoldsFirstRow) {
  const JetLoad load = JetLoad::from_table(bilinear_table());
  for (double r : {0.0, 0.3e-3, 2.7e-3})
    EXPECT_DOUBLE_EQ(load.increment(r, 0.2e-3), bilinear_f(r, 1e-3));
  EXPECT_DOUBLE_EQ(load.increment(0.3e-3, -4e-3), bilinear_f(0.3e-3, 1e-3));
}

TEST(JetLoad, StandoffBeyondTableDecaysSelfSimilarly) {
  const double p0 = 200e6, a = 0.8e-3, n = 2.0;
  const JetLoad load = JetLoad::from_table(quadratic_table(p0, a, n));
  // Peak follows (s_max / s)^n exactly.
  EXPECT_DOUBLE_EQ(load.increment(0.0, 10e-3), p0 * std::pow(0.5, n));
  // Width grows as s^(n/2): the edge of the quadratic moves from a to 2a at s = 2 s_max.
  // Interpolation error of the linear pieces: h^2/8 |p''| = 2.4e-6 p0 for h = 1.25 a / 400.
  EXPECT_NEAR(load.increment(a, 10e-3), 0.25 * p0 * 0.75, 3e-6 * p0);
  EXPECT_GT(load.increment(1.9 * a, 10e-3), 0.0);
  EXPECT_EQ(load.increment(2.01 * a, 10e-3), 0.0);
  // Force integral conserved: analytic pi p0 a^2 / 2 at both; trapezoid on 4000 panels
  // resolves the quadratic to ~1e-6 relative, the table's linear pieces to ~1e-5.
  auto force = [&](double s) {
    double f = 0;
    const int m = 4000;
    const double rmax = 1.3 * a * std::max(1.0, s / 5e-3), h = rmax / m;
    for (int k = 0; k < m; ++k) {
      const double r0 = k * h, r1 = r0 + h;
      f += 0.5 * h * (load.increment(r0, s) * r0 + load.increment(r1, s) * r1) * 2 * M_PI;
    }
    return f;
  };
  const double f_ref = M_PI * p0 * a * a / 2;
  EXPECT_NEAR(force(5e-3), f_ref, 1e-4 * f_ref);
  EXPECT_NEAR(force(10e-3), f_ref, 1e-4 * f_ref);
  EXPECT_NEAR(force(25e-3), f_ref, 1e-4 * f_ref);
}

TEST(JetLoad, RampLinearSmoothstepStartStop) {
  // t - t_start loses ~1e-3 / 1e-4 = 10x relative precision: allow 1e-13 in the factor.
  constexpr double kTimeRound = 1e-13;
  BoundaryTable t = bilinear_table();
  t.time.t_start = 1e-3;
  t.time.t_ramp = 1e-4;
  t.time.t_stop = 5e-3;
  const JetLoad lin = JetLoad::from_table(t);
  EXPECT_EQ(lin.ramp(0.0), 0.0);
  EXPECT_NEAR(lin.ramp(1e-3 + 0.5e-4), 0.5, kTimeRound);
  EXPECT_EQ(lin.ramp(2e-3), 1.0);
  EXPECT_NEAR(lin.ramp(5e-3 + 0.25e-4), 0.75, kTimeRound);  // falls over t_ramp after t_stop
  EXPECT_EQ(lin.ramp(6e-3), 0.0);
  t.time.shape = RampShape::Smoothstep;
  const JetLoad sm = JetLoad::from_table(t);
  EXPECT_NEAR(sm.ramp(1e-3 + 0.25e-4), 0.25 * 0.25 * (3 - 0.5), kTimeRound);  // 3u^2 - 2u^3
  EXPECT_NEAR(sm.ramp(1e-3 + 0.5e-4), 0.5, kTimeRound);
}

TEST(JetLoad, WaterHammerSpikeAtFirstImpact) {
  BoundaryTable t = bilinear_table();
  t.time.t_ramp = 1e-4;
  t.time.spike_factor = 4.5;
  t.time.spike_duration = 2e-6;
  const JetLoad load = JetLoad::from_table(t);
  EXPECT_DOUBLE_EQ(load.ramp(0.0), 4.5);
  EXPECT_DOUBLE_EQ(load.ramp(1e-6), 2.25);
  EXPECT_DOUBLE_EQ(load.ramp(5e-5), 0.5);  // spike over, back on the ramp
  EXPECT_EQ(load.ramp(-1e-9), 0.0);
}

TEST(JetLoad, LineAndArcPaths) {
  BoundaryTable t = bilinear_table();
  t.time.t_start = 1e-3;
  t.path.kind = PathKind::Line;
  t.path.x0 = -2e-3;
  t.path.y0 = 1e-3;
  t.path.vx = 0.157;
  const JetLoad line = JetLoad::from_table(t);
  EXPECT_DOUBLE_EQ(line.axis(0.0)[0], -2e-3);  // before the jet starts it waits at x0
  EXPECT_DOUBLE_EQ(line.axis(1e-3 + 0.01)[0], -2e-3 + 0.157 * 0.01);
  EXPECT_DOUBLE_EQ(line.axis(1e-3 + 0.01)[1], 1e-3);

  t.path = JetPath{};
  t.path.kind = PathKind::Arc;
  t.path.centre_x = 0.0;
  t.path.centre_y = -0.075;
  t.path.radius = 0.075;
  t.path.omega = 2 * M_PI * 20 / 60;  // 20 RPM
  t.path.phase0 = M_PI / 2;
  const JetLoad arc = JetLoad::from_table(t);
  const auto a0 = arc.axis(1e-3);
  EXPECT_NEAR(a0[0], 0.0, 1e-15);
  EXPECT_NEAR(a0[1], 0.0, 1e-15);
  const double dt = 0.05;
  const auto a1 = arc.axis(1e-3 + dt);
  EXPECT_NEAR(std::hypot(a1[0], a1[1] + 0.075), 0.075, 1e-15);
  // Chord after dt: 2 R sin(omega dt / 2); speed omega R = 157 mm/s.
  EXPECT_NEAR(std::hypot(a1[0] - a0[0], a1[1] - a0[1]), 2 * 0.075 * std::sin(t.path.omega * dt / 2),
              1e-15);
  EXPECT_LT(a1[0], 0.0);  // counter-clockwise from the top of the circle moves towards -x
}

TEST(JetLoad, PressureIsBackPressurePlusRampedIncrement) {
  BoundaryTable t = bilinear_table();
  t.path.x0 = 1e-3;
  t.path.y0 = -0.5e-3;
  const JetLoad load = JetLoad::from_table(t);
  const double z = -1.5e-3;  // 1.5 mm deep in the crater: s = 4.5 mm
  const double r = std::hypot(1e-3 - 1.3e-3, -0.5e-3 - 0.1e-3);
  EXPECT_DOUBLE_EQ(load.pressure(1.3e-3, 0.1e-3, z, 1.0), 20e6 + bilinear_f(r, 4.5e-3));
  EXPECT_DOUBLE_EQ(load.pressure(1.3e-3, 0.1e-3, z, 0.5e-4), 20e6 + 0.5 * bilinear_f(r, 4.5e-3));
  EXPECT_EQ(load.pressure(0.1, 0.1, 0.0, 1.0), 20e6);  // far from the jet: Pb only
}

TEST(JetLoad, BatchEqualsScalarExactly) {
  BoundaryTable t = quadratic_table(210e6, 0.9e-3, 2.0);
  t.path.kind = PathKind::Arc;
  t.path.centre_y = -0.075;
  t.path.radius = 0.075;
  t.path.omega = 2.1;
  t.path.phase0 = M_PI / 2;
  t.time.shape = RampShape::Smoothstep;
  const JetLoad load = JetLoad::from_table(t);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uxy(-2e-3, 2e-3), uz(-8e-3, 0.5e-3);
  const std::size_t n = 2000;
  std::vector<double> xyz(3 * n), p(n);
  for (double& v : xyz) v = uxy(rng);
  for (std::size_t k = 0; k < n; ++k) xyz[3 * k + 2] = uz(rng);
  for (double time : {0.0, 3e-5, 2e-4, 0.01}) {
    load.pressure_batch(xyz.data(), n, time, p.data());
    for (std::size_t k = 0; k < n; ++k)
      ASSERT_EQ(p[k], load.pressure(xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2], time)) << k;
  }
}

TEST(JetLoad, FromTableRejectsInvalidTable) {
  BoundaryTable t = bilinear_table();
  t.dp.pop_back();
  EXPECT_THROW(JetLoad::from_table(t), common::IoError);
}

}  // namespace
}  // namespace jetgroove::coupling
