// Contact in motion with a test-local explicit loop (the solver does not call contact yet):
// a tet sliding on a plane under tilted gravity (block on an incline) and a head-on impact of
// two tets. Elastic tets are St Venant-Kirchhoff, written here independently of fdem/.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "fdem/fracture/contact_potential.hpp"

namespace jetgroove::fdem {
namespace {

using Tet = std::array<double, 12>;

struct Body {  // one elastic tet
  Tet x0{}, x{}, v{};
  double rho = 2650.0, lambda = 0.0, mu = 0.0, volume = 0.0, dm_inv[3][3] = {};
  bool fixed = false;
  double node_mass() const { return rho * volume / 4.0; }
};

void invert3(const double a[3][3], double r[3][3], double& det) {
  det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
        a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
        a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[i][j] = (a[(j + 1) % 3][(i + 1) % 3] * a[(j + 2) % 3][(i + 2) % 3] -
                 a[(j + 1) % 3][(i + 2) % 3] * a[(j + 2) % 3][(i + 1) % 3]) / det;
}

Body make_body(const Tet& x, double young, double nu) {
  Body b;
  b.x0 = b.x = x;
  b.lambda = young * nu / ((1 + nu) * (1 - 2 * nu));
  b.mu = young / (2 * (1 + nu));
  double dm[3][3], det;
  for (int c = 0; c < 3; ++c)
    for (int d = 0; d < 3; ++d) dm[d][c] = x[3 * (c + 1) + d] - x[d];
  invert3(dm, b.dm_inv, det);
  b.volume = std::abs(det) / 6.0;
  return b;
}

// f[12] += elastic corner forces: H = -V P Dm^-T, P = F S, S = lambda tr(E) I + 2 mu E.
void elastic_forces(const Body& b, double f[12]) {
  double ds[3][3], F[3][3] = {}, E[3][3], S[3][3], P[3][3] = {};
  for (int c = 0; c < 3; ++c)
    for (int d = 0; d < 3; ++d) ds[d][c] = b.x[3 * (c + 1) + d] - b.x[d];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) F[i][j] += ds[i][k] * b.dm_inv[k][j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double c = 0.0;
      for (int k = 0; k < 3; ++k) c += F[k][i] * F[k][j];
      E[i][j] = 0.5 * (c - (i == j ? 1.0 : 0.0));
    }
  const double tr = E[0][0] + E[1][1] + E[2][2];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) S[i][j] = 2 * b.mu * E[i][j] + (i == j ? b.lambda * tr : 0.0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) P[i][j] += F[i][k] * S[k][j];
  for (int c = 0; c < 3; ++c)
    for (int d = 0; d < 3; ++d) {
      double h = 0.0;
      for (int k = 0; k < 3; ++k) h += P[d][k] * b.dm_inv[c][k];  // (P Dm^-T)[d][c]
      f[3 * (c + 1) + d] -= b.volume * h;
      f[d] += b.volume * h;
    }
}

// Strain energy V (mu E:E + lambda/2 tr(E)^2) [J].
double strain_energy(const Body& b) {
  double ds[3][3], F[3][3] = {}, E[3][3];
  for (int c = 0; c < 3; ++c)
    for (int d = 0; d < 3; ++d) ds[d][c] = b.x[3 * (c + 1) + d] - b.x[d];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) F[i][j] += ds[i][k] * b.dm_inv[k][j];
  double ee = 0.0, tr = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double c = 0.0;
      for (int k = 0; k < 3; ++k) c += F[k][i] * F[k][j];
      E[i][j] = 0.5 * (c - (i == j ? 1.0 : 0.0));
      ee += E[i][j] * E[i][j];
    }
  tr = E[0][0] + E[1][1] + E[2][2];
  return b.volume * (b.mu * ee + 0.5 * b.lambda * tr * tr);
}

Tet regular(double a, double z0, double up) {  // base at z0, apex at z0 + up * height
  const double r = a / std::sqrt(3.0), hgt = a * std::sqrt(2.0 / 3.0);
  Tet t{};
  for (int k = 0; k < 3; ++k) {
    t[3 * k] = r * std::cos(2 * M_PI * k / 3);
    t[3 * k + 1] = r * std::sin(2 * M_PI * k / 3);
    t[3 * k + 2] = z0;
  }
  t[11] = z0 + up * hgt;
  return t;
}

