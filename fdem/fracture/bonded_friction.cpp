// Coulomb friction across a paired broken joint (see bonded_friction.hpp).
#include "fdem/fracture/bonded_friction.hpp"

#include <algorithm>
#include <cmath>

namespace jetgroove::fdem {

namespace {

// Barycentric coordinates of the joint's integration points (joint_element.hpp).
constexpr double kBary[3][3] = {{2.0 / 3.0, 1.0 / 6.0, 1.0 / 6.0},
                                {1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0},
                                {1.0 / 6.0, 1.0 / 6.0, 2.0 / 3.0}};

struct Gap {
  double n[3];       // unit normal of the mid-surface, A to B [-]
  double area;       // mid-surface area [m2]
  double dn[3];      // normal opening per point [m]
  double s[3][3];    // slip vector per point [m]
};

Gap joint_gap(const double x[18]) {
  Gap g;
  double m[3][3], d[3][3];
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      m[i][k] = 0.5 * (x[3 * i + k] + x[9 + 3 * i + k]);
      d[i][k] = x[9 + 3 * i + k] - x[3 * i + k];
    }
  const double e1[3] = {m[1][0] - m[0][0], m[1][1] - m[0][1], m[1][2] - m[0][2]};
  const double e2[3] = {m[2][0] - m[0][0], m[2][1] - m[0][1], m[2][2] - m[0][2]};
  const double c[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                       e1[0] * e2[1] - e1[1] * e2[0]};
  const double a2 = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  const double inv = a2 > 0.0 ? 1.0 / a2 : 0.0;
  for (int k = 0; k < 3; ++k) g.n[k] = c[k] * inv;
  g.area = 0.5 * a2;
  for (int p = 0; p < 3; ++p) {
    double q[3];
    for (int k = 0; k < 3; ++k) q[k] = kBary[p][0] * d[0][k] + kBary[p][1] * d[1][k] + kBary[p][2] * d[2][k];
    g.dn[p] = q[0] * g.n[0] + q[1] * g.n[1] + q[2] * g.n[2];
    for (int k = 0; k < 3; ++k) g.s[p][k] = q[k] - g.dn[p] * g.n[k];
  }
  return g;
}

}  // namespace

void bonded_slip(const double x[18], double s[9]) {
  const Gap g = joint_gap(x);
  for (int p = 0; p < 3; ++p)
    for (int k = 0; k < 3; ++k) s[3 * p + k] = g.s[p][k];
}

bool bonded_open(const double x[18]) {
  const Gap g = joint_gap(x);
  return g.dn[0] > 0.0 && g.dn[1] > 0.0 && g.dn[2] > 0.0;
}

BondedEval bonded_friction(const double x[18], const BondedFace& b, double anchor[9],
                           double f[18]) {
  const Gap g = joint_gap(x);
  const double wa = g.area / 3.0;
  std::fill_n(f, 18, 0.0);
  BondedEval ev;
  ev.open = true;
  for (int p = 0; p < 3; ++p) {
    double* a = anchor + 3 * p;
    ev.open = ev.open && g.dn[p] > 0.0;
    const double sigma = b.kn * std::max(-g.dn[p], 0.0);  // compression [Pa]
    if (!(sigma > 0.0)) {
      for (int k = 0; k < 3; ++k) a[k] = g.s[p][k];
      continue;
    }
    ev.touching = true;
    ev.normal_force += wa * sigma;
    // The anchor lives in the tangent plane of the current frame: drop its normal part.
    const double an = a[0] * g.n[0] + a[1] * g.n[1] + a[2] * g.n[2];
    double t[3];  // traction on face B [Pa]
    for (int k = 0; k < 3; ++k) t[k] = -b.kt * (g.s[p][k] - (a[k] - an * g.n[k]));
    const double mag = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    const double cap = b.mu * sigma;
    if (mag > cap) {
      ev.slipping = true;
      const double r = cap / mag;
      for (int k = 0; k < 3; ++k) t[k] *= r;
      ev.dissipated += b.kt > 0.0 ? wa * cap * (mag - cap) / b.kt : 0.0;
    }
    for (int k = 0; k < 3; ++k) a[k] = b.kt > 0.0 ? g.s[p][k] + t[k] / b.kt : g.s[p][k];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) {
        f[9 + 3 * i + k] += kBary[p][i] * wa * t[k];
        f[3 * i + k] -= kBary[p][i] * wa * t[k];
      }
  }
  return ev;
}

}  // namespace jetgroove::fdem
