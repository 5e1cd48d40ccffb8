// The assembled FDEM problem: topology, reference geometry, materials, masses, constraints
// and loads. Built once (model_builder.hpp or by hand in tests); the solver only reads it,
// except the pressure loads' scratch buffers.
#pragma once
#include <cstdint>
#include <vector>

#include "fdem/joints/joint_element.hpp"
#include "fdem/loads.hpp"
#include "fdem/node_kernel.hpp"
#include "fdem/tet_kernel.hpp"
#include "fdem/topology.hpp"

namespace jetgroove::fdem {

struct Model {
  Topology topo;
  TetGeometry geom;
  std::vector<TetLaw> laws;           // tet material table
  std::vector<double> damping_ratio;  // [laws] Munjiza viscous damping ratio xi [-] (0 = off)
  std::vector<int32_t> tet_material;  // [T] row of laws
  std::vector<int32_t> tet_grain;     // [T] grain id (-1 = none) [-]
  std::vector<JointProps> joint_props;  // joint material table
  std::vector<int32_t> joint_prop;      // [J] row of joint_props
  std::vector<double> joint_h;          // [J] mean of the two tets' mean edge lengths [m]
  std::vector<double> mass;             // [N] lumped mass, rho V / 4 per tet corner [kg]
  std::vector<uint8_t> fixed;           // [N] kFix* flags
  std::vector<PressureLoad> loads;      // boundary pressures (confinement, Pb, jet, ...)
  AbsorbingFaces absorbing;             // viscous absorbing boundary (fdem.loads.absorbing)
  double gravity[3] = {0, 0, 0};        // [m/s2]
};

// Fills geom, mass, joint_h and default-sized fixed/material/grain arrays from topo and laws
// (tet_material must be set, or is set to 0 everywhere if empty). Validates sizes.
void finish_model(Model& m);

// Bytes held by the model's arrays (topology, geometry, materials, masses, loads' face
// lists) [B]; the solver state is counted separately (bench, docs/fdem.md Performance).
double model_memory_bytes(const Model& m);

// Viscous coefficient per tet eta = xi 2 h sqrt(E rho) [Pa s]; empty if every xi is 0.
std::vector<double> viscous_coefficients(const Model& m);

// A tet kernel view of the model's own arrays (every tet, connectivity, Dm^-1, volumes,
// materials, laws); the caller adds the state (x, v, f_slot, ...) and the options.
TetKernelView model_tet_view(const Model& m);
// A node kernel view of the model's own arrays (every node, the tet / joint / boundary-face
// incidence, masses, constraints, gravity); the caller adds the state and the force slots.
NodeKernelView model_node_view(const Model& m);

}  // namespace jetgroove::fdem
