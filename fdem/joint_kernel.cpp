// Joint force kernel (see joint_kernel.hpp). Hot loop: no allocation, no state write on the
// intact path, which runs kJointLanes joints at a time in structure-of-arrays form (SIMD).
//
// Work per joint on the intact path (kJointIntactBytes, kJointIntactFlops): reads 6 node ids
// (24 B), h (8 B), prop (4 B), the damaged flag (1 B; the 72 B of point states only off the
// intact path) and 6 positions (144 B; shared with the neighbouring joints and tets, so partly
// from cache: counted in full, an upper bound of the traffic); writes the 9 face-B force
// components (72 B contiguous in the compact layout, plus 72 B of write-allocate read).
// Flops: frame 36 (mid-points, gaps, edges, cross product, norm), 18 for 1/h, the penalties
// and the area weight; per point 18 (gap interpolation) + 5 (normal) + 6 (slip) + 8 (strength
// check) + 9 (traction), then 3 x 9 x 2 for the shape-function scatter; 10 for the energy.
#include "fdem/joint_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fdem/prefetch.hpp"

namespace jetgroove::fdem {

namespace {

constexpr int L = kJointLanes;

// Inputs of one block of L joints, lane-major so every formula below is one SIMD loop.
// A lane that does not take the intact path holds zeros and harmless law constants.
struct JointBlock {
  double x[18][L];  // positions of the 6 nodes [m]
  double kn[L], kt[L], t_str[L], coh[L], tan_phi[L], fs_floor[L];  // JointLawParams
  bool take[L];     // lane on the intact path (valid, on, every point at D = 0)
  // Every lane taken is screened (JointKernelView::screened) or not taken: the strength
  // parameters t_str .. fs_floor are not loaded and the strength check is skipped.
  bool screened;
};

// Outputs of the intact path of one block.
struct JointBlockOut {
  double fb[9][L];  // forces on face B [N]
  double psi[L];    // elastic energy [J]
  double elastic[L];  // 1 if every point is inside its strength surface, else 0
  double sn[kJointPoints][L], dt2[kJointPoints][L];  // normal traction [Pa], slip^2 [m2]
};

bool all_intact(const JointPointState* st) {
  return st[0].damage == 0.0 && st[1].damage == 0.0 && st[2].damage == 0.0;
}

// ids[l]: the joint of lane l, -1 = none.
void load_block(const JointKernelView& k, const int32_t (&ids)[L], JointBlock& b) {
  b.screened = k.screened != nullptr;
  for (int l = 0; l < L; ++l) {
    const int32_t j = ids[l];
    bool take = j >= 0 && !(k.skip && k.skip[j]);
    if (take) take = k.damaged ? k.damaged[j] == 0 : all_intact(k.state + kJointPoints * j);
    b.take[l] = take;
    if (take && b.screened) b.screened = k.screened[j] != 0;
  }
  for (int l = 0; l < L; ++l) {
    const int32_t j = ids[l];
    if (!b.take[l]) {
      for (int i = 0; i < 18; ++i) b.x[i][l] = 0.0;
      b.kn[l] = b.kt[l] = b.tan_phi[l] = b.fs_floor[l] = 0.0;
      b.t_str[l] = b.coh[l] = 1.0;
      continue;
    }
    const int32_t* n = k.joint_nodes + 6 * j;
    for (int a = 0; a < 6; ++a)
      for (int c = 0; c < 3; ++c) b.x[3 * a + c][l] = k.x[3 * n[a] + c];
    // Inline: a screened block loads only the penalties of the props row.
    const JointLawParams q = joint_law_params(k.props[k.prop[j]], k.h[j]);
    b.kn[l] = q.kn;
    b.kt[l] = q.kt;
    if (b.screened) continue;
    b.t_str[l] = q.t_str;
    b.coh[l] = q.cohesion;
    b.tan_phi[l] = q.tan_phi;
    b.fs_floor[l] = q.fs_floor;
  }
}

// The intact elastic joint, L at a time: the formulas of joint_frame, joint_point_gap, the
// fast path of joint_point_law and joint_forces in the same order (so the same forces up to
// the compiler's multiply-add fusion), without the law's branches and the face-A half.
void intact_block(const JointBlock& b, JointBlockOut& o) {
  double n[3][L], wa[L], gap[3][3][L];
  {
    double m[3][3][L], e1[3][L], e2[3][L];
    for (int i = 0; i < 3; ++i)
      for (int c = 0; c < 3; ++c)
        for (int l = 0; l < L; ++l) {
          m[i][c][l] = 0.5 * (b.x[3 * i + c][l] + b.x[9 + 3 * i + c][l]);
          gap[i][c][l] = b.x[9 + 3 * i + c][l] - b.x[3 * i + c][l];
        }
    for (int c = 0; c < 3; ++c)
      for (int l = 0; l < L; ++l) {
        e1[c][l] = m[1][c][l] - m[0][c][l];
        e2[c][l] = m[2][c][l] - m[0][c][l];
      }
    double cr[3][L], a2[L];
#pragma omp simd
    for (int l = 0; l < L; ++l) {
      cr[0][l] = e1[1][l] * e2[2][l] - e1[2][l] * e2[1][l];
      cr[1][l] = e1[2][l] * e2[0][l] - e1[0][l] * e2[2][l];
      cr[2][l] = e1[0][l] * e2[1][l] - e1[1][l] * e2[0][l];
      a2[l] = cr[0][l] * cr[0][l] + cr[1][l] * cr[1][l] + cr[2][l] * cr[2][l];
    }
    // Vectorised with -fno-math-errno for this file (fdem/CMakeLists.txt): with errno,
    // std::sqrt branches to the library and stays scalar (session 6, in-process A/B at 1e5
    // tets, 1 thread: joint kernel 4.79 against 5.26 ms per step).
#pragma omp simd
    for (int l = 0; l < L; ++l) a2[l] = std::sqrt(a2[l]);
#pragma omp simd
    for (int l = 0; l < L; ++l) {
      // A collapsed face gives no normal, no NaN (the division is not conditional: SIMD).
      const double inv = a2[l] > 0.0 ? 1.0 / (a2[l] > 0.0 ? a2[l] : 1.0) : 0.0;
      n[0][l] = cr[0][l] * inv;
      n[1][l] = cr[1][l] * inv;
      n[2][l] = cr[2][l] * inv;
      wa[l] = 0.5 * a2[l] / kJointPoints;
    }
  }
  for (int i = 0; i < 9; ++i)
    for (int l = 0; l < L; ++l) o.fb[i][l] = 0.0;
  for (int l = 0; l < L; ++l) o.psi[l] = 0.0;
  for (int g = 0; g < kJointPoints; ++g) {
    const double b0 = kJointPointBary[g][0], b1 = kJointPointBary[g][1], b2 = kJointPointBary[g][2];
#pragma omp simd
    for (int l = 0; l < L; ++l) {
      const double d0 = b0 * gap[0][0][l] + b1 * gap[1][0][l] + b2 * gap[2][0][l];
      const double d1 = b0 * gap[0][1][l] + b1 * gap[1][1][l] + b2 * gap[2][1][l];
      const double d2 = b0 * gap[0][2][l] + b1 * gap[1][2][l] + b2 * gap[2][2][l];
      const double n0 = n[0][l], n1 = n[1][l], n2 = n[2][l];
      const double dn = d0 * n0 + d1 * n1 + d2 * n2;
      const double t0 = d0 - dn * n0, t1 = d1 - dn * n1, t2 = d2 - dn * n2;
      const double dt2 = t0 * t0 + t1 * t1 + t2 * t2;
      const double sn = b.kn[l] * dn, kt = b.kt[l];
      o.sn[g][l] = sn;  // for strength_check
      o.dt2[g][l] = dt2;
      o.psi[l] += 0.5 * (b.kn[l] * dn * dn + kt * dt2);
      const double w = -wa[l];
      const double tb0 = w * (sn * n0 + kt * t0), tb1 = w * (sn * n1 + kt * t1),
                   tb2 = w * (sn * n2 + kt * t2);  // force on face B
      o.fb[0][l] += b0 * tb0;
      o.fb[1][l] += b0 * tb1;
      o.fb[2][l] += b0 * tb2;
      o.fb[3][l] += b1 * tb0;
      o.fb[4][l] += b1 * tb1;
      o.fb[5][l] += b1 * tb2;
      o.fb[6][l] += b2 * tb0;
      o.fb[7][l] += b2 * tb1;
      o.fb[8][l] += b2 * tb2;
    }
  }
  for (int l = 0; l < L; ++l) o.psi[l] *= wa[l];
}

// o.elastic[l] = 1 if every point of lane l is inside its strength surface (the fast-path
// test of joint_point_law), else 0. Skipped for a screened block (all 1).
void strength_check(const JointBlock& b, JointBlockOut& o) {
  for (int l = 0; l < L; ++l) o.elastic[l] = 1.0;
  if (b.screened) return;
  for (int g = 0; g < kJointPoints; ++g) {
#pragma omp simd
    for (int l = 0; l < L; ++l) {
      const double sn = o.sn[g][l], kt = b.kt[l];
      // mohr_coulomb_strength with std::min / std::max spelled out (values, not references).
      const double tc = b.t_str[l] < sn ? b.t_str[l] : sn;
      const double fc = b.coh[l] - tc * b.tan_phi[l];
      const double fs = fc < b.fs_floor[l] ? b.fs_floor[l] : fc;
      const bool ok = (sn <= b.t_str[l]) & (kt * kt * o.dt2[g][l] <= fs * fs);
      o.elastic[l] = ok ? o.elastic[l] : 0.0;
    }
  }
}

// The positions of a later block are requested ahead: the gather through joint_nodes (face B
// lies on a neighbour tet, anywhere along the tet order) defeats the hardware prefetcher, and
// at 1e5 joints the misses, not the arithmetic, set the kernel's time. Face B only: face A is
// on tet A, and the joints follow their tet A (Topology), whose nodes follow the tets, so
// those positions stream (session 6, in-process A/B at 1e5, 1 thread: 4.79 against 4.99 ms).
constexpr int kPrefetchBlocks = 4;

inline void prefetch_positions(const JointKernelView& k, int32_t j0) {
  if (j0 + L > k.n_joints) return;
  const int32_t* n = k.joint_nodes + 6 * j0;
  for (int l = 0; l < L; ++l)
    for (int a = 3; a < 6; ++a) prefetch_line(k.x + 3 * n[6 * l + a]);
}

inline double* face_b_slots(const JointKernelView& k, int32_t j) {
  return k.f_slot + (k.compact ? 9 * static_cast<int64_t>(j) : 18 * static_cast<int64_t>(j) + 9);
}

// Joint j's face-B forces fb[9] (face A: their negatives) in the layout of the call.
inline void store_forces(const JointKernelView& k, int32_t j, const double* fb) {
  double* out = face_b_slots(k, j);
  for (int i = 0; i < 9; ++i) out[i] = fb[i];
}

// Any joint off the intact path: the element function with the full law.
void full_joint(const JointKernelView& k, int32_t j) {
  const int32_t* n = k.joint_nodes + 6 * j;
  double xl[18];
  for (int a = 0; a < 6; ++a)
    for (int c = 0; c < 3; ++c) xl[3 * a + c] = k.x[3 * n[a] + c];
  JointPointState* st = k.state + kJointPoints * j;
  double f[18];
  JointEval ev{0.0, 0.0};
  joint_forces(xl, k.h[j], k.props[k.prop[j]], st, f, &ev);
  store_forces(k, j, f + 9);
  if (ev.dissipated != 0.0) k.dissipated[j] += ev.dissipated;
  if (k.energy) k.energy[j] = ev.elastic_energy;
  if (k.damaged && !all_intact(st)) k.damaged[j] = 1;
}

// One block of lanes ids (-1 = none): the intact path in SIMD, the rest through full_joint.
// Out of line: one copy of the code for every caller, so a joint's forces do not depend on
// the function that computed them.
// ahead >= 0: the positions of joints ahead .. ahead + L are requested first.
[[gnu::noinline]] void joint_block(const JointKernelView& k, const int32_t (&ids)[L], int32_t ahead) {
  if (ahead >= 0) prefetch_positions(k, ahead);
  JointBlock b;
  JointBlockOut o;
  load_block(k, ids, b);
  intact_block(b, o);
  strength_check(b, o);
  for (int l = 0; l < L; ++l) {
    const int32_t j = ids[l];
    if (j < 0) continue;
    double fb[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    if (k.skip && k.skip[j]) {  // joint of a removed tet, or handed over to contact
      store_forces(k, j, fb);
      continue;
    }
    if (!(b.take[l] && o.elastic[l] != 0.0)) {
      full_joint(k, j);
      continue;
    }
    for (int i = 0; i < 9; ++i) fb[i] = o.fb[i][l];
    store_forces(k, j, fb);
    if (k.energy) k.energy[j] = o.psi[l];
  }
}

}  // namespace

void joint_forces_all(const JointKernelView& k) {
  const int32_t nb = (k.n_joints + L - 1) / L;
#pragma omp parallel for schedule(static) if (k.n_joints >= k.parallel_min)
  for (int32_t blk = 0; blk < nb; ++blk) {
    const int32_t j0 = blk * L;
    int32_t ids[L];
    for (int l = 0; l < L; ++l) ids[l] = j0 + l < k.n_joints ? j0 + l : -1;
    joint_block(k, ids, j0 + kPrefetchBlocks * L);
  }
}

void joint_forces_range(const JointKernelView& k, int32_t j0, int32_t j1, const uint8_t* exclude) {
  for (int32_t b0 = j0; b0 < j1; b0 += L) {
    int32_t ids[L];
    for (int l = 0; l < L; ++l) {
      const int32_t j = b0 + l;
      ids[l] = j < j1 && !(exclude && exclude[j]) ? j : -1;
    }
    joint_block(k, ids, b0 + (kPrefetchBlocks + 1) * L <= j1 ? b0 + kPrefetchBlocks * L : -1);
  }
}

void joint_forces_list(const JointKernelView& k, const int32_t* list, int32_t n) {
  const int32_t nb = (n + L - 1) / L;
#pragma omp parallel for schedule(static) if (n >= k.parallel_min)
  for (int32_t blk = 0; blk < nb; ++blk) {
    int32_t ids[L];
    for (int l = 0; l < L; ++l) ids[l] = blk * L + l < n ? list[blk * L + l] : -1;
    joint_block(k, ids, -1);
  }
}

double joint_screen_bound(const double x[18], double h, const JointProps& p, double radius) {
  const JointLawParams q = joint_law_params(p, h);
  const JointFrame fr = joint_frame(x);
  // Mid-surface edges e1, e2 (as joint_frame): each moves by at most 2 R, so the cross product
  // |e1 x e2| = 2 area changes by at most 2 R (|e1| + |e2|) + 4 R^2, and the unit normal by
  // eps <= 2 |d(e1 x e2)| / |e1 x e2| (and never more than 2).
  double el[2] = {0.0, 0.0};
  for (int e = 0; e < 2; ++e) {
    double s2 = 0.0;
    for (int c = 0; c < 3; ++c) {
      const double d = 0.5 * (x[3 * (e + 1) + c] + x[9 + 3 * (e + 1) + c]) - 0.5 * (x[c] + x[9 + c]);
      s2 += d * d;
    }
    el[e] = std::sqrt(s2);
  }
  const double r = radius, a2 = 2.0 * fr.area;
  const double dcross = 2.0 * r * (el[0] + el[1]) + 4.0 * r * r;
  const double eps = a2 > 0.0 ? std::min(2.0, 2.0 * dcross / a2) : 2.0;
  double u = 0.0;
  for (int g = 0; g < kJointPoints; ++g) {
    double dt[3];
    const double dn = joint_point_gap(fr, g, dt);
    const double t_abs = std::sqrt(dt[0] * dt[0] + dt[1] * dt[1] + dt[2] * dt[2]);
    // |d| <= |dn| + |t|; the gap d = x_B - x_A of a point changes by at most 2 R (a convex
    // combination of node pairs, each node moving at most R). With the normal off by eps:
    // d'.n' <= dn + |d| eps + 2 R and |(I - n'n') d'| <= |t| + 2 eps |d| + 2 R.
    const double d_abs = std::abs(dn) + t_abs;
    const double dn_max = dn + d_abs * eps + 2.0 * r;
    const double t_max = t_abs + 2.0 * eps * d_abs + 2.0 * r;
    const double sn_max = q.kn * dn_max;
    // While sn <= T the shear strength max(c - sn tan(phi), floor) >= c - sn_max tan(phi).
    const double fs_min = q.cohesion - sn_max * q.tan_phi;
    const double u_shear = fs_min > 0.0 ? q.kt * t_max / fs_min : std::numeric_limits<double>::infinity();
    u = std::max({u, sn_max / q.t_str, u_shear});
  }
  return u;
}

int32_t screen_joints(const JointKernelView& k, double radius, uint8_t* screened) {
  int32_t count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count) if (k.n_joints >= k.parallel_min)
  for (int32_t j = 0; j < k.n_joints; ++j) {
    uint8_t s = 0;
    const bool intact = k.damaged ? k.damaged[j] == 0 : all_intact(k.state + kJointPoints * j);
    if (intact && !(k.skip && k.skip[j])) {
      const int32_t* n = k.joint_nodes + 6 * j;
      double xl[18];
      for (int a = 0; a < 6; ++a)
        for (int c = 0; c < 3; ++c) xl[3 * a + c] = k.x[3 * n[a] + c];
      s = joint_screen_bound(xl, k.h[j], k.props[k.prop[j]], radius) <= kScreenLimit ? 1 : 0;
    }
    screened[j] = s;
    count += s;
  }
  return count;
}

void mark_damaged_joints(const JointPointState* st, int32_t n_joints, uint8_t* damaged) {
  for (int32_t j = 0; j < n_joints; ++j) damaged[j] = all_intact(st + kJointPoints * j) ? 0 : 1;
}

}  // namespace jetgroove::fdem
