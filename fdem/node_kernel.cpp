// Node update and deterministic reductions (see node_kernel.hpp).
#include "fdem/node_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "fdem/prefetch.hpp"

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

constexpr double kSlotSign[2] = {1.0, -1.0};  // face B, face A (times -1 is exact)

inline void gather_joint(const NodeKernelView& k, int32_t i, double s[3]) {
  const Incidence& inc = *k.joint_inc;
  const double* f = k.f_joint;
  const bool compact = k.joint_compact;
  const int32_t* code = k.joint_code;
  if (compact && code) {
    for (int32_t p = inc.offset[i]; p < inc.offset[i + 1]; ++p) {
      const double* fs = f + (code[p] >> 1);
      // Sign from a table, not a conditional: GCC turns the conditional into a branch on
      // the face side, which is unpredictable (half the slots of a node are face A).
      const double sign = kSlotSign[code[p] & 1];
      s[0] += sign * fs[0];
      s[1] += sign * fs[1];
      s[2] += sign * fs[2];
    }
    return;
  }
  for (int32_t p = inc.offset[i]; p < inc.offset[i + 1]; ++p) {
    const int32_t slot = inc.slot[p];
    const double* fs = joint_slot_force(f, slot, compact);
    const double sign = kSlotSign[slot % 6 < 3 ? 1 : 0];
    s[0] += sign * fs[0];
    s[1] += sign * fs[1];
    s[2] += sign * fs[2];
  }
}

// Joint slots of a fused tet's corner from the tet's codes (NodeKernelView::tet_joint_code):
// cc holds the corner's 3 slots, row the tet's tet_prefetch row. The same addresses and signs
// as gather_joint, in the same order (the node's incidence order), so the same sum bitwise.
// A corner with fewer slots (a face on the boundary) adds +0 for the rest: exact, as the sum,
// started at +0 and never -0 (x - x rounds to +0), does not change.
alignas(64) constexpr double kZeroForce[3] = {0.0, 0.0, 0.0};
constexpr uint32_t kCornerOnFace = 1u << 15;  // in a corner's 16 bits: it has boundary-face slots

inline void gather_joint_coded(const double* f, const int32_t* row, uint32_t cc, double s[3]) {
  for (int k = 0; k < 3; ++k) {
    const uint32_t q = (cc >> (5 * k)) & 31u, b = (q >> 2) & 3u;
    const double* fs = b == 3u ? kZeroForce : f + row[q & 3u] + 3 * b;
    const double sign = kSlotSign[q >> 4];
    s[0] += sign * fs[0];
    s[1] += sign * fs[1];
    s[2] += sign * fs[2];
  }
}

constexpr int64_t kBlock = 4096;  // reduction block: fixed, so sums do not depend on threads

// Nodes are integrated NL = 4 kTetLanes at a time in structure-of-arrays form: the 4 corners
// of a block of kTetLanes tets (fused kernel) or NL entries of the node list. The gathers
// are scalar (each node has its own slot count); the integration is one SIMD loop, the same
// code for every node, so a node's update depends neither on its block nor on the kernel.
constexpr int NL = 4 * kTetLanes;

// Rows on 64-byte boundaries, so each 512-bit load of integrate_block lies in one cache line
// (as TetBlock, tet_kernel.cpp).
struct alignas(64) NodeBlock {
  double fi[3][NL], fl[3][NL];  // internal forces; loads and gravity [N]
  double x[3][NL], v[3][NL];    // positions [m], velocities [m/s]
  double m[NL];                 // lumped mass [kg]
  double held[3][NL];           // 1 = component fixed, else 0
  double wext[NL], wdamp[NL];   // this step's work of the loads, of the mass damping [J]
  double speed2[NL];            // |v_new|^2 [m2/s2] (NodeKernelView::max_speed)
  // sum of (a - a) over x_new, v_new: 0 if all finite, NaN if one is NaN or Inf
  // (NodeKernelView::nonfinite; floating point, so the update loop stays one SIMD loop)
  double bad[NL];
};

constexpr uint64_t kExponent = 0x7ff0000000000000ull;  // NaN or Inf: every exponent bit set

