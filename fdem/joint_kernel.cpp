// Joint force kernel (see joint_kernel.hpp). Hot loop: no allocation, no state write on the
// intact path.
//
// Work per joint on the intact path (kJointIntactBytes, kJointIntactFlops): reads 6 node ids
// (24 B), h (8 B), prop (4 B), 3 point states (72 B) and 6 positions (144 B; shared with the
// neighbouring joints and tets, so partly from cache: counted in full, an upper bound of the
// traffic); writes the 9 face-B force components (72 B, plus 72 B of write-allocate read).
// Flops: frame 36 (mid-points, gaps, edges, cross product, norm), 18 for 1/h, the penalties
// and the area weight; per point 18 (gap interpolation) + 5 (normal) + 6 (slip) + 8 (strength
// check) + 9 (traction), then 3 x 9 x 2 for the shape-function scatter; 10 for the energy.
#include "fdem/joint_kernel.hpp"

namespace jetgroove::fdem {

namespace {

// The intact elastic joint: every point intact (D = 0) and inside its strength surface, the
// case of almost every joint at almost every step. Same arithmetic as joint_forces (so the
// same forces), without the law's branches, without state writes (an intact elastic point's
// state does not change) and without the face-A half. false, nothing written, otherwise.
inline bool intact_joint(const double xl[18], const JointLawParams& q,
                         const JointPointState* st, double* fb, double* energy) {
  if (st[0].damage != 0.0 || st[1].damage != 0.0 || st[2].damage != 0.0) return false;
  const JointFrame fr = joint_frame(xl);
  double dn[kJointPoints], dt[kJointPoints][3], dt2[kJointPoints];
  bool elastic = true;
  for (int g = 0; g < kJointPoints; ++g) {
    dn[g] = joint_point_gap(fr, g, dt[g]);
    dt2[g] = dt[g][0] * dt[g][0] + dt[g][1] * dt[g][1] + dt[g][2] * dt[g][2];
    const double sn = q.kn * dn[g];
    const double fs = mohr_coulomb_strength(q, sn);
    elastic = elastic & (sn <= q.t_str) & (q.kt * q.kt * dt2[g] <= fs * fs);
  }
  if (!elastic) return false;
  const double wa = fr.area / kJointPoints;
  double f[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  for (int g = 0; g < kJointPoints; ++g) {
    const double sn = q.kn * dn[g];
    for (int k = 0; k < 3; ++k) {
      const double tb = -wa * (sn * fr.n[k] + q.kt * dt[g][k]);  // force on face B
      for (int i = 0; i < 3; ++i) f[3 * i + k] += kJointPointBary[g][i] * tb;
    }
  }
  for (int i = 0; i < 9; ++i) fb[i] = f[i];
  if (energy) {
    double psi = 0.0;
    for (int g = 0; g < kJointPoints; ++g) psi += 0.5 * (q.kn * dn[g] * dn[g] + q.kt * dt2[g]);
    *energy = wa * psi;
  }
  return true;
}

}  // namespace

void joint_forces_all(const JointKernelView& k) {
#pragma omp parallel for schedule(static) if (k.n_joints >= k.parallel_min)
  for (int32_t j = 0; j < k.n_joints; ++j) {
    if (k.skip && k.skip[j]) continue;  // joint of a removed tet: slots zeroed at removal
    const int32_t* n = k.joint_nodes + 6 * j;
    double xl[18];
    for (int a = 0; a < 6; ++a)
      for (int c = 0; c < 3; ++c) xl[3 * a + c] = k.x[3 * n[a] + c];
    const JointProps& p = k.props[k.prop[j]];
    JointPointState* st = k.state + kJointPoints * j;
    double* fb = k.f_slot + 18 * static_cast<int64_t>(j) + 9;
    if (intact_joint(xl, joint_law_params(p, k.h[j]), st, fb, k.energy ? k.energy + j : nullptr))
      continue;
    double f[18];
    JointEval ev{0.0, 0.0};
    joint_forces(xl, k.h[j], p, st, f, &ev);
    for (int i = 0; i < 9; ++i) fb[i] = f[9 + i];
    if (ev.dissipated != 0.0) k.dissipated[j] += ev.dissipated;
    if (k.energy) k.energy[j] = ev.elastic_energy;
  }
}

}  // namespace jetgroove::fdem
