// Per-integration-point cohesive law of the FDEM joint: penalty elasticity, Mohr-Coulomb with
// tension cut-off, linear softening with exact pure-mode fracture energy, linear mixed mode,
// secant (irreversible) damage. Inline: it runs for every joint point at every time step.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace jetgroove::fdem {

// Constants of one joint material on one joint (no divisions beyond p / h: the intact
// elastic fast path needs nothing else; the softening branch derives its lengths itself).
struct JointLawParams {
  double kn;        // normal penalty stiffness per area p_n / h [Pa/m]
  double kt;        // tangential penalty stiffness per area p_t / h [Pa/m]
  double t_str;     // tensile strength T [Pa]
  double cohesion;  // c [Pa]
  double tan_phi;   // [-]
  double g_ic;      // [N/m]
  double g_iic;     // [N/m]
  double fs_floor;  // lower bound of the shear strength (guards c - T tan(phi) -> 0) [Pa]
};

// What the law returns for one point (tractions on face B are -(sigma_n n + k_t_sec dt)).
struct JointPointResult {
  double sigma_n;    // normal traction, tension positive [Pa]
  double kt_sec;     // secant tangential stiffness: shear traction vector = kt_sec * dt [Pa/m]
  double psi;        // stored (recoverable) energy per area [J/m2]
  double dissipated; // energy per area dissipated by the damage growth of this call [J/m2]
  double damage;     // new softening progress D [-]
  double shear_strength;  // shear-strength history of the softening branch, 0 if intact [Pa]
  uint8_t mode_bits; // bit 0: opening past its peak, bit 1: slip past its peak (when D grew)
};

// Softening lengths shorter than this fraction of the peak displacement are treated as brittle
// (snap-back: the penalty is too soft for the fracture energy; see joint_critical_length).
constexpr double kBrittleFraction = 1e-9;

// Shear strength of Mohr-Coulomb with tension cut-off, sigma_n tension positive [Pa].
inline double mohr_coulomb_strength(const JointLawParams& q, double sigma_n) {
  return std::max(q.cohesion - std::min(sigma_n, q.t_str) * q.tan_phi, q.fs_floor);
}

// One pure-mode branch of the law: linear rise to the strength f at d_peak = f / k, linear
// softening to zero at d_crit = 2 G / f, so that the whole curve encloses exactly G.
struct SofteningBranch {
  double f;       // strength [Pa]
  double d_peak;  // gap at the peak [m]
  double len;     // softening length d_crit - d_peak (clamped > 0 when brittle) [m]
};

inline SofteningBranch softening_branch(double f, double k, double g) {
  const double d_peak = f / k;
  return {f, d_peak, std::max(2.0 * g / f - d_peak, kBrittleFraction * d_peak)};
}

// Secant stiffness at progress D: f (1 - D) / (d_peak + D len); the penalty at D = 0, 0 at 1.
inline double secant_stiffness(const SofteningBranch& b, double d) {
  return b.f * (1.0 - d) / (b.d_peak + d * b.len);
}

// Energy per area released per unit D at gap ratio rho = gap / envelope gap (<= 1): the rate
// -dpsi/dD of the secant law, f (d_peak + len) / 2 rho^2 (= G rho^2 unless brittle).
inline double release_rate(const SofteningBranch& b, double gap, double d) {
  const double rho = std::min(gap / (b.d_peak + d * b.len), 1.0);
  return 0.5 * b.f * (b.d_peak + b.len) * rho * rho;
}

// Softening branch of the law (any point with damage, or loaded past a peak). fs0: shear
// strength history [Pa] (set at the onset, then non-increasing; ignored while d0 = 0).
inline JointPointResult joint_point_softening(const JointLawParams& q, double dn, double dt2,
                                              double d0, double fs0) {
  const double dn_pos = std::max(dn, 0.0);
  const SofteningBranch nb = softening_branch(q.t_str, q.kn, q.g_ic);
  // Shear strength: Mohr-Coulomb with the current normal stress (its tension taken with the
  // damage of the previous call) while intact; once softening, a history variable that only
  // decreases (its decrease releases stored energy, counted as dissipated). With D and fs both
  // irreversible, the softening branch derives from a stored energy psi(gap, D, fs), so that
  // work = d(psi) + dissipation, and the traction never leaves the current Mohr-Coulomb surface.
  const double sn0 = dn > 0.0 ? secant_stiffness(nb, d0) * dn : q.kn * dn;
  const double fs_mc = mohr_coulomb_strength(q, sn0);
  const double fs = d0 > 0.0 ? std::min(fs0, fs_mc) : fs_mc;
  const SofteningBranch tb = softening_branch(fs, q.kt, q.g_iic);
  double released = 0.0;  // stored energy released by the strength drop at fixed gap [J/m2]
  if (d0 > 0.0 && fs < fs0) {
    const SofteningBranch tb0 = softening_branch(fs0, q.kt, q.g_iic);
    released = 0.5 * dt2 * (secant_stiffness(tb0, d0) - secant_stiffness(tb, d0));
  }
  // Normalised softening coordinates: 0 at the peak, 1 at zero traction in that pure mode.
  const double dt_abs = std::sqrt(dt2);
  const double o = std::max(dn_pos - nb.d_peak, 0.0) / nb.len;
  const double s = std::max(dt_abs - tb.d_peak, 0.0) / tb.len;
  // Linear mixed-mode interaction D = o + s (a proportional path then dissipates between
  // G_IC and G_IIC; the elliptic sqrt(o^2 + s^2) overshoots G_IIC near pure slip). The history
  // never decreases.
  const double d = std::min(std::max(d0, o + s), 1.0);

  JointPointResult r;
  r.kt_sec = secant_stiffness(tb, d);
  r.sigma_n = dn > 0.0 ? secant_stiffness(nb, d) * dn : q.kn * dn;
  r.psi = 0.5 * (r.sigma_n * dn + r.kt_sec * dt2);
  // Rate taken at the end of the step: exact in pure modes for any step size.
  r.dissipated =
      released + (d - d0) * (release_rate(nb, dn_pos, d) + release_rate(tb, dt_abs, d));
  r.damage = d;
  r.shear_strength = d > 0.0 ? fs : 0.0;
  r.mode_bits = d > d0 ? static_cast<uint8_t>((o > 0.0 ? 1 : 0) | (s > 0.0 ? 2 : 0)) : 0;
  return r;
}

// The law at one point. dn: normal opening [m] (positive = faces apart), dt2: squared slip
// magnitude [m2], d0: softening progress before the call (history, never decreases), fs0:
// the shear-strength history [Pa].
inline JointPointResult joint_point_law(const JointLawParams& q, double dn, double dt2,
                                        double d0, double fs0) {
  const double sn = q.kn * dn;
  const double fs = mohr_coulomb_strength(q, sn);
  // Fast path (almost every point, almost every step): intact and inside the strength surface,
  // plain penalty elasticity without divisions or square roots.
  if (d0 == 0.0 && sn <= q.t_str && q.kt * q.kt * dt2 <= fs * fs) {
    return {sn, q.kt, 0.5 * (sn * dn + q.kt * dt2), 0.0, 0.0, 0.0, 0};
  }
  // Broken: compression penalty only (the same k_n as intact, so no stiffness jump).
  if (d0 >= 1.0) {
    const double sc = std::min(sn, 0.0);
    return {sc, 0.0, 0.5 * sc * std::min(dn, 0.0), 0.0, 1.0, fs0, 0};
  }
  return joint_point_softening(q, dn, dt2, d0, fs0);
}

}  // namespace jetgroove::fdem