// One explicit step for two bodies in contact: v += a dt, x += v dt. Optional gravity and a
// viscous damping of the z velocity (normal to the plane) only.
struct Pair {
  Body a, b;
  ContactLaw law{};
  double ft[3] = {0, 0, 0};
  double g[3] = {0, 0, 0};
  double normal_damping = 0.0;  // [1/s]
  PairEval step(double dt) {
    double f[24] = {}, fc[24];
    const PairEval ev = contact_pair(a.x.data(), b.x.data(), a.v.data(), b.v.data(), dt, law, ft, fc);
    for (int i = 0; i < 24; ++i) f[i] = fc[i];
    elastic_forces(a, f);
    elastic_forces(b, f + 12);
    Body* bodies[2] = {&a, &b};
    for (int s = 0; s < 2; ++s) {
      Body& B = *bodies[s];
      if (B.fixed) continue;
      const double m = B.node_mass();
      for (int i = 0; i < 12; ++i) {
        const int d = i % 3;
        B.v[i] += (f[12 * s + i] / m + g[d]) * dt;
        if (d == 2) B.v[i] -= normal_damping * B.v[i] * dt;
      }
      for (int i = 0; i < 12; ++i) B.x[i] += B.v[i] * dt;
    }
    return ev;
  }
};

double mean_x(const Body& b, int d, bool vel) {
  double s = 0.0;
  for (int c = 0; c < 4; ++c) s += vel ? b.v[3 * c + d] : b.x[3 * c + d];
  return 0.25 * s;
}

// A tet on a large fixed one whose top face is z = 0; gravity tilted by theta about y, so the
// plane is an incline of angle theta. The tet starts at the static overlap (the force is linear
// in the overlap: found from one probe) so that it does not bounce.
Pair incline(double theta, double mu) {
  Pair p;
  p.b = make_body({-1, -1, 0.0, 2, -1, 0.0, -1, 2, 0.0, 0, 0, -1}, 1e10, 0.25);
  p.b.fixed = true;
  p.law = ContactLaw{1e9, 1e9, mu};
  const double probe = 1e-7;
  p.a = make_body(regular(0.1, -probe, 1.0), 1e10, 0.25);
  double f[24];
  const double n_probe = potential_contact(p.a.x.data(), p.b.x.data(), 1e9, f).force[2];
  const double weight_n = 4 * p.a.node_mass() * 9.81 * std::cos(theta);
  p.a = make_body(regular(0.1, -probe * weight_n / n_probe, 1.0), 1e10, 0.25);
  p.g[0] = 9.81 * std::sin(theta);
  p.g[2] = -9.81 * std::cos(theta);
  p.normal_damping = 2000.0;  // damps the normal (z) vibration only
  return p;
}

TEST(ContactDynamics, BlockSlidesDownAnInclineAtTheCoulombRate) {
  const double theta = 30.0 * M_PI / 180.0, mu = 0.3, dt = 1e-6;
  Pair p = incline(theta, mu);
  for (int s = 0; s < 5000; ++s) p.step(dt);  // let the start transient pass (5 ms)
  const double v1 = mean_x(p.a, 0, true);
  int slipping = 0;
  const int n = 20000;
  for (int s = 0; s < n; ++s) slipping += p.step(dt).slipping;
  const double v2 = mean_x(p.a, 0, true);
  const double a_ref = 9.81 * (std::sin(theta) - mu * std::cos(theta));
  EXPECT_EQ(slipping, n);
  std::printf("incline: a = %.6f m/s2, reference %.6f, relative error %.2e\n", (v2 - v1) / (n * dt),
              a_ref, (v2 - v1) / (n * dt) / a_ref - 1.0);
  // 2 %: the acceptance tolerance (residual vibration modulates N slightly).
  EXPECT_NEAR((v2 - v1) / (n * dt), a_ref, 0.02 * a_ref);
}

TEST(ContactDynamics, BlockStaysPutWhenTanThetaBelowMu) {
  const double theta = 15.0 * M_PI / 180.0, mu = 0.3, dt = 1e-6;  // tan(theta) = 0.27 < mu
  Pair p = incline(theta, mu);
  const double gx = p.g[0], x0 = mean_x(p.a, 0, false);
  const int ramp = 10000;  // 10 ms, ~5 tangential periods: quasi-static loading
  double drift = 0.0, kt = 0.0;
  int slips = 0;
  for (int s = 0; s < 25000; ++s) {
    p.g[0] = gx * std::min(1.0, (s + 1.0) / ramp);
    const PairEval ev = p.step(dt);
    slips += ev.slipping;
    kt = p.law.tangential_penalty * ev.area /
         (0.5 * (tet_edge_mean(p.a.x.data()) + tet_edge_mean(p.b.x.data())));
    drift = std::max(drift, std::abs(mean_x(p.a, 0, false) - x0));
  }
  EXPECT_EQ(slips, 0);
  // Bound: the elastic tangential displacement m g sin(theta) / k_t of the contact spring,
  // plus 20 % for the ramp overshoot and the block's own (much stiffer) shear.
  const double m = 4 * p.a.node_mass();
  const double bound = 1.2 * m * 9.81 * std::sin(theta) / kt;
  std::printf("stick: drift %.3e m, bound %.3e m\n", drift, bound);
  EXPECT_LT(drift, bound);
  EXPECT_LT(bound, 1e-6) << "the stick test must be meaningful (sub-micrometre drift)";
}

