// Constant-strain tetrahedron kernels: reference geometry, St Venant-Kirchhoff forces with
// finite rotation (F from current and reference edge vectors, so rigid rotations give zero
// stress), optional Munjiza viscous damping, strain energy and Cauchy stress for output.
#pragma once
#include <cstdint>
#include <vector>

#include "fdem/topology.hpp"

namespace jetgroove::fdem {

// One elastic material (a row of the tet material table).
struct TetLaw {
  double rho = 0.0;     // density [kg/m3]
  double young = 0.0;   // E [Pa]
  double poisson = 0.0; // nu [-]
  double lambda = 0.0;  // Lame lambda [Pa]
  double mu = 0.0;      // shear modulus [Pa]
};
TetLaw make_tet_law(double rho, double young, double poisson);

// Reference-configuration data per tet, precomputed once.
struct TetGeometry {
  std::vector<double> dm_inv;  // [9T] inverse of Dm = [X1-X0 | X2-X0 | X3-X0], row-major [1/m]
  std::vector<double> volume;  // [T] reference volume [m3]
  std::vector<double> h;       // [T] mean edge length [m]
};
// Throws NumericsError if a tet has non-positive volume.
TetGeometry make_tet_geometry(const Topology& topo);

// Arrays the force kernel reads and writes (a view; nothing is owned).
struct TetKernelView {
  int32_t n_tets = 0;
  const int32_t* tet_nodes = nullptr;  // [4T]
  const double* dm_inv = nullptr;      // [9T] [1/m]
  const double* volume = nullptr;      // [T] [m3]
  const int32_t* material = nullptr;   // [T] row of laws
  const TetLaw* laws = nullptr;
  const double* eta = nullptr;         // [T] viscous damping coefficient [Pa s]; null = none
  const double* x = nullptr;           // [3N] current positions [m]
  const double* v = nullptr;           // [3N] velocities (at t - dt/2) [m/s]
  double* f_slot = nullptr;            // [12T] out: forces ON the 4 corners [N]
  double* visc_work = nullptr;         // [T] in/out: += viscous dissipation this step [J]
  double* energy = nullptr;            // [T] out if non-null: strain energy now [J]
  int32_t parallel_min = 0;            // run serially below this many tets (OpenMP overhead)
  const uint8_t* skip = nullptr;       // [T] nonzero = removed: nothing written; null = none
  const int32_t* list = nullptr;       // [n_tets] tet ids to evaluate; null = 0 .. n_tets-1
};

// Work per tet and call of tet_forces without damping, for the bench's roofline: reads 4
// node ids, Dm^-1, volume, material (100 B) and 4 positions (96 B, counted in full), writes
// 12 force components (96 B plus 96 B write-allocate). Flops of the lane code: F 54 (edges 9,
// product 45), Green strain 39 (6 entries: E is symmetric), SVK stress 13, P = F S 45,
// corner forces 66.
constexpr double kTetBytes = 16 + 72 + 8 + 4 + 4 * 24 + 2 * 12 * 8;  // [B]
constexpr double kTetFlops = 54 + 39 + 13 + 45 + 66;                 // [flop]

// Tets are evaluated kTetLanes at a time in structure-of-arrays form (one SIMD loop per
// formula). Every tet, in a full block or in a short last block (unused lanes hold a padding
// unit tet), goes through the same lane code, so its forces depend neither on the block it
// falls in nor on the thread count nor on the kernel calling it (tet_forces, tet_node_update).
constexpr int kTetLanes = 8;

// Corner forces of one block of tets, lane-major: f[3 a + c][l] = component c of the force
// ON corner a of the block's tet l [N].
struct TetLaneForces {
  alignas(64) double f[12][kTetLanes];
};

// Writes every tet's corner forces (elastic + viscous) into f_slot; OpenMP over fixed blocks
// of kTetLanes entries of k.list (or of 0 .. n_tets-1).
void tet_forces(const TetKernelView& k, double dt);

// Corner forces of tets ids[0 .. n), n <= kTetLanes, into lanes 0 .. n of out (elastic +
// viscous), their viscous work booked and their strain energy written (if k.energy): what
// tet_forces does per block, for fused kernels. A skipped tet (k.skip) gets zero forces and
// no books.
void tet_lane_forces(const TetKernelView& k, const int32_t* ids, int n, double dt,
                     TetLaneForces& out);

// Cauchy stress per tet, symmetric, stored xx yy zz xy yz xz [Pa], tension positive.
void tet_cauchy_stress(const TetKernelView& k, double* stress6);

// Deformation gradient of one tet (row-major 3x3) [-].
void tet_deformation_gradient(const double* x, const int32_t* nodes, const double* dm_inv,
                              double F[9]);

}  // namespace jetgroove::fdem
