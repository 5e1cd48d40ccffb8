// Distributed-potential contact of two tets: momentum balance, zero force apart, normal force
// for a face-face overlap growing with overlap, agreement with a direct volume quadrature of
// p * integral (grad phi_a - grad phi_b) dV, and Coulomb stick/slip.
#include "fdem/fracture/contact_potential.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace jetgroove::fdem {
namespace {

using Tet = std::array<double, 12>;

// Regular tet of edge a, base face horizontal at height z0 (centred at x = y = 0), apex up.
Tet regular_up(double a, double z0, double dx = 0.0, double dy = 0.0) {
  const double r = a / std::sqrt(3.0), hgt = a * std::sqrt(2.0 / 3.0);
  Tet t{};
  for (int k = 0; k < 3; ++k) {
    const double ang = 2.0 * M_PI * k / 3.0;
    t[3 * k] = dx + r * std::cos(ang);
    t[3 * k + 1] = dy + r * std::sin(ang);
    t[3 * k + 2] = z0;
  }
  t[9] = dx;
  t[10] = dy;
  t[11] = z0 + hgt;
  return t;
}

// Large target whose top face is the plane z = 0 (body below).
Tet big_target(double size) {
  return {-size, -size, 0.0, 2 * size, -size, 0.0, -size, 2 * size, 0.0, 0.0, 0.0, -size};
}

double norm3(const double* v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

void check_balance(const Tet& a, const Tet& b, const double f[24]) {
  double sum[3] = {0, 0, 0}, mom[3] = {0, 0, 0}, fmax = 0.0;
  for (int n = 0; n < 8; ++n) {
    const double* x = n < 4 ? &a[3 * n] : &b[3 * (n - 4)];
    const double* g = &f[3 * n];
    for (int k = 0; k < 3; ++k) sum[k] += g[k];
    mom[0] += x[1] * g[2] - x[2] * g[1];
    mom[1] += x[2] * g[0] - x[0] * g[2];
    mom[2] += x[0] * g[1] - x[1] * g[0];
    fmax = std::max(fmax, norm3(g));
  }
  ASSERT_GT(fmax, 0.0);
  // Each traction sample is applied with +/- sign at one point through shape functions that
  // sum to one and reproduce position: only round-off remains.
  EXPECT_LT(norm3(sum), 1e-12 * fmax);
  EXPECT_LT(norm3(mom), 1e-12 * fmax * 3.0);
}

TEST(PotentialContact, EqualAndOppositeForRandomOverlaps) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  int touching = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Tet a, b;
    for (double& v : a) v = u(rng);
    for (double& v : b) v = u(rng) + 0.15;
    double f[24];
    const PotentialContact pc = potential_contact(a.data(), b.data(), 1e9, f);
    if (!pc.touching) continue;
    ++touching;
    check_balance(a, b, f);
  }
  EXPECT_GT(touching, 50);
}

TEST(PotentialContact, ZeroWhenApart) {
  const Tet b = big_target(1.0);
  const Tet a = regular_up(0.1, 1e-6);  // just above the target's face
  double f[24];
  std::fill(f, f + 24, 7.0);
  const PotentialContact pc = potential_contact(a.data(), b.data(), 1e9, f);
  EXPECT_FALSE(pc.touching);
  for (double v : f) EXPECT_EQ(v, 0.0);
}

TEST(PotentialContact, FaceFaceOverlapIsNormalAndGrowsWithOverlap) {
  const Tet b = big_target(1.0);
  double last = 0.0;
  for (double delta : {1e-4, 3e-4, 1e-3, 3e-3}) {
    const Tet a = regular_up(0.1, -delta, 0.05, 0.07);
    double f[24];
    const PotentialContact pc = potential_contact(a.data(), b.data(), 1e9, f);
    ASSERT_TRUE(pc.touching);
    check_balance(a, b, f);
    const double fn = pc.force[2];
    // Tangential parts cancel by the three-fold symmetry of the contactor: round-off only.
    EXPECT_LT(std::hypot(pc.force[0], pc.force[1]), 1e-12 * fn) << delta;
    EXPECT_GT(fn, last) << "normal force must grow with the overlap";
    last = fn;
  }
}