// Node i into lane p: its forces summed (the given forces ftet[0], ftet[kTetLanes],
// ftet[2 kTetLanes] of its only tet, lane-major as TetLaneForces, or its tet slots), joints, loads, wetted surface, contact, in this fixed order.
// Always inlined: a call per node costs as much as the update (the view's fields reloaded).
// jrow non-null: the joint slots come from the tet's codes jcode (gather_joint_coded).
[[gnu::always_inline]] inline void gather_node(const NodeKernelView& k, int32_t i,
                                               const double* ftet, NodeBlock& b, int p,
                                               const int32_t* jrow = nullptr, uint32_t jcode = 0) {
  const double m = k.mass[i];
  double fi[3] = {0, 0, 0}, fl[3] = {m * k.gravity[0], m * k.gravity[1], m * k.gravity[2]};
  if (ftet) {
    for (int d = 0; d < 3; ++d) fi[d] += ftet[d * kTetLanes];
  } else {
    gather(*k.tet_inc, k.f_tet, i, fi);
  }
  if (k.f_joint) {
    if (jrow)
      gather_joint_coded(k.f_joint, jrow, jcode, fi);
    else
      gather_joint(k, i, fi);
  }
  // A coded corner without boundary-face slots (bit 15 of its code clear) skips the empty loop
  // and the read of its offsets.
  if (!jrow || (jcode & kCornerOnFace) != 0) gather(*k.face_inc, k.f_face, i, fl);
  if (k.f_wet) gather(*k.wet_inc, k.f_wet, i, fl);
  if (k.f_contact)
    for (int32_t p2 = k.c_off[i]; p2 < k.c_off[i + 1]; ++p2)
      for (int d = 0; d < 3; ++d) fi[d] += k.f_contact[3 * static_cast<int64_t>(k.c_slot[p2]) + d];
  const uint8_t fx = k.fixed[i];
  const double* xi = k.x + 3 * static_cast<int64_t>(i);
  const double* vi = k.v + 3 * static_cast<int64_t>(i);
  for (int d = 0; d < 3; ++d) {
    b.fi[d][p] = fi[d];
    b.fl[d][p] = fl[d];
    b.x[d][p] = xi[d];
    b.v[d][p] = vi[d];
    b.held[d][p] = fx & (1u << d) ? 1.0 : 0.0;
  }
  b.m[p] = m;
}

// Unused lanes p0 .. NL: a free unit mass at rest with no force (finite, never stored).
inline void clear_lanes(NodeBlock& b, int p0) {
  for (int p = p0; p < NL; ++p) {
    for (int d = 0; d < 3; ++d) b.fi[d][p] = b.fl[d][p] = b.x[d][p] = b.v[d][p] = b.held[d][p] = 0.0;
    b.m[p] = 1.0;
  }
}

// The explicit scheme with semi-implicit mass damping, v_new = (v_old (1 - c dt/2) + a dt) /
// (1 + c dt/2) (a1, a2 those factors), x += v_new dt, and the work of loads and damping over
// the mid-step velocity. One division per node (dt / m), not one per component. Out of line:
// one copy of the code for both kernels (the same instructions, so the same rounding).
[[gnu::noinline]] void integrate_block(NodeBlock& b, double dt, double c, double a1, double a2) {
#pragma omp simd
  for (int p = 0; p < NL; ++p) {
    const double m = b.m[p], dt_m = dt / m;
    double wext = 0.0, wdamp = 0.0, s2 = 0.0;
    double bad = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double vo = b.v[d][p];
      double vn = (vo * a1 + (b.fi[d][p] + b.fl[d][p]) * dt_m) * a2;
      vn = b.held[d][p] != 0.0 ? 0.0 : vn;
      const double vm = 0.5 * (vo + vn);
      wext += b.fl[d][p] * vm * dt;
      wdamp += c * m * vm * vm * dt;
      b.v[d][p] = vn;
      b.x[d][p] += vn * dt;
      s2 += vn * vn;
      bad += (vn - vn) + (b.x[d][p] - b.x[d][p]);  // exact 0 unless NaN or Inf (no -ffast-math)
    }
    b.wext[p] = wext;
    b.wdamp[p] = wdamp;
    b.speed2[p] = s2;
    b.bad[p] = bad;
  }
}

[[gnu::always_inline]] inline void store_node(const NodeKernelView& k, int32_t i,
                                              const NodeBlock& b, int p) {
  double* xi = k.x + 3 * static_cast<int64_t>(i);
  double* vi = k.v + 3 * static_cast<int64_t>(i);
  for (int d = 0; d < 3; ++d) {
    vi[d] = b.v[d][p];
    xi[d] = b.x[d][p];
  }
  // Skipping a zero increment changes nothing (the books are never -0) and saves the
  // write-back of two arrays for the unloaded interior nodes.
  if (b.wext[p] != 0.0) k.w_ext[i] += b.wext[p];
  if (b.wdamp[p] != 0.0) k.w_damp[i] += b.wdamp[p];
  if (k.dw_ext) k.dw_ext[i] = b.wext[p];
  if (k.dw_damp) k.dw_damp[i] = b.wdamp[p];
}

