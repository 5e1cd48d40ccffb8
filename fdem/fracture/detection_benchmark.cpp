// Detection cost benchmark (see detection_benchmark.hpp).
#include "fdem/fracture/detection_benchmark.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>

#include "common/error.hpp"
#include "fdem/fracture/contact_detector.hpp"

namespace jetgroove::fdem {
namespace {

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct SplitMix64 {
  uint64_t s;
  uint64_t next() {
    uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform() { return (next() >> 11) * (1.0 / 9007199254740992.0); }  // [0, 1)
};

}  // namespace

void random_tet_packing(int64_t n, double spacing, double radius, uint64_t seed,
                        std::vector<double>& x, std::vector<int32_t>& tet_nodes) {
  if (n <= 0 || n > (int64_t{1} << 29))
    throw common::ConfigError("random_tet_packing: tet count must lie in [1, 2^29]");
  const int64_t side = static_cast<int64_t>(std::ceil(std::cbrt(static_cast<double>(n))));
  SplitMix64 rng{seed};
  x.resize(12 * n);
  tet_nodes.resize(4 * n);
  for (int64_t t = 0; t < n; ++t) {
    const double c[3] = {(t % side + 0.5 + 0.2 * (rng.uniform() - 0.5)) * spacing,
                         ((t / side) % side + 0.5 + 0.2 * (rng.uniform() - 0.5)) * spacing,
                         (t / (side * side) + 0.5 + 0.2 * (rng.uniform() - 0.5)) * spacing};
    for (int k = 0; k < 4; ++k) {
      double p[3], r2;
      do {  // rejection sampling in the unit ball
        for (double& v : p) v = 2.0 * rng.uniform() - 1.0;
        r2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
      } while (r2 > 1.0);
      for (int d = 0; d < 3; ++d) x[12 * t + 3 * k + d] = c[d] + radius * p[d];
      tet_nodes[4 * t + k] = static_cast<int32_t>(4 * t + k);
    }
  }
}

std::vector<DetectionTiming> time_detection(std::span<const int64_t> sizes, int repeats,
                                            uint64_t seed) {
  std::vector<DetectionTiming> out;
  std::vector<double> x;
  std::vector<int32_t> tets;
  for (int64_t n : sizes) {
    random_tet_packing(n, 1.0, 0.6, seed, x, tets);
    ContactDetector det(tets, static_cast<int32_t>(4 * n), {}, 0.05);
    const std::vector<uint8_t> all(n, 1);
    det.detect(x, all, {});  // warm-up: sizes the buffers once
    DetectionTiming r{n, det.pair_count(), 1e300, 1e300};
    for (int i = 0; i < std::max(repeats, 1); ++i) {
      const double c0 = cpu_seconds();
      const auto t0 = std::chrono::steady_clock::now();
      det.detect(x, all, {});
      const auto t1 = std::chrono::steady_clock::now();
      r.seconds = std::min(r.seconds, cpu_seconds() - c0);
      r.wall_seconds = std::min(r.wall_seconds, std::chrono::duration<double>(t1 - t0).count());
    }
    out.push_back(r);
  }
  return out;
}

double detection_cost_exponent(std::span<const DetectionTiming> timings) {
  if (timings.size() < 2)
    throw common::ConfigError("detection_cost_exponent: needs at least two sizes");
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(timings.size());
  for (const DetectionTiming& t : timings) {
    const double lx = std::log(static_cast<double>(t.tets)), ly = std::log(t.seconds);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace jetgroove::fdem
