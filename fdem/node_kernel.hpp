// Node update: gathers each node's force slots in a fixed order (no atomics, so the result
// does not depend on the thread count), adds gravity, integrates the explicit scheme
// v += a dt, x += v dt with optional mass-proportional damping, and books the work done.
#pragma once
#include <cstdint>
#include <vector>

#include "fdem/tet_kernel.hpp"
#include "fdem/topology.hpp"

namespace jetgroove::fdem {

// Fixed-component flags per node: bit k set = component k held (velocity zero).
constexpr uint8_t kFixX = 1, kFixY = 2, kFixZ = 4, kFixAll = 7;

struct NodeKernelView {
  int32_t n_nodes = 0;
  const Incidence* tet_inc = nullptr;
  const Incidence* joint_inc = nullptr;
  const Incidence* face_inc = nullptr;
  const double* f_tet = nullptr;    // [12T] tet corner forces [N]
  const double* f_joint = nullptr;  // [18J] joint forces [N]; face-B half (JointKernelView)
  bool joint_compact = false;       // f_joint in the compact layout (JointKernelView::compact)
  // [joint_inc slots] optional, compact layout only: slot p's force offset in f_joint times 2,
  // plus 1 for a face-A slot (make_joint_codes): saves decoding 6 j + c at every gather.
  const int32_t* joint_code = nullptr;
  const double* f_face = nullptr;   // [9F] pressure forces on face nodes [N]
  const Incidence* wet_inc = nullptr;  // optional: wetted-surface slots (fracture chain)
  const double* f_wet = nullptr;    // [9 NF] water pressure forces on face nodes [N]
  // optional contact slots (internal forces): node i's slots c_slot[c_off[i] .. c_off[i+1])
  const int32_t* c_off = nullptr;   // [N+1]
  const int32_t* c_slot = nullptr;
  const double* f_contact = nullptr;  // [3 slots] contact forces ON nodes [N]
  const double* mass = nullptr;     // [N] lumped mass [kg]
  const uint8_t* fixed = nullptr;   // [N] kFix* flags
  double gravity[3] = {0, 0, 0};    // [m/s2]
  double mass_damping = 0.0;        // c [1/s]: damping force -c m v
  double* x = nullptr;              // [3N] in/out positions [m]
  double* v = nullptr;              // [3N] in/out velocities (t-dt/2 -> t+dt/2) [m/s]
  double* w_ext = nullptr;          // [N] in/out: += work of loads and gravity [J]
  double* w_damp = nullptr;         // [N] in/out: += work dissipated by mass damping [J]
  double* dw_ext = nullptr;         // [N] out if non-null: this step's increment of w_ext [J]
  double* dw_damp = nullptr;        // [N] out if non-null: this step's increment of w_damp [J]
  int32_t parallel_min = 0;         // run serially below this many nodes
  const int32_t* list = nullptr;    // [n_nodes] node ids to update; null = 0 .. n_nodes-1
  // out if non-null: the largest |v| after the update over the nodes updated [m/s] (the joint
  // screen's displacement book: each node moves |v| dt in the step)
  double* max_speed = nullptr;
  // out if non-null: set to 1 (never cleared) if a position or velocity the kernel wrote is
  // NaN or Inf. The non-finite guard: every node is written every step, so this is the check
  // of all of x and v without a pass of its own (a - a summed in the update: 0 unless NaN or Inf).
  uint8_t* nonfinite = nullptr;
  // [4T] optional, compact layout (fused kernel): per tet, the f_joint offsets (9 j) of the
  // joints on its faces, -1 = none (make_tet_joint_prefetch). The fused kernel requests their
  // forces ahead from this list, two lines per joint, instead of one line per joint slot of
  // each node read through the incidence offsets and gather codes (the loop cost more than it saved).
  const int32_t* tet_prefetch = nullptr;
  // [T] optional, with tet_prefetch (fused kernel): per tet, where its corners' joint forces lie
  // in its tet_prefetch row (make_tet_joint_codes), so a fused node's joint gather needs no
  // incidence offsets and gather codes (~64 B of index data per tet, session 8). A tet coded
  // kNoTetJointCode gathers through joint_inc as before.
  const uint64_t* tet_joint_code = nullptr;
};

// NodeKernelView::tet_joint_code of a tet that cannot be coded (a corner with a joint slot not
// in the tet's row, or more than 3 joint slots: a node shared with other tets).
constexpr uint64_t kNoTetJointCode = ~0ull;

// Work uses the mid-step velocity (v_old + v_new) / 2, which makes the kinetic energy
// telescope exactly in the audit. Nodes go in fixed blocks of 4 kTetLanes list entries
// (gathers scalar, integration SIMD).
void node_update(const NodeKernelView& k, double dt);

// Tet forces and node update fused, for tets whose 4 nodes have no other tet (every
// fracturable tet): each block of kTetLanes tets of tets[0 .. n_tets) computes its corner
// forces (tet_lane_forces, viscous work and energy booked as tet_forces does) and updates its
// 4 kTetLanes nodes with them, as node_update would from their slots (the same sums in the
// same order and the same lane code, so the same result); the forces do not go through
// tk.f_slot (written only when non-finite, for the guard). k.n_nodes and k.list are not used.
// Saves per tet the 96 B of slot writes, their write-allocate and read-back, and the second
// read of the corner positions.
void tet_node_update(const TetKernelView& tk, const int32_t* tets, int32_t n_tets,
                     const NodeKernelView& k, double dt);

// What tet_node_update_range found over its chunk (k.max_speed and k.nonfinite are not written).
struct NodeRangeResult {
  double max_speed2 = 0.0;  // largest |v_new|^2 of the chunk's nodes if k.max_speed, else 0 [m2/s2]
  bool nonfinite = false;   // a position or velocity written is NaN or Inf
};
// tet_node_update, serially, over tets[t0 .. t1) of tets[0 .. n_tets) (t0 a multiple of
// kTetLanes): a chunk of the caller's own parallel region, the same result per tet and node.
NodeRangeResult tet_node_update_range(const TetKernelView& tk, const int32_t* tets, int32_t n_tets, int32_t t0,
                                      int32_t t1, const NodeKernelView& k, double dt);

// NodeKernelView::joint_code for the topology's joint incidence.
std::vector<int32_t> make_joint_codes(const Topology& t);
// NodeKernelView::tet_prefetch for the topology [4T].
std::vector<int32_t> make_tet_joint_prefetch(const Topology& t);
// NodeKernelView::tet_joint_code [T] for the topology and its make_tet_joint_prefetch rows pf:
// bits 16 a .. 16 a + 15 describe corner a's joint slots k = 0, 1, 2 in its incidence order
// (the gather's summation order), 5 bits each at 16 a + 5 k: the row entry e (bits 0-1), the
// face-B node b of the pair (bits 2-3; 3 = no slot), 1 for a face-A slot (bit 4). The force
// of a slot lies at f_joint[pf[4 t + e] + 3 b .. + 3), negated for face A. Bit 16 a + 15: the
// corner has boundary-face slots (face_inc; a corner without skips that gather).
std::vector<uint64_t> make_tet_joint_codes(const Topology& t, const std::vector<int32_t>& pf);

// Work of one node_update over the topology's incidence lists without contact, for the
// bench's roofline (formulas in node_kernel.cpp).
double node_update_bytes(const Topology& t);  // [B]
double node_update_flops(const Topology& t);  // [flop]
// The same for tet_node_update over n_fused tets plus node_update over the other nodes.
double tet_node_update_bytes(const Topology& t, int32_t n_fused);  // [B]
double tet_node_update_flops(const Topology& t, int32_t n_fused);  // [flop]

// Deterministic sums: fixed blocks independent of the thread count, blocks added in order.
// scratch holds the block sums; it grows once and is reused (no allocation in steady state).
double sum_fixed_order(const double* a, int64_t n, std::vector<double>& scratch);
// sum_i 0.5 m_i |v_i|^2 [J], same fixed order.
double kinetic_energy(const double* mass, const double* v, int32_t n_nodes,
                      std::vector<double>& scratch);

}  // namespace jetgroove::fdem