// Requests the joint force slots node i will gather: a node's joints on the far side of its
// faces were written by neighbour tets anywhere along the tet order, a pattern the hardware
// prefetcher cannot follow (at 1e5 tets these misses set the node kernel's time).
inline void prefetch_joint_slots(const NodeKernelView& k, int32_t i) {
  if (!k.f_joint) return;
  const Incidence& inc = *k.joint_inc;
  if (k.joint_compact && k.joint_code) {
    for (int32_t p = inc.offset[i]; p < inc.offset[i + 1]; ++p)
      prefetch_line(k.f_joint + (k.joint_code[p] >> 1));
    return;
  }
  for (int32_t p = inc.offset[i]; p < inc.offset[i + 1]; ++p)
    prefetch_line(joint_slot_force(k.f_joint, inc.slot[p], k.joint_compact));
}

constexpr int32_t kPrefetchTets = 2 * kTetLanes;  // fused kernel: tets ahead whose slots are requested
constexpr int32_t kPrefetchNodes = NL;        // node kernel: nodes ahead

// The joint forces tet t's nodes will gather (NodeKernelView::tet_prefetch): 72 B per joint,
// at most two cache lines, so its first and last value. Session 6, in-process A/B at 1e5 tets,
// 1 thread, fused kernel: 9.7 ms against 10.6 with the per-slot prefetch (10.3 with the joints
// whose face B is on the tet only, 11.2 with no prefetch).
inline void prefetch_tet_joints(const NodeKernelView& k, const int32_t* pf, int32_t t) {
  for (int a = 0; a < 4; ++a) {
    const int32_t off = pf[4 * static_cast<int64_t>(t) + a];
    if (off < 0) continue;
    prefetch_line(k.f_joint + off);
    prefetch_line(k.f_joint + off + 8);
  }
}

// True unless a force of lane l is NaN or Inf (exponent bits all set): no branch per value.
inline bool finite_lane(const TetLaneForces& tf, int l) {
  uint64_t bad = 0;
  for (int i = 0; i < 12; ++i) {
    uint64_t bits;
    std::memcpy(&bits, &tf.f[i][l], sizeof bits);
    bad |= static_cast<uint64_t>((bits & kExponent) == kExponent);
  }
  return bad == 0;
}

// Largest |v_new|^2 of lanes 0 .. n of a block (padding lanes excluded).
inline double block_speed2(const NodeBlock& b, int n) {
  double m = 0.0;
  for (int p = 0; p < n; ++p) m = b.speed2[p] > m ? b.speed2[p] : m;
  return m;
}

// True if a lane of the block wrote a non-finite x or v (padding lanes are finite).
inline bool block_bad(const NodeBlock& b) {
  double bad = 0.0;
  for (int p = 0; p < NL; ++p) bad += b.bad[p];
  return bad != 0.0;  // NaN != 0
}

}  // namespace

void node_update(const NodeKernelView& k, double dt) {
  const double c = k.mass_damping;
  const double a1 = 1.0 - 0.5 * c * dt, a2 = 1.0 / (1.0 + 0.5 * c * dt);
  const int32_t nb = (k.n_nodes + NL - 1) / NL;
  double vmax2 = 0.0;  // a max: the same whatever the thread count
  uint64_t bad = 0;
#pragma omp parallel for schedule(static) reduction(max : vmax2) reduction(| : bad) if (k.n_nodes >= k.parallel_min)
  for (int32_t blk = 0; blk < nb; ++blk) {
    const int32_t q0 = blk * NL;
    const int n = k.n_nodes - q0 < NL ? k.n_nodes - q0 : NL;
    for (int32_t q = q0 + kPrefetchNodes; q < q0 + kPrefetchNodes + n && q < k.n_nodes; ++q)
      prefetch_joint_slots(k, k.list ? k.list[q] : q);
    NodeBlock b;
    for (int p = 0; p < n; ++p) gather_node(k, k.list ? k.list[q0 + p] : q0 + p, nullptr, b, p);
    clear_lanes(b, n);
    integrate_block(b, dt, c, a1, a2);
    if (k.max_speed) vmax2 = std::max(vmax2, block_speed2(b, n));
    bad |= block_bad(b) ? 1 : 0;
    for (int p = 0; p < n; ++p) store_node(k, k.list ? k.list[q0 + p] : q0 + p, b, p);
  }
  if (k.max_speed) *k.max_speed = std::sqrt(vmax2);
  if (k.nonfinite && bad) *k.nonfinite = 1;
}

