// Microstructure generation: grain sizes drawn per mineral, seeds placed by random sequential
// addition of non-overlapping spheres, power weights tuned on a sample grid until grain volumes
// and the region's mineral fractions match the request (docs/fdem.md "Granite").
#include "fdem/granite/microstructure.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <cstdlib>

#include "common/error.hpp"
#include "common/log.hpp"
#include "fdem/granite/seeded_random.hpp"

namespace jetgroove::fdem {

using common::cat;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPacking = 0.25;  // sphere volume fraction of the initial seed packing [-]
constexpr uint64_t kStreamSizes = 1, kStreamSeeds = 2;

double sphere_volume(double d) { return kPi / 6.0 * d * d * d; }
double equivalent_diameter(double v) { return std::cbrt(6.0 * v / kPi); }

// Diameter distribution d(u) = min + (max - min) u^k, u uniform on (0,1): its mean is
// min + (max - min) / (k + 1), so k is fixed by the requested mean; skewed to small grains.
double diameter_at(const MineralShare& s, double u) {
  if (!(s.max_size > s.min_size)) return s.mean_size;
  const double k = (s.max_size - s.min_size) / (s.mean_size - s.min_size) - 1.0;
  return s.min_size + (s.max_size - s.min_size) * std::pow(u, k);
}

double mean_grain_volume(const MineralShare& s) {
  constexpr int n = 4000;  // midpoint rule: far below the sampling noise of any grain count
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += sphere_volume(diameter_at(s, (i + 0.5) / n));
  return sum / n;
}

struct Grain {
  int mineral;
  double volume;  // target [m3]
};

// Grain targets: count from the volume budget, diameters by stratified sampling (one draw per
// 1/n quantile, so the drawn mean is close to the requested one), volumes scaled to fill f V.
std::vector<Grain> draw_grains(const MicrostructureSpec& spec, double domain_volume) {
  SeededRandom rng(spec.seed, kStreamSizes);
  std::vector<Grain> grains;
  for (const auto& s : spec.minerals) {
    const double budget = s.fraction * domain_volume;
    const long n = std::max(1L, std::lround(budget / mean_grain_volume(s)));
    std::vector<double> v(n);
    for (long i = 0; i < n; ++i) v[i] = sphere_volume(diameter_at(s, (i + rng.uniform()) / n));
    const double scale = budget / std::accumulate(v.begin(), v.end(), 0.0);
    for (double x : v) grains.push_back({s.mineral, x * scale});
  }
  if (grains.size() > 2'000'000)
    throw common::ConfigError(cat("granite microstructure: ", grains.size(),
                                  " grains requested; enlarge the grain sizes or shrink the region"));
  // Largest first: big spheres are placed while there is room for them.
  std::stable_sort(grains.begin(), grains.end(), [](const Grain& a, const Grain& b) { return a.volume > b.volume; });
  return grains;
}

// Random sequential addition of non-overlapping spheres of radius kPacking^(1/3) x the
// grain's equivalent radius; a sphere that finds no room in 1000 tries shrinks by 10 %.
// Returns seeds [3G] and radii [G]; the power diagram of such spheres has no empty cell.
void place_seeds(const MicrostructureSpec& spec, const GrainBox& dom, const std::vector<Grain>& grains,
                 std::vector<double>& seeds, std::vector<double>& radius) {
  SeededRandom rng(spec.seed, kStreamSeeds);
  const double kappa = std::cbrt(kPacking);
  const double r_max = kappa * 0.5 * equivalent_diameter(grains.front().volume);
  std::array<int, 3> n;
  std::array<double, 3> cell;
  for (int k = 0; k < 3; ++k) {
    const double len = dom.hi[k] - dom.lo[k];
    n[k] = std::max(1, static_cast<int>(len / (2.0 * r_max)));
    cell[k] = len / n[k];
  }
  std::vector<std::vector<int32_t>> bins(static_cast<size_t>(n[0]) * n[1] * n[2]);
  auto coord = [&](const double* p, int k) { return std::clamp(int((p[k] - dom.lo[k]) / cell[k]), 0, n[k] - 1); };
  seeds.assign(3 * grains.size(), 0.0);
  radius.assign(grains.size(), 0.0);
  for (size_t g = 0; g < grains.size(); ++g) {
    double r = kappa * 0.5 * equivalent_diameter(grains[g].volume);
    double* p = &seeds[3 * g];
    for (int attempt = 0;; ++attempt) {
      if (attempt > 0 && attempt % 1000 == 0) r *= 0.9;
      for (int k = 0; k < 3; ++k) p[k] = rng.uniform(dom.lo[k], dom.hi[k]);
      bool free = true;
      const int c[3] = {coord(p, 0), coord(p, 1), coord(p, 2)};
      for (int z = std::max(0, c[2] - 1); free && z <= std::min(n[2] - 1, c[2] + 1); ++z)
        for (int y = std::max(0, c[1] - 1); free && y <= std::min(n[1] - 1, c[1] + 1); ++y)
          for (int x = std::max(0, c[0] - 1); free && x <= std::min(n[0] - 1, c[0] + 1); ++x)
            for (int32_t o : bins[(size_t(z) * n[1] + y) * n[0] + x]) {
              const double* q = &seeds[3 * o];
              const double d2 = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]);
              if (d2 < (r + radius[o]) * (r + radius[o])) { free = false; break; }
            }
      if (free) break;
    }
    radius[g] = r;
    bins[(size_t(coord(p, 2)) * n[1] + coord(p, 1)) * n[0] + coord(p, 0)].push_back(static_cast<int32_t>(g));
  }
}

