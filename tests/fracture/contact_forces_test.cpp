// Batched contact forces: gather assembly conserves momentum and is independent of the thread
// count; friction history survives a re-detection that keeps the pair and resets otherwise.
#include "fdem/fracture/contact_forces.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "fdem/fracture/contact_detector.hpp"
#include "block_mesh.hpp"
#include "fdem/fracture/detection_benchmark.hpp"

namespace jetgroove::fdem {
namespace {

TEST(ContactForces, GatherConservesMomentumAndIsThreadIndependent) {
  std::vector<double> x;
  std::vector<int32_t> tets;
  random_tet_packing(3000, 1.0, 1.0, 21, x, tets);
  const int32_t nn = static_cast<int32_t>(x.size() / 3), nt = static_cast<int32_t>(tets.size() / 4);
  std::vector<double> v(x.size());
  for (size_t i = 0; i < v.size(); ++i) v[i] = std::sin(0.37 * static_cast<double>(i));
  const std::vector<uint8_t> all(nt, 1);
  ContactDetector det(tets, nn, {}, 0.01);
  det.detect(x, all, {});
  std::vector<double> f[2];
  const int saved = omp_get_max_threads();
  for (int nth : {1, 2}) {
    omp_set_num_threads(nth);
    ContactForces cf(tets, nn, ContactLaw{1e9, 1e9, 0.5});
    cf.set_pairs(det.pairs());
    const ContactTotals tot = cf.compute(x, v, 1e-7);
    EXPECT_GT(tot.touching, 100);
    f[nth - 1].assign(x.size(), 0.0);
    cf.gather(f[nth - 1]);
  }
  omp_set_num_threads(saved);
  EXPECT_EQ(f[0], f[1]);  // bitwise
  double sum[3] = {0, 0, 0}, fmax = 0.0;
  for (int32_t i = 0; i < nn; ++i)
    for (int k = 0; k < 3; ++k) {
      sum[k] += f[0][3 * i + k];
      fmax = std::max(fmax, std::abs(f[0][3 * i + k]));
    }
  ASSERT_GT(fmax, 0.0);
  // Equal and opposite per pair: the total is round-off of ~1e4 terms of size <= fmax.
  for (double s : sum) EXPECT_LT(std::abs(s), 1e-11 * fmax * nn);
}

// Two tets face to face 1e-3 apart, each moving 1e-5 per step towards the other, the whole
// scene turned by `tilt` [rad] about x then z (0: the faces horizontal, so the boxes are apart
// until step 50; tilted, the boxes overlap from the start and the tets are told apart by a face
// plane). Both ContactForces get the bound `moved` (each node's displacement since set_pairs,
// here exact); one skips, the other evaluates every step. Returns the evaluations skipped;
// first_touch: the first step at which each touches.
int approach(double tilt, int first_touch[2], double* box_gap_at_start) {
  const std::vector<int32_t> tets = {0, 1, 2, 3, 4, 5, 6, 7};
  const double gap0 = 1e-3, step = 1e-5;
  const std::vector<double> x0 = {-1, -1, 0, 2, -1, 0, -1, 2, 0, 0, 0, -1,
                                  0.05, 0.0, gap0, -0.025, 0.0433, gap0, -0.025, -0.0433, gap0, 0.0, 0.0, 0.08 + gap0};
  const double ca = std::cos(tilt), sa = std::sin(tilt), cb = std::cos(0.6 * tilt), sb = std::sin(0.6 * tilt);
  auto turn = [&](double* p) {  // about x by tilt, then about z by 0.6 tilt
    const double y = ca * p[1] - sa * p[2], z = sa * p[1] + ca * p[2];
    const double x = cb * p[0] - sb * y, y2 = sb * p[0] + cb * y;
    p[0] = x, p[1] = y2, p[2] = z;
  };
  const std::vector<double> v(24, 0.0);
  ContactForces on(tets, 8, ContactLaw{1e9, 1e11, 0.6}), off(tets, 8, ContactLaw{1e9, 1e11, 0.6});
  off.set_skip_apart(false);
  const std::vector<int32_t> pair = {0, 1};
  on.set_pairs(pair);
  off.set_pairs(pair);
  int skipped = 0;
  first_touch[0] = first_touch[1] = -1;
  for (int k = 0; k < 80; ++k) {
    std::vector<double> x = x0;
    for (int c = 0; c < 8; ++c) {
      x[3 * c + 2] += (c < 4 ? 1.0 : -1.0) * step * k;
      turn(&x[3 * c]);
    }
    if (k == 0) *box_gap_at_start = box_gap(x.data(), x.data() + 12);
    const double moved = step * k;
    const ContactTotals a = on.compute(x, v, 1e-6, moved), b = off.compute(x, v, 1e-6, moved);
    skipped += a.skipped;
    EXPECT_EQ(b.skipped, 0);
    if (a.touching > 0 && first_touch[0] < 0) first_touch[0] = k;
    if (b.touching > 0 && first_touch[1] < 0) first_touch[1] = k;
    EXPECT_EQ(on.slots(), off.slots()) << "step " << k;
  }
  // Without a bound nothing is skipped.
  on.set_pairs(pair);
  EXPECT_EQ(on.compute(x0, v, 1e-6).skipped, 0);
  return skipped;
}

TEST(ContactForces, ApartPairIsSkippedOnlyWhileAPlaneSeparatesIt) {
  // The skip may leave a pair out only while 2 x moved < the clearance of the plane that
  // separated it at its last evaluation, so the slots must equal the every-step evaluation's at
  // every step and the first touching step must be the same. A bound that forgot the other
  // tet's motion (moved < clearance) would skip to step 100 and miss the contact, checked.
  for (const double tilt : {0.0, 0.7}) {
    int touch[2];
    double gap = 0.0;
    const int skipped = approach(tilt, touch, &gap);
    std::printf("tilt %.1f: box gap at the start %.3e m; skipped %d of 80 evaluations; first touching step %d "
                "(skip) / %d (no skip)\n", tilt, gap, skipped, touch[0], touch[1]);
    if (tilt == 0.0) {
      EXPECT_GT(gap, 0.0);  // the box test separates them
    } else {
      EXPECT_EQ(gap, 0.0);  // the boxes overlap: a face plane separates them
    }
    EXPECT_GE(touch[1], 50);  // the faces meet at step 50 (to rounding, once turned)
    EXPECT_EQ(touch[0], touch[1]);
    EXPECT_GT(skipped, 40);  // about half the approach: each evaluation halves the allowance
  }
}

TEST(ContactForces, FrictionHistoryFollowsThePair) {
  // Two tets overlapping face to face, the upper one sliding along x.
  const std::vector<int32_t> tets = {0, 1, 2, 3, 4, 5, 6, 7};
  std::vector<double> x = {-1, -1, 0, 2, -1, 0, -1, 2, 0, 0, 0, -1,
                           0.05, 0.0, -1e-3, -0.025, 0.0433, -1e-3, -0.025, -0.0433, -1e-3,
                           0.0, 0.0, 0.08};
  std::vector<double> v(24, 0.0);
  for (int c = 4; c < 8; ++c) v[3 * c] = 1.0;
  ContactForces cf(tets, 8, ContactLaw{1e9, 1e11, 0.6});
  const std::vector<int32_t> pair = {0, 1};
  cf.set_pairs(pair);
  cf.compute(x, v, 1e-6);
  const double ft = cf.friction_history()[0];
  EXPECT_GT(ft, 0.0);  // on tet 0 (the lower), along the upper one's motion
  cf.set_pairs(pair);  // re-detection keeping the pair
  EXPECT_EQ(cf.friction_history()[0], ft);
  cf.set_pairs(std::vector<int32_t>{});
  cf.set_pairs(pair);  // the pair disappeared in between: fresh history
  EXPECT_EQ(cf.friction_history()[0], 0.0);
}

// The potential force is conservative for rigid translations (it is minus the gradient of
// p * integral over the overlap of (phi_a + phi_b)): pushing one tet into another along a
// closed, non-symmetric path returns the work done, whatever the overlap geometry.
TEST(ContactForces, ContactWorkOfAClosedTranslationPathVanishes) {
  const std::vector<int32_t> tets = {0, 1, 2, 3, 4, 5, 6, 7};
  // Lower: an irregular tet with its top face z = 0; upper: apex down, just above it.
  const std::vector<double> x0 = {0.0, 0.0, 0.0, 0.2, 0.02, 0.0, 0.05, 0.18, 0.0, 0.09, 0.07, -0.15,
                                  0.02, 0.03, 0.09, 0.13, 0.05, 0.1, 0.06, 0.12, 0.11,
                                  0.07, 0.06, 1e-4};
  ContactForces cf(tets, 8, ContactLaw{1e9, 0.0, 0.0});
  cf.set_pairs(std::vector<int32_t>{0, 1});
  // Path of the upper tet's offset: down-left, up-right, back to the start (not symmetric).
  const double corners[4][3] = {{0, 0, 0}, {-0.03, 0.01, -6e-3}, {0.02, -0.01, -2e-3}, {0, 0, 0}};
  const int n = 4000;
  const double dt = 1e-3;
  double work = 0.0, peak = 0.0;
  std::vector<double> x = x0, v(24, 0.0);
  for (int leg = 0; leg < 3; ++leg)
    for (int i = 0; i < n; ++i) {
      double vel[3];
      for (int k = 0; k < 3; ++k) vel[k] = (corners[leg + 1][k] - corners[leg][k]) / (n * dt);
      // Midpoint rule: forces at the middle of the increment.
      for (int c = 4; c < 8; ++c)
        for (int k = 0; k < 3; ++k) {
          x[3 * c + k] = x0[3 * c + k] + corners[leg][k] +
                         (i + 0.5) / n * (corners[leg + 1][k] - corners[leg][k]);
          v[3 * c + k] = vel[k];
        }
      cf.compute(x, v, dt);
      const double pw = cf.power(v);
      work += pw * dt;
      peak = std::max(peak, std::abs(work));
    }
  ASSERT_GT(peak, 0.0);
  // Midpoint quadrature of a continuous, piecewise-smooth work integral: O(1/n^2) (measured
  // 2e-8 of the peak at n = 4000); a force that is not a gradient would leave O(1) of it.
  std::printf("closed path: net contact work %.3e J, peak %.3e J\n", work, peak);
  EXPECT_LT(std::abs(work), 1e-6 * peak);
}

// On a jointed block just after a crack opened: the faces of the broken joints coincide, so
// contact starts from zero force (continuous hand-over); pressing the cut-off top layer down
// gives forces across the crack only, summing to zero.
TEST(ContactForces, BrokenJointsOfABlockHandOverFromZeroForce) {
  const testing::BlockMesh m = testing::make_block_mesh(2, 2, 2, 0.01);
  std::vector<uint8_t> intact(m.n_joints(), 1), part;
  std::vector<uint8_t> top(m.n_tets());
  for (int32_t t = 0; t < m.n_tets(); ++t) top[t] = m.cell_of(t)[2] == 0;
  int broken = 0;
  for (int32_t j = 0; j < m.n_joints(); ++j)
    if (top[m.joint_tets[2 * j]] != top[m.joint_tets[2 * j + 1]]) {
      intact[j] = 0;  // the horizontal crack at z = -h
      ++broken;
    }
  ASSERT_EQ(broken, 8);  // 4 cube faces x 2 triangles
  free_face_participants(m.n_tets(), m.face_tet, m.joint_tets, intact, {}, part);
  ContactDetector det(m.tet_nodes, m.n_nodes(), m.joint_tets, 1e-4);
  det.update(m.x0, part, intact);
  ContactForces cf(m.tet_nodes, m.n_nodes(), ContactLaw{1e10, 1e10, 0.5});
  cf.set_pairs(det.pairs());
  const std::vector<double> v(m.x0.size(), 0.0);
  std::vector<double> f(m.x0.size(), 0.0);
  cf.compute(m.x0, v, 1e-7);
  cf.gather(f);
  const double scale = 1e10 * 0.01 * 0.01;  // p A of one cube face [N]
  for (double g : f) EXPECT_LT(std::abs(g), 1e-12 * scale);
  std::vector<double> x = m.x0;  // press the top layer 1 um into the bottom one
  for (int32_t t = 0; t < m.n_tets(); ++t)
    if (top[t])
      for (int c = 0; c < 4; ++c) x[3 * m.tet_nodes[4 * t + c] + 2] -= 1e-6;
  EXPECT_FALSE(det.update(x, part, intact));  // 1 um < b/2: the list is still valid
  const ContactTotals tot = cf.compute(x, v, 1e-7);
  EXPECT_GT(tot.touching, 0);
  std::fill(f.begin(), f.end(), 0.0);
  cf.gather(f);
  double fz_top = 0.0, sum[3] = {0, 0, 0};
  for (int32_t t = 0; t < m.n_tets(); ++t)
    for (int c = 0; c < 4; ++c) {
      const int32_t n = m.tet_nodes[4 * t + c];
      if (top[t]) fz_top += f[3 * n + 2];
      for (int k = 0; k < 3; ++k) sum[k] += f[3 * n + k];
    }
  EXPECT_GT(fz_top, 0.0);  // the top layer is pushed back up
  // Equal and opposite per sample: round-off of a few hundred terms of size <= fz_top.
  for (double s : sum) EXPECT_LT(std::abs(s), 1e-12 * fz_top);
}

}  // namespace
}  // namespace jetgroove::fdem
