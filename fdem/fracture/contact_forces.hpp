// Contact forces of a detected pair list (per-pair force slots, 8 nodes x 3) and of the paired
// broken joints' friction (6 nodes x 3 each), for gather assembly; friction history carried
// while a pair or joint persists; the node -> slot incidence the solver gathers through.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "fdem/fracture/bonded_friction.hpp"
#include "fdem/fracture/contact_potential.hpp"

namespace jetgroove::fdem {

struct ContactTotals {
  int32_t touching = 0;     // pairs in contact
  int32_t slipping = 0;     // pairs at the Coulomb limit
  double dissipated = 0.0;  // friction work of this evaluation [J]
  double damping_dissipated = 0.0;  // normal damping work of this evaluation [J]
  int32_t bonded_touching = 0;  // paired broken joints in compression
  int32_t bonded_slipping = 0;  // ... at the Coulomb limit somewhere
  int32_t skipped = 0;  // pairs not evaluated: provably still apart (compute's `moved`)
};

class ContactForces {
public:
  // tet_nodes: [4T] node ids (copied); n_nodes: N.
  ContactForces(std::span<const int32_t> tet_nodes, int32_t n_nodes, ContactLaw law);

  // Adopts a new sorted pair list [2P] (ContactDetector::pairs()); friction history of pairs
  // present in the previous list is kept, new pairs start at zero. Rebuilds the incidence.
  // Allocates only when the list grew beyond its previous capacity.
  void set_pairs(std::span<const int32_t> pairs);
  // Adopts the paired broken joints [Q] sorted by joint id (friction only: their normal
  // compression stays with the joint law), at positions x [3N] [m]: entries already present
  // keep their slip anchors, new ones start at zero force. Rebuilds the incidence.
  void set_bonded(std::span<const BondedFace> faces, std::span<const double> x);
  // Evaluates every pair and every bonded joint at positions x [3N] [m] and velocities v
  // [3N] [m/s] over the step dt [s] into the slots. Parallel over pairs, no allocation.
  // moved: a bound on every node's displacement since the last set_pairs [m] (the detector's
  // max_displacement(); negative: none known). With it, a pair that a plane separated with
  // clearance g at its last evaluation (the box test's axis or the face test's face plane,
  // PotentialContact::clearance), when the bound was m0, is skipped while moved < g/2 - m0
  // (less small margins): the same plane still separates the tets, so they would give zero
  // force again, and the pair's slots, history and state already hold exactly that.
  // Checkpoint restore (fdem/crater_state.cpp): adopts a saved pair list [2P] with its
  // friction history [3P] [N], bonded entries [Q] with their slip anchors [9Q] [m] and the
  // slots [24P + 18Q] [N], exactly as pairs(), friction_history(), bonded(), bonded_anchors()
  // and slots() returned them. Rebuilds the incidence. InternalError on inconsistent sizes.
  void restore(std::span<const int32_t> pairs, std::span<const double> ft,
               std::span<const BondedFace> bonded, std::span<const double> anchors,
               std::span<const double> slots);
  ContactTotals compute(std::span<const double> x, std::span<const double> v, double dt,
                        double moved = -1.0);
  // Off: every pair is evaluated at every compute (for measuring the skip; on by default).
  void set_skip_apart(bool on) { skip_apart_ = on; }
  // f [3N] += contact force of every node [N], summed over its slots in increasing slot order
  // (independent of the thread count).
  void gather(std::span<double> f) const;
  // Power of the contact forces in the slots at nodal velocities v [3N] [m/s] [W]: summed per
  // pair, then over pairs in pair order (thread-count independent). Integrated over time it is
  // the contact work the energy audit needs (stored contact energy + friction dissipation).
  double power(std::span<const double> v);

  int32_t pair_count() const { return static_cast<int32_t>(pairs_.size() / 2); }
  int32_t bonded_count() const { return static_cast<int32_t>(bonded_.size()); }
  const std::vector<BondedFace>& bonded() const { return bonded_; }
  const std::vector<double>& bonded_anchors() const { return anchor_; }  // [9Q] [m]
  const std::vector<int32_t>& pairs() const { return pairs_; }  // [2P]
  // [24P + 18Q] slot s = 8 p + k, k < 4 the corners of tet pairs[2p], k >= 4 of pairs[2p+1];
  // then slot 8P + 6 q + k for node k of bonded entry q [N]
  const std::vector<double>& slots() const { return slots_; }
  const std::vector<double>& friction_history() const { return ft_; }  // [3P] on tet a [N]
  // Node -> slot lists (CSR over N nodes, slot ids increasing within a node).
  const std::vector<int32_t>& incidence_offset() const { return inc_off_; }  // [N+1]
  const std::vector<int32_t>& incidence_slot() const { return inc_slot_; }  // [8P + 6Q]
  const ContactLaw& law() const { return law_; }

private:
  void build_incidence();
  void size_slots();
  int32_t slot_node(size_t s) const;  // node of slot s

  std::vector<int32_t> tet_nodes_;
  int32_t n_nodes_;
  ContactLaw law_;
  std::vector<int32_t> pairs_, old_pairs_;
  std::vector<double> ft_, old_ft_;  // [3P]
  std::vector<double> slots_;        // [24P]
  std::vector<double> diss_;         // [P] friction work per pair [J]
  std::vector<double> ddiss_;        // [P] damping work per pair [J]
  std::vector<double> power_;        // [P] scratch of power() [W]
  std::vector<uint8_t> state_;       // [P] bit 0 touching, bit 1 slipping
  std::vector<double> apart_limit_;  // [P] skip while compute's moved is below this [m] (-1: evaluate)
  bool skip_apart_ = true;
  std::vector<BondedFace> bonded_, old_bonded_;  // [Q]
  std::vector<double> anchor_, old_anchor_;      // [9Q] slip anchors [m]
  std::vector<double> bdiss_;                    // [Q] friction work per entry [J]
  std::vector<uint8_t> bstate_;                  // [Q] bit 0 touching, bit 1 slipping
  std::vector<int32_t> inc_off_, inc_slot_, cursor_;
};

}  // namespace jetgroove::fdem
