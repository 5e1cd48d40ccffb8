// Voronoi-type granite microstructure: a power diagram whose cells are grains with
// mineral-specific sizes, tuned so the realised volume fractions in the region and the grain
// volumes match the request; reproducible from an integer seed. Tets take the grain of their
// centroid (assign_grains).
#pragma once
#include <cstdint>
#include <vector>

#include "fdem/granite/material_library.hpp"
#include "fdem/granite/power_diagram.hpp"

namespace jetgroove::fdem {

struct MicrostructureSpec {
  GrainBox region;                     // [m] microstructure region (inside it tets take grains)
  uint64_t seed = 0;                   // integer seed: same seed, same microstructure
  std::vector<MineralShare> minerals;  // requested fractions (sum 1) and grain sizes
  // Numerical settings (<= 0: automatic).
  double margin = 0.0;          // [m] padding of the generation box around the region; auto: 0.5 max_size
  double sample_spacing = 0.0;  // [m] tuning sample grid; auto: smallest mean_size / 6
  int max_iterations = 80;      // weight-tuning iterations in all [-]
  double volume_tolerance = 0.05;     // grain tuning stops when Microstructure::volume_error is below [-]
  double fraction_tolerance = 0.005;  // mineral tuning stops when every |realised / requested - 1| is below [-]
};

struct Microstructure {
  PowerDiagram diagram;              // grain g = seed g
  GrainBox region;                   // [m]
  std::vector<int32_t> grain_mineral;       // [G] mineral index (MaterialLibrary::minerals)
  std::vector<double> grain_target_volume;  // [G] requested whole-grain volume [m3]
  std::vector<double> grain_volume;         // [G] realised whole-grain volume (tuning samples) [m3]
  std::vector<double> grain_region_volume;  // [G] realised volume inside the region [m3]
  int iterations = 0;                       // tuning iterations used [-]
  // sum |V_g - V_target,g| / box volume at the end: the fraction of volume in the wrong grain [-]
  double volume_error = 0.0;
  std::vector<double> grain_centroid;       // [3G] centroid of each whole grain (tuning samples) [m]

  int32_t grain_count() const { return static_cast<int32_t>(grain_mineral.size()); }
  int32_t locate(const double* p) const { return diagram.locate(p); }  // grain at p [3] [m]
};

// Builds the microstructure. Throws common::ConfigError if the request cannot be met (empty
// region, fractions not summing to 1, a sample grid too large).
Microstructure generate_microstructure(const MicrostructureSpec& spec);

// Grain of each tet centroid: centroids [3n] xyz per tet [m] -> [n] grain id, -1 outside the
// region (Macro).
std::vector<int32_t> assign_grains(const Microstructure& ms, const double* centroids, size_t n);

struct MineralStats {
  int mineral = -1;                   // index into MaterialLibrary::minerals
  double requested_fraction = 0.0;    // [-]
  double realised_fraction = 0.0;     // [-] volume fraction in the region
  double requested_mean_size = 0.0;   // [m]
  double realised_mean_size = 0.0;    // [m] mean equivalent-sphere diameter of whole grains centred in the region
  double realised_min_size = 0.0;     // [m]
  double realised_max_size = 0.0;     // [m]
  int32_t grains = 0;                 // grains of this mineral whose centroid lies in the region
};

// Realised fractions from tets: tet_grain [n] (assign_grains), tet_volume [n] [m3] (empty: equal
// volumes). Grain sizes are those of the whole grains present, from the tuning samples.
std::vector<MineralStats> microstructure_report(const Microstructure& ms, const MicrostructureSpec& spec,
                                                const std::vector<int32_t>& tet_grain,
                                                const std::vector<double>& tet_volume);
// The same from the tuning samples alone (no tets).
std::vector<MineralStats> microstructure_report(const Microstructure& ms, const MicrostructureSpec& spec);

}  // namespace jetgroove::fdem
