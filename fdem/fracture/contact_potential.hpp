// Distributed-potential penalty contact between two tetrahedra (Munjiza) and Coulomb friction
// with a tangential penalty: the per-pair kernel. Formulation and its derivation: docs/fdem.md
// "Contact, wetted surface and fragments".
#pragma once
#include <cstdint>

namespace jetgroove::fdem {

struct ContactLaw {
  double normal_penalty;      // p_n [Pa]: force = p_n * integral of the potential gradients
  double tangential_penalty;  // p_t [Pa]: tangential stiffness k_t = p_t * area / h [N/m]
  double friction;            // Coulomb coefficient mu [-] (e.g. the joints' tan(phi))
  // Viscous normal damping c [Pa s/m]: f = -c A v_n n at the contact point, limited so that
  // the total normal force never pulls (0 = off).
  double normal_damping = 0.0;
};

// Normal (potential) part of the contact of tets a and b.
struct PotentialContact {
  double force[3] = {0, 0, 0};    // resultant on tet a [N]; tet b gets -force
  double area = 0.0;              // mean of the areas of a's surface inside b and b's inside a [m2]
  double point_a[4] = {0, 0, 0, 0};  // barycentric coordinates in a of the contact point [-]
  double point_b[4] = {0, 0, 0, 0};  // ... in b (force-weighted centroid of the tractions)
  bool touching = false;          // the tets overlap with a non-zero pressure
  // > 0: a plane separates the tets with this gap [m] (the axis of the box test, or the face
  // plane the face test rejected them by); 0: none found (touching, or the clipping gave zero).
  double clearance = 0.0;
};

// xa, xb: [12] corner coordinates, xyz per corner [m] (either orientation). penalty: p_n [Pa].
// f: [24] forces on a's corners then b's corners [N], overwritten. The potential of a tet is
// phi = 4 min(barycentric) (0 on its surface, 1 at the centroid, linear on the 4 centroid-face
// sub-tets); the force on a is p_n * integral over the overlap of (grad phi_a - grad phi_b) dV,
// evaluated exactly as surface integrals of phi_b over a's faces inside b and of phi_a over
// b's faces inside a. Each traction sample acts at one point on both tets: linear and angular
// momentum are conserved to round-off.
PotentialContact potential_contact(const double xa[12], const double xb[12], double penalty,
                                   double f[24]);

// Coulomb friction with a tangential penalty, incremental form. ft: [3] tangential force on
// tet a [N], the pair's history (in/out). n: [3] unit contact normal; normal_force: N >= 0
// [N]; du: [3] displacement increment of a relative to b at the contact point [m]; kt:
// tangential stiffness [N/m]. The history is first rotated into the current tangent plane
// (magnitude kept), then ft -= kt du_t, then capped at mu N (slip). Returns the energy
// dissipated by slip in this increment [J]; *slipping tells whether the cap was active.
double coulomb_friction(const double n[3], double normal_force, const double du[3], double kt,
                        double mu, double ft[3], bool* slipping);

struct PairEval {
  double normal_force = 0.0;      // |potential force| N [N]
  double tangential_force = 0.0;  // |ft| [N]
  double dissipated = 0.0;        // friction work of this call [J]
  double damping_dissipated = 0.0;  // normal damping work of this call [J]
  double area = 0.0;              // contact area [m2]
  bool touching = false, slipping = false;
  double clearance = 0.0;         // PotentialContact::clearance [m]
};

// Mean edge length of a tet from its corner coordinates xt [12] [m].
double tet_edge_mean(const double xt[12]);

// Largest separation of the axis-aligned boxes of tets xa, xb [12] along an axis [m]; <= 0
// when they overlap (potential_contact gives zero force when it is > 0).
double box_gap(const double xa[12], const double xb[12]);

// Full pair: potential normal force plus friction, at positions xa, xb [12] [m] with corner
// velocities va, vb [12] [m/s] over the step dt [s]. k_t = p_t * area / h, h the mean edge
// length of the two tets; the Coulomb cap uses the potential normal force (damping excluded). ft: [3] the pair's friction history (reset to 0 when apart). f:
// [24] forces on a's corners then b's [N], overwritten.
PairEval contact_pair(const double xa[12], const double xb[12], const double va[12],
                      const double vb[12], double dt, const ContactLaw& law, double ft[3],
                      double f[24]);

}  // namespace jetgroove::fdem
