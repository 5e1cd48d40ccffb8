// Power (Laguerre) diagram of weighted seeds in a box, with fast point location: the cell of
// seed i is where the power distance |x - s_i|^2 - w_i is smallest. A block grid stores, per
// block, the few seeds that can win anywhere in it, so a query scans ~10 seeds.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace jetgroove::fdem {

// Axis-aligned box [lo, hi] [m].
struct GrainBox {
  std::array<double, 3> lo{0, 0, 0};  // [m]
  std::array<double, 3> hi{0, 0, 0};  // [m]
  double volume() const { return (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]); }
  bool contains(const double* p) const {
    return p[0] >= lo[0] && p[0] <= hi[0] && p[1] >= lo[1] && p[1] <= hi[1] && p[2] >= lo[2] && p[2] <= hi[2];
  }
};

class PowerDiagram {
public:
  PowerDiagram() = default;
  // seeds: [3S] xyz per seed [m], inside `domain`; weights: [S] [m2]; block: block edge [m].
  PowerDiagram(const GrainBox& domain, std::vector<double> seeds, std::vector<double> weights, double block);

  // Replaces the weights [S] [m2] (seeds stay) and rebuilds the candidate lists.
  void set_weights(std::vector<double> weights);

  // Seed whose cell holds p [3] (points outside the domain are clamped onto it first). Ties go
  // to the lower seed index, so the result is deterministic.
  int32_t locate(const double* p) const;
  // Batch form: pts [3n] xyz per point [m] -> out [n].
  void locate(const double* pts, size_t n, int32_t* out) const;

  const GrainBox& domain() const { return domain_; }
  const std::vector<double>& seeds() const { return seeds_; }      // [3S] [m]
  const std::vector<double>& weights() const { return weights_; }  // [S] [m2]
  int32_t seed_count() const { return static_cast<int32_t>(weights_.size()); }
  // Mean candidate-list length (cost of a query) [-].
  double mean_candidates() const;

private:
  struct Grid {
    std::array<int, 3> n{1, 1, 1};
    std::array<double, 3> cell{1, 1, 1};  // [m]
    int index(const std::array<int, 3>& c) const { return (c[2] * n[1] + c[1]) * n[0] + c[0]; }
    std::array<int, 3> coord(const GrainBox& dom, const double* p) const;
  };
  void bin_seeds();
  void build_blocks();
  void block_candidates(const GrainBox& b, std::vector<int32_t>& out) const;
  double initial_bound(const GrainBox& b) const;
  double bin_gap2(const GrainBox& b, const std::array<int, 3>& c) const;

  GrainBox domain_;
  std::vector<double> seeds_, weights_;
  double w_max_ = 0.0;
  Grid seed_grid_, block_grid_;
  std::vector<int32_t> bin_offset_, bin_seed_;      // seeds of seed bin k: bin_seed_[bin_offset_[k]..]
  std::vector<double> bin_w_max_;                   // [bins] largest weight in each seed bin [m2]
  std::vector<int32_t> block_offset_, block_cand_;  // candidates of block k
};

}  // namespace jetgroove::fdem
