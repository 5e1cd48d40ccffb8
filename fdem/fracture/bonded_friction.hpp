// Coulomb friction across a broken joint whose faces still pair: the joint law keeps their
// normal compression (same k_n as intact), this kernel adds the friction the broken law lacks.
// The joint-side half of the joint-to-contact hand-over (docs/fdem.md, Contact, hand-over).
#pragma once
#include <cstdint>

namespace jetgroove::fdem {

// One broken, still paired joint (nodes in the joint's layout: 0-2 face A, 3-5 the
// coincident copies on face B).
struct BondedFace {
  int32_t joint = 0;      // joint id (sort key: friction history follows it across lists)
  int32_t nodes[6] = {};  // node ids
  double kn = 0.0;        // normal penalty per area of the joint, p_n / h [Pa/m]
  double kt = 0.0;        // tangential stiffness per area, p_t / h [Pa/m]
  double mu = 0.0;        // Coulomb coefficient [-]
};

struct BondedEval {
  double normal_force = 0.0;  // compressive normal force of the joint's broken law [N]
  double dissipated = 0.0;    // friction work of this call [J]
  bool touching = false;      // some point in compression
  bool slipping = false;      // some point at the Coulomb limit
  bool open = false;          // every point strictly open (the pair can go to contact)
};

// Same gap measure as the joint element (fdem/joints/joint_element.hpp: node-pair gaps in the
// frame of the current mid-surface, 3 points at barycentric (2/3, 1/6, 1/6) and permutations,
// weight area / 3), so the normal force is exactly the broken joint's compression. Per point:
// sigma_c = k_n max(-dn, 0); tangential traction on face B t = -k_t (s - a), s the slip, a the
// slip anchor (history, [9] in/out, 3 per point, in m), capped at mu sigma_c (the anchor
// follows when slipping); an open point resets its anchor to s (no force, no memory).
// x: [18] node coordinates [m]; f: [18] forces ON the 6 nodes [N], overwritten.
BondedEval bonded_friction(const double x[18], const BondedFace& b, double anchor[9],
                           double f[18]);

// True if every point of the joint at x [18] [m] is strictly open (dn > 0): the broken law's
// force and energy are then exactly 0, so the faces can go to contact without a jump.
bool bonded_open(const double x[18]);

// Slip vectors of the 3 points at x [18] [m] into s [9] [m] (to start an anchor at zero force).
void bonded_slip(const double x[18], double s[9]);

}  // namespace jetgroove::fdem
