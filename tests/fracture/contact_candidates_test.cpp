// fdem.contact.candidates (issue 9 point 5): `all` puts every fracturable tet into contact
// detection instead of the tets with a free face. The detector finds more candidate pairs;
// a fracturing run changes only through the few extra pairs that touch (an enclosed tet's
// edge or vertex against a tet of another fragment), by a small, bounded force.
// fdem.contact.skip_apart: skipping the pairs that a plane provably still separates leaves a
// fracturing run bitwise the same.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "fdem/crater.hpp"
#include "fdem/fracture/contact_detector.hpp"
#include "fdem/node_kernel.hpp"
#include "fdem/simulation.hpp"
#include "../fdem/fdem_test_util.hpp"

namespace jetgroove::fdem {
namespace {

constexpr double kH = 1e-3;  // cell size [m]
constexpr int kN = 3;        // cells per side

TEST(ContactCandidates, AllZoneTetsJoinTheFreeFaceParticipants) {
  const TetMesh mesh = testing::structured_box(kN, kN, kN, kN * kH, kN * kH, kN * kH);
  const Topology t = build_topology(mesh, {});
  const int32_t nt = t.tet_count(), nj = t.joint_count();
  std::vector<uint8_t> intact(nj, 1), removed(nt, 0), free_faces, all;
  removed[0] = 1;
  free_face_participants(nt, t.face_tet, t.joint_tets, intact, removed, free_faces);
  all = free_faces;
  add_zone_participants(t.tet_zone, static_cast<uint8_t>(Zone::Fracturable), removed, all);
  int32_t n_free = 0, n_all = 0;
  for (int32_t e = 0; e < nt; ++e) {
    n_free += free_faces[e];
    n_all += all[e];
    EXPECT_LE(free_faces[e], all[e]);  // a superset
  }
  EXPECT_EQ(n_all, nt - 1);  // everything but the removed tet
  EXPECT_LT(n_free, n_all);  // the centre cell's 6 tets have no free face (tet 0 is removed,
                             // its neighbours gain one)
  // The detector sees more candidates, none of them between tets joined by an intact joint.
  ContactDetector det(t.tet_nodes, t.n_nodes, t.joint_tets, 0.1 * kH);
  det.detect(t.x0, free_faces, intact);
  const int32_t pairs_free = det.pair_count();
  det.detect(t.x0, all, intact);
  std::printf("participants %d (free faces) vs %d (all); candidate pairs %d vs %d\n", n_free, n_all,
              pairs_free, det.pair_count());
  EXPECT_GT(det.pair_count(), pairs_free);
}

constexpr double kE = 67.3e9;       // [Pa]
constexpr double kWater = 20e6;     // sudden pressure on the top [Pa]
constexpr double kContactP = kE;    // contact penalty p_c (FractureSettings default 1 x E) [Pa]

// Fully jointed kN^3 block, base fixed, weak brittle joints (T = 10 MPa) and a sudden 20 MPa
// of "water" on the top: joints break, the water enters the cracks, pieces open and come into
// contact (nothing is removed, so the pieces stay in the model).
std::unique_ptr<Simulation> fracture_sim(bool all_candidates, bool skip_apart = true) {
  TetMesh mesh = testing::structured_box(kN, kN, kN, kN * kH, kN * kH, kN * kH);
  Model m;
  m.topo = build_topology(mesh, {});
  m.laws = {make_tet_law(2630.0, kE, 0.27)};
  m.damping_ratio = {0.0};
  m.joint_props = {{10e6, 20e6, 0.5, 0.01, 0.1, 10 * kE, 10 * kE}};
  PressureLoad w;
  w.name = "water";
  w.pressure = kWater;
  w.faces = faces_on_plane(m.topo, 2, kN * kH, 1e-12);
  m.loads.push_back(w);
  finish_model(m);
  for (int32_t i : nodes_of_faces(m.topo, faces_on_plane(m.topo, 2, 0.0, 1e-12))) m.fixed[i] = kFixAll;
  auto sim = std::make_unique<Simulation>(std::move(m), testing::quiet_solver());
  FractureSettings fs;
  fs.normal_penalty_factor = kContactP / kE;
  fs.removal.policy = RemovalPolicy::Free;  // the region holds everything and nothing moves 1 m
  fs.removal.max_displacement = 1.0;
  for (int k = 0; k < 3; ++k) {
    fs.removal.region_min[k] = -1.0;
    fs.removal.region_max[k] = 1.0;
  }
  fs.removal_interval = 10;
  fs.all_contact_candidates = all_candidates;
  fs.skip_apart_contacts = skip_apart;
  sim->enable_fracture(fs, CraterSettings{}, "water", true);
  return sim;
}

// Largest slot force [N] of the pairs `all` adds: a tet without a free face. The crater's
// intact joints are its excluded joints that are not paired (a broken joint is paired, or
// handed over and no longer excluded); nothing is removed here.
double extra_pair_force(const Simulation& sim) {
  const Topology& t = sim.model().topo;
  const Crater& c = *sim.crater();
  std::vector<uint8_t> intact = c.contact_excluded(), part;
  for (int32_t j : c.paired_joints()) intact[j] = 0;
  free_face_participants(t.tet_count(), t.face_tet, t.joint_tets, intact, {}, part);
  const ContactForces& cf = *c.contact_forces_state();
  double g = 0.0;
  for (int32_t p = 0; p < cf.pair_count(); ++p)
    if (!part[cf.pairs()[2 * p]] || !part[cf.pairs()[2 * p + 1]])
      for (int q = 0; q < 24; ++q) g = std::max(g, std::abs(cf.slots()[24 * p + q]));
  return g;
}

double max_slot(const Simulation& sim) {
  double f = 0.0;
  for (double v : sim.crater()->contact_forces_state()->slots()) f = std::max(f, std::abs(v));
  return f;
}

TEST(ContactCandidates, AllCandidatesChangeTheRunOnlyThroughEdgeContactsOfEnclosedTets) {
  // Not bitwise in general. A tet without a free face is bonded to its 4 face neighbours, but
  // it can still touch, at a shared edge or vertex, a tet of another fragment: that pair is a
  // contact `free_faces` misses. Every other extra pair overlaps nothing and gets exact zeros
  // (+0 changes no gathered force, power or energy book). So, stepping both runs in lockstep:
  // (1) they stay bitwise equal up to the first step at which an extra pair carries a force;
  // (2) those forces are small: an edge pressed into a face overlaps it by delta ~ h sigma / p_c
  // over a length ~h, against a face contact's area ~h^2, so their ratio to the largest contact
  // force is ~sigma / p_c; with the dynamic overshoot of a sudden load (up to 2x) and a crack
  // tip's stress concentration allowed for (5x), the bound is 10 sigma / p_c = 3e-3.
  const int steps = 300;
  const auto ff = fracture_sim(false), all = fracture_sim(true);
  int first_extra = -1, first_diff = -1;
  int32_t pairs_ff = 0, pairs_all = 0;
  double max_force = 0.0, max_extra = 0.0;
  for (int s = 0; s < steps; ++s) {
    ff->step();
    all->step();
    if (s == 0) {
      pairs_ff = ff->crater()->contact_detector()->pair_count();
      pairs_all = all->crater()->contact_detector()->pair_count();
    }
    const double extra = extra_pair_force(*all);
    if (extra > 0.0 && first_extra < 0) first_extra = s;
    if (first_diff < 0 && std::memcmp(ff->x().data(), all->x().data(), ff->x().size() * sizeof(double)) != 0)
      first_diff = s;
    max_extra = std::max(max_extra, extra);
    max_force = std::max(max_force, max_slot(*all));
  }
  double dx = 0.0, u = 0.0;
  for (size_t k = 0; k < ff->x().size(); ++k) {
    dx = std::max(dx, std::abs(all->x()[k] - ff->x()[k]));
    u = std::max(u, std::abs(ff->x()[k] - ff->model().topo.x0[k]));
  }
  std::printf("pairs at the first detection: free_faces %d, all %d; broken joints %d (free_faces) %d (all), "
              "handed over %d; first step with an extra-pair force %d, first step with different positions "
              "%d; largest contact force %.4e N, on extra pairs %.4e N (ratio %.3e, bound %.1e); after %d steps "
              "max |x_all - x_ff| %.3e m of max |u| %.3e m\n",
              pairs_ff, pairs_all, ff->crater()->broken_joints(), all->crater()->broken_joints(),
              ff->crater()->handed_over(), first_extra, first_diff, max_force, max_extra, max_extra / max_force,
              10 * kWater / kContactP, steps, dx, u);
  ASSERT_GT(ff->crater()->broken_joints(), 0) << "the case must fracture";
  ASSERT_GT(max_force, 0.0) << "the case must have contact forces";
  EXPECT_GT(pairs_all, pairs_ff) << "all must give the detector more candidates";
  // (1): no difference before the first extra-pair force (none at all without one).
  if (first_extra < 0) {
    EXPECT_EQ(first_diff, -1);
  } else if (first_diff >= 0) {
    EXPECT_GE(first_diff, first_extra) << "positions differ before any extra-pair force";
  }
  EXPECT_LE(max_extra, 10 * kWater / kContactP * max_force);
}

TEST(ContactSkipApart, FracturingRunIsBitwiseTheSameWithTheSkip) {
  // The same run as above, stepped in lockstep with and without the skip: positions, contact
  // slots and friction histories bitwise equal at every step, while the skip leaves out a
  // share of the evaluations (it must act, or the comparison says nothing).
  const int steps = 300;
  const auto on = fracture_sim(false, true), off = fracture_sim(false, false);
  int64_t skipped = 0, evaluated = 0, skipped_off = 0;
  int first_diff = -1;
  for (int s = 0; s < steps; ++s) {
    on->step();
    off->step();
    const ContactForces& a = *on->crater()->contact_forces_state();
    const ContactForces& b = *off->crater()->contact_forces_state();
    skipped += on->crater()->last_contact_totals().skipped;
    skipped_off += off->crater()->last_contact_totals().skipped;
    evaluated += a.pair_count();
    if (first_diff < 0 && (on->x() != off->x() || a.slots() != b.slots() ||
                           a.friction_history() != b.friction_history()))
      first_diff = s;
  }
  std::printf("broken joints %d, candidate pair evaluations %lld, skipped %lld (%.1f %%); first difference at step %d\n",
              on->crater()->broken_joints(), static_cast<long long>(evaluated), static_cast<long long>(skipped),
              100.0 * static_cast<double>(skipped) / static_cast<double>(evaluated), first_diff);
  ASSERT_GT(on->crater()->broken_joints(), 0) << "the case must fracture";
  EXPECT_EQ(first_diff, -1) << "the skip changed the run";
  EXPECT_GT(skipped, 0) << "the skip never acted";
  EXPECT_EQ(skipped_off, 0);
  // The crater's running counts (the run log's "contact pairs" line) add up the same.
  EXPECT_EQ(on->crater()->contact_pair_counts().candidates, evaluated);
  EXPECT_EQ(on->crater()->contact_pair_counts().skipped, skipped);
  EXPECT_EQ(off->crater()->contact_pair_counts().skipped, 0);
}

}  // namespace
}  // namespace jetgroove::fdem