// Regular sample grid (cell centres) over the generation box, with a flag for the region.
struct Samples {
  std::array<int, 3> n;
  std::array<double, 3> h;  // [m]
  double dv = 0.0;          // [m3] volume per sample
};

Samples make_samples(const GrainBox& dom, double spacing) {
  Samples s;
  double total = 1.0;
  for (int k = 0; k < 3; ++k) {
    const double len = dom.hi[k] - dom.lo[k];
    s.n[k] = std::max(1, static_cast<int>(std::ceil(len / spacing)));
    s.h[k] = len / s.n[k];
    total *= s.n[k];
  }
  if (total > 3e7)
    throw common::ConfigError(cat("granite microstructure: the tuning grid of spacing ", spacing, " m has ", total,
                                  " samples (limit 3e7): increase sampling.spacing"));
  s.dv = s.h[0] * s.h[1] * s.h[2];
  return s;
}

// Counts samples per grain (whole box) and per grain inside the region.
void measure(const PowerDiagram& pd, const GrainBox& dom, const GrainBox& region, const Samples& s,
             std::vector<double>& vol, std::vector<double>& region_vol, std::vector<double>& centroid) {
  std::fill(vol.begin(), vol.end(), 0.0);
  std::fill(region_vol.begin(), region_vol.end(), 0.0);
  std::fill(centroid.begin(), centroid.end(), 0.0);
  double p[3];
  for (int z = 0; z < s.n[2]; ++z) {
    p[2] = dom.lo[2] + (z + 0.5) * s.h[2];
    for (int y = 0; y < s.n[1]; ++y) {
      p[1] = dom.lo[1] + (y + 0.5) * s.h[1];
      for (int x = 0; x < s.n[0]; ++x) {
        p[0] = dom.lo[0] + (x + 0.5) * s.h[0];
        const int32_t g = pd.locate(p);
        vol[g] += s.dv;
        for (int k = 0; k < 3; ++k) centroid[3 * g + k] += p[k];
        if (region.contains(p)) region_vol[g] += s.dv;
      }
    }
  }
  for (size_t g = 0; g < vol.size(); ++g)
    for (int k = 0; k < 3; ++k) centroid[3 * g + k] *= vol[g] > 0.0 ? s.dv / vol[g] : 0.0;
}

// Weight tuning. Phase 1 moves each grain's weight toward its target volume; phase 2 shifts
// the weights of whole minerals so the region's fractions match (a window of a few dozen
// large grains misses the box-wide fractions by a few per cent otherwise).
struct Tuner {
  const MicrostructureSpec& spec;
  GrainBox dom;
  std::vector<double> w;        // [G] power weights [m2]
  std::vector<double> f_reg;    // [minerals] realised region fractions [-]
  double f_err = 0.0;           // max |realised / requested - 1| of the region fractions [-]

