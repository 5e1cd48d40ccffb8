// The 6-node FDEM joint element: cohesive forces between two tetrahedron faces, evaluated at
// kJointPoints points in the frame of the current mid-surface (law: joint_law.hpp, docs:
// docs/fdem.md "Joint law"). Inline: the solver calls it for every joint at every step.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "fdem/joints/joint_law.hpp"

namespace jetgroove::fdem {

constexpr int kJointPoints = 3;  // integration points per joint face (>= 3 required)

// Penalty defaults, as multiples of the Young's modulus of the adjacent tetrahedra: each
// interface adds a compliance ~E/p of one element layer, and the stable step shrinks by
// ~sqrt(E/p) (0.32 at p = 10 E). See docs/fdem.md "Joint law".
constexpr double kDefaultNormalPenaltyFactor = 10.0;      // p_n / E [-]
constexpr double kDefaultTangentialPenaltyFactor = 10.0;  // p_t / E [-]

struct JointProps {           // one row per joint material
  double tensile_strength;    // T [Pa]
  double cohesion;            // c [Pa]
  double tan_phi;             // friction tan(phi) [-]
  double g_ic, g_iic;         // fracture energies [J/m2 = N/m]
  double normal_penalty;      // p_n [Pa] (Munjiza-style: stiffness per area = p_n / h)
  double tangential_penalty;  // p_t [Pa]
};

enum class JointStatus : uint8_t { Intact = 0, Softening = 1, Broken = 2 };
// Bit flags: Mixed = Tensile | Shear.
enum class FailureMode : uint8_t { None = 0, Tensile = 1, Shear = 2, Mixed = 3 };

// History of one integration point; a joint stores kJointPoints of them (24 bytes each).
struct JointPointState {
  // Softening progress D [-], irreversible, 0 up to the peak, 1 when broken. It is NOT the
  // secant damage: it is the sum of the normalised softening displacements (linear mixed-mode
  // law), and the fraction of the pure-mode fracture energy already dissipated (Phi = G D).
  double damage;
  // Shear strength [Pa] of the softening branch: c - sigma_n tan(phi) at the onset, then only
  // decreasing with the current Mohr-Coulomb value (0 while intact).
  double shear_strength;
  JointStatus status;  // Intact (D = 0), Softening (0 < D < 1), Broken (D = 1)
  // Which displacements were past their peak while D grew (OR-ed over the history, frozen
  // once broken): Tensile = opening only, Shear = slip only, Mixed = both.
  FailureMode mode;
};

struct JointEval {
  double elastic_energy;  // [J] energy stored in this joint now
  double dissipated;      // [J] energy dissipated by this joint during this call
};

// A fresh, intact point.
constexpr JointPointState kIntactJointPoint{0.0, 0.0, JointStatus::Intact, FailureMode::None};

// Barycentric coordinates of the integration points: the degree-2 interior Gauss rule
// (weights 1/3), exact for the quadratic penalty energy of a linear gap field.
constexpr double kJointPointBary[kJointPoints][3] = {
    {2.0 / 3.0, 1.0 / 6.0, 1.0 / 6.0},
    {1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0},
    {1.0 / 6.0, 1.0 / 6.0, 2.0 / 3.0}};

// Law constants of material p on a joint between tets of characteristic length h [m].
inline JointLawParams joint_law_params(const JointProps& p, double h) {
  const double inv_h = 1.0 / h;
  return {p.normal_penalty * inv_h, p.tangential_penalty * inv_h, p.tensile_strength, p.cohesion,
          p.tan_phi, p.g_ic, p.g_iic, 1e-6 * p.cohesion};
}

// Gap geometry of the joint in the current mid-surface frame.
struct JointFrame {
  double n[3];     // unit normal of the mid-surface, from face A to face B [-]
  double area;     // mid-surface area [m2]
  double gap[3][3];  // node-pair gaps x_{3+i} - x_i [m]
};

inline JointFrame joint_frame(const double x[18]) {
  JointFrame fr;
  double m[3][3];
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      m[i][k] = 0.5 * (x[3 * i + k] + x[9 + 3 * i + k]);
      fr.gap[i][k] = x[9 + 3 * i + k] - x[3 * i + k];
    }
  const double e1[3] = {m[1][0] - m[0][0], m[1][1] - m[0][1], m[1][2] - m[0][2]};
  const double e2[3] = {m[2][0] - m[0][0], m[2][1] - m[0][1], m[2][2] - m[0][2]};
  const double c[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                       e1[0] * e2[1] - e1[1] * e2[0]};
  const double a2 = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  const double inv = a2 > 0.0 ? 1.0 / a2 : 0.0;  // a collapsed face gives no normal, no NaN
  for (int k = 0; k < 3; ++k) fr.n[k] = c[k] * inv;
  fr.area = 0.5 * a2;
  return fr;
}

// Gap at integration point g split into normal opening dn [m] and slip vector dt [m].
inline double joint_point_gap(const JointFrame& fr, int g, double dt[3]) {
  double d[3];
  for (int k = 0; k < 3; ++k)
    d[k] = kJointPointBary[g][0] * fr.gap[0][k] + kJointPointBary[g][1] * fr.gap[1][k] +
           kJointPointBary[g][2] * fr.gap[2][k];
  const double dn = d[0] * fr.n[0] + d[1] * fr.n[1] + d[2] * fr.n[2];
  for (int k = 0; k < 3; ++k) dt[k] = d[k] - dn * fr.n[k];
  return dn;
}

