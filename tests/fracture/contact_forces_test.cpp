// Batched contact forces: gather assembly conserves momentum and is independent of the thread
// count; friction history survives a re-detection that keeps the pair and resets otherwise.
#include "fdem/fracture/contact_forces.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <vector>

#include "fdem/fracture/contact_detector.hpp"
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

}  // namespace
}  // namespace jetgroove::fdem
