// Contact detection: exact agreement with a brute-force pair search on random tet soups, the
// exclusion rules, the Verlet buffer guarantee and thread-count independence.
#include "fdem/fracture/contact_detector.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "block_mesh.hpp"
#include "fdem/fracture/detection_benchmark.hpp"

namespace jetgroove::fdem {
namespace {

struct Soup {
  std::vector<double> x;
  std::vector<int32_t> tets, joint_tets;
  std::vector<uint8_t> participant, joint_intact;
  int32_t n_nodes() const { return static_cast<int32_t>(x.size() / 3); }
};

// Random packing with some shared nodes, random joints and a random participant subset.
Soup make_soup(int64_t n, uint64_t seed, bool share_nodes = true) {
  Soup s;
  random_tet_packing(n, 1.0, 0.6, seed, s.x, s.tets);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int32_t> pick(0, static_cast<int32_t>(n) - 1);
  for (int k = 0; share_nodes && k < static_cast<int>(n / 10); ++k) {  // share a node
    const int32_t a = pick(rng), b = pick(rng);
    if (a != b) s.tets[4 * a + 1] = s.tets[4 * b + 2];
  }
  for (int k = 0; k < static_cast<int>(n / 2); ++k) {
    const int32_t a = pick(rng), b = std::min<int32_t>(a + 1 + pick(rng) % 3, n - 1);
    if (a == b) continue;
    s.joint_tets.push_back(a);
    s.joint_tets.push_back(b);
    s.joint_intact.push_back(rng() % 2);
  }
  s.participant.resize(n);
  for (auto& p : s.participant) p = rng() % 10 < 8;
  return s;
}

// Independent O(P^2) reference of the documented candidate rule.
std::vector<int32_t> brute_force(const Soup& s, double buffer) {
  const int32_t nt = static_cast<int32_t>(s.tets.size() / 4);
  std::vector<double> box(6 * nt);
  for (int32_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      double lo = 1e300, hi = -1e300;
      for (int c = 0; c < 4; ++c) {
        lo = std::min(lo, s.x[3 * s.tets[4 * t + c] + k]);
        hi = std::max(hi, s.x[3 * s.tets[4 * t + c] + k]);
      }
      box[6 * t + k] = lo - 0.5 * buffer;
      box[6 * t + 3 + k] = hi + 0.5 * buffer;
    }
  std::vector<int32_t> out;
  for (int32_t a = 0; a < nt; ++a)
    for (int32_t b = a + 1; b < nt; ++b) {
      if (!s.participant[a] || !s.participant[b]) continue;
      bool ov = true;
      for (int k = 0; k < 3; ++k)
        ov = ov && box[6 * a + k] <= box[6 * b + 3 + k] && box[6 * b + k] <= box[6 * a + 3 + k];
      if (!ov) continue;
      bool shared = false;
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) shared = shared || s.tets[4 * a + i] == s.tets[4 * b + j];
      for (size_t j = 0; j < s.joint_intact.size(); ++j) {
        const int32_t p = s.joint_tets[2 * j], q = s.joint_tets[2 * j + 1];
        if (s.joint_intact[j] && ((p == a && q == b) || (p == b && q == a))) shared = true;
      }
      if (shared) continue;
      out.push_back(a);
      out.push_back(b);
    }
  return out;
}

TEST(ContactDetector, EqualsBruteForceOnRandomSoups) {
  for (uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    for (double buffer : {0.01, 0.2}) {
      Soup s = make_soup(700, seed);
      ContactDetector det(s.tets, s.n_nodes(), s.joint_tets, buffer);
      det.detect(s.x, s.participant, s.joint_intact);
      const std::vector<int32_t> ref = brute_force(s, buffer);
      EXPECT_GT(ref.size(), 200u) << "the soup must produce many candidate pairs";
      EXPECT_TRUE(det.dense_grid());
      EXPECT_EQ(det.pairs(), ref) << "seed " << seed << " buffer " << buffer;
    }
  }
}

// Two clusters far apart: the dense grid would be sparse, so the spatial hash is used.
TEST(ContactDetector, HashModeEqualsBruteForce) {
  for (uint64_t seed : {6u, 7u, 8u}) {
    Soup s = make_soup(600, seed, false);
    for (size_t i = 0; i < s.x.size() / 6; ++i) s.x[3 * i] += 1e4;  // the first 300 tets
    ContactDetector det(s.tets, s.n_nodes(), s.joint_tets, 0.2);
    det.detect(s.x, s.participant, s.joint_intact);
    EXPECT_FALSE(det.dense_grid());
    const std::vector<int32_t> ref = brute_force(s, 0.2);
    EXPECT_GT(ref.size(), 100u);
    EXPECT_EQ(det.pairs(), ref) << "seed " << seed;
  }
}

TEST(ContactDetector, IndependentOfThreadCount) {
  Soup s = make_soup(5000, 7);
  std::vector<int32_t> res[2];
  const int saved = omp_get_max_threads();
  for (int nth : {1, 2}) {
    omp_set_num_threads(nth);
    ContactDetector det(s.tets, s.n_nodes(), s.joint_tets, 0.05);
    det.detect(s.x, s.participant, s.joint_intact);
    res[nth - 1] = det.pairs();
  }
  omp_set_num_threads(saved);
  EXPECT_FALSE(res[0].empty());
  EXPECT_EQ(res[0], res[1]);
}

// After arbitrary motions of at most buffer/2 per node, every pair whose current (uninflated)
// boxes overlap is still in the list, and no re-detection happens; beyond that it reruns.
TEST(ContactDetector, VerletBufferKeepsListComplete) {
  const double b = 0.1;
  Soup s = make_soup(1500, 11);
  ContactDetector det(s.tets, s.n_nodes(), s.joint_tets, b);
  ASSERT_TRUE(det.update(s.x, s.participant, s.joint_intact));
  const std::vector<int32_t> listed = det.pairs();
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  Soup moved = s;
  for (size_t i = 0; i < s.x.size() / 3; ++i) {
    double d[3] = {g(rng), g(rng), g(rng)};
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int k = 0; k < 3; ++k) moved.x[3 * i + k] += 0.49 * b * d[k] / len;
  }
  EXPECT_FALSE(det.update(moved.x, moved.participant, moved.joint_intact));
  EXPECT_NEAR(det.max_displacement(), 0.49 * b, 1e-12);
  const std::vector<int32_t> now = brute_force(moved, 0.0);
  for (size_t p = 0; p < now.size(); p += 2) {
    bool found = false;
    for (size_t q = 0; q < listed.size() && !found; q += 2)
      found = listed[q] == now[p] && listed[q + 1] == now[p + 1];
    EXPECT_TRUE(found) << "pair " << now[p] << "," << now[p + 1] << " lost";
  }
  moved.x[0] = s.x[0] + 0.51 * b;  // node 0 now 0.51 b away
  moved.x[1] = s.x[1];
  moved.x[2] = s.x[2];
  EXPECT_TRUE(det.update(moved.x, moved.participant, moved.joint_intact));
  EXPECT_EQ(det.pairs(), brute_force(moved, b));
}

