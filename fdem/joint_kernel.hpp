// Joint force kernel: evaluates every 6-node joint (law in fdem/joints/) into its own force
// slots, accumulating the fracture energy dissipated per joint. OpenMP over joints.
#pragma once
#include <cstdint>
#include <vector>

#include "fdem/joints/joint_element.hpp"
#include "fdem/topology.hpp"

namespace jetgroove::fdem {

struct JointKernelView {
  int32_t n_joints = 0;
  const int32_t* joint_nodes = nullptr;  // [6J] (see Topology)
  const double* h = nullptr;             // [J] characteristic length of the adjacent tets [m]
  const int32_t* prop = nullptr;         // [J] row of props
  const JointProps* props = nullptr;
  const double* x = nullptr;             // [3N] current positions [m]
  JointPointState* state = nullptr;      // [kJointPoints J] in/out: damage history
  // [18J] out: forces ON the 6 nodes [N]. Only the face-B half (slots 6j+3 .. 6j+5) is
  // written: the face-A forces are exactly their negatives (each pair's forces are equal and
  // opposite, bitwise), and the node kernel reads them so (gather_joint in node_kernel).
  // Layout: compact = false: joint j's face B at f_slot[18j + 9 .. 18j + 18) (the slot
  // layout of Topology; the rest is not read); compact = true: at f_slot[9j .. 9j + 9), so
  // the kernel writes and the node kernel reads 72 contiguous bytes per joint (no half-used
  // cache lines). Joints switched off (skip) get zeros in the layout of the call.
  double* f_slot = nullptr;
  double* dissipated = nullptr;          // [J] in/out: += fracture energy dissipated [J]
  double* energy = nullptr;              // [J] out if non-null: joint elastic energy now [J]
  int32_t parallel_min = 0;              // run serially below this many joints
  const uint8_t* skip = nullptr;         // [J] nonzero = off (a tet removed); null = none
  // [J] in/out, optional: 1 once a point of the joint has softening progress D > 0 (set by
  // the kernel when the law raises it), 0 = every point at D = 0. Replaces the read of the 72
  // bytes of point states per joint on the intact path; must agree with `state` on entry
  // (mark_damaged_joints). Null: the kernel reads the states.
  uint8_t* damaged = nullptr;
  bool compact = false;  // layout of f_slot (above)
  // [J] optional: 1 = the joint's strength check is provably passed for now (screen_joints):
  // a block of kJointLanes joints all screened (or off the intact path) skips the strength
  // parameter loads and the check; forces are computed as without. Null: every joint checked.
  const uint8_t* screened = nullptr;
};

// Joints are evaluated in fixed blocks of kJointLanes (SIMD lanes of the intact path); the
// blocks, not the thread count, decide how a joint is computed, so results do not depend on it.
constexpr int kJointLanes = 8;

void joint_forces_all(const JointKernelView& k);
// The same, serially, for joints j0 .. j1 except those with exclude[j] != 0 (null: none),
// and, threaded over fixed blocks, for the joints list[0 .. n). Every joint is computed by
// the same lane code whatever its block, so all three give the same forces bitwise.
void joint_forces_range(const JointKernelView& k, int32_t j0, int32_t j1, const uint8_t* exclude);
void joint_forces_list(const JointKernelView& k, const int32_t* list, int32_t n);

// Bound-based joint screen (fdem.joints.screen_interval, docs/fdem.md Performance): an upper
// bound of the strength utilisation of an intact joint (x[18] its node positions [m], h [m])
// over every configuration whose nodes lie within `radius` [m] of x: the largest over its
// points of the normal traction / T and the slip traction / the Mohr-Coulomb strength, with
// the gap change (2 radius) and the normal's rotation bounded. Below 1 no point can leave its
// strength surface (the intact path's check passes) while no node has moved further.
double joint_screen_bound(const double x[18], double h, const JointProps& p, double radius);
// A joint is screened when its bound is at most this (the margin covers rounding) [-].
constexpr double kScreenLimit = 1.0 - 1e-6;
// screened[j] = 1 for each joint on the intact path (not skipped, every point at D = 0, per
// k.damaged or k.state) whose bound at k.x is <= kScreenLimit, else 0; returns their count.
int32_t screen_joints(const JointKernelView& k, double radius, uint8_t* screened);

// damaged[j] = 1 if a point of joint j has D > 0, else 0 (n_joints entries of st / 3).
void mark_damaged_joints(const JointPointState* st, int32_t n_joints, uint8_t* damaged);

// Work of the kernel per joint and call on the intact path in the compact layout, for the
// bench's roofline (formulas in joint_kernel.cpp): bytes moved to and from memory,
// double-precision flops.
constexpr double kJointIntactBytes = 6 * 4 + 8 + 4 + 1 + 2 * 9 * 8 + 6 * 3 * 8;  // [B]
constexpr double kJointIntactFlops = 36 + 18 + 3 * (9 * 2 + 5 + 6 + 8 + 9) + 3 * 9 * 2 + 10;

}  // namespace jetgroove::fdem