  void measure_all(Microstructure& ms, const Samples& s) {
    measure(ms.diagram, dom, spec.region, s, ms.grain_volume, ms.grain_region_volume, ms.grain_centroid);
    std::fill(f_reg.begin(), f_reg.end(), 0.0);
    double total = 0.0;
    for (int32_t g = 0; g < ms.grain_count(); ++g) {
      f_reg[ms.grain_mineral[g]] += ms.grain_region_volume[g];
      total += ms.grain_region_volume[g];
    }
    for (double& x : f_reg) x /= total;
    f_err = 0.0;
    for (const auto& m : spec.minerals) f_err = std::max(f_err, std::abs(f_reg[m.mineral] / m.fraction - 1.0));
    double e1 = 0.0;  // misplaced volume: robust to the many tiny grains only a few samples wide
    for (int32_t g = 0; g < ms.grain_count(); ++g) e1 += std::abs(ms.grain_volume[g] - ms.grain_target_volume[g]);
    ms.volume_error = e1 / dom.volume();
    common::log_debug("granite") << "tuning " << ms.iterations << ": region fraction error " << f_err
                                 << ", volume error " << ms.volume_error;
  }

  // dV/dw of a cell of radius R is ~pi R, so dw = 1.5 (R_t^2 - R^2) ~ 3 R dR is ~3/4 of a
  // Newton step: fast, and damped enough for the cells' mutual coupling.
  void grain_step(Microstructure& ms) {
    for (int32_t g = 0; g < ms.grain_count(); ++g) {
      const double rt2 = std::pow(3.0 * ms.grain_target_volume[g] / (4.0 * kPi), 2.0 / 3.0);
      const double r2 = std::pow(3.0 * ms.grain_volume[g] / (4.0 * kPi), 2.0 / 3.0);
      w[g] += 1.5 * (rt2 - r2);
    }
    ms.diagram.set_weights(w);
  }

  // A weight shift dw grows a grain's volume by dV/V ~ 3 dw / (4 R^2); half of the shift that
  // would close the relative fraction error e, i.e. dw = (2/3) e <R^2>, for every mineral.
  void mineral_step(Microstructure& ms) {
    std::vector<double> r2(f_reg.size(), 0.0), n(f_reg.size(), 0.0);
    for (int32_t g = 0; g < ms.grain_count(); ++g) {
      r2[ms.grain_mineral[g]] += std::pow(3.0 * ms.grain_target_volume[g] / (4.0 * kPi), 2.0 / 3.0);
      n[ms.grain_mineral[g]] += 1.0;
    }
    std::vector<double> dw(f_reg.size(), 0.0);
    for (const auto& m : spec.minerals)
      dw[m.mineral] = f_reg[m.mineral] > 0.0 ? (2.0 / 3.0) * (m.fraction / f_reg[m.mineral] - 1.0) * r2[m.mineral] / n[m.mineral]
                                             : r2[m.mineral] / n[m.mineral];
    for (int32_t g = 0; g < ms.grain_count(); ++g) w[g] += dw[ms.grain_mineral[g]];
    ms.diagram.set_weights(w);
  }
};

GrainBox generation_box(const MicrostructureSpec& spec, double& min_mean) {
  if (!(spec.region.volume() > 0.0)) throw common::ConfigError("granite microstructure: the region has no volume");
  double f_sum = 0.0, max_size = 0.0;
  min_mean = 1e300;
  for (const auto& m : spec.minerals) {
    f_sum += m.fraction;
    max_size = std::max(max_size, m.max_size);
    min_mean = std::min(min_mean, m.mean_size);
  }
  if (spec.minerals.empty() || std::abs(f_sum - 1.0) > 1e-6)
    throw common::ConfigError(cat("granite microstructure: mineral fractions must sum to 1, got ", f_sum));
  const double margin = spec.margin > 0.0 ? spec.margin : 0.5 * max_size;
  GrainBox dom = spec.region;
  for (int k = 0; k < 3; ++k) {
    dom.lo[k] -= margin;
    dom.hi[k] += margin;
  }
  return dom;
}

}  // namespace

