// Node update and deterministic reductions (see node_kernel.hpp).
#include "fdem/node_kernel.hpp"

#include <algorithm>
#include <cstring>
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

// Where the force of joint slot s = 6 j + c lies: the joint kernel writes face B only (c >= 3);
// a face-A slot reads the negated force of its pair partner 6 j + c + 3 (equal and opposite,
// bitwise). Layouts as JointKernelView::compact.
inline const double* joint_slot_force(const double* f, int32_t slot, bool compact) {
  const int32_t j = slot / 6, c = slot % 6;
  const int32_t b = c < 3 ? c : c - 3;  // the face-B node of the pair
  return f + (compact ? 9 * static_cast<int64_t>(j) + 3 * b : 18 * static_cast<int64_t>(j) + 9 + 3 * b);
}

inline void gather_joint(const Incidence& inc, const double* f, bool compact,
                         const int32_t* code, int32_t i, double s[3]) {
  if (compact && code) {
    for (int32_t p = inc.offset[i]; p < inc.offset[i + 1]; ++p) {
      const double* fs = f + (code[p] >> 1);
      const double sign = code[p] & 1 ? -1.0 : 1.0;
      s[0] += sign * fs[0];
      s[1] += sign * fs[1];
      s[2] += sign * fs[2];
    }
    return;
  }
  for (int32_t p = inc.offset[i]; p < inc.offset[i + 1]; ++p) {
    const int32_t slot = inc.slot[p];
    const double* fs = joint_slot_force(f, slot, compact);
    const double sign = slot % 6 < 3 ? -1.0 : 1.0;
    s[0] += sign * fs[0];
    s[1] += sign * fs[1];
    s[2] += sign * fs[2];
  }
}

constexpr int64_t kBlock = 4096;  // reduction block: fixed, so sums do not depend on threads

// Node i: gathers its slots (tet slots from f_tet, or the given forces ftet[3] of its only
// tet), integrates and books. a1, a2: the semi-implicit damping factors of node_update.
// Always inlined: a call per node costs as much as the update (the view's fields reloaded).
[[gnu::always_inline]] inline void update_node(const NodeKernelView& k, int32_t i,
                                               const double* ftet, double dt, double a1,
                                               double a2) {
  const double c = k.mass_damping;
  const double m = k.mass[i];
  double fi[3] = {0, 0, 0}, fl[3] = {m * k.gravity[0], m * k.gravity[1], m * k.gravity[2]};
  if (ftet) {
    for (int d = 0; d < 3; ++d) fi[d] += ftet[d];
  } else {
    gather(*k.tet_inc, k.f_tet, i, fi);
  }
  if (k.f_joint) gather_joint(*k.joint_inc, k.f_joint, k.joint_compact, k.joint_code, i, fi);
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

// Requests the joint force slots node i will gather: a node's joints on the far side of its
// faces were written by neighbour tets anywhere along the tet order, a pattern the hardware
// prefetcher cannot follow (at 1e5 tets these misses set the node kernel's time).
inline void prefetch_joint_slots(const NodeKernelView& k, int32_t i) {
  if (!k.f_joint) return;
  const Incidence& inc = *k.joint_inc;
  if (k.joint_compact && k.joint_code) {
    for (int32_t p = inc.offset[i]; p < inc.offset[i + 1]; ++p)
      __builtin_prefetch(k.f_joint + (k.joint_code[p] >> 1));
    return;
  }
  for (int32_t p = inc.offset[i]; p < inc.offset[i + 1]; ++p)
    __builtin_prefetch(joint_slot_force(k.f_joint, inc.slot[p], k.joint_compact));
}

constexpr int32_t kPrefetchTets = 8;    // fused kernel: tets ahead whose slots are requested
constexpr int32_t kPrefetchNodes = 32;  // node kernel: nodes ahead

// True unless a value of f[0 .. 12) is NaN or Inf (exponent bits all set): no branch per value.
inline bool finite12(const double* f) {
  constexpr uint64_t kExponent = 0x7ff0000000000000ull;
  uint64_t bad = 0;
  for (int i = 0; i < 12; ++i) {
    uint64_t bits;
    std::memcpy(&bits, f + i, sizeof bits);
    bad |= static_cast<uint64_t>((bits & kExponent) == kExponent);
  }
  return bad == 0;
}

}  // namespace

void node_update(const NodeKernelView& k, double dt) {
  const double c = k.mass_damping;
  const double a1 = 1.0 - 0.5 * c * dt, a2 = 1.0 / (1.0 + 0.5 * c * dt);
#pragma omp parallel for schedule(static) if (k.n_nodes >= k.parallel_min)
  for (int32_t q = 0; q < k.n_nodes; ++q) {
    if (q + kPrefetchNodes < k.n_nodes)
      prefetch_joint_slots(k, k.list ? k.list[q + kPrefetchNodes] : q + kPrefetchNodes);
    update_node(k, k.list ? k.list[q] : q, nullptr, dt, a1, a2);
  }
}

void tet_node_update(const TetKernelView& tk, const int32_t* tets, int32_t n_tets,
                     const NodeKernelView& k, double dt) {
  const double c = k.mass_damping;
  const double a1 = 1.0 - 0.5 * c * dt, a2 = 1.0 / (1.0 + 0.5 * c * dt);
#pragma omp parallel for schedule(static) if (n_tets >= tk.parallel_min)
  for (int32_t q = 0; q < n_tets; ++q) {
    if (q + kPrefetchTets < n_tets)
      for (int a = 0; a < 4; ++a) prefetch_joint_slots(k, tk.tet_nodes[4 * tets[q + kPrefetchTets] + a]);
    const int32_t t = tets[q];
    double f[12] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};  // a removed tet: zero, as its slots
    if (!(tk.skip && tk.skip[t])) {
      tet_corner_forces(tk, t, dt, f);
      // The non-finite guard searches f_tet first: a bad force goes there to be named.
      if (!finite12(f))
        for (int i = 0; i < 12; ++i) tk.f_slot[12 * static_cast<int64_t>(t) + i] = f[i];
    }
    const int32_t* n = tk.tet_nodes + 4 * t;
    for (int a = 0; a < 4; ++a) update_node(k, n[a], f + 3 * a, dt, a1, a2);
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

std::vector<int32_t> make_joint_codes(const Topology& t) {
  std::vector<int32_t> code(t.joint_inc.slot.size());
  for (size_t p = 0; p < code.size(); ++p) {
    const int32_t slot = t.joint_inc.slot[p], j = slot / 6, c = slot % 6;
    code[p] = 2 * (9 * j + 3 * (c < 3 ? c : c - 3)) + (c < 3 ? 1 : 0);
  }
  return code;
}

// Fused kernel over n_fused tets whose 4 nodes are theirs alone: the tet kernel's reads
// (kTetBytes without its 2 x 96 B of slot writes) plus the node update's, without each fused
// node's tet offset (4 B), position read (24 B, already read by the tet part) and tet slot
// (28 B). Flops: both kernels' (the tet force enters the sum with the same 3 adds).
double tet_node_update_bytes(const Topology& t, int32_t n_fused) {
  return n_fused * (kTetBytes - 2 * 96.0) + node_update_bytes(t) - 4.0 * n_fused * (4 + 24 + 28);
}

double tet_node_update_flops(const Topology& t, int32_t n_fused) {
  return n_fused * kTetFlops + node_update_flops(t);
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