struct Impact {
  double momentum_change = 0.0;  // relative to the momentum scale [-]
  double ke0 = 0.0, ke1 = 0.0;   // kinetic energy before and after [J]
  double elastic1 = 0.0;         // strain energy left in the tets after [J]
  double damped = 0.0;           // sum of the contact damping work [J]
  bool separated = false;
};

// Head-on impact of two tets (masses 1:2), base faces meeting; tets 1000x stiffer than the
// contact. c: contact normal damping [Pa s/m].
Impact head_on(double c) {
  Pair p;
  const double gap = 1e-4, v0 = 1.0;
  p.a = make_body(regular(0.1, -gap, -1.0), 1e11, 0.25);  // apex down, base on top
  p.b = make_body(regular(0.1, gap, 1.0), 1e11, 0.25);    // base at the bottom
  for (int k = 0; k < 4; ++k) {
    p.a.v[3 * k + 2] = v0;
    p.b.v[3 * k + 2] = -0.5 * v0;
  }
  p.b.rho = 2.0 * p.a.rho;  // unequal masses: a non-trivial momentum balance
  p.law = ContactLaw{1e8, 1e8, 0.0, c};
  const auto momentum = [&]() {
    return 4 * (p.a.node_mass() * mean_x(p.a, 2, true) + p.b.node_mass() * mean_x(p.b, 2, true));
  };
  const auto kinetic = [&]() {
    double e = 0.0;
    for (int i = 0; i < 12; ++i)
      e += 0.5 * (p.a.node_mass() * p.a.v[i] * p.a.v[i] + p.b.node_mass() * p.b.v[i] * p.b.v[i]);
    return e;
  };
  Impact r;
  const double p0 = momentum();
  r.ke0 = kinetic();
  bool touched = false;
  for (int s = 0; s < 200000 && !r.separated; ++s) {
    const PairEval ev = p.step(2e-7);
    r.damped += ev.damping_dissipated;
    touched = touched || ev.touching;
    r.separated = touched && !ev.touching && mean_x(p.b, 2, true) > mean_x(p.a, 2, true);
  }
  r.momentum_change = std::abs(momentum() - p0) / (4 * (p.a.node_mass() + p.b.node_mass()) * v0);
  r.ke1 = kinetic();
  r.elastic1 = strain_energy(p.a) + strain_energy(p.b);
  return r;
}

TEST(ContactDynamics, HeadOnImpactConservesMomentumAndRecoversEnergy) {
  const Impact r = head_on(0.0);
  ASSERT_TRUE(r.separated);
  std::printf("impact: momentum change %.2e of the scale, kinetic energy after/before %.5f\n",
              r.momentum_change, r.ke1 / r.ke0);
  EXPECT_LT(r.momentum_change, 1e-10);
  // The tets are 1000x stiffer than the contact, so little energy stays in their vibration.
  EXPECT_NEAR(r.ke1, r.ke0, 0.03 * r.ke0);
}

TEST(ContactDynamics, DampedImpactLosesWhatTheDampingDissipated) {
  // About 10 % of critical damping of the contact spring (k ~ 4e7 N/m, reduced mass 0.2 kg).
  const Impact r = head_on(1.4e5);
  ASSERT_TRUE(r.separated);
  const double lost = r.ke0 - r.ke1 - r.elastic1;
  std::printf("damped impact: energy lost %.6e J, damping work %.6e J (%.2f %% of KE)\n", lost,
              r.damped, 100.0 * r.damped / r.ke0);
  EXPECT_LT(r.momentum_change, 1e-10);
  EXPECT_GT(r.damped, 0.05 * r.ke0) << "the damping must matter for the test to mean anything";
  // 1 %: the acceptance tolerance; the remainder is the O(dt) inconsistency of evaluating the
  // damper power with the half-step velocity.
  EXPECT_NEAR(lost, r.damped, 0.01 * r.damped);
}

}  // namespace
}  // namespace jetgroove::fdem
