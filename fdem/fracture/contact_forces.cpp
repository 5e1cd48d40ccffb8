// Batched contact forces over a pair list (see contact_forces.hpp).
#include "fdem/fracture/contact_forces.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.hpp"
#include "fdem/fracture/parallel.hpp"

namespace jetgroove::fdem {

ContactForces::ContactForces(std::span<const int32_t> tet_nodes, int32_t n_nodes, ContactLaw law)
    : tet_nodes_(tet_nodes.begin(), tet_nodes.end()), n_nodes_(n_nodes), law_(law) {
  if (!(law.normal_penalty > 0.0) || law.tangential_penalty < 0.0 || law.friction < 0.0 ||
      law.normal_damping < 0.0)
    throw common::ConfigError("ContactForces: expected normal_penalty > 0 [Pa], "
                              "tangential_penalty >= 0 [Pa], friction >= 0 [-] and "
                              "normal_damping >= 0 [Pa s/m]");
  for (int32_t id : tet_nodes_)
    if (id < 0 || id >= n_nodes)
      throw common::ConfigError("ContactForces: tet node id " + std::to_string(id) +
                                " outside [0, " + std::to_string(n_nodes) + ")");
  inc_off_.assign(static_cast<size_t>(n_nodes) + 1, 0);
}

void ContactForces::set_pairs(std::span<const int32_t> pairs) {
  for (size_t p = 2; p + 1 < pairs.size(); p += 2)
    if (pairs[p - 2] > pairs[p] || (pairs[p - 2] == pairs[p] && pairs[p - 1] >= pairs[p + 1]))
      throw common::InternalError("ContactForces::set_pairs: pairs must be sorted by (a, b)");
  old_pairs_.swap(pairs_);
  old_ft_.swap(ft_);
  pairs_.assign(pairs.begin(), pairs.end());
  const size_t np = pairs_.size() / 2, no = old_pairs_.size() / 2;
  ft_.assign(3 * np, 0.0);
  // Both lists are sorted by (a, b): one merge pass carries the history of persisting pairs.
  size_t o = 0;
  for (size_t p = 0; p < np; ++p) {
    const int64_t key = (int64_t(pairs_[2 * p]) << 32) | uint32_t(pairs_[2 * p + 1]);
    while (o < no && ((int64_t(old_pairs_[2 * o]) << 32) | uint32_t(old_pairs_[2 * o + 1])) < key)
      ++o;
    if (o < no && ((int64_t(old_pairs_[2 * o]) << 32) | uint32_t(old_pairs_[2 * o + 1])) == key)
      std::copy_n(&old_ft_[3 * o], 3, &ft_[3 * p]);
  }
  diss_.assign(np, 0.0);
  ddiss_.assign(np, 0.0);
  state_.assign(np, 0);
  apart_limit_.assign(np, -1.0);  // the displacement bound restarts with the list
  size_slots();
  build_incidence();
}

void ContactForces::set_bonded(std::span<const BondedFace> faces, std::span<const double> x) {
  if (x.size() != 3 * static_cast<size_t>(n_nodes_))
    throw common::InternalError("ContactForces::set_bonded: x must be 3N long");
  for (size_t q = 1; q < faces.size(); ++q)
    if (faces[q - 1].joint >= faces[q].joint)
      throw common::InternalError("ContactForces::set_bonded: entries must be sorted by joint");
  for (const BondedFace& b : faces)
    for (int32_t id : b.nodes)
      if (id < 0 || id >= n_nodes_)
        throw common::InternalError("ContactForces::set_bonded: node id out of range");
  old_bonded_.swap(bonded_);
  old_anchor_.swap(anchor_);
  bonded_.assign(faces.begin(), faces.end());
  anchor_.assign(9 * bonded_.size(), 0.0);
  size_t o = 0;  // both lists sorted by joint id: one merge pass carries the anchors
  for (size_t q = 0; q < bonded_.size(); ++q) {
    while (o < old_bonded_.size() && old_bonded_[o].joint < bonded_[q].joint) ++o;
    if (o < old_bonded_.size() && old_bonded_[o].joint == bonded_[q].joint) {
      std::copy_n(&old_anchor_[9 * o], 9, &anchor_[9 * q]);
      continue;
    }
    double xl[18];  // a new entry starts anchored where it is: zero friction force
    for (int a = 0; a < 6; ++a)
      for (int d = 0; d < 3; ++d) xl[3 * a + d] = x[3 * bonded_[q].nodes[a] + d];
    bonded_slip(xl, &anchor_[9 * q]);
  }
  bdiss_.assign(bonded_.size(), 0.0);
  bstate_.assign(bonded_.size(), 0);
  size_slots();
  build_incidence();
}

void ContactForces::restore(std::span<const int32_t> pairs, std::span<const double> ft,
                            std::span<const BondedFace> bonded, std::span<const double> anchors,
                            std::span<const double> slots) {
  if (pairs.size() % 2 != 0 || ft.size() != 3 * (pairs.size() / 2) || anchors.size() != 9 * bonded.size() ||
      slots.size() != 3 * (4 * pairs.size() + 6 * bonded.size()))
    throw common::InternalError("ContactForces::restore: inconsistent pair, history, anchor or slot sizes");
  const int32_t nt = static_cast<int32_t>(tet_nodes_.size() / 4);
  for (int32_t t : pairs)
    if (t < 0 || t >= nt) throw common::InternalError("ContactForces::restore: tet id out of range");
  set_pairs(pairs);  // checks the order, sizes the per-pair arrays
  std::copy(ft.begin(), ft.end(), ft_.begin());
  bonded_.assign(bonded.begin(), bonded.end());
  for (size_t q = 0; q < bonded_.size(); ++q)
    for (int32_t id : bonded_[q].nodes)
      if (id < 0 || id >= n_nodes_ || (q > 0 && bonded_[q - 1].joint >= bonded_[q].joint))
        throw common::InternalError("ContactForces::restore: bonded entries out of order or node id out of range");
  anchor_.assign(anchors.begin(), anchors.end());
  bdiss_.assign(bonded_.size(), 0.0);
  bstate_.assign(bonded_.size(), 0);
  size_slots();
  std::copy(slots.begin(), slots.end(), slots_.begin());
  // The restored slots may hold forces before the next compute(): power() counts every pair.
  std::fill(state_.begin(), state_.end(), uint8_t{1});
  build_incidence();
}

void ContactForces::size_slots() {
  const size_t n = 8 * pairs_.size() / 2 + 6 * bonded_.size();
  slots_.assign(3 * n, 0.0);
  power_.assign(pairs_.size() / 2 + bonded_.size(), 0.0);
}

int32_t ContactForces::slot_node(size_t s) const {
  const size_t pair_slots = 4 * pairs_.size();
  if (s < pair_slots) return tet_nodes_[4 * pairs_[2 * (s / 8) + (s % 8) / 4] + s % 4];
  const size_t b = s - pair_slots;
  return bonded_[b / 6].nodes[b % 6];
}

void ContactForces::build_incidence() {
  const size_t n = slots_.size() / 3;
  std::fill(inc_off_.begin(), inc_off_.end(), 0);
  for (size_t s = 0; s < n; ++s) ++inc_off_[slot_node(s) + 1];
  for (int32_t i = 0; i < n_nodes_; ++i) inc_off_[i + 1] += inc_off_[i];
  inc_slot_.resize(n);
  cursor_.assign(inc_off_.begin(), inc_off_.end() - 1);
  for (size_t s = 0; s < n; ++s)  // increasing slot order, so each node's list is sorted
    inc_slot_[cursor_[slot_node(s)]++] = static_cast<int32_t>(s);
}

namespace {

// The limit of compute's `moved` below which tets xa, xb stay apart, from the clearance g of
// the plane that separated them (PotentialContact::clearance) and the bound m0 at which it was
// measured: every point of either tet moves by at most m0 + moved, so the same fixed plane
// still separates them, by g - 2 (m0 + moved), while that is positive. The limit keeps
// 1e-12 of the pair's largest coordinate of it (~1e4 times the rounding of the barycentric
// coordinates in the face tests and the clipping, so a pair separated by that much gives
// zero force whichever test rejects it), and a relative 1e-9 for the rounding of g, of the
// bound and of this subtraction. -1 if no separating plane was found.
double apart_limit(double clearance, const double xa[12], const double xb[12], double m0) {
  double big = 0.0;
  for (int k = 0; k < 12; ++k) big = std::max({big, std::abs(xa[k]), std::abs(xb[k])});
  const double g = clearance - 1e-12 * big;
  return g > 0.0 ? 0.5 * g * (1.0 - 1e-9) - m0 : -1.0;
}

}  // namespace

ContactTotals ContactForces::compute(std::span<const double> x, std::span<const double> v,
                                     double dt, double moved) {
  if (x.size() != 3 * static_cast<size_t>(n_nodes_) || v.size() != x.size())
    throw common::InternalError("ContactForces::compute: x and v must be 3N long");
  const int32_t np = pair_count();
  const bool skip = skip_apart_ && moved >= 0.0;
  int32_t skipped = 0;
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : skipped) if(np >= kParallelMinPairs)
  for (int32_t p = 0; p < np; ++p) {
    if (skip && moved < apart_limit_[p]) {
      ++skipped;
      continue;
    }
    double xa[12], xb[12], va[12], vb[12];
    const int32_t* na = &tet_nodes_[4 * pairs_[2 * p]];
    const int32_t* nb = &tet_nodes_[4 * pairs_[2 * p + 1]];
    for (int c = 0; c < 4; ++c)
      for (int d = 0; d < 3; ++d) {
        xa[3 * c + d] = x[3 * na[c] + d];
        xb[3 * c + d] = x[3 * nb[c] + d];
        va[3 * c + d] = v[3 * na[c] + d];
        vb[3 * c + d] = v[3 * nb[c] + d];
      }
    double* f = &slots_[24 * static_cast<size_t>(p)];
    const PairEval ev = contact_pair(xa, xb, va, vb, dt, law_, &ft_[3 * p], f);
    diss_[p] = ev.dissipated;
    ddiss_[p] = ev.damping_dissipated;
    state_[p] = static_cast<uint8_t>((ev.touching ? 1 : 0) | (ev.slipping ? 2 : 0));
    if (skip) apart_limit_[p] = ev.touching ? -1.0 : apart_limit(ev.clearance, xa, xb, moved);
  }
  const int32_t nq = bonded_count();
  double* bslots = slots_.data() + 24 * static_cast<size_t>(np);
#pragma omp parallel for schedule(static) if(nq >= kParallelMinCheap)
  for (int32_t q = 0; q < nq; ++q) {
    double xl[18];
    for (int a = 0; a < 6; ++a)
      for (int d = 0; d < 3; ++d) xl[3 * a + d] = x[3 * bonded_[q].nodes[a] + d];
    const BondedEval ev = bonded_friction(xl, bonded_[q], &anchor_[9 * q], bslots + 18 * q);
    bdiss_[q] = ev.dissipated;
    bstate_[q] = static_cast<uint8_t>((ev.touching ? 1 : 0) | (ev.slipping ? 2 : 0));
  }
  ContactTotals t;  // serial sums in pair order: independent of the thread count
  t.skipped = skipped;
  for (int32_t p = 0; p < np; ++p) {
    t.dissipated += diss_[p];
    t.damping_dissipated += ddiss_[p];
    t.touching += state_[p] & 1;
    t.slipping += (state_[p] >> 1) & 1;
  }
  for (int32_t q = 0; q < nq; ++q) {
    t.dissipated += bdiss_[q];
    t.bonded_touching += bstate_[q] & 1;
    t.bonded_slipping += (bstate_[q] >> 1) & 1;
  }
  return t;
}