TEST(ContactDetector, IntactJointExcludesUntilBroken) {
  testing::BlockMesh m = testing::make_block_mesh(2, 2, 2, 0.01);
  std::vector<uint8_t> intact(m.n_joints(), 1), part;
  free_face_participants(m.n_tets(), m.face_tet, m.joint_tets, intact, {}, part);
  ContactDetector det(m.tet_nodes, m.n_nodes(), m.joint_tets, 1e-4);
  det.update(m.x0, part, intact);
  const auto joined = [&](int32_t j) {
    const auto& p = det.pairs();
    for (size_t q = 0; q < p.size(); q += 2)
      if (p[q] == std::min(m.joint_tets[2 * j], m.joint_tets[2 * j + 1]) &&
          p[q + 1] == std::max(m.joint_tets[2 * j], m.joint_tets[2 * j + 1]))
        return true;
    return false;
  };
  for (int32_t j = 0; j < m.n_joints(); ++j) EXPECT_FALSE(joined(j)) << "joint " << j;
  intact[0] = 0;
  free_face_participants(m.n_tets(), m.face_tet, m.joint_tets, intact, {}, part);
  det.request_detection();
  EXPECT_TRUE(det.update(m.x0, part, intact));
  EXPECT_TRUE(joined(0));
}

TEST(ContactDetector, VertexNeighboursOfOneBondedGroupAreExcluded) {
  // Intact 2x2x2 block: without groups, tets meeting at a vertex or an edge (no joint between
  // them) are candidates; with one group they are not, unless joined by a broken joint; with
  // a group per tet nothing changes. The rule the solver's hand-over relies on.
  testing::BlockMesh m = testing::make_block_mesh(2, 2, 2, 0.01);
  std::vector<uint8_t> intact(m.n_joints(), 1), part(m.n_tets(), 1);
  std::vector<int32_t> vertex(m.tet_nodes.size());
  for (size_t k = 0; k < vertex.size(); ++k) vertex[k] = m.node_origin[m.tet_nodes[k]];
  const auto share_vertex = [&](int32_t a, int32_t b) {
    for (int i = 0; i < 4; ++i)
      for (int k = 0; k < 4; ++k)
        if (vertex[4 * a + i] == vertex[4 * b + k]) return true;
    return false;
  };
  const auto count_neighbours = [&](const ContactDetector& d) {
    int n = 0;
    for (size_t q = 0; q < d.pairs().size(); q += 2) n += share_vertex(d.pairs()[q], d.pairs()[q + 1]);
    return n;
  };
  ContactDetector det(m.tet_nodes, m.n_nodes(), m.joint_tets, 1e-4);
  det.detect(m.x0, part, intact);
  const int free_pairs = det.pair_count(), neighbours = count_neighbours(det);
  EXPECT_GT(neighbours, 0);
  std::vector<int32_t> own(m.n_tets());
  for (int32_t t = 0; t < m.n_tets(); ++t) own[t] = t;
  det.set_groups(vertex, own);
  det.detect(m.x0, part, intact);
  EXPECT_EQ(det.pair_count(), free_pairs);
  det.set_groups(vertex, std::vector<int32_t>(m.n_tets(), 0));
  det.detect(m.x0, part, intact);
  EXPECT_EQ(count_neighbours(det), 0);
  EXPECT_EQ(det.pair_count(), free_pairs - neighbours);
  intact[0] = 0;  // a broken joint: its two tets are candidates again
  det.detect(m.x0, part, intact);
  EXPECT_EQ(count_neighbours(det), 1);
  const int32_t a = std::min(m.joint_tets[0], m.joint_tets[1]);
  const int32_t b = std::max(m.joint_tets[0], m.joint_tets[1]);
  bool found = false;
  for (size_t q = 0; q < det.pairs().size(); q += 2)
    found = found || (det.pairs()[q] == a && det.pairs()[q + 1] == b);
  EXPECT_TRUE(found);
}

