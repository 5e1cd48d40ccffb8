// fdem_fracture_bench: prints the time per contact detection for random tet packings of
// 1e4, 1e5, 1e6 tets (or the sizes given as arguments) and the fitted cost exponent.
// Run with OMP_NUM_THREADS=1 for the exponent (CPU time of idle OpenMP threads spinning is
// counted otherwise).
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <vector>

#include "fdem/fracture/detection_benchmark.hpp"

int main(int argc, char** argv) {
  try {
    std::vector<int64_t> sizes;
    for (int i = 1; i < argc; ++i) sizes.push_back(std::atoll(argv[i]));
    if (sizes.empty()) sizes = {10000, 100000, 1000000};
    const auto timings = jetgroove::fdem::time_detection(sizes, 3, 12345);
    std::printf("%12s %12s %14s %14s %14s\n", "tets", "pairs", "cpu s/detect", "cpu us/tet",
                "wall s/detect");
    for (const auto& t : timings)
      std::printf("%12lld %12lld %14.6f %14.4f %14.6f\n", static_cast<long long>(t.tets),
                  static_cast<long long>(t.pairs), t.seconds, 1e6 * t.seconds / t.tets,
                  t.wall_seconds);
    std::printf("cost exponent k (time ~ n^k): %.4f\n",
                jetgroove::fdem::detection_cost_exponent(timings));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fdem_fracture_bench: %s\n", e.what());
    return 1;
  }
}
