// Power-diagram point location: seed bins + per-block candidate lists (see the header).
#include "fdem/granite/power_diagram.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "common/error.hpp"
#include "common/log.hpp"

namespace jetgroove::fdem {

namespace {

// Squared distance from p to the nearest / farthest point of box b.
double dmin2(const GrainBox& b, const double* p) {
  double s = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double d = std::max({b.lo[k] - p[k], 0.0, p[k] - b.hi[k]});
    s += d * d;
  }
  return s;
}
double dmax2(const GrainBox& b, const double* p) {
  double s = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double d = std::max(std::abs(p[k] - b.lo[k]), std::abs(p[k] - b.hi[k]));
    s += d * d;
  }
  return s;
}

}  // namespace

std::array<int, 3> PowerDiagram::Grid::coord(const GrainBox& dom, const double* p) const {
  std::array<int, 3> c;
  for (int k = 0; k < 3; ++k)
    c[k] = std::clamp(static_cast<int>(std::floor((p[k] - dom.lo[k]) / cell[k])), 0, n[k] - 1);
  return c;
}

PowerDiagram::PowerDiagram(const GrainBox& domain, std::vector<double> seeds, std::vector<double> weights,
                           double block)
    : domain_(domain), seeds_(std::move(seeds)) {
  if (seeds_.size() != 3 * weights.size() || weights.empty() || !(block > 0.0) || !(domain.volume() > 0.0))
    throw common::InternalError("PowerDiagram: need >= 1 seed, 3 coordinates per weight, a positive block size");
  // Seed bins hold ~2 seeds each on average; blocks are the given size.
  const double bin = std::cbrt(2.0 * domain.volume() / static_cast<double>(weights.size()));
  for (int k = 0; k < 3; ++k) {
    const double len = domain.hi[k] - domain.lo[k];
    seed_grid_.n[k] = std::max(1, static_cast<int>(std::ceil(len / bin)));
    seed_grid_.cell[k] = len / seed_grid_.n[k];
    block_grid_.n[k] = std::max(1, static_cast<int>(std::ceil(len / block)));
    block_grid_.cell[k] = len / block_grid_.n[k];
  }
  const double blocks = double(block_grid_.n[0]) * block_grid_.n[1] * block_grid_.n[2];
  if (blocks > 5e7)
    throw common::ConfigError(common::cat("power diagram: ", blocks, " lookup blocks of ", block,
                                          " m: the block size is too small for the domain"));
  bin_seeds();
  set_weights(std::move(weights));
}

void PowerDiagram::bin_seeds() {
  const int nbins = seed_grid_.n[0] * seed_grid_.n[1] * seed_grid_.n[2];
  bin_offset_.assign(nbins + 1, 0);
  const int32_t s_count = static_cast<int32_t>(seeds_.size() / 3);
  std::vector<int32_t> bin_of(s_count);
  for (int32_t s = 0; s < s_count; ++s) {
    bin_of[s] = seed_grid_.index(seed_grid_.coord(domain_, &seeds_[3 * s]));
    ++bin_offset_[bin_of[s] + 1];
  }
  for (int k = 0; k < nbins; ++k) bin_offset_[k + 1] += bin_offset_[k];
  bin_seed_.assign(s_count, 0);
  std::vector<int32_t> fill(bin_offset_.begin(), bin_offset_.end() - 1);
  for (int32_t s = 0; s < s_count; ++s) bin_seed_[fill[bin_of[s]]++] = s;  // increasing s per bin
}

void PowerDiagram::set_weights(std::vector<double> weights) {
  if (weights.size() * 3 != seeds_.size()) throw common::InternalError("PowerDiagram::set_weights: wrong size");
  weights_ = std::move(weights);
  w_max_ = *std::max_element(weights_.begin(), weights_.end());
  bin_w_max_.assign(bin_offset_.size() - 1, -std::numeric_limits<double>::infinity());
  for (size_t k = 0; k + 1 < bin_offset_.size(); ++k)
    for (int32_t i = bin_offset_[k]; i < bin_offset_[k + 1]; ++i)
      bin_w_max_[k] = std::max(bin_w_max_[k], weights_[bin_seed_[i]]);
  build_blocks();
}