TEST(ContactDetector, ParticipantsAreTetsWithAFreeFace) {
  testing::BlockMesh m = testing::make_block_mesh(3, 3, 3, 1.0);
  std::vector<uint8_t> intact(m.n_joints(), 1), part, removed(m.n_tets(), 0);
  free_face_participants(m.n_tets(), m.face_tet, m.joint_tets, intact, removed, part);
  int inner = 0;
  for (int32_t t = 0; t < m.n_tets(); ++t) {
    const auto c = m.cell_of(t);
    const bool interior_cell = c[0] == 1 && c[1] == 1 && c[2] == 1;
    if (interior_cell) {
      ++inner;
      EXPECT_EQ(part[t], 0) << "tet " << t << " of the centre cube has no free face";
    }
  }
  EXPECT_EQ(inner, 6);
  // Removing a neighbour frees the faces it covered.
  for (int32_t j = 0; j < m.n_joints(); ++j) {
    const int32_t a = m.joint_tets[2 * j], b = m.joint_tets[2 * j + 1];
    if (m.cell_of(a)[2] == 1 && m.cell_of(a)[0] == 1 && m.cell_of(a)[1] == 1 &&
        m.tet_cell[b] != m.tet_cell[a]) {
      removed[b] = 1;
      free_face_participants(m.n_tets(), m.face_tet, m.joint_tets, intact, removed, part);
      EXPECT_EQ(part[a], 1);
      EXPECT_EQ(part[b], 0);
      break;
    }
  }
}

}  // namespace
}  // namespace jetgroove::fdem
