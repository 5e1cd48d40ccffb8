// Detection cost benchmark (a documented command, not a test): time per contact detection on
// random tet packings of growing size and the fitted exponent of time ~ n^k.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

namespace jetgroove::fdem {

// A random packing of n tets: one tet per cell of a cubic lattice of spacing `spacing` [m],
// corners drawn uniformly in a ball of radius `radius` [m] around the jittered cell centre
// (radius > spacing/2 makes neighbours overlap). Deterministic for a seed (splitmix64).
// x: [12n] positions [m]; tet_nodes: [4n] (every tet owns its 4 nodes).
void random_tet_packing(int64_t n, double spacing, double radius, uint64_t seed,
                        std::vector<double>& x, std::vector<int32_t>& tet_nodes);

struct DetectionTiming {
  int64_t tets = 0;
  int64_t pairs = 0;
  double seconds = 0.0;       // process CPU time per detection, best of the repeats [s]
  double wall_seconds = 0.0;  // wall time of the same detection [s]
};

// Times ContactDetector::detect on random_tet_packing(n, 1, 0.6, seed) for every n.
std::vector<DetectionTiming> time_detection(std::span<const int64_t> sizes, int repeats,
                                            uint64_t seed);

// Least-squares slope of log(seconds) (CPU time: insensitive to other load on the machine)
// against log(tets) [-].
double detection_cost_exponent(std::span<const DetectionTiming> timings);

}  // namespace jetgroove::fdem