Microstructure generate_microstructure(const MicrostructureSpec& spec) {
  double min_mean = 0.0;
  const GrainBox dom = generation_box(spec, min_mean);
  const auto grains = draw_grains(spec, dom.volume());
  std::vector<double> seeds, radius;
  place_seeds(spec, dom, grains, seeds, radius);
  int n_minerals = 0;
  for (const auto& m : spec.minerals) n_minerals = std::max(n_minerals, m.mineral + 1);
  Tuner tuner{spec, dom, std::vector<double>(grains.size()), std::vector<double>(n_minerals, 0.0)};
  Microstructure ms;
  ms.region = spec.region;
  for (size_t g = 0; g < grains.size(); ++g) {
    tuner.w[g] = radius[g] * radius[g];  // spheres' power diagram: no empty cell to start with
    ms.grain_mineral.push_back(grains[g].mineral);
    ms.grain_target_volume.push_back(grains[g].volume);
  }
  ms.diagram = PowerDiagram(dom, seeds, tuner.w, 0.75 * min_mean);  // blocks ~ half the smallest grains
  const size_t ng = grains.size();
  ms.grain_volume.assign(ng, 0.0);
  ms.grain_region_volume.assign(ng, 0.0);
  ms.grain_centroid.assign(3 * ng, 0.0);
  // Grain volumes on a grid twice as coarse (8x cheaper), then on the fine one; region
  // fractions last, on the fine grid. The phases end by 1/2, 3/4 and all of max_iterations.
  const double spacing = spec.sample_spacing > 0.0 ? spec.sample_spacing : min_mean / 6.0;
  const Samples coarse = make_samples(dom, 2.0 * spacing), fine = make_samples(dom, spacing);
  const int budget[3] = {spec.max_iterations / 2, 3 * spec.max_iterations / 4, spec.max_iterations};  // cumulative
  const Samples* grid[3] = {&coarse, &fine, &fine};
  for (int phase = 0; phase < 3; ++phase) {
    for (;;) {
      ++ms.iterations;
      tuner.measure_all(ms, *grid[phase]);
      const bool done = phase < 2 ? ms.volume_error < spec.volume_tolerance : tuner.f_err < spec.fraction_tolerance;
      if (done || ms.iterations >= budget[phase]) break;
      phase < 2 ? tuner.grain_step(ms) : tuner.mineral_step(ms);
    }
  }
  common::log_info("granite") << "microstructure: " << ng << " grains, " << ms.iterations
                              << " tuning iterations, region fraction error " << tuner.f_err << ", volume error "
                              << ms.volume_error;
  return ms;
}

std::vector<int32_t> assign_grains(const Microstructure& ms, const double* centroids, size_t n) {
  std::vector<int32_t> out(n, -1);
  for (size_t i = 0; i < n; ++i)
    if (ms.region.contains(centroids + 3 * i)) out[i] = ms.locate(centroids + 3 * i);
  return out;
}

namespace {
std::vector<MineralStats> report_from(const Microstructure& ms, const MicrostructureSpec& spec,
                                      const std::vector<double>& region_vol) {
  std::vector<MineralStats> out;
  double total = std::accumulate(region_vol.begin(), region_vol.end(), 0.0);
  for (const auto& m : spec.minerals) {
    MineralStats s;
    s.mineral = m.mineral;
    s.requested_fraction = m.fraction;
    s.requested_mean_size = m.mean_size;
    s.realised_min_size = 1e300;
    double vol = 0.0, dsum = 0.0;
    for (int32_t g = 0; g < ms.grain_count(); ++g) {
      if (ms.grain_mineral[g] != m.mineral) continue;
      vol += region_vol[g];
      // Sizes of the grains whose centroid lies in the region: grains merely touching it would
      // favour large ones (a big grain reaches the region from farther away).
      if (!(ms.grain_volume[g] > 0.0) || !ms.region.contains(&ms.grain_centroid[3 * g])) continue;
      const double d = equivalent_diameter(ms.grain_volume[g]);
      dsum += d;
      s.realised_min_size = std::min(s.realised_min_size, d);
      s.realised_max_size = std::max(s.realised_max_size, d);
      ++s.grains;
    }
    s.realised_fraction = total > 0.0 ? vol / total : 0.0;
    s.realised_mean_size = s.grains ? dsum / s.grains : 0.0;
    if (!s.grains) s.realised_min_size = 0.0;
    out.push_back(s);
  }
  return out;
}
}  // namespace

std::vector<MineralStats> microstructure_report(const Microstructure& ms, const MicrostructureSpec& spec,
                                                const std::vector<int32_t>& tet_grain,
                                                const std::vector<double>& tet_volume) {
  if (!tet_volume.empty() && tet_volume.size() != tet_grain.size())
    throw common::InternalError("microstructure_report: tet_volume and tet_grain differ in size");
  std::vector<double> region_vol(ms.grain_count(), 0.0);
  for (size_t t = 0; t < tet_grain.size(); ++t)
    if (tet_grain[t] >= 0) region_vol[tet_grain[t]] += tet_volume.empty() ? 1.0 : tet_volume[t];
  return report_from(ms, spec, region_vol);
}

std::vector<MineralStats> microstructure_report(const Microstructure& ms, const MicrostructureSpec& spec) {
  return report_from(ms, spec, ms.grain_region_volume);
}

}  // namespace jetgroove::fdem