void ContactForces::gather(std::span<double> f) const {
  if (f.size() != 3 * static_cast<size_t>(n_nodes_))
    throw common::InternalError("ContactForces::gather: f must be 3N long");
#pragma omp parallel for schedule(static) if(n_nodes_ >= kParallelMinCheap)
  for (int32_t i = 0; i < n_nodes_; ++i) {
    double s[3] = {0, 0, 0};
    for (int32_t k = inc_off_[i]; k < inc_off_[i + 1]; ++k)
      for (int d = 0; d < 3; ++d) s[d] += slots_[3 * inc_slot_[k] + d];
    for (int d = 0; d < 3; ++d) f[3 * i + d] += s[d];
  }
}

double ContactForces::power(std::span<const double> v) {
  if (v.size() != 3 * static_cast<size_t>(n_nodes_))
    throw common::InternalError("ContactForces::power: v must be 3N long");
  // Entry e (pairs, then bonded joints) owns a contiguous run of slots: 8 or 6 nodes. A pair
  // that was not touching at the last compute() has zero forces, so zero power, exactly.
  const int32_t np = pair_count(), ne = np + bonded_count();
#pragma omp parallel for schedule(static) if(ne >= kParallelMinCheap)
  for (int32_t e = 0; e < ne; ++e) {
    if (e < np && !(state_[e] & 1)) {
      power_[e] = 0.0;
      continue;
    }
    const size_t ue = static_cast<size_t>(e), unp = static_cast<size_t>(np);
    const size_t first = e < np ? 8 * ue : 8 * unp + 6 * (ue - unp);
    const size_t count = e < np ? 8 : 6;
    double w = 0.0;
    for (size_t s = first; s < first + count; ++s) {
      const int32_t node = slot_node(s);
      const double* f = &slots_[3 * s];
      w += f[0] * v[3 * node] + f[1] * v[3 * node + 1] + f[2] * v[3 * node + 2];
    }
    power_[e] = w;
  }
  double sum = 0.0;
  for (int32_t e = 0; e < ne; ++e) sum += power_[e];
  return sum;
}

}  // namespace jetgroove::fdem