// At a joint failure the two faces coincide: contact must start from zero force (continuous
// hand-over) and grow linearly with the overlap (penalty regime) for small overlaps.
TEST(PotentialContact, CoincidentFacesGiveZeroForceThenLinearGrowth) {
  const Tet below = {0.0, 0.0, 0.0, 0.1, 0.0, 0.0, 0.0, 0.1, 0.0, 0.02, 0.03, -0.08};
  Tet above = {0.0, 0.0, 0.0, 0.1, 0.0, 0.0, 0.0, 0.1, 0.0, 0.03, 0.02, 0.09};
  const double p = 1e10, area = 0.5 * 0.1 * 0.1;
  double f[24];
  const PotentialContact pc0 = potential_contact(above.data(), below.data(), p, f);
  EXPECT_LT(norm3(pc0.force), 1e-12 * p * area);
  double per_delta[2];
  for (int i = 0; i < 2; ++i) {
    const double delta = (i + 1) * 1e-7;
    Tet a = above;
    for (int c = 0; c < 4; ++c) a[3 * c + 2] -= delta;
    const PotentialContact pc = potential_contact(a.data(), below.data(), p, f);
    per_delta[i] = pc.force[2] / delta;
  }
  EXPECT_GT(per_delta[0], 0.0);
  // Departure from linearity is O(delta / h) = O(1e-5).
  EXPECT_NEAR(per_delta[1], per_delta[0], 1e-4 * per_delta[0]);
}

// Direct midpoint quadrature of p * integral over the overlap of (grad phi_a - grad phi_b).
struct BaryMap {
  double o[3], m[3][3];
  explicit BaryMap(const Tet& x) {
    double e[3][3];
    for (int c = 0; c < 3; ++c)
      for (int d = 0; d < 3; ++d) e[d][c] = x[3 * (c + 1) + d] - x[d];
    const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
                       e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                       e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        m[r][c] = (e[(c + 1) % 3][(r + 1) % 3] * e[(c + 2) % 3][(r + 2) % 3] -
                   e[(c + 1) % 3][(r + 2) % 3] * e[(c + 2) % 3][(r + 1) % 3]) / det;
    for (int d = 0; d < 3; ++d) o[d] = x[d];
  }
  // Barycentrics at p; grad of lambda_k is row k-1 of m (row sum for k = 0).
  void at(const double p[3], double l[4]) const {
    for (int r = 0; r < 3; ++r)
      l[r + 1] = m[r][0] * (p[0] - o[0]) + m[r][1] * (p[1] - o[1]) + m[r][2] * (p[2] - o[2]);
    l[0] = 1.0 - l[1] - l[2] - l[3];
  }
  void grad_phi(const double l[4], double g[3]) const {  // phi = 4 min lambda
    const int k = static_cast<int>(std::min_element(l, l + 4) - l);
    for (int d = 0; d < 3; ++d)
      g[d] = 4.0 * (k == 0 ? -(m[0][d] + m[1][d] + m[2][d]) : m[k - 1][d]);
  }
};

