// Microstructure acceptance (issue 7, point 1): realised fractions and mean grain sizes over a
// 20 mm cube, reproducibility by seed; and the power-diagram point location against brute force.
#include "fdem/granite/microstructure.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"

#include "fdem/granite/seeded_random.hpp"

namespace jetgroove::fdem {
namespace {

MaterialLibrary sidobre() { return load_material_library("cases/materials/sidobre.yaml"); }

MicrostructureSpec cube_spec(double edge, uint64_t seed) {
  MicrostructureSpec s;
  s.region.lo = {-0.5 * edge, -0.5 * edge, -edge};
  s.region.hi = {0.5 * edge, 0.5 * edge, 0.0};
  s.seed = seed;
  s.minerals = sidobre().composition;
  return s;
}

// Tet-like centroids: cell centres of a regular n^3 grid over the region.
std::vector<double> grid_centroids(const GrainBox& b, int n) {
  std::vector<double> c;
  c.reserve(3 * size_t(n) * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int ijk[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) c.push_back(b.lo[a] + (ijk[a] + 0.5) * (b.hi[a] - b.lo[a]) / n);
      }
  return c;
}

TEST(PowerDiagram, LocateMatchesBruteForce) {
  // Independent reference: the argmin of |x - s|^2 - w over all seeds.
  GrainBox dom;
  dom.hi = {1.0, 2.0, 0.5};
  SeededRandom rng(5, 0);
  const int ns = 400;
  std::vector<double> seeds, w;
  for (int s = 0; s < ns; ++s) {
    for (int k = 0; k < 3; ++k) seeds.push_back(rng.uniform(dom.lo[k], dom.hi[k]));
    w.push_back(rng.uniform(-0.01, 0.03));  // weights comparable to the squared seed spacing
  }
  const PowerDiagram pd(dom, seeds, w, 0.05);
  for (int i = 0; i < 20000; ++i) {
    const double p[3] = {rng.uniform(0, 1), rng.uniform(0, 2), rng.uniform(0, 0.5)};
    int best = 0;
    double best_pow = 1e300;
    for (int s = 0; s < ns; ++s) {
      const double dx = p[0] - seeds[3 * s], dy = p[1] - seeds[3 * s + 1], dz = p[2] - seeds[3 * s + 2];
      const double pw = dx * dx + dy * dy + dz * dz - w[s];
      if (pw < best_pow) {
        best_pow = pw;
        best = s;
      }
    }
    ASSERT_EQ(pd.locate(p), best) << "point " << i;
  }
}

TEST(Microstructure, FractionsAndGrainSizesOverA20mmCube) {
  const MicrostructureSpec spec = cube_spec(0.020, 11);
  const Microstructure ms = generate_microstructure(spec);
  const auto c = grid_centroids(spec.region, 80);  // 0.25 mm cells: 512 000 tet-like centroids
  const auto tet_grain = assign_grains(ms, c.data(), c.size() / 3);
  const auto stats = microstructure_report(ms, spec, tet_grain, {});
  ASSERT_EQ(stats.size(), 3u);
  const MaterialLibrary lib = sidobre();
  for (const auto& s : stats) {
    const std::string& name = lib.minerals[s.mineral].name;
    // Acceptance: fractions within 2 % (relative) of the request, mean sizes within 15 %.
    EXPECT_NEAR(s.realised_fraction / s.requested_fraction, 1.0, 0.02) << name;
    EXPECT_NEAR(s.realised_mean_size / s.requested_mean_size, 1.0, 0.15) << name;
    EXPECT_GT(s.grains, 20) << name << ": too few grains for a mean";
    RecordProperty(name + "_fraction", std::to_string(s.realised_fraction));
    RecordProperty(name + "_mean_size_mm", std::to_string(s.realised_mean_size * 1e3));
  }
  // Feldspar crystals are the large ones (Sidobre).
  EXPECT_GT(stats[0].realised_mean_size, 1.5 * stats[1].realised_mean_size);
  EXPECT_GT(stats[1].realised_mean_size, stats[2].realised_mean_size);
}

TEST(Microstructure, SameSeedSameGrainsOtherSeedOther) {
  const MicrostructureSpec spec = cube_spec(0.008, 3);
  const Microstructure a = generate_microstructure(spec), b = generate_microstructure(spec);
  EXPECT_EQ(a.diagram.seeds(), b.diagram.seeds());
  EXPECT_EQ(a.diagram.weights(), b.diagram.weights());
  EXPECT_EQ(a.grain_mineral, b.grain_mineral);
  const auto c = grid_centroids(spec.region, 40);
  const auto ga = assign_grains(a, c.data(), c.size() / 3), gb = assign_grains(b, c.data(), c.size() / 3);
  EXPECT_EQ(ga, gb);
  MicrostructureSpec other = spec;
  other.seed = 4;
  const Microstructure o = generate_microstructure(other);
  const auto go = assign_grains(o, c.data(), c.size() / 3);
  size_t same_mineral = 0;
  for (size_t i = 0; i < ga.size(); ++i) same_mineral += a.grain_mineral[ga[i]] == o.grain_mineral[go[i]];
  // Independent microstructures agree on the mineral only by chance (~0.6^2 + 0.3^2 + 0.1^2 = 0.46).
  EXPECT_LT(double(same_mineral) / ga.size(), 0.75);
}

TEST(Microstructure, CentroidsOutsideTheRegionAreMacro) {
  const MicrostructureSpec spec = cube_spec(0.006, 1);
  const Microstructure ms = generate_microstructure(spec);
  const double pts[9] = {0.0, 0.0, -0.003, 0.0, 0.0, 0.001, 0.004, 0.0, -0.003};
  const auto g = assign_grains(ms, pts, 3);
  EXPECT_GE(g[0], 0);
  EXPECT_EQ(g[1], -1);
  EXPECT_EQ(g[2], -1);
}

TEST(Microstructure, RejectsFractionsNotSummingToOne) {
  MicrostructureSpec spec = cube_spec(0.006, 1);
  spec.minerals[0].fraction = 0.5;
  EXPECT_THROW(generate_microstructure(spec), common::ConfigError);
}

}  // namespace
}  // namespace jetgroove::fdem
