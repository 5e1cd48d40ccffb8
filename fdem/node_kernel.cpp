// Node update and deterministic reductions (see node_kernel.hpp).
#include "fdem/node_kernel.hpp"

#include <algorithm>
#include <vector>

namespace jetgroove::fdem {

namespace {

inline void gather(const Incidence& inc, const double* f, int32_t i, double s[3]) {
  for (int32_t p = inc.offset[i]; p < inc.offset[i + 1]; ++p) {
    const double* fs = f + 3 * static_cast<int64_t>(inc.slot[p]);
    s[0] += fs[0];
    s[1] += fs[1];
    s[2] += fs[2];
  }
}

// Joint slot s = 6 j + c: the joint kernel writes face B only (c >= 3); a face-A slot reads
// the negated force of its pair partner 6 j + c + 3 (equal and opposite, bitwise).
inline void gather_joint(const Incidence& inc, const double* f, int32_t i, double s[3]) {
  for (int32_t p = inc.offset[i]; p < inc.offset[i + 1]; ++p) {
    const int32_t slot = inc.slot[p];
    const bool face_a = slot % 6 < 3;
    const double* fs = f + 3 * static_cast<int64_t>(face_a ? slot + 3 : slot);
    const double sign = face_a ? -1.0 : 1.0;
    s[0] += sign * fs[0];
    s[1] += sign * fs[1];
    s[2] += sign * fs[2];
  }
}

constexpr int64_t kBlock = 4096;  // reduction block: fixed, so sums do not depend on threads

}  // namespace

void node_update(const NodeKernelView& k, double dt) {
  const double c = k.mass_damping;
  const double a1 = 1.0 - 0.5 * c * dt, a2 = 1.0 / (1.0 + 0.5 * c * dt);
#pragma omp parallel for schedule(static) if (k.n_nodes >= k.parallel_min)
  for (int32_t i = 0; i < k.n_nodes; ++i) {
    const double m = k.mass[i];
    double fi[3] = {0, 0, 0}, fl[3] = {m * k.gravity[0], m * k.gravity[1], m * k.gravity[2]};
    gather(*k.tet_inc, k.f_tet, i, fi);
    if (k.f_joint) gather_joint(*k.joint_inc, k.f_joint, i, fi);
    gather(*k.face_inc, k.f_face, i, fl);
    if (k.f_wet) gather(*k.wet_inc, k.f_wet, i, fl);
    if (k.f_contact)
      for (int32_t p = k.c_off[i]; p < k.c_off[i + 1]; ++p)
        for (int d = 0; d < 3; ++d) fi[d] += k.f_contact[3 * static_cast<int64_t>(k.c_slot[p]) + d];
    double wext = 0.0, wdamp = 0.0;
    const uint8_t fx = k.fixed[i];
    const double dt_m = dt / m;  // one division per node, not one per component
    for (int d = 0; d < 3; ++d) {
      const double vo = k.v[3 * i + d];
      // semi-implicit damping: v_new = (v_old (1 - c dt/2) + a dt) / (1 + c dt/2)
      double vn = (vo * a1 + (fi[d] + fl[d]) * dt_m) * a2;
      if (fx & (1u << d)) vn = 0.0;
      const double vm = 0.5 * (vo + vn);
      wext += fl[d] * vm * dt;
      wdamp += c * m * vm * vm * dt;
      k.v[3 * i + d] = vn;
      k.x[3 * i + d] += vn * dt;
    }
    // Skipping a zero increment changes nothing (the books are never -0) and saves the
    // write-back of two arrays for the unloaded interior nodes.
    if (wext != 0.0) k.w_ext[i] += wext;
    if (wdamp != 0.0) k.w_damp[i] += wdamp;
    if (k.dw_ext) k.dw_ext[i] = wext;
    if (k.dw_damp) k.dw_damp[i] = wdamp;
  }
}

// Per node: 3 x 2 offsets (12 B, each read once), mass, flags, x and v read and written
// (105 B); per slot its id and 3 forces (28 B); w_ext read and written at loaded nodes only
// (boundary-face slots, counted per slot: an upper bound). Flops: per node 3 for gravity and
// 16 per component; per slot 3 adds (joint slots 6: the sign).
double node_update_bytes(const Topology& t) {
  const double slots = static_cast<double>(t.tet_inc.slot.size() + t.joint_inc.slot.size() +
                                           t.face_inc.slot.size());
  return t.n_nodes * (12.0 + 8 + 1 + 48 + 48) + 28.0 * slots + 16.0 * t.face_inc.slot.size();
}

double node_update_flops(const Topology& t) {
  return t.n_nodes * (3.0 + 3 * 16) + 3.0 * t.tet_inc.slot.size() +
         6.0 * t.joint_inc.slot.size() + 3.0 * t.face_inc.slot.size();
}

double sum_fixed_order(const double* a, int64_t n, std::vector<double>& part) {
  const int64_t nb = (n + kBlock - 1) / kBlock;
  if (part.size() < static_cast<size_t>(nb)) part.resize(static_cast<size_t>(nb));
#pragma omp parallel for schedule(static) if (nb > 1)
  for (int64_t b = 0; b < nb; ++b) {
    double s = 0.0;
    for (int64_t i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i) s += a[i];
    part[b] = s;
  }
  double s = 0.0;
  for (int64_t b = 0; b < nb; ++b) s += part[b];
  return s;
}

double kinetic_energy(const double* mass, const double* v, int32_t n,
                      std::vector<double>& part) {
  const int64_t nb = (n + kBlock - 1) / kBlock;
  if (part.size() < static_cast<size_t>(nb)) part.resize(static_cast<size_t>(nb));
#pragma omp parallel for schedule(static) if (nb > 1)
  for (int64_t b = 0; b < nb; ++b) {
    double s = 0.0;
    for (int64_t i = b * kBlock; i < std::min<int64_t>(n, (b + 1) * kBlock); ++i)
      s += 0.5 * mass[i] * (v[3 * i] * v[3 * i] + v[3 * i + 1] * v[3 * i + 1] +
                            v[3 * i + 2] * v[3 * i + 2]);
    part[b] = s;
  }
  double s = 0.0;
  for (int64_t b = 0; b < nb; ++b) s += part[b];
  return s;
}

}  // namespace jetgroove::fdem