TEST(PotentialContact, MatchesDirectVolumeQuadrature) {
  const Tet a = {0.0, 0.0, 0.0, 1.0, 0.1, 0.0, 0.2, 0.9, 0.1, 0.3, 0.2, 0.8};
  const Tet b = {0.35, 0.3, 0.15, 1.3, 0.5, 0.4, 0.5, 1.2, 0.2, 0.6, 0.4, 1.1};
  double f[24];
  const double p = 1.0;
  const PotentialContact pc = potential_contact(a.data(), b.data(), p, f);
  ASSERT_TRUE(pc.touching);
  const BaryMap ma(a), mb(b);
  const int n = 160;
  double ref[3] = {0, 0, 0};
  const double h = 1.3 / n, dv = h * h * h;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const double q[3] = {(i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h};
        double la[4], lb[4];
        ma.at(q, la);
        mb.at(q, lb);
        if (*std::min_element(la, la + 4) < 0 || *std::min_element(lb, lb + 4) < 0) continue;
        double ga[3], gb[3];
        ma.grad_phi(la, ga);
        mb.grad_phi(lb, gb);
        for (int d = 0; d < 3; ++d) ref[d] += p * (ga[d] - gb[d]) * dv;
      }
  // The midpoint grid misplaces the discontinuities of a piecewise-constant field by up to
  // half a cell: an O(h) error. Measured differences for this pair: 1.2e-2 (n = 80), 2.6e-4
  // (160), 6.5e-4 (320), 8.9e-5 (640), so 1e-2 at n = 160 bounds the grid error, not the
  // kernel (which is exact up to round-off).
  const double mag = norm3(ref);
  ASSERT_GT(mag, 0.0);
  double diff[3];
  for (int d = 0; d < 3; ++d) diff[d] = pc.force[d] - ref[d];
  EXPECT_LT(norm3(diff), 1e-2 * mag) << pc.force[0] << " " << pc.force[1] << " " << pc.force[2]
                                     << " vs " << ref[0] << " " << ref[1] << " " << ref[2];
}

// A small tet pressed into a large fixed one, driven tangentially at constant speed: the
// friction force grows as k_t * u while sticking and saturates at mu N.
TEST(Friction, StickThenSlipAtMuN) {
  // p_t chosen so that the Coulomb limit is reached after a few hundred steps.
  const ContactLaw law{1e9, 1e11, 0.6};
  const Tet b = big_target(1.0);
  const Tet a = regular_up(0.1, -1e-3);
  Tet va{}, vb{};
  for (int c = 0; c < 4; ++c) va[3 * c] = 1.0;  // contactor moves along +x at 1 m/s
  const double dt = 1e-6;
  double ft[3] = {0, 0, 0}, f[24];
  Tet x = a;
  double kt = 0.0, n_force = 0.0;
  bool slipped = false;
  int stick_steps = 0;
  for (int s = 1; s <= 4000; ++s) {
    for (int c = 0; c < 4; ++c) x[3 * c] = a[3 * c] + s * dt;
    const PairEval ev = contact_pair(x.data(), b.data(), va.data(), vb.data(), dt, law, ft, f);
    ASSERT_TRUE(ev.touching);
    n_force = ev.normal_force;
    const double h = 0.5 * (tet_edge_mean(x.data()) + tet_edge_mean(b.data()));
    kt = law.tangential_penalty * ev.area / h;
    EXPECT_LT(ft[0], 0.0);  // opposes the motion
    if (!ev.slipping && !slipped) {
      ++stick_steps;
      EXPECT_NEAR(-ft[0], kt * s * dt, 1e-9 * kt * s * dt);  // exact elastic stick
    } else {
      slipped = true;
      // Slip at mu N: the cap is applied exactly, so only round-off remains (brief: 1 %).
      EXPECT_NEAR(ev.tangential_force, law.friction * n_force, 1e-10 * n_force);
    }
  }
  EXPECT_TRUE(slipped);
  EXPECT_GT(stick_steps, 10);
  // Reversing the drive unloads elastically: the pair sticks again.
  for (int c = 0; c < 4; ++c) va[3 * c] = -1.0;
  const double before = ft[0];
  const PairEval ev = contact_pair(x.data(), b.data(), va.data(), vb.data(), dt, law, ft, f);
  EXPECT_FALSE(ev.slipping);
  EXPECT_NEAR(ft[0] - before, kt * dt, 1e-6 * kt * dt);
}

TEST(Friction, HistoryResetWhenApart) {
  const ContactLaw law{1e9, 1e9, 0.6};
  const Tet b = big_target(1.0);
  const Tet a = regular_up(0.1, 1e-3);
  Tet v{};
  double ft[3] = {5, 0, 0}, f[24];
  const PairEval ev = contact_pair(a.data(), b.data(), v.data(), v.data(), 1e-8, law, ft, f);
  EXPECT_FALSE(ev.touching);
  EXPECT_EQ(ft[0], 0.0);
}

}  // namespace
}  // namespace jetgroove::fdem