namespace {

// Block q0 .. min(q0 + kTetLanes, end) of tets[0 .. n_tets) of tet_node_update (slots
// prefetched up to n_tets); returns the largest |v_new|^2 of its nodes [m2/s2] (0 unless
// k.max_speed) and whether one of them got a non-finite x or v.
[[gnu::always_inline]] inline NodeRangeResult tet_node_block(const TetKernelView& tk, const int32_t* tets, int32_t n_tets,
                                                    int32_t end, int32_t q0, const NodeKernelView& k, double dt,
                                                    double c, double a1, double a2) {
  constexpr int L = kTetLanes;
  const int n = end - q0 < L ? end - q0 : L;
  const int32_t ahead = q0 + kPrefetchTets, ahead_end = std::min(ahead + n, n_tets);
  if (k.tet_prefetch && k.f_joint) {
    for (int32_t q = ahead; q < ahead_end; ++q) prefetch_tet_joints(k, k.tet_prefetch, tets[q]);
  } else {
    for (int32_t q = ahead; q < ahead_end; ++q)
      for (int a = 0; a < 4; ++a) prefetch_joint_slots(k, tk.tet_nodes[4 * tets[q] + a]);
  }
  TetLaneForces tf;  // a removed tet: zero, as its slots
  tet_lane_forces(tk, tets + q0, n, dt, tf);
  NodeBlock b;
  const bool coded = k.tet_joint_code && k.tet_prefetch && k.joint_compact && k.f_joint;
  for (int l = 0; l < n; ++l) {
    const int32_t t = tets[q0 + l];
    // The non-finite guard searches f_tet first: a bad force goes there to be named.
    if (!finite_lane(tf, l))
      for (int i = 0; i < 12; ++i) tk.f_slot[12 * static_cast<int64_t>(t) + i] = tf.f[i][l];
    const int32_t* nd = tk.tet_nodes + 4 * static_cast<int64_t>(t);
    const uint64_t code = coded ? k.tet_joint_code[t] : kNoTetJointCode;
    const int32_t* row = code != kNoTetJointCode ? k.tet_prefetch + 4 * static_cast<int64_t>(t) : nullptr;
    for (int a = 0; a < 4; ++a)
      gather_node(k, nd[a], &tf.f[3 * a][l], b, 4 * l + a, row, static_cast<uint32_t>(code >> (16 * a)) & 0xffffu);
  }
  clear_lanes(b, 4 * n);
  integrate_block(b, dt, c, a1, a2);
  for (int l = 0; l < n; ++l) {
    const int32_t* nd = tk.tet_nodes + 4 * static_cast<int64_t>(tets[q0 + l]);
    for (int a = 0; a < 4; ++a) store_node(k, nd[a], b, 4 * l + a);
  }
  return {k.max_speed ? block_speed2(b, 4 * n) : 0.0, block_bad(b)};
}

}  // namespace

void tet_node_update(const TetKernelView& tk, const int32_t* tets, int32_t n_tets,
                     const NodeKernelView& k, double dt) {
  constexpr int L = kTetLanes;
  const double c = k.mass_damping;
  const double a1 = 1.0 - 0.5 * c * dt, a2 = 1.0 / (1.0 + 0.5 * c * dt);
  const int32_t nb = (n_tets + L - 1) / L;
  double vmax2 = 0.0;
  bool bad = false;
#pragma omp parallel for schedule(static) reduction(max : vmax2) reduction(|| : bad) if (n_tets >= tk.parallel_min)
  for (int32_t blk = 0; blk < nb; ++blk) {
    const NodeRangeResult r = tet_node_block(tk, tets, n_tets, n_tets, blk * L, k, dt, c, a1, a2);
    vmax2 = std::max(vmax2, r.max_speed2);
    bad = bad || r.nonfinite;
  }
  if (k.max_speed) *k.max_speed = std::sqrt(vmax2);
  if (k.nonfinite && bad) *k.nonfinite = 1;
}

NodeRangeResult tet_node_update_range(const TetKernelView& tk, const int32_t* tets, int32_t n_tets, int32_t t0,
                                      int32_t t1, const NodeKernelView& k, double dt) {
  const double c = k.mass_damping;
  const double a1 = 1.0 - 0.5 * c * dt, a2 = 1.0 / (1.0 + 0.5 * c * dt);
  NodeRangeResult out;
  for (int32_t q0 = t0; q0 < t1; q0 += kTetLanes) {
    const NodeRangeResult r = tet_node_block(tk, tets, n_tets, t1 < n_tets ? t1 : n_tets, q0, k, dt, c, a1, a2);
    out.max_speed2 = std::max(out.max_speed2, r.max_speed2);
    out.nonfinite = out.nonfinite || r.nonfinite;
  }
  return out;
}

