// Portable seeded random numbers for the microstructure: std::mt19937_64 is specified bit for
// bit by the standard, the std distributions are not, so the few we need are written here.
#pragma once
#include <cstdint>
#include <random>

namespace jetgroove::fdem {

class SeededRandom {
public:
  // `stream` separates independent uses of one user seed (seeds, sizes, defects, ...).
  SeededRandom(uint64_t seed, uint64_t stream) : gen_(seed * 0x9E3779B97F4A7C15ULL ^ (stream + 1)) {}

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(gen_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  // Uniform integer in [0, n), n > 0, without modulo bias (rejection of the top remainder).
  uint64_t below(uint64_t n) {
    const uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    uint64_t r = gen_();
    while (r >= limit) r = gen_();
    return r % n;
  }

private:
  std::mt19937_64 gen_;
};

}  // namespace jetgroove::fdem
