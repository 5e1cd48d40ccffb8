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
  double* f_slot = nullptr;              // [18J] out: forces ON the 6 nodes [N]
  double* dissipated = nullptr;          // [J] in/out: += fracture energy dissipated [J]
  double* energy = nullptr;              // [J] out if non-null: joint elastic energy now [J]
  int32_t parallel_min = 0;              // run serially below this many joints
  const uint8_t* skip = nullptr;         // [J] nonzero = off (a tet removed); null = none
};

void joint_forces_all(const JointKernelView& k);

}  // namespace jetgroove::fdem
