// Fragments on hand-built joint graphs: components, deterministic labels, shared-node
// (continuum) connectivity, refresh after breaking, fixed/wetted flags and removal policies.
#include "fdem/fracture/fragments.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "common/error.hpp"
#include "fdem/fracture/removal_policy.hpp"

namespace jetgroove::fdem {
namespace {

// n tets, each owning 4 nodes, except that the given tets share their node 0 with tet `with`.
std::vector<int32_t> own_nodes(int n) {
  std::vector<int32_t> t(4 * n);
  for (int i = 0; i < 4 * n; ++i) t[i] = i;
  return t;
}

TEST(Fragments, ComponentsOverIntactJoints) {
  // Joints: 0-1, 1-2, 3-4, 2-5 (listed in a scrambled order); tet 6 alone.
  const std::vector<int32_t> jt = {3, 4, 2, 5, 1, 0, 2, 1};
  Fragments fr(own_nodes(7), 28, jt);
  fr.refresh(std::vector<uint8_t>{1, 1, 1, 1}, {});
  EXPECT_EQ(fr.label(), (std::vector<int32_t>{0, 0, 0, 3, 3, 0, 6}));
  EXPECT_EQ(fr.count(), 3);
  // Break 2-5 and 1-2: {0,1} {2} {3,4} {5} {6}.
  fr.refresh(std::vector<uint8_t>{1, 0, 1, 0}, {});
  EXPECT_EQ(fr.label(), (std::vector<int32_t>{0, 0, 2, 3, 3, 5, 6}));
  EXPECT_EQ(fr.count(), 5);
  // All joints broken: every tet is its own fragment.
  fr.refresh(std::vector<uint8_t>{0, 0, 0, 0}, {});
  EXPECT_EQ(fr.label(), (std::vector<int32_t>{0, 1, 2, 3, 4, 5, 6}));
}

TEST(Fragments, SharedNodesConnectContinuumTets) {
  std::vector<int32_t> tn = own_nodes(5);
  tn[4 * 4 + 2] = tn[4 * 1 + 3];  // tet 4 shares a node with tet 1 (continuum zone)
  tn[4 * 3 + 0] = tn[4 * 4 + 1];  // tet 3 shares a node with tet 4
  Fragments fr(tn, 20, std::vector<int32_t>{0, 2});
  fr.refresh(std::vector<uint8_t>{0}, {});
  EXPECT_EQ(fr.label(), (std::vector<int32_t>{0, 1, 2, 1, 1}));
  fr.refresh(std::vector<uint8_t>{1}, {});
  EXPECT_EQ(fr.label(), (std::vector<int32_t>{0, 1, 0, 1, 1}));
}

TEST(Fragments, RemovedTetsLeaveTheGraph) {
  // Chain 0-1-2: removing 1 splits it.
  Fragments fr(own_nodes(3), 12, std::vector<int32_t>{0, 1, 1, 2});
  fr.refresh(std::vector<uint8_t>{1, 1}, std::vector<uint8_t>{0, 1, 0});
  EXPECT_EQ(fr.label(), (std::vector<int32_t>{0, -1, 2}));
  EXPECT_EQ(fr.count(), 2);
}

struct PolicyCase {
  Fragments fr;
  std::vector<double> vol{1, 2, 3, 4, 5, 6};
  std::vector<uint8_t> fixed, wetted;
  std::vector<double> x0, x;
  // Fragments {0,1} (fixed base), {2,3} (wetted, detached), {4} (buried), {5} (moved away).
  PolicyCase() : fr(own_nodes(6), 24, std::vector<int32_t>{0, 1, 2, 3}) {
    fr.refresh(std::vector<uint8_t>{1, 1}, {});
    fixed.assign(24, 0);
    fixed[2] = 1;  // a node of tet 0
    wetted = {0, 0, 0, 1, 0, 0};
    x0.assign(72, 0.0);
    x = x0;
    for (int c = 0; c < 4; ++c) x[3 * (20 + c) + 2] = 0.5;  // tet 5 lifted by 0.5 m
    fr.summarize(vol, fixed, wetted, x, x0);
  }
};

std::vector<int32_t> labels_removed(const PolicyCase& pc, const RemovalSettings& s) {
  std::vector<int32_t> rows, out;
  select_removals(s, pc.fr, rows);
  for (int32_t r : rows) out.push_back(pc.fr.fragments()[r].label);
  return out;
}

TEST(RemovalPolicy, RegistryAndSelection) {
  PolicyCase pc;
  ASSERT_EQ(pc.fr.fragments().size(), 4u);
  EXPECT_TRUE(pc.fr.fragments()[0].fixed);
  EXPECT_TRUE(pc.fr.fragments()[1].wetted);
  EXPECT_DOUBLE_EQ(pc.fr.fragments()[1].volume, 7.0);
  EXPECT_DOUBLE_EQ(pc.fr.fragments()[3].max_displacement, 0.5);
  RemovalSettings s;
  s.policy = removal_policy("isolated");
  EXPECT_EQ(labels_removed(pc, s), (std::vector<int32_t>{2, 4, 5}));
  s.policy = removal_policy("exposed");
  EXPECT_EQ(labels_removed(pc, s), (std::vector<int32_t>{2}));
  s.policy = removal_policy("free");
  s.region_min[0] = s.region_min[1] = s.region_min[2] = -1.0;
  s.region_max[0] = s.region_max[1] = s.region_max[2] = 1.0;
  s.max_displacement = 0.4;
  EXPECT_EQ(labels_removed(pc, s), (std::vector<int32_t>{5}));
  s.max_displacement = 0.0;  // off: everything stays inside the box
  EXPECT_TRUE(labels_removed(pc, s).empty());
  s.region_max[2] = 0.1;  // tet 5's centroid (z = 0.5) now outside the region
  EXPECT_EQ(labels_removed(pc, s), (std::vector<int32_t>{5}));
  EXPECT_EQ(removal_policies().size(), 4u);
  try {
    removal_policy("exposd");
    FAIL() << "unknown name accepted";
  } catch (const common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("isolated, exposed, free, mobile"), std::string::npos);
  }
}

TEST(RemovalPolicy, BooksRemovedMassAndMomentum) {
  PolicyCase pc;
  RemovalSettings s;
  s.policy = RemovalPolicy::Exposed;
  std::vector<int32_t> rows, gone;
  select_removals(s, pc.fr, rows);
  std::vector<uint8_t> removed(6, 0);
  std::vector<double> mass = {10, 20, 30, 40, 50, 60}, v(72, 0.0);
  for (int c = 0; c < 4; ++c) v[3 * (12 + c)] = 2.0;  // tet 3 moves at 2 m/s along x
  RemovedBooks books;
  remove_fragments(pc.fr, rows, own_nodes(6), pc.vol, mass, v, removed, gone, books);
  EXPECT_EQ(gone, (std::vector<int32_t>{2, 3}));
  EXPECT_EQ(removed, (std::vector<uint8_t>{0, 0, 1, 1, 0, 0}));
  EXPECT_EQ(books.fragments, 1);
  EXPECT_DOUBLE_EQ(books.volume, 7.0);
  EXPECT_DOUBLE_EQ(books.mass, 70.0);
  EXPECT_DOUBLE_EQ(books.momentum[0], 80.0);
  EXPECT_DOUBLE_EQ(books.kinetic_energy, 80.0);
}

}  // namespace
}  // namespace jetgroove::fdem
