// Joint force kernel: evaluates every 6-node joint (law in fdem/joints/) into its own force
// slots, accumulating the fracture energy dissipated per joint. OpenMP over joints.
#pragma once
#include <cstdint>

#include "fdem/joints/joint_element.hpp"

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
  // opposite, bitwise), and the node kernel reads them so (joint_slot_force in node_kernel).
  // The A half keeps whatever it held (zero from allocation); nothing reads it.
  double* f_slot = nullptr;
  double* dissipated = nullptr;          // [J] in/out: += fracture energy dissipated [J]
  double* energy = nullptr;              // [J] out if non-null: joint elastic energy now [J]
  int32_t parallel_min = 0;              // run serially below this many joints
  const uint8_t* skip = nullptr;         // [J] nonzero = off (a tet removed); null = none
};

void joint_forces_all(const JointKernelView& k);

// Work of the kernel per joint and call on the intact path, for the bench's roofline
// (formulas in joint_kernel.cpp): bytes moved to and from memory, double-precision flops.
constexpr double kJointIntactBytes = 6 * 4 + 8 + 4 + 3 * 24 + 2 * 9 * 8 + 6 * 3 * 8;  // [B]
constexpr double kJointIntactFlops = 36 + 18 + 3 * (9 * 2 + 5 + 6 + 8 + 9) + 3 * 9 * 2 + 10;

}  // namespace jetgroove::fdem
