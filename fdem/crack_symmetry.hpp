// Rotational symmetry of a joint damage field about a vertical jet axis (issue 5, acceptance 7):
// the damage envelope per angular sector against the same measure of the axisymmetrised field
// sampled on the same joints, plus the angular harmonics and the damage centroid.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "fdem/topology.hpp"

namespace jetgroove::fdem {

struct CrackSymmetrySpec {
  std::array<double, 2> axis{0.0, 0.0};  // jet axis (x, y) [m]
  int sectors = 8;                       // angular sectors of the envelope [-]
  double envelope_fraction = 0.9;        // sector radius holding this fraction of its damage [-]
  double ring_width = 0.0;               // [m] radial bin of the axisymmetrisation (e.g. h)
  double layer_depth = 0.0;              // [m] depth bin of the axisymmetrisation (e.g. h)
};

// Symmetry measures of one damage field (weights w_j = damage d_j in [0, 1] of joint j at its
// reference centroid; joints with d_j = 0 carry no weight).
struct SymmetryMeasures {
  double damage_sum = 0.0;                // sum of d_j [-]
  double centroid_offset = 0.0;           // |sum d_j (x_j, y_j) - axis| / sum d_j [m]
  std::array<double, 4> harmonic{};       // |sum d_j e^{i k theta_j}| / sum d_j, k = 0..3 [-]
  std::vector<double> sector_radius;      // [sectors] envelope radius per sector [m]
  double radius_mean = 0.0;               // mean of sector_radius [m]
  double radius_spread = 0.0;             // max - min of sector_radius [m]
  double radius_rms = 0.0;                // rms deviation of sector_radius from its mean [m]
};

struct CrackSymmetry {
  int32_t damaged = 0;       // joints with d > 0
  int32_t broken = 0;        // joints with d >= 1
  SymmetryMeasures measured;
  // The same measures of the axisymmetrised field: each joint gets the mean damage of the
  // (ring, layer) bin it falls in, so what remains is the sampling of this mesh alone.
  SymmetryMeasures axisymmetric;
};

SymmetryMeasures symmetry_measures(const std::vector<double>& xyz, const std::vector<double>& w,
                                   const CrackSymmetrySpec& spec);
// Joint reference centroids [3J] [m] of a topology.
std::vector<double> joint_centroids(const Topology& topo);
// damage: [J] per joint (Simulation::joint_damage()). Throws ConfigError on bad spec or sizes.
CrackSymmetry crack_symmetry(const Topology& topo, const std::vector<double>& damage,
                             const CrackSymmetrySpec& spec);

}  // namespace jetgroove::fdem