// An upper bound on the smallest power distance over block b: the farthest-corner power of
// the seeds in the bins around the block centre (rings grow until one seed is seen).
double PowerDiagram::initial_bound(const GrainBox& b) const {
  const double c[3] = {0.5 * (b.lo[0] + b.hi[0]), 0.5 * (b.lo[1] + b.hi[1]), 0.5 * (b.lo[2] + b.hi[2])};
  const auto cc = seed_grid_.coord(domain_, c);
  double best = std::numeric_limits<double>::infinity();
  const int max_ring = std::max({seed_grid_.n[0], seed_grid_.n[1], seed_grid_.n[2]});
  for (int ring = 1; ring <= max_ring && !std::isfinite(best); ++ring) {
    std::array<int, 3> lo, hi;
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::max(0, cc[k] - ring);
      hi[k] = std::min(seed_grid_.n[k] - 1, cc[k] + ring);
    }
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int x = lo[0]; x <= hi[0]; ++x) {
          const int bin = seed_grid_.index({x, y, z});
          for (int32_t i = bin_offset_[bin]; i < bin_offset_[bin + 1]; ++i) {
            const int32_t s = bin_seed_[i];
            best = std::min(best, dmax2(b, &seeds_[3 * s]) - weights_[s]);
          }
        }
  }
  return best;
}

// Every seed that can win somewhere in b: its lowest power over b is <= the bound u; such a
// seed lies within sqrt(u + w_max) of b.
void PowerDiagram::block_candidates(const GrainBox& b, std::vector<int32_t>& out) const {
  const double u = initial_bound(b);
  const double reach = std::sqrt(std::max(0.0, u + w_max_));
  double lo_p[3], hi_p[3];
  for (int k = 0; k < 3; ++k) {
    lo_p[k] = b.lo[k] - reach;
    hi_p[k] = b.hi[k] + reach;
  }
  const auto lo = seed_grid_.coord(domain_, lo_p), hi = seed_grid_.coord(domain_, hi_p);
  out.clear();
  for (int z = lo[2]; z <= hi[2]; ++z)
    for (int y = lo[1]; y <= hi[1]; ++y)
      for (int x = lo[0]; x <= hi[0]; ++x) {
        const int bin = seed_grid_.index({x, y, z});
        if (bin_gap2(b, {x, y, z}) - bin_w_max_[bin] > u) continue;  // no seed of this bin can win
        for (int32_t i = bin_offset_[bin]; i < bin_offset_[bin + 1]; ++i) {
          const int32_t s = bin_seed_[i];
          if (dmin2(b, &seeds_[3 * s]) - weights_[s] <= u) out.push_back(s);
        }
      }
  std::sort(out.begin(), out.end());  // lower index first: deterministic tie-breaking
}

// Squared gap between block b and seed bin c (0 if they overlap).
double PowerDiagram::bin_gap2(const GrainBox& b, const std::array<int, 3>& c) const {
  double s = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double lo = domain_.lo[k] + c[k] * seed_grid_.cell[k], hi = lo + seed_grid_.cell[k];
    const double d = std::max({lo - b.hi[k], 0.0, b.lo[k] - hi});
    s += d * d;
  }
  return s;
}

void PowerDiagram::build_blocks() {
  const auto& g = block_grid_;
  block_offset_.assign(1, 0);
  block_cand_.clear();
  std::vector<int32_t> cand;
  for (int z = 0; z < g.n[2]; ++z)
    for (int y = 0; y < g.n[1]; ++y)
      for (int x = 0; x < g.n[0]; ++x) {
        GrainBox b;
        const int c[3] = {x, y, z};
        for (int k = 0; k < 3; ++k) {
          b.lo[k] = domain_.lo[k] + c[k] * g.cell[k];
          b.hi[k] = b.lo[k] + g.cell[k];
        }
        block_candidates(b, cand);
        block_cand_.insert(block_cand_.end(), cand.begin(), cand.end());
        block_offset_.push_back(static_cast<int32_t>(block_cand_.size()));
      }
}

int32_t PowerDiagram::locate(const double* p) const {
  double q[3];
  for (int k = 0; k < 3; ++k) q[k] = std::clamp(p[k], domain_.lo[k], domain_.hi[k]);
  const int blk = block_grid_.index(block_grid_.coord(domain_, q));
  int32_t best = -1;
  double best_pow = std::numeric_limits<double>::infinity();
  for (int32_t i = block_offset_[blk]; i < block_offset_[blk + 1]; ++i) {
    const int32_t s = block_cand_[i];
    const double* x = &seeds_[3 * s];
    const double dx = q[0] - x[0], dy = q[1] - x[1], dz = q[2] - x[2];
    const double pw = dx * dx + dy * dy + dz * dz - weights_[s];
    if (pw < best_pow) {
      best_pow = pw;
      best = s;
    }
  }
  return best;
}

void PowerDiagram::locate(const double* pts, size_t n, int32_t* out) const {
  for (size_t i = 0; i < n; ++i) out[i] = locate(pts + 3 * i);
}

double PowerDiagram::mean_candidates() const {
  return static_cast<double>(block_cand_.size()) / static_cast<double>(block_offset_.size() - 1);
}

}  // namespace jetgroove::fdem