// Per node: 3 x 2 offsets (12 B, each read once), mass, flags, x and v read and written
// (105 B); per slot its id (joint slots: gather code) and 3 forces (28 B); w_ext read and
// written at loaded nodes only (boundary-face slots, counted per slot: an upper bound).
// Flops: per node 3 for gravity and 16 per component; per slot 3 adds (joint slots 6: the
// sign, a multiply-add).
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

std::vector<int32_t> make_tet_joint_prefetch(const Topology& t) {
  std::vector<int32_t> pf(4 * static_cast<size_t>(t.tet_count()), -1);  // a tet has 4 faces
  for (int32_t j = 0; j < t.joint_count(); ++j)
    for (int s = 0; s < 2; ++s) {
      int32_t* row = pf.data() + 4 * static_cast<int64_t>(t.joint_tets[2 * j + s]);
      int a = 0;
      while (a < 4 && row[a] >= 0) ++a;
      if (a < 4) row[a] = 9 * j;
    }
  return pf;
}

// Per corner: its joint slots in incidence order, each as the row entry that holds the joint,
// the face-B node of its pair and the side (layout in node_kernel.hpp).
std::vector<uint64_t> make_tet_joint_codes(const Topology& t, const std::vector<int32_t>& pf) {
  constexpr uint64_t kNoSlot = 3u << 2;  // b = 3: no slot
  const Incidence& inc = t.joint_inc;
  std::vector<uint64_t> code(static_cast<size_t>(t.tet_count()), kNoTetJointCode);
  for (int32_t e = 0; e < t.tet_count(); ++e) {
    uint64_t c = 0;
    bool ok = true;
    for (int a = 0; a < 4 && ok; ++a) {
      const int32_t i = t.tet_nodes[4 * static_cast<int64_t>(e) + a];
      const int32_t n = inc.offset[i + 1] - inc.offset[i];
      ok = n <= 3;
      if (t.face_inc.offset[i + 1] > t.face_inc.offset[i]) c |= static_cast<uint64_t>(kCornerOnFace) << (16 * a);
      for (int k = 0; k < 3 && ok; ++k) {
        uint64_t q = kNoSlot;
        if (k < n) {
          const int32_t slot = inc.slot[inc.offset[i] + k], j = slot / 6, s = slot % 6;
          int r = 0;
          while (r < 4 && pf[4 * static_cast<int64_t>(e) + r] != 9 * j) ++r;
          ok = r < 4;
          q = static_cast<uint64_t>(r) | static_cast<uint64_t>(s < 3 ? s : s - 3) << 2 | (s < 3 ? 16u : 0u);
        }
        c |= q << (16 * a + 5 * k);
      }
    }
    if (ok) code[e] = c;
  }
  return code;
}

// Fused kernel over n_fused tets whose 4 nodes are theirs alone: the tet kernel's reads
// (kTetBytes without its 2 x 96 B of slot writes) plus the node update's, without each fused
// node's tet offset (4 B), position read (24 B, already read by the tet part) and tet slot
// (28 B), plus the tet's prefetch list (16 B, NodeKernelView::tet_prefetch, session 6).
// Flops: both kernels' (the tet force enters the sum with the same 3 adds).
// Session 8: the fused nodes' joint gathers read the tet's 8 B of codes (tet_joint_code)
// instead of the joint offsets (4 B per node), the gather codes (4 B per joint slot) and, at
// nodes without boundary-face slots, the face offsets (4 B): taken off for the fused share of
// the nodes (exact when every tet or none is fused, as in the bench's blocks).
double tet_node_update_bytes(const Topology& t, int32_t n_fused) {
  const double share = t.tet_count() > 0 ? static_cast<double>(n_fused) / t.tet_count() : 0.0;
  int64_t no_face = 0;
  for (int32_t i = 0; i < t.n_nodes; ++i) no_face += t.face_inc.offset[i + 1] == t.face_inc.offset[i] ? 1 : 0;
  const double index = 4.0 * (t.n_nodes + static_cast<double>(t.joint_inc.slot.size()) + static_cast<double>(no_face));
  return n_fused * (kTetBytes - 2 * 96.0 + 16.0 + 8.0) + node_update_bytes(t) - 4.0 * n_fused * (4 + 24 + 28) -
         share * index;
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