// A joint with a broken point whose node pairs have moved apart by more than this fraction of
// h is a crack hinging about its last points, where the small-gap frame of joint_forces (the
// frame's own derivatives neglected, an error O(gap / h)) no longer holds: its remaining points
// break (docs/fdem.md, "Wide-gap rule").
constexpr double kWideGapFraction = 0.01;

// True if a node pair of the joint (its frame's gaps) is more than kWideGapFraction h apart.
inline bool joint_gap_wide(const JointFrame& fr, double h) {
  const double lim2 = kWideGapFraction * kWideGapFraction * h * h;
  bool wide = false;
  for (const auto& g : fr.gap) wide = wide || g[0] * g[0] + g[1] * g[1] + g[2] * g[2] > lim2;
  return wide;
}

inline JointStatus joint_status_of(double damage) {
  return damage >= 1.0 ? JointStatus::Broken
                       : (damage > 0.0 ? JointStatus::Softening : JointStatus::Intact);
}

// Nodes 0-2: face A (counter-clockwise seen from outside tet A, so its normal points from A to
// B), nodes 3-5: face B with node 3+i initially coincident with node i. x: current positions
// (18, xyz per node) [m]; h: characteristic length of the adjacent tets [m] (penalty
// stiffness per area = p / h). Writes f[18] = forces ON the 6 nodes [N]; updates st[]; ev may
// be null. Forces are traction x shape function x weight x current mid-surface area (the
// geometric stiffness of the frame is neglected: it is O(gap / h) relative). Wide-gap rule: if
// a point is broken and a node-pair gap exceeds kWideGapFraction h, the other points break
// here; what they stored beyond the broken law's compression energy is dissipated.
inline void joint_forces(const double x[18], double h, const JointProps& p,
                         JointPointState st[kJointPoints], double f[18], JointEval* ev) {
  const JointLawParams q = joint_law_params(p, h);
  const JointFrame fr = joint_frame(x);
  const double wa = fr.area / kJointPoints;
  for (int i = 0; i < 18; ++i) f[i] = 0.0;
  const bool wide = (st[0].damage >= 1.0 || st[1].damage >= 1.0 || st[2].damage >= 1.0) && joint_gap_wide(fr, h);
  double psi = 0.0, diss = 0.0;
  for (int g = 0; g < kJointPoints; ++g) {
    double dt[3];
    const double dn = joint_point_gap(fr, g, dt);
    const double dt2 = dt[0] * dt[0] + dt[1] * dt[1] + dt[2] * dt[2];
    if (wide && st[g].damage < 1.0) {  // the law's state at this gap, then the break
      const JointPointResult r0 = joint_point_law(q, dn, dt2, st[g].damage, st[g].shear_strength);
      const JointPointResult r1 = joint_point_law(q, dn, dt2, 1.0, r0.shear_strength);
      diss += r0.dissipated + r0.psi - r1.psi;
      st[g].damage = 1.0;
      st[g].shear_strength = r0.shear_strength;
      const uint8_t bits = r0.mode_bits ? r0.mode_bits : (dn * dn > dt2 ? 1 : 2);  // the larger gap
      st[g].mode = static_cast<FailureMode>(static_cast<uint8_t>(st[g].mode) | bits);
    }
    const JointPointResult r = joint_point_law(q, dn, dt2, st[g].damage, st[g].shear_strength);
    st[g].damage = r.damage;
    st[g].shear_strength = r.shear_strength;
    st[g].status = joint_status_of(r.damage);
    st[g].mode = static_cast<FailureMode>(static_cast<uint8_t>(st[g].mode) | r.mode_bits);
    psi += r.psi;
    diss += r.dissipated;
    for (int k = 0; k < 3; ++k) {
      const double tb = -wa * (r.sigma_n * fr.n[k] + r.kt_sec * dt[k]);  // force on face B
      for (int i = 0; i < 3; ++i) {
        f[9 + 3 * i + k] += kJointPointBary[g][i] * tb;
        f[3 * i + k] -= kJointPointBary[g][i] * tb;
      }
    }
  }
  if (ev) {
    ev->elastic_energy = wa * psi;
    ev->dissipated = wa * diss;
  }
}

// Cheap conservative check: true if every point is intact and its elastic tractions are below
// margin (0 < margin <= 1) times the tensile and Mohr-Coulomb strengths, i.e. no point can
// start softening at this configuration.
inline bool joint_below_strength(const double x[18], double h, const JointProps& p,
                                 const JointPointState st[kJointPoints], double margin) {
  const JointLawParams q = joint_law_params(p, h);
  const JointFrame fr = joint_frame(x);
  bool below = true;
  for (int g = 0; g < kJointPoints; ++g) {
    double dt[3];
    const double sn = q.kn * joint_point_gap(fr, g, dt);
    const double tau2 = q.kt * q.kt * (dt[0] * dt[0] + dt[1] * dt[1] + dt[2] * dt[2]);
    const double fs = margin * mohr_coulomb_strength(q, sn);
    below = below && st[g].damage == 0.0 && sn <= margin * q.t_str && tau2 <= fs * fs;
  }
  return below;
}

// Throws common::ConfigError naming `where` unless p is physical: all values positive and
// c > T tan(phi) (the shear strength at the tension cut-off must stay positive).
void validate_joint_props(const JointProps& p, const std::string& where);

// Largest characteristic length h [m] for which the pure-mode dissipation is exactly G_IC and
// G_IIC (softening lengths positive, no snap-back) down to the normal stress sigma_n_min [Pa]
// (<= 0, the most compressive normal stress expected). Beyond it the law turns brittle and
// dissipates the peak elastic energy f^2 h / (2 p) > G instead.
double joint_critical_length(const JointProps& p, double sigma_n_min);

}  // namespace jetgroove::fdem
